#!/usr/bin/env python3
"""Generates scenes/lounge: a room of curved furniture as a published environment package comes
(an environment URDF of 100+ links, COLLADA meshes, package:// URIs): bent-tube chairs,
cushioned sofas, potted plants, round tables and lamps, finely tessellated (370k triangles
drawn), with collision boxes as such packages often give. A test asset for drawing dense
curved meshes at interactive rates; its flat patches are few, so re-triangulating them gains
nothing. Run from the repository root: python3 scripts/make_lounge.py
"""
import math
import os

from asset_formats import write_collada_nodes
from robot_shapes import Mesh, superquadric

OUT = os.path.join(os.path.dirname(__file__), "..", "scenes", "lounge")
PKG = "package://lounge/meshes/"


def revolve(profile, n=48):
    """A surface of revolution about z from a (radius, z) profile, its ends closed."""
    m = Mesh()
    for r, z in profile:
        for j in range(n):
            a = 2 * math.pi * j / n
            m.v.append((r * math.cos(a), r * math.sin(a), z))
    for i in range(len(profile) - 1):
        for j in range(n):
            a0, a1 = i * n + j, i * n + (j + 1) % n
            m.f += [(a0, a1, a1 + n), (a0, a1 + n, a0 + n)]
    for i, flip in ((0, True), (len(profile) - 1, False)):
        c = len(m.v)
        m.v.append((0.0, 0.0, profile[i][1]))
        for j in range(n):
            a0, a1 = i * n + j, i * n + (j + 1) % n
            m.f.append((c, a1, a0) if flip else (c, a0, a1))
    return m


def tube(path, radius, n=14):
    """A round tube swept along a 3D path (rotation-minimising frames), ends open."""
    m = Mesh()
    ref = (0.0, 0.0, 1.0)
    for p in range(len(path)):
        a, b = path[max(p - 1, 0)], path[min(p + 1, len(path) - 1)]
        t = [b[k] - a[k] for k in range(3)]
        lt = math.sqrt(sum(c * c for c in t))
        t = [c / lt for c in t]
        if abs(sum(t[k] * ref[k] for k in range(3))) > 0.9:
            ref = (1.0, 0.0, 0.0)
        u = [ref[1] * t[2] - ref[2] * t[1], ref[2] * t[0] - ref[0] * t[2], ref[0] * t[1] - ref[1] * t[0]]
        lu = math.sqrt(sum(c * c for c in u))
        u = [c / lu for c in u]
        w = [t[1] * u[2] - t[2] * u[1], t[2] * u[0] - t[0] * u[2], t[0] * u[1] - t[1] * u[0]]
        ref = tuple(u)
        for j in range(n):
            c, s = math.cos(2 * math.pi * j / n), math.sin(2 * math.pi * j / n)
            m.v.append(tuple(path[p][k] + radius * (c * u[k] + s * w[k]) for k in range(3)))
    for p in range(len(path) - 1):
        for j in range(n):
            a0, a1 = p * n + j, p * n + (j + 1) % n
            m.f += [(a0, a1, a1 + n), (a0, a1 + n, a0 + n)]
    return m


def rounded(points, radius, steps=12):
    """A polyline with each inner corner replaced by a circular arc (a bent tube's bends)."""
    out = [points[0]]
    for i in range(1, len(points) - 1):
        p0, p1, p2 = points[i - 1], points[i], points[i + 1]
        d0 = [p1[k] - p0[k] for k in range(3)]
        d1 = [p2[k] - p1[k] for k in range(3)]
        l0 = math.sqrt(sum(c * c for c in d0))
        l1 = math.sqrt(sum(c * c for c in d1))
        r = min(radius, 0.45 * l0, 0.45 * l1)
        a = [p1[k] - d0[k] / l0 * r for k in range(3)]
        b = [p1[k] + d1[k] / l1 * r for k in range(3)]
        for s in range(steps + 1):  # quadratic Bezier through the corner
            f = s / steps
            out.append(tuple((1 - f) ** 2 * a[k] + 2 * f * (1 - f) * p1[k] + f * f * b[k]
                             for k in range(3)))
    out.append(points[-1])
    return out


def densify(path, step=0.02):
    out = [path[0]]
    for a, b in zip(path, path[1:]):
        d = math.dist(a, b)
        k = max(1, int(d / step))
        out += [tuple(a[i] + (b[i] - a[i]) * s / k for i in range(3)) for s in range(1, k + 1)]
    return out


def cantilever_chair():
    """A bent steel-tube chair (seat 0.45 m up) with a cushion and a back pad."""
    frame = Mesh()
    for y in (-0.22, 0.22):
        pts = [(0.25, y, 0.0), (-0.25, y, 0.0), (-0.2, y, 0.44), (0.22, y, 0.44), (0.26, y, 0.86)]
        frame.add(tube(densify(rounded(pts, 0.08)), 0.012))
    frame.add(tube(densify(rounded([(0.25, -0.22, 0.0), (0.25, 0.22, 0.0)], 0.05)), 0.012))
    frame.add(superquadric((-0.01, 0, 0.47), (0.23, 0.23, 0.03), 0.3, 14, 28))
    frame.add(superquadric((0.24, 0, 0.72), (0.025, 0.2, 0.12), 0.3, 14, 28))
    return [frame]


def sofa():
    m = Mesh()
    m.add(superquadric((0, 0, 0.2), (0.45, 1.0, 0.14), 0.25, 16, 32))
    for y in (-0.62, 0.0, 0.62):
        m.add(superquadric((-0.05, y, 0.4), (0.38, 0.3, 0.08), 0.4, 14, 28))
        m.add(superquadric((0.34, y, 0.66), (0.1, 0.29, 0.2), 0.45, 14, 28))
    for y in (-1.05, 1.05):
        m.add(superquadric((0, y, 0.38), (0.45, 0.09, 0.25), 0.35, 14, 28))
    return [m]


def plant():
    pot = revolve([(0.0, 0.0), (0.12, 0.0), (0.15, 0.3), (0.16, 0.32), (0.13, 0.32), (0.12, 0.28)], 40)
    leaves = Mesh()
    for k in range(14):
        a = 2 * math.pi * k / 14 + 0.3 * math.sin(k)
        lean = 0.5 + 0.4 * ((k * 7) % 5) / 5
        pts = []
        for s in range(24):
            f = s / 23
            rr = 0.45 * f * lean
            pts.append((rr * math.cos(a), rr * math.sin(a), 0.3 + 0.7 * f - 0.35 * f * f * lean))
        leaves.add(tube(pts, 0.012 * (1.2 - 0.8 * 0), 8))
    return [pot, leaves]


def round_table():
    top = revolve([(0.0, 0.72), (0.45, 0.72), (0.46, 0.73), (0.46, 0.75), (0.45, 0.76), (0.0, 0.76)], 72)
    base = revolve([(0.0, 0.0), (0.28, 0.0), (0.27, 0.02), (0.06, 0.05), (0.04, 0.12),
                    (0.035, 0.4), (0.04, 0.65), (0.08, 0.72), (0.0, 0.72)], 48)
    return [top, base]


def lamp():
    shade = revolve([(0.06, 1.45), (0.2, 1.2), (0.21, 1.19), (0.07, 1.46)], 56)
    stem = revolve([(0.0, 0.0), (0.17, 0.0), (0.16, 0.03), (0.015, 0.05), (0.015, 1.2), (0.0, 1.2)], 32)
    return [shade, stem]


SHAPES = {"chair": cantilever_chair, "sofa": sofa, "plant": plant, "table": round_table,
          "lamp": lamp}
COLORS = {"chair": (0.75, 0.76, 0.8), "sofa": (0.35, 0.45, 0.6), "plant": (0.25, 0.55, 0.3),
          "table": (0.6, 0.45, 0.3), "lamp": (0.9, 0.85, 0.7)}
BOXES = {"chair": ((0.0, 0, 0.43), (0.55, 0.5, 0.86)), "sofa": ((0, 0, 0.4), (0.95, 2.2, 0.8)),
         "plant": ((0, 0, 0.5), (0.9, 0.9, 1.0)), "table": ((0, 0, 0.38), (0.92, 0.92, 0.76)),
         "lamp": ((0, 0, 0.72), (0.42, 0.42, 1.46))}


def layout():
    """(kind, x, y, yaw): a 12 x 9 m lounge, tables ringed by chairs, sofas along the walls."""
    items = []
    for i in range(4):
        for j in range(3):
            if len(items) > 95 or (i, j) == (1, 1):  # an open floor in the middle
                continue
            cx, cy = 1.8 + 2.8 * i, 1.6 + 2.9 * j
            items.append(("table", cx, cy, 0.0))
            for k in range(4):
                a = math.pi / 2 * k + 0.4
                items.append(("chair", cx + 0.8 * math.cos(a), cy + 0.8 * math.sin(a), a))
            items.append(("plant", cx + 1.2, cy - 1.1, 0.0))
            items.append(("lamp", cx - 1.2, cy + 1.1, 0.0))
    for x in (2.5, 6.0, 9.5):
        items.append(("sofa", x, 8.5, -math.pi / 2))
        items.append(("sofa", x, 0.5, math.pi / 2))
    for x in (0.5, 11.5):
        for y in (2.5, 6.5):
            items.append(("plant", x, y, 0.0))
    for x in (0.8, 4.25, 7.75, 11.2):
        for y in (0.4, 8.6):
            items.append(("plant", x, y, 0.0))
    for x in (0.4, 11.6):
        for y in (1.2, 4.5, 7.8):
            items.append(("lamp", x, y, 0.0))
    return items


def urdf(items):
    out = ['<?xml version="1.0"?>', "<!-- generated by scripts/make_lounge.py -->",
           '<robot name="lounge">', '<link name="world"/>']
    for n, (kind, x, y, yaw) in enumerate(items):
        (bx, by, bz), (sx, sy, sz) = BOXES[kind]
        name = "%s_%d" % (kind, n)
        out.append('<link name="%s"><visual><geometry><mesh filename="%s%s.dae"/></geometry>'
                   '</visual><collision><origin xyz="%g %g %g"/><geometry><box size="%g %g %g"/>'
                   '</geometry></collision></link>' % (name, PKG, kind, bx, by, bz, sx, sy, sz))
        out.append('<joint name="%s_joint" type="fixed"><parent link="world"/><child link="%s"/>'
                   '<origin xyz="%g %g 0" rpy="0 0 %g"/></joint>' % (name, name, x, y, yaw))
    out.append("</robot>")
    return "\n".join(out) + "\n"


if __name__ == "__main__":
    os.makedirs(os.path.join(OUT, "meshes"), exist_ok=True)
    tris = {}
    for kind, make in SHAPES.items():
        parts = make()
        write_collada_nodes(os.path.join(OUT, "meshes", kind + ".dae"),
                            [(m.v, m.f) for m in parts], 1.0, COLORS[kind])
        tris[kind] = sum(len(m.f) for m in parts)
    items = layout()
    with open(os.path.join(OUT, "lounge.urdf"), "w") as f:
        f.write(urdf(items))
    with open(os.path.join(OUT, "package.xml"), "w") as f:
        f.write('<?xml version="1.0"?>\n<!-- generated by scripts/make_lounge.py -->\n'
                '<package format="2"><name>lounge</name><version>1.0.0</version>'
                '<description>A lounge of curved furniture (a Glissade test asset)</description>'
                '<maintainer email="glissade@example.org">Glissade</maintainer>'
                '<license>BSD</license></package>\n')
    drawn = sum(tris[k] for k, *_ in items)
    print("%d links, %d triangles drawn; per mesh %s" % (len(items), drawn, tris))
