# The cluttered scene (cluttered.yaml) with Osprey (scripts/make_osprey.py), a test robot whose
# collision geometry is its dense, non-convex visual COLLADA, as many published packages ship.
name: osprey_cluttered
robot: ../resources/robots/osprey/osprey.yaml
environment:
  - { name: wall_left, mesh: cluttered/wall.obj, pose: { xyz: [0.25, 0.8, 0] }, color: [0.8, 0.8, 0.75, 1] }
  - { name: wall_right, mesh: cluttered/wall.obj, pose: { xyz: [0.25, -0.8, 0] }, color: [0.8, 0.8, 0.75, 1] }
  - { name: head_bar, mesh: cluttered/bar_across.obj, pose: { xyz: [-0.6, 0, 1.52] }, color: [0.8, 0.2, 0.2, 1] }
  - { name: box_left, mesh: cluttered/box.obj, pose: { xyz: [0.2, 0.50, 0.85] }, color: [0.9, 0.6, 0.1, 1] }
  - { name: box_right, mesh: cluttered/box.obj, pose: { xyz: [0.2, -0.50, 0.85] }, color: [0.9, 0.6, 0.1, 1] }
  - { name: chest_bar, mesh: cluttered/bar_side.obj, pose: { xyz: [0.9, 0.525, 1.05] }, color: [0.8, 0.2, 0.2, 1] }
start: { base: [-1.5, 0.0, 0.0] }
goal: { base: [2.0, 0.0, 0.0] }
planner: { seed: 1, clearance: 0.003, timeout: 60, bounds: [-2.0, -0.75, 2.5, 0.75] }
