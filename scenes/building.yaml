# A user's own building (scripts/make_building.py): an environment URDF of 122 links with doors,
# drawers (some coupled by <mimic>), JPEG-, PNG- and embedded-textured visuals and one missing
# texture. The robot walks from one room's centre through an open double door, then a single
# door, to the centre of the room diagonally across.
name: building
robot: ../resources/robots/hrp2c/hrp2c.yaml
environment:
  - name: building
    urdf: building/building.urdf
    joints: { door0_leaf0_joint: 1.5708, door5_leaf0_joint: 1.5708, room00_cabinet_drawer2_joint: 0.3 }
start: { base: [2.0, 2.0, 0.0] }
goal: { base: [6.0, 6.0, 1.5708] }
planner: { seed: 1, clearance: 0.003, timeout: 60, bounds: [0.3, 0.3, 11.7, 7.7] }
