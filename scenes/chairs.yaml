# Passing between two chairs (Dalibard et al. 2011, first experiment). The 0.58 m gap between
# the armrests is narrower than the robot with its arms down (0.6 m): it must lift or tuck its
# arms above the armrests while walking forward.
name: chairs
robot: ../resources/robots/hrp2c/hrp2c.yaml
environment:
  - name: chairs
    urdf: chairs/chairs.urdf
start: { base: [-1.2, 0.0, 0.0] }
goal: { base: [1.2, 0.0, 0.0] }
planner: { seed: 1, clearance: 0.005, timeout: 30, bounds: [-2.0, -0.35, 2.0, 0.35], yaw: [-0.35, 0.35] }  # between the chairs, facing forward
walk: { single_support: 0.75, double_support: 0.1, step_height: 0.05 }
