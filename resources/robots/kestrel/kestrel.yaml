# Glissade robot profile for the Kestrel package (scripts/make_kestrel.py). The package has no
# SRDF: the half-sitting below is the one published with it, a little off the stance (Glissade
# projects it on load; `glissade-cli check-robot` reports by how much). No walk: keys: the gait
# is derived from the robot's legs, soles and CoM height.
name: kestrel
urdf: urdf/kestrel.urdf
packages: { kestrel_description: . }
feet:
  left:  { link: l_foot, sole_center: [0.02, 0.0, -0.09], sole_size: [0.2, 0.08] }
  right: { link: r_foot, sole_center: [0.02, 0.0, -0.09], sole_size: [0.2, 0.08] }
hands:
  right: { link: r_hand, point: [0.0, 0.0, -0.10] }
  left:  { link: l_hand, point: [0.0, 0.0, -0.10] }
locked_joints: [r_index_proximal, l_index_proximal]
# The URDF's efforts are TALOS's published ones scaled to this robot (scripts/effort_limits.py):
# verify fails a walk that needs more, and simulate clamps at them.
effort_limits: published
half_sitting:
  torso_pitch: 0
  l_hip_pitch: -0.4
  l_knee: 0.8
  l_ankle_pitch: -0.4
  l_ankle_roll: 0.02
  l_shoulder_pitch: 0.25
  l_shoulder_roll: 0.15
  l_elbow: -0.5
  l_index_proximal: 0.3
  r_hip_pitch: -0.4
  r_knee: 0.8
  r_ankle_pitch: -0.4
  r_ankle_roll: 0.018
  r_shoulder_pitch: 0.25
  r_shoulder_roll: -0.15
  r_elbow: -0.5
  r_index_proximal: -0.3
disable_collisions:
  - [pelvis, l_thigh]
  - [l_shin, l_foot]
  - [pelvis, r_thigh]
  - [r_shin, r_foot]
  - [pelvis, torso]
  - [torso, head]
  - [l_shoulder_link, l_upper_arm]
  - [l_forearm, l_hand]
  - [r_shoulder_link, r_upper_arm]
  - [r_forearm, r_hand]
