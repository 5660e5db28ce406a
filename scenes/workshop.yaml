# Down a workshop aisle 1.25 m wide between shelving, across two things on the floor: a rubber
# cable protector (5 cm high, 11 cm deep) laid a little askew, and a board (4 cm by 9 cm) left
# across the way further on. The feet step over both; the body keeps clear of the shelves.
name: workshop
robot: ../resources/robots/hrp2c/hrp2c.yaml
environment:
  - { name: shelving_north, box: [4.4, 0.45, 1.9], pose: { xyz: [0.0, 0.85, 0.95] }, color: [0.45, 0.5, 0.55, 1] }
  - { name: shelving_south, box: [4.4, 0.45, 1.9], pose: { xyz: [0.0, -0.85, 0.95] }, color: [0.45, 0.5, 0.55, 1] }
  - { name: cable_protector, box: [0.11, 1.25, 0.05], pose: { xyz: [-0.45, 0.0, 0.025], rpy: [0, 0, 0.14] }, color: [0.15, 0.15, 0.15, 1] }
  - { name: board, box: [0.09, 1.1, 0.04], pose: { xyz: [0.75, 0.05, 0.02] }, color: [0.75, 0.6, 0.4, 1] }
start: { base: [-1.9, 0.0, 0.0] }
goal: { base: [1.9, 0.0, 0.0] }
planner: { seed: 1, timeout: 30, bounds: [-2.1, -0.45, 2.1, 0.45], yaw: [-0.6, 0.6] }
