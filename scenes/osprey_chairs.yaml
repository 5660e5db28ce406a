# The chairs scene (chairs.yaml) with Osprey (scripts/make_osprey.py), a test robot whose
# collision geometry is its dense, non-convex visual COLLADA, as many published packages ship.
name: osprey_chairs
robot: ../resources/robots/osprey/osprey.yaml
environment:
  - name: chairs
    urdf: chairs/chairs.urdf
start: { base: [-1.2, 0.0, 0.0] }
goal: { base: [1.2, 0.0, 0.0] }
planner: { seed: 1, clearance: 0.005, timeout: 30, bounds: [-2.0, -0.35, 2.0, 0.35], yaw: [-0.35, 0.35] }  # between the chairs, facing forward
