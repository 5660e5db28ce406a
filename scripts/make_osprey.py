#!/usr/bin/env python3
"""Generates resources/robots/osprey: Kestrel's kinematics and masses (scripts/make_kestrel.py)
dressed as many published packages are, with the visual COLLADA files as its collision
geometry: 200-700 triangles a link, non-convex (a U-shaped pelvis, hollow torso, head and shin
shells, claw-like hands), in centimetres under node matrices scaling by 0.01, some files with
two nodes. A test asset for robot collision geometry: nothing in Glissade knows its name.
Run from the repository root: python3 scripts/make_osprey.py
"""
import math
import os

import make_kestrel as k
from asset_formats import write_collada_nodes
from robot_shapes import Mesh, _sp, _ss, rounded_slab, superquadric

OUT = os.path.join(os.path.dirname(__file__), "..", "resources", "robots", "osprey")
PKG = "package://osprey_description/meshes/"


def shell(center, half, thickness, opening=0.5, nu=9, nv=18, e=0.6):
    """A hollow superquadric shell open at the bottom (a cover, a helmet): outer and inner
    surfaces joined at the rim, `opening` the rim's angle above the bottom pole (rad)."""
    m = Mesh()
    inner = tuple(h - thickness for h in half)

    for size in (half, inner):
        for i in range(nu + 1):
            u = -math.pi / 2 + opening + (math.pi - opening) * i / nu
            for j in range(nv):
                v = -math.pi + 2 * math.pi * j / nv
                m.v.append((center[0] + size[0] * _sp(u, e) * _sp(v, e),
                            center[1] + size[1] * _sp(u, e) * _ss(v, e),
                            center[2] + size[2] * _ss(u, e)))
    ring = lambda s, i, j: s * (nu + 1) * nv + i * nv + j % nv
    for s, flip in ((0, False), (1, True)):
        for i in range(nu):
            for j in range(nv):
                a0, a1 = ring(s, i, j), ring(s, i, j + 1)
                b0, b1 = ring(s, i + 1, j), ring(s, i + 1, j + 1)
                tris = [(a0, a1, b1)] + ([(a0, b1, b0)] if i < nu - 1 else [])
                m.f += [(a, c, b) if flip else (a, b, c) for a, b, c in tris]
    for j in range(nv):  # the rim
        o0, o1, i0, i1 = ring(0, 0, j), ring(0, 0, j + 1), ring(1, 0, j), ring(1, 0, j + 1)
        m.f += [(o0, i1, o1), (o0, i0, i1)]
    return m


def tube(path, half, nv=12):
    """A tube of superelliptic section (half sizes: along x, and across in the path's plane)
    swept along a path in the y-z plane, its ends capped: a U-shaped pelvis or a claw."""
    m = Mesh()
    for p in range(len(path)):
        a, b = path[max(p - 1, 0)], path[min(p + 1, len(path) - 1)]
        ty, tz = b[0] - a[0], b[1] - a[1]
        ln = math.hypot(ty, tz)
        ny, nz = -tz / ln, ty / ln  # in-plane normal
        for j in range(nv):
            w = 2 * math.pi * j / nv
            cx = math.copysign(abs(math.cos(w)) ** 0.6, math.cos(w)) * half[0]
            cn = math.copysign(abs(math.sin(w)) ** 0.6, math.sin(w)) * half[1]
            m.v.append((cx, path[p][0] + cn * ny, path[p][1] + cn * nz))
    for p in range(len(path) - 1):
        for j in range(nv):
            a0, a1 = p * nv + j, p * nv + (j + 1) % nv
            m.f += [(a0, a1 + nv, a1), (a0, a0 + nv, a1 + nv)]
    for p, flip in ((0, True), (len(path) - 1, False)):
        c = len(m.v)
        m.v.append((0.0, path[p][0], path[p][1]))
        for j in range(nv):
            a0, a1 = p * nv + j, p * nv + (j + 1) % nv
            m.f.append((c, a1, a0) if flip else (c, a0, a1))
    return m


def u_path(width, z_low, z_high, n_side=5, n_arc=10):
    """Down one side, over an arch and down the other (y, z)."""
    r = width / 2
    pts = [(-r, z_low + (z_high - z_low) * i / n_side) for i in range(n_side)]
    pts += [(-r * math.cos(math.pi * i / n_arc), z_high + 0.6 * r * math.sin(math.pi * i / n_arc))
            for i in range(n_arc + 1)]
    pts += [(r, z_high - (z_high - z_low) * i / n_side) for i in range(1, n_side + 1)]
    return pts


def claw():
    """A palm across the wrist with two fingers down: the hand's U."""
    return tube([(y, z) for y, z in u_path(0.07, -0.10, -0.03)], (0.022, 0.012), nv=10)


SHAPES = {  # each a list of parts, one COLLADA node each
    "pelvis": lambda: [tube(u_path(0.22, -0.08, 0.0), (0.08, 0.035))],
    "hip": lambda: [superquadric((0, 0, 0), (0.05, 0.05, 0.055), 0.7, 10, 14)],
    "thigh": lambda: [superquadric((0, 0, -0.16), (0.065, 0.06, 0.15), 0.5, 10, 16),
                      superquadric((0.02, 0, -0.33), (0.04, 0.045, 0.03), 0.6, 8, 12)],
    "shin": lambda: [shell((0, 0, -0.18), (0.055, 0.05, 0.17), 0.012, opening=0.7)],
    "foot": lambda: [superquadric((0, 0, -0.035), (0.05, 0.04, 0.035), 0.5, 10, 16),
                     rounded_slab(k.SOLE["center"], 0.20, 0.08, k.SOLE["z"], -0.062, 0.025)],
    "torso": lambda: [shell((0, 0, 0.22), (0.12, 0.15, 0.21), 0.015, opening=0.6)],
    "head": lambda: [shell((0.01, 0, 0.12), (0.095, 0.085, 0.12), 0.01, opening=0.8)],
    "camera": lambda: [superquadric((0, 0, 0), (0.015, 0.04, 0.015), 0.3, 6, 10)],
    "shoulder": lambda: [superquadric((0, 0, 0), (0.055, 0.055, 0.055), 0.7, 10, 16)],
    "upper_arm": lambda: [superquadric((0, 0, -0.12), (0.045, 0.045, 0.11), 0.5, 10, 16),
                          superquadric((0, 0, -0.26), (0.035, 0.04, 0.025), 0.6, 8, 12)],
    "forearm": lambda: [superquadric((0, 0, -0.13), (0.04, 0.04, 0.12), 0.5, 12, 18)],
    "palm": lambda: [claw()],
    "phalanx": lambda: [superquadric((0, 0, -0.022), (0.008, 0.009, 0.022), 0.5, 10, 12)],
}
COLORS = {"white": (0.92, 0.92, 0.9), "orange": (0.95, 0.45, 0.1), "black": (0.1, 0.1, 0.1),
          "shell": (0.85, 0.86, 0.88), "dark": (0.2, 0.2, 0.24)}


def write_meshes(d):
    counts = {}
    for name, make in SHAPES.items():
        parts = make()
        look = next((l["visual"][2] for l in k.links if l.get("visual") and l["visual"][0] == name),
                    "white")
        cm = [([(100 * x, 100 * y, 100 * z) for x, y, z in m.v], m.f) for m in parts]
        write_collada_nodes(os.path.join(d, name + ".dae"), cm, 0.01, COLORS[look],
                            "Y_UP" if name in ("torso", "upper_arm", "shoulder") else "Z_UP")
        counts[name] = sum(len(m.f) for m in parts)
    return counts


def urdf():
    out = ['<?xml version="1.0"?>', "<!-- generated by scripts/make_osprey.py -->",
           '<robot name="osprey">']
    for l in k.links:
        out.append('  <link name="%s">' % l["name"])
        if l["mass"] > 0:
            i = l["mass"] * 0.004
            out.append('    <inertial><origin xyz="%s" rpy="0 0 0"/><mass value="%g"/>'
                       '<inertia ixx="%.4g" ixy="0" ixz="0" iyy="%.4g" iyz="0" izz="%.4g"/>'
                       '</inertial>' % (k.f3(l["com"]), l["mass"], i, i, i))
        if l.get("visual"):
            mesh = '<geometry><mesh filename="%s%s.dae"/></geometry>' % (PKG, l["visual"][0])
            out.append("    <visual>%s</visual>" % mesh)
            if l["visual"][0] != "camera":
                out.append("    <collision>%s</collision>" % mesh)
        out.append("  </link>")
        out += k.joint_xml(l)
    out.append("</robot>")
    return "\n".join(out) + "\n"


if __name__ == "__main__":
    for l in k.links:  # collision geometry is the visual, as in the package this imitates
        l["collision"] = l["visual"] if l.get("visual") and l["visual"][0] != "camera" else None
    for sub in ("urdf", "meshes"):
        os.makedirs(os.path.join(OUT, sub), exist_ok=True)
    with open(os.path.join(OUT, "package.xml"), "w") as f:
        f.write(k.PACKAGE_XML.replace("kestrel", "osprey").replace("Kestrel", "Osprey")
                .replace("make_kestrel", "make_osprey"))
    counts = write_meshes(os.path.join(OUT, "meshes"))
    with open(os.path.join(OUT, "urdf", "osprey.urdf"), "w") as f:
        f.write(urdf())
    half = "\n".join("  %s: %g" % kv for kv in k.HALF_SITTING.items())
    # As a MoveIt-made SRDF disables them: pairs adjacent through links without geometry, and
    # pairs in contact in the default posture (the pelvis's U around the thighs' tops).
    touching = k.adjacent_through_empty() + [("pelvis", "l_thigh"), ("pelvis", "r_thigh")]
    pairs = "\n".join("  - [%s, %s]" % ab for ab in touching)
    profile = k.PROFILE.format(sx=k.SOLE["center"][0], sy=k.SOLE["center"][1], sz=k.SOLE["z"],
                               lx=k.SOLE["size"][0], ly=k.SOLE["size"][1], half=half, pairs=pairs)
    profile = (profile.replace("kestrel", "osprey").replace("Kestrel", "Osprey")
               .replace("make_kestrel", "make_osprey"))
    with open(os.path.join(OUT, "osprey.yaml"), "w") as f:
        f.write(profile)
    print("triangles per mesh:", counts)
