# The apartment scene (apartment.yaml) with Osprey (scripts/make_osprey.py), a test robot whose
# collision geometry is its dense, non-convex visual COLLADA, as many published packages ship.
name: osprey_apartment
robot: ../resources/robots/osprey/osprey.yaml
environment:
  - { name: inner_wall, mesh: apartment/inner_wall.obj, pose: { xyz: [0, 0, 0] }, color: [0.85, 0.83, 0.78, 1] }
  - { name: wall_west, mesh: apartment/wall4.obj, pose: { xyz: [-3.0, 0, 0] }, color: [0.85, 0.83, 0.78, 1] }
  - { name: wall_east, mesh: apartment/wall4.obj, pose: { xyz: [3.0, 0, 0] }, color: [0.85, 0.83, 0.78, 1] }
  - { name: wall_north, mesh: apartment/wall6.obj, pose: { xyz: [0, 2.0, 0] }, color: [0.85, 0.83, 0.78, 1] }
  - { name: wall_south, mesh: apartment/wall6.obj, pose: { xyz: [0, -2.0, 0] }, color: [0.85, 0.83, 0.78, 1] }
  - { name: table, mesh: apartment/table.obj, pose: { xyz: [1.8, 0.8, 0] }, color: [0.55, 0.36, 0.2, 1] }
  - { name: cup, mesh: apartment/cup.obj, pose: { xyz: [1.45, 0.6, 0.75] }, color: [0.9, 0.9, 0.95, 1] }
  - { name: shelf, mesh: apartment/shelf.obj, pose: { xyz: [-2.7, -1.2, 0] }, color: [0.45, 0.3, 0.2, 1] }
  - { name: sofa, mesh: apartment/sofa.obj, pose: { xyz: [-1.2, 1.4, 0], rpy: [0, 0, -1.5708] }, color: [0.3, 0.4, 0.6, 1] }
start: { base: [-1.8, -0.8, 0.0] }
goal: { hand: right, position: [1.45, 0.6, 0.93] }
planner: { seed: 1, clearance: 0.003, timeout: 60, bounds: [-2.8, -1.8, 2.8, 1.8] }
