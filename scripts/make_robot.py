#!/usr/bin/env python3
"""Generates resources/robots/hrp2c: an HRP-2-class humanoid (URDF + OBJ meshes).

Figures from shared/FACTS.md: 30 actuated joints in HRP-2's layout, half-sitting waist height
0.6487 m, thigh and shank 0.30 m, sole 0.24 x 0.14 m at 0.105 m below the ankle, about 58 kg.
The chest's centre of mass is solved for so that the half-sitting CoM sits at 0.81 m.
Run from the repository root: python3 scripts/make_robot.py
"""
import math
import os

OUT = os.path.join(os.path.dirname(__file__), "..", "resources", "robots", "hrp2c")
D = math.radians

from effort_limits import effort
from robot_shapes import Mesh, app, mul, rot, rounded_slab, superquadric

# Effort limits by joint role (scripts/effort_limits.py); legs 0.30 + 0.30 m to the ankle and
# 0.105 m to the sole.
LEG = 0.705
ROLES = {"LEG_JOINT0": "hip_yaw", "LEG_JOINT1": "hip_roll", "LEG_JOINT2": "hip_pitch",
         "LEG_JOINT3": "knee", "LEG_JOINT4": "ankle_pitch", "LEG_JOINT5": "ankle_roll",
         "CHEST_JOINT0": "torso", "CHEST_JOINT1": "torso", "HEAD_JOINT0": "neck_yaw",
         "HEAD_JOINT1": "neck_pitch", "ARM_JOINT0": "shoulder_1", "ARM_JOINT1": "shoulder_2",
         "ARM_JOINT2": "shoulder_3", "ARM_JOINT3": "elbow", "ARM_JOINT4": "wrist_1",
         "ARM_JOINT5": "wrist_2", "ARM_JOINT6": "wrist_3"}

# ---------------------------------------------------------------- robot description
WHITE, GREY, BLUE, DARK = "white", "grey", "blue", "dark"
COLORS = {WHITE: (0.86, 0.87, 0.90, 1), GREY: (0.35, 0.37, 0.42, 1),
          BLUE: (0.20, 0.36, 0.74, 1), DARK: (0.10, 0.11, 0.14, 1)}

links = []  # dicts: name, parent, joint, type, xyz, axis, limits, mass, com, half, visuals


def link(name, parent, joint, xyz, axis, lim, mass, com, half, visuals=(), collide=None):
    links.append(dict(name=name, parent=parent, joint=joint, xyz=xyz, axis=axis, lim=lim,
                      mass=mass, com=com, half=half, visuals=list(visuals),
                      collide=collide))


X, Y, Z = (1, 0, 0), (0, 1, 0), (0, 0, 1)
links.append(dict(name="BODY", parent=None, mass=8.5, com=(0, 0, 0.03), half=(0.11, 0.15, 0.08),
                  visuals=[("pelvis", WHITE)], collide="pelvis"))

for side, s in (("L", 1), ("R", -1)):
    P = side + "LEG_"
    mirror = lambda lo, hi: (lo, hi) if s > 0 else (-hi, -lo)
    link(P + "LINK0", "BODY", P + "JOINT0", (0, s * 0.095, 0), Z, mirror(D(-30), D(45)), 0.9,
         (0, 0, 0), (0.05, 0.05, 0.05))
    link(P + "LINK1", P + "LINK0", P + "JOINT1", (0, 0, 0), X, mirror(D(-20), D(35)), 0.9,
         (0, 0, 0), (0.05, 0.05, 0.05))
    link(P + "LINK2", P + "LINK1", P + "JOINT2", (0, 0, 0), Y, (D(-125), D(42)), 4.0,
         (0, 0, -0.13), (0.07, 0.065, 0.16), [("thigh", WHITE), ("hip_joint", GREY)], "thigh")
    link(P + "LINK3", P + "LINK2", P + "JOINT3", (0, 0, -0.30), Y, (D(-2), D(150)), 2.2,
         (0, 0, -0.14), (0.06, 0.055, 0.17), [("shank", WHITE), ("knee_joint", GREY)], "shank")
    link(P + "LINK4", P + "LINK3", P + "JOINT4", (0, 0, -0.30), Y, (D(-75), D(42)), 0.4,
         (0, 0, 0), (0.04, 0.04, 0.04))
    link(P + "LINK5", P + "LINK4", P + "JOINT5", (0, 0, 0), X, mirror(D(-20), D(35)), 1.3,
         (0.01, 0, -0.07), (0.12, 0.07, 0.05), [("foot", WHITE), ("sole", DARK)], "foot")

link("CHEST_LINK0", "BODY", "CHEST_JOINT0", (0, 0, 0.13), Z, (D(-45), D(45)), 0.6, (0, 0, 0),
     (0.05, 0.05, 0.05))
link("CHEST_LINK1", "CHEST_LINK0", "CHEST_JOINT1", (0, 0, 0), Y, (D(-5), D(60)), 17.5,
     (-0.03, 0, 0.25), (0.15, 0.17, 0.2), [("torso", WHITE), ("backpack", GREY), ("chest_plate", BLUE)],
     "chest")
link("HEAD_LINK0", "CHEST_LINK1", "HEAD_JOINT0", (0, 0, 0.47), Z, (D(-45), D(45)), 0.3, (0, 0, 0),
     (0.03, 0.03, 0.03))
link("HEAD_LINK1", "HEAD_LINK0", "HEAD_JOINT1", (0, 0, 0), Y, (D(-30), D(45)), 2.4,
     (0.01, 0, 0.12), (0.1, 0.09, 0.12), [("head", WHITE), ("visor", DARK)], "head")

for side, s in (("L", 1), ("R", -1)):
    P = side + "ARM_"
    mirror = lambda lo, hi: (lo, hi) if s > 0 else (-hi, -lo)
    link(P + "LINK0", "CHEST_LINK1", P + "JOINT0", (0, s * 0.235, 0.36), Y, (D(-180), D(60)), 0.6,
         (0, 0, 0), (0.06, 0.06, 0.06), [("shoulder", GREY)], "shoulder")
    link(P + "LINK1", P + "LINK0", P + "JOINT1", (0, 0, 0), X, mirror(D(-10), D(95)), 0.5,
         (0, 0, 0), (0.04, 0.04, 0.04))
    link(P + "LINK2", P + "LINK1", P + "JOINT2", (0, 0, 0), Z, (D(-90), D(90)), 1.7,
         (0, 0, -0.12), (0.05, 0.05, 0.14), [("upper_arm", WHITE)], "upper_arm")
    link(P + "LINK3", P + "LINK2", P + "JOINT3", (0, 0, -0.25), Y, (D(-135), D(2)), 1.1,
         (0, 0, -0.11), (0.045, 0.045, 0.13), [("forearm", WHITE), ("elbow_joint", GREY)], "forearm")
    link(P + "LINK4", P + "LINK3", P + "JOINT4", (0, 0, -0.25), Z, (D(-90), D(90)), 0.3,
         (0, 0, 0), (0.03, 0.03, 0.03))
    link(P + "LINK5", P + "LINK4", P + "JOINT5", (0, 0, 0), Y, (D(-90), D(90)), 0.5,
         (0, 0, -0.06), (0.025, 0.045, 0.06), [("hand", GREY)], "hand")
    link(P + "LINK6", P + "LINK5", P + "JOINT6", (0.0, 0, -0.04), Y, (D(-20), D(60)), 0.1,
         (0.035, 0, -0.07), (0.012, 0.03, 0.05), [("finger", DARK)], "finger")

# Mesh shapes in their link frames.
SHAPES = {
    "pelvis": lambda: superquadric((0, 0, 0.04), (0.11, 0.15, 0.08), 0.4),
    "hip_joint": lambda: superquadric((0, 0, 0), (0.06, 0.055, 0.06), 0.7, 8, 14),
    "thigh": lambda: superquadric((0, 0, -0.15), (0.07, 0.062, 0.15), 0.5),
    "knee_joint": lambda: superquadric((0, 0, 0), (0.055, 0.062, 0.055), 0.7, 8, 14),
    "shank": lambda: superquadric((0, 0, -0.155), (0.058, 0.054, 0.15), 0.5),
    "foot": lambda: superquadric((0, 0, -0.045), (0.065, 0.055, 0.04), 0.5, 10, 16)
    .add(rounded_slab((0.01, 0), 0.235, 0.135, -0.098, -0.070, 0.03)),
    "sole": lambda: rounded_slab((0.01, 0), 0.24, 0.14, -0.105, -0.097, 0.03),
    "torso": lambda: superquadric((-0.01, 0, 0.25), (0.13, 0.17, 0.2), 0.35),
    "backpack": lambda: superquadric((-0.15, 0, 0.26), (0.06, 0.13, 0.15), 0.3),
    "chest_plate": lambda: superquadric((0.105, 0, 0.30), (0.035, 0.11, 0.08), 0.3),
    "head": lambda: superquadric((0.0, 0, 0.13), (0.1, 0.09, 0.115), 0.6)
    .add(superquadric((0, 0, 0.02), (0.04, 0.04, 0.04), 0.8, 8, 12)),
    "visor": lambda: superquadric((0.075, 0, 0.14), (0.035, 0.075, 0.04), 0.4),
    "shoulder": lambda: superquadric((0, 0, 0), (0.06, 0.06, 0.06), 0.7, 10, 16),
    "upper_arm": lambda: superquadric((0, 0, -0.13), (0.05, 0.05, 0.12), 0.5),
    "elbow_joint": lambda: superquadric((0, 0, 0), (0.045, 0.05, 0.045), 0.7, 8, 14),
    "forearm": lambda: superquadric((0, 0, -0.12), (0.045, 0.045, 0.12), 0.5),
    "hand": lambda: superquadric((0, 0, -0.065), (0.025, 0.045, 0.06), 0.4, 10, 16),
    "finger": lambda: superquadric((0.035, 0, -0.075), (0.012, 0.03, 0.05), 0.4, 8, 12),
}
# Collision meshes: one per link, the union of the shell shapes (coarser where it pays).
COLLISION = {
    "pelvis": ["pelvis"], "thigh": ["thigh"], "shank": ["shank"], "foot": ["foot", "sole"],
    "chest": ["torso", "backpack"], "head": ["head"], "shoulder": ["shoulder"],
    "upper_arm": ["upper_arm"], "forearm": ["forearm"], "hand": ["hand"], "finger": ["finger"],
}

HALF_SITTING = {}
for side, s in (("L", 1), ("R", -1)):
    for j, v in enumerate((0, 0, -0.4538, 0.8727, -0.4189, 0)):
        HALF_SITTING["%sLEG_JOINT%d" % (side, j)] = v
    for j, v in enumerate((0.2618, s * 0.1745, 0, -0.5236, 0, 0, 0.1)):
        HALF_SITTING["%sARM_JOINT%d" % (side, j)] = v

# ---------------------------------------------------------------- half-sitting CoM
def com_half_sitting():
    pose = {}
    total, mc = 0.0, [0.0, 0.0, 0.0]
    for l in links:
        if l["parent"] is None:
            R, p = [[1, 0, 0], [0, 1, 0], [0, 0, 1]], [0, 0, 0.6487]
        else:
            Rp, pp = pose[l["parent"]]
            p = [a + b for a, b in zip(pp, app(Rp, l["xyz"]))]
            R = mul(Rp, rot(l["axis"], HALF_SITTING.get(l["joint"], 0.0)))
        pose[l["name"]] = (R, p)
        c = [a + b for a, b in zip(p, app(R, l["com"]))]
        total += l["mass"]
        mc = [m + l["mass"] * ci for m, ci in zip(mc, c)]
    return total, [m / total for m in mc]


chest = next(l for l in links if l["name"] == "CHEST_LINK1")
for _ in range(30):  # solve the chest com height for a half-sitting CoM at 0.81 m
    mass, com = com_half_sitting()
    cx, cy, cz = chest["com"]
    chest["com"] = (cx - (com[0] - 0.01) * mass / chest["mass"], cy,
                    cz + (0.81 - com[2]) * mass / chest["mass"])
mass, com = com_half_sitting()

# ---------------------------------------------------------------- write
os.makedirs(os.path.join(OUT, "meshes"), exist_ok=True)
os.makedirs(os.path.join(OUT, "urdf"), exist_ok=True)
for name, make in SHAPES.items():
    make().write(os.path.join(OUT, "meshes", name + ".obj"))
for name, parts in COLLISION.items():
    m = Mesh()
    for p in parts:
        m.add(SHAPES[p]())
    m.write(os.path.join(OUT, "meshes", name + "_collision.obj"))

f3 = lambda v: " ".join("%.6g" % x for x in v)
lines = ['<?xml version="1.0"?>', "<!-- generated by scripts/make_robot.py -->",
         '<robot name="hrp2c">']
for cname, rgba in COLORS.items():
    lines.append('  <material name="%s"><color rgba="%s"/></material>' % (cname, f3(rgba)))
for l in links:
    a, b, c = l["half"]
    m = l["mass"]
    lines.append('  <link name="%s">' % l["name"])
    lines.append('    <inertial><origin xyz="%s"/><mass value="%g"/>' % (f3(l["com"]), m))
    lines.append('      <inertia ixx="%.5g" iyy="%.5g" izz="%.5g" ixy="0" ixz="0" iyz="0"/></inertial>'
                 % (m / 3 * (b * b + c * c), m / 3 * (a * a + c * c), m / 3 * (a * a + b * b)))
    for shape, color in l["visuals"]:
        lines.append('    <visual><geometry><mesh filename="package://hrp2c/meshes/%s.obj"/></geometry>'
                     '<material name="%s"/></visual>' % (shape, color))
    if l["collide"]:
        lines.append('    <collision><geometry><mesh filename="package://hrp2c/meshes/%s_collision.obj"/>'
                     '</geometry></collision>' % l["collide"])
    lines.append("  </link>")
    if l["parent"]:
        lines.append('  <joint name="%s" type="revolute"><parent link="%s"/><child link="%s"/>'
                     % (l["joint"], l["parent"], l["name"]))
        lines.append('    <origin xyz="%s"/><axis xyz="%s"/>' % (f3(l["xyz"]), f3(l["axis"])))
        lines.append('    <limit lower="%.4f" upper="%.4f" effort="%g" velocity="4"/></joint>'
                     % (l["lim"] + (effort(ROLES[l["joint"][1:] if l["joint"][0] in "LR" else
                                                  l["joint"]], mass, LEG),)))
lines.append("</robot>")
with open(os.path.join(OUT, "urdf", "hrp2c.urdf"), "w") as out:
    out.write("\n".join(lines) + "\n")
print("mass %.2f kg, half-sitting com (%.4f, %.4f, %.4f), chest com %s"
      % (mass, com[0], com[1], com[2], f3(chest["com"])))

# SRDF: half-sitting, and the self-collision pairs that touch in half-sitting by design
# (non-adjacent links meeting at hips, knees, ankles and shoulders; see check-robot).
TOUCHING = [(a.replace("%s", side), b.replace("%s", side)) for side in "LR" for a, b in (
    ("BODY", "%sLEG_LINK2"), ("%sLEG_LINK3", "%sLEG_LINK5"), ("%sARM_LINK0", "%sARM_LINK2"))] + [("CHEST_LINK1", "HEAD_LINK1")]
os.makedirs(os.path.join(OUT, "srdf"), exist_ok=True)
srdf = ['<?xml version="1.0"?>', "<!-- generated by scripts/make_robot.py -->", '<robot name="hrp2c">',
        '  <group name="all"><chain base_link="BODY" tip_link="HEAD_LINK1"/></group>',
        '  <group_state name="half_sitting" group="all">']
for j, v in HALF_SITTING.items():
    srdf.append('    <joint name="%s" value="%g"/>' % (j, v))
srdf.append("  </group_state>")
for a, b in TOUCHING:
    srdf.append('  <disable_collisions link1="%s" link2="%s" reason="Default"/>' % (a, b))
srdf.append("</robot>")
with open(os.path.join(OUT, "srdf", "hrp2c.srdf"), "w") as out:
    out.write("\n".join(srdf) + "\n")
