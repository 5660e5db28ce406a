# From the hall into the study over a wooden door sill: the 0.9 m doorway has a threshold 4 cm
# high and 9 cm deep across it. The feet step over the sill (check-scene lists what they step
# over); nothing else may touch it.
name: doorstep
robot: ../resources/robots/hrp2c/hrp2c.yaml
environment:
  - { name: wall_north, box: [0.12, 1.6, 2.4], pose: { xyz: [0.0, 1.25, 1.2] }, color: [0.86, 0.84, 0.79, 1] }
  - { name: wall_south, box: [0.12, 1.6, 2.4], pose: { xyz: [0.0, -1.25, 1.2] }, color: [0.86, 0.84, 0.79, 1] }
  - { name: lintel, box: [0.12, 0.9, 0.3], pose: { xyz: [0.0, 0.0, 2.25] }, color: [0.86, 0.84, 0.79, 1] }
  - { name: sill, box: [0.09, 0.9, 0.04], pose: { xyz: [0.0, 0.0, 0.02] }, color: [0.55, 0.38, 0.22, 1] }
  - { name: hall_cabinet, box: [0.45, 0.4, 0.9], pose: { xyz: [-1.0, 0.75, 0.45] }, color: [0.5, 0.45, 0.4, 1] }
  - { name: study_desk, box: [1.2, 0.6, 0.75], pose: { xyz: [1.4, -1.05, 0.375] }, color: [0.6, 0.45, 0.3, 1] }
start: { base: [-1.4, -0.3, 0.2] }
goal: { base: [1.3, 0.3, 0.0] }
planner: { seed: 1, timeout: 30, bounds: [-2.0, -1.0, 2.0, 1.0] }
