# The cluttered scene (cluttered.yaml) with the second robot, Kestrel (scripts/make_kestrel.py): 1.7 m,
# 0.20 x 0.08 m soles, its gait derived from its own legs (no walk: keys).
name: kestrel_cluttered
robot: ../resources/robots/kestrel/kestrel.yaml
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
