"""Joint effort limits for the generated robots, from a published humanoid of their class.

TALOS (PAL Robotics; 1.75 m, 95 kg, legs 0.38 + 0.325 m) publishes its motors' limits in its URDF
(talos_data/robots/talos_reduced.urdf in Gepetto's example-robot-data): hips 100 (yaw), 160
(roll, pitch), knee 300, ankle 160 (pitch), 100 (roll), torso 78, neck 8 (tilt), 4 (pan), arm
44.64, 22.32, 17.86, elbow 17.86, wrist 3, 6.6, 6.6 N m. A smaller robot needs less: its joints
take TALOS's limits scaled by mass times leg length, the moment its weight makes about a leg.
"""

TALOS_MASS, TALOS_LEG = 95.0, 0.705
TALOS = {
    "hip_yaw": 100, "hip_roll": 160, "hip_pitch": 160, "knee": 300, "ankle_pitch": 160,
    "ankle_roll": 100, "torso": 78, "neck_pitch": 8, "neck_yaw": 4,
    "shoulder_1": 44.64, "shoulder_2": 22.32, "shoulder_3": 17.86, "elbow": 17.86,
    "wrist_1": 3, "wrist_2": 6.6, "wrist_3": 6.6,
}


def effort(role, mass, leg):
    """N m for a joint of this role on a robot of this mass (kg) and leg length (m)."""
    return round(TALOS[role] * mass * leg / (TALOS_MASS * TALOS_LEG), 1)
