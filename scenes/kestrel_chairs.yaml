# The chairs scene (chairs.yaml) with the second robot, Kestrel (scripts/make_kestrel.py): 1.7 m,
# 0.20 x 0.08 m soles, its gait derived from its own legs (no walk: keys).
name: kestrel_chairs
robot: ../resources/robots/kestrel/kestrel.yaml
environment:
  - name: chairs
    urdf: chairs/chairs.urdf
start: { base: [-1.2, 0.0, 0.0] }
goal: { base: [1.2, 0.0, 0.0] }
planner: { seed: 1, clearance: 0.005, timeout: 30, bounds: [-2.0, -0.35, 2.0, 0.35], yaw: [-0.35, 0.35] }  # between the chairs, facing forward
