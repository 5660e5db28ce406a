#!/usr/bin/env python3
"""Writes a corpus of planning problems: rooms people have, for each shipped robot.

    scripts/make_corpus.py --out corpus [--count 200] [--floor-count 36] [--seed 1]
        [--cli build/app/cli/glissade-cli]

Scene k (1..count) is drawn from its own seed, so a scene never changes when --count does.
Scenes come in blocks of 16, every kind of room for both robots; odd blocks form the development
half, even blocks the held-back half (`bench --corpus DIR --half dev`).
Each scene is marked feasible or not by a check made here, on a 2 cm floor grid: a channel as
wide as the robot's body without its arms plus 15 cm, from the start to the goal (or to within
reach of a hand target), around everything whose underside is lower than the robot can duck
(8 % of its height). It is a check of the room, not a proof: corpus.json says which it is.
After them come --floor-count scenes with things on the floor to step over (a sill in a
doorway, a cable protector across a corridor, a board or a crate across a passage), in blocks
of 6 alternating between the halves; the check then also passes over what the robot's legs
cross in one step (`step_over` of check-robot: no higher than its height, no deeper than the
depth it crosses at that height), the generator drawing some too high or too deep on purpose.
The robots' sizes come from `glissade-cli check-robot --json` (its `extent` and `step_over`).
"""
import argparse
import json
import math
import os
import random
import subprocess
import sys
from collections import deque

ROBOTS = ["resources/robots/hrp2c/hrp2c.yaml", "resources/robots/kestrel/kestrel.yaml"]
KINDS = ["gap", "doorway", "l_corridor", "u_corridor", "beams", "furnished", "hand_table",
         "hand_shelf"]
FLOOR_KINDS = ["sill", "cable", "floor_board"]
WALL_T, WALL_H = 0.1, 2.2
CELL = 0.02
DUCK = 0.08        # share of its height a robot can duck by bending its knees
CHANNEL = 0.15     # room beyond the body's width the check asks for
REACH = 0.55       # a hand target is in reach from a base this close (horizontally)
COLORS = {"wall": [0.82, 0.8, 0.76, 1], "wood": [0.6, 0.42, 0.25, 1],
          "fabric": [0.35, 0.45, 0.6, 1], "metal": [0.55, 0.57, 0.6, 1],
          "beam": [0.8, 0.2, 0.2, 1]}


class Box:
    def __init__(self, name, center, size, yaw=0.0, color="wood"):
        self.name, self.center, self.size, self.yaw, self.color = name, center, size, yaw, color

    def bottom(self):
        return self.center[2] - self.size[2] / 2

    def top(self):
        return self.center[2] + self.size[2] / 2

    def yaml(self):
        c = [round(v, 4) for v in self.center]
        s = [round(v, 4) for v in self.size]
        rpy = f", rpy: [0, 0, {round(self.yaw, 4)}]" if self.yaw else ""
        return (f"  - {{ name: {self.name}, box: {s}, pose: {{ xyz: {c}{rpy} }}, "
                f"color: {COLORS[self.color]} }}")

    def distance2d(self, x, y):
        """Distance from (x, y) to the box's footprint (0 inside)."""
        dx, dy = x - self.center[0], y - self.center[1]
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        lx, ly = c * dx + s * dy, -s * dx + c * dy
        ex = max(abs(lx) - self.size[0] / 2, 0.0)
        ey = max(abs(ly) - self.size[1] / 2, 0.0)
        return math.hypot(ex, ey)


class Room:
    """A scene being written: boxes, a start, a goal, bounds."""

    def __init__(self, rng):
        self.rng, self.boxes, self.counts = rng, [], {}
        self.start = self.goal = self.hand = None
        self.bounds = None

    def add(self, kind, center, size, yaw=0.0, color="wood"):
        self.counts[kind] = self.counts.get(kind, 0) + 1
        self.boxes.append(Box(f"{kind}_{self.counts[kind]}", center, size, yaw, color))

    def walls(self, x0, y0, x1, y1):
        """Four walls around the floor [x0, x1] x [y0, y1]."""
        t, h = WALL_T, WALL_H
        self.add("wall", [(x0 + x1) / 2, y0 - t / 2, h / 2], [x1 - x0 + 2 * t, t, h], color="wall")
        self.add("wall", [(x0 + x1) / 2, y1 + t / 2, h / 2], [x1 - x0 + 2 * t, t, h], color="wall")
        self.add("wall", [x0 - t / 2, (y0 + y1) / 2, h / 2], [t, y1 - y0, h], color="wall")
        self.add("wall", [x1 + t / 2, (y0 + y1) / 2, h / 2], [t, y1 - y0, h], color="wall")
        self.bounds = [x0, y0, x1, y1]

    def block(self, x0, y0, x1, y1, kind="wall"):
        self.add(kind, [(x0 + x1) / 2, (y0 + y1) / 2, WALL_H / 2], [x1 - x0, y1 - y0, WALL_H],
                 color="wall")

    # Furniture, each a few boxes, placed by its footprint's centre (x, y) and yaw.
    def table(self, x, y, sx, sy, h, yaw=0.0, kind="table"):
        c, s = math.cos(yaw), math.sin(yaw)
        self.add(kind, [x, y, h - 0.02], [sx, sy, 0.04], yaw)
        for u in (-1, 1):
            for v in (-1, 1):
                lx, ly = u * (sx / 2 - 0.05), v * (sy / 2 - 0.05)
                self.add(kind + "_leg", [x + c * lx - s * ly, y + s * lx + c * ly, (h - 0.04) / 2],
                         [0.05, 0.05, h - 0.04], yaw)

    def cabinet(self, x, y, sx, sy, h, yaw=0.0):
        self.add("cabinet", [x, y, h / 2], [sx, sy, h], yaw)

    def sofa(self, x, y, sx, sy, yaw=0.0):
        self.add("sofa", [x, y, 0.22], [sx, sy, 0.44], yaw, color="fabric")
        c, s = math.cos(yaw), math.sin(yaw)
        back = -(sy / 2 - 0.1)
        self.add("sofa_back", [x - s * back, y + c * back, 0.6], [sx, 0.2, 0.32], yaw,
                 color="fabric")

    def chair(self, x, y, yaw=0.0):
        self.table(x, y, 0.45, 0.45, 0.45, yaw, kind="chair")
        c, s = math.cos(yaw), math.sin(yaw)
        self.add("chair_back", [x + s * 0.2, y - c * 0.2, 0.7], [0.45, 0.04, 0.5], yaw)

    def shelf(self, x, y, sx, sy, h, levels, yaw=0.0):
        """Open shelving: sides, a back, and boards at the given heights; returns cubby heights."""
        c, s = math.cos(yaw), math.sin(yaw)

        def at(lx, ly):
            return x + c * lx - s * ly, y + s * lx + c * ly

        for u in (-1, 1):
            px, py = at(u * (sx / 2 - 0.01), 0)
            self.add("shelf_side", [px, py, h / 2], [0.02, sy, h], yaw)
        px, py = at(0, -(sy / 2 - 0.01))
        self.add("shelf_back", [px, py, h / 2], [sx, 0.02, h], yaw)
        for z in levels:
            self.add("shelf_board", [x, y, z], [sx - 0.04, sy - 0.02, 0.02], yaw)

    def free_point(self, x0, y0, x1, y1, clearance, tries=200):
        for _ in range(tries):
            x, y = self.rng.uniform(x0, x1), self.rng.uniform(y0, y1)
            if all(b.distance2d(x, y) > clearance for b in self.boxes):
                return x, y
        return None


def gap(room, dims):
    rng = room.rng
    L, W = rng.uniform(4.5, 5.5), rng.uniform(2.4, 3.2)
    room.walls(-L / 2, -W / 2, L / 2, W / 2)
    g = rng.uniform(0.45, 1.0)
    c = rng.uniform(-W / 2 + 0.5 + g / 2, W / 2 - 0.5 - g / 2)
    for side, (a, b) in enumerate([(c + g / 2, W / 2), (-W / 2, c - g / 2)]):
        depth = rng.uniform(0.45, 0.8)
        kind = rng.choice(["desk", "cabinet", "sofa", "shelf"])
        mid = (a + b) / 2
        if kind == "desk":
            room.table(0, mid, depth, b - a, rng.uniform(0.72, 0.78), kind="desk")
        elif kind == "cabinet":
            room.cabinet(0, mid, depth, b - a, rng.uniform(1.6, 2.0))
        elif kind == "sofa":
            room.sofa(0, mid, b - a, max(depth, 0.8), yaw=math.pi / 2 if side else -math.pi / 2)
        else:
            room.shelf(0, mid, b - a, depth, 1.8, [0.4, 0.8, 1.2, 1.6], yaw=math.pi / 2)
    room.start = [-L / 2 + 0.7, rng.uniform(-W / 2 + 0.6, W / 2 - 0.6), rng.uniform(-0.4, 0.4)]
    room.goal = [L / 2 - 0.7, rng.uniform(-W / 2 + 0.6, W / 2 - 0.6), rng.uniform(-0.4, 0.4)]


def doorway(room, dims):
    rng = room.rng
    L, W = rng.uniform(4.5, 5.5), rng.uniform(2.6, 3.6)
    room.walls(-L / 2, -W / 2, L / 2, W / 2)
    d = rng.uniform(0.6, 1.1)
    c = rng.uniform(-W / 2 + 0.3 + d / 2, W / 2 - 0.3 - d / 2)
    x = rng.uniform(-0.5, 0.5)
    room.add("wall", [x, (c + d / 2 + W / 2) / 2, WALL_H / 2], [WALL_T, W / 2 - c - d / 2, WALL_H],
             color="wall")
    room.add("wall", [x, (c - d / 2 - W / 2) / 2, WALL_H / 2], [WALL_T, c - d / 2 + W / 2, WALL_H],
             color="wall")
    if rng.random() < 0.6:  # a lintel, sometimes lower than the robot's head
        z = dims["height"] + rng.uniform(-0.7 * DUCK * dims["height"], 0.25)
        room.add("lintel", [x, c, (z + WALL_H) / 2], [WALL_T, d, WALL_H - z], color="wall")
    if rng.random() < 0.5:  # a cabinet beside the door
        side = rng.choice([-1, 1])
        room.cabinet(x + side * 0.35, c + rng.choice([-1, 1]) * (d / 2 + 0.3), 0.5, 0.5,
                     rng.uniform(0.8, 1.9))
    room.start = [-L / 2 + 0.7, rng.uniform(-W / 2 + 0.6, W / 2 - 0.6), rng.uniform(-0.5, 0.5)]
    room.goal = [L / 2 - 0.7, rng.uniform(-W / 2 + 0.6, W / 2 - 0.6), rng.uniform(-0.5, 0.5)]


def l_corridor(room, dims):
    rng = room.rng
    w, A, B = rng.uniform(0.8, 1.3), rng.uniform(2.2, 3.2), rng.uniform(2.2, 3.2)
    m = rng.choice([-1, 1])  # turn left or right
    room.walls(0, 0, A, B) if m > 0 else room.walls(0, -B, A, 0)
    # The inside of the L is solid: the rest of the building.
    room.block(0, w, A - w, B) if m > 0 else room.block(0, -B, A - w, -w)
    room.start = [0.6, m * w / 2, rng.uniform(-0.3, 0.3)]
    room.goal = [A - w / 2, m * (B - 0.6), m * math.pi / 2 + rng.uniform(-0.3, 0.3)]


def u_corridor(room, dims):
    rng = room.rng
    w, A, s = rng.uniform(0.8, 1.3), rng.uniform(2.2, 3.2), rng.uniform(0.1, 0.6)
    room.walls(0, 0, A, 2 * w + s)
    room.block(0, w, A - w, w + s)
    room.start = [0.6, w / 2, rng.uniform(-0.3, 0.3)]
    room.goal = [0.6, w + s + w / 2, math.pi + rng.uniform(-0.3, 0.3)]


def beams(room, dims):
    rng = room.rng
    L, w = rng.uniform(4.0, 5.0), rng.uniform(1.1, 1.6)
    room.walls(-L / 2, -w / 2, L / 2, w / 2)
    xs = sorted(rng.uniform(-L / 2 + 1.2, L / 2 - 1.2) for _ in range(rng.randint(1, 3)))
    for x in xs:
        kind = rng.choice(["head", "chest", "arms"])
        if kind == "head":  # a bar across at head height: duck under it
            z = dims["height"] - rng.uniform(0.2, 0.9) * DUCK * dims["height"]
            room.add("beam", [x, 0, z + 0.04], [0.08, w, 0.08], color="beam")
        elif kind == "chest":  # a bar from one wall at chest height
            out = rng.uniform(0.15, 0.4)
            side = rng.choice([-1, 1])
            room.add("beam", [x, side * (w / 2 - out / 2), rng.uniform(0.95, 1.2)],
                     [0.08, out, 0.08], color="beam")
        else:  # boxes from both walls at arm height
            z = rng.uniform(0.8, 1.1)
            for side in (-1, 1):
                out = rng.uniform(0.1, (w - dims["body_width"] - CHANNEL) / 2)
                room.add("box", [x, side * (w / 2 - out / 2), z], [0.3, out, 0.3], color="metal")
    room.start = [-L / 2 + 0.6, rng.uniform(-0.1, 0.1), rng.uniform(-0.2, 0.2)]
    room.goal = [L / 2 - 0.6, rng.uniform(-0.1, 0.1), rng.uniform(-0.2, 0.2)]


def furniture(room, x0, y0, x1, y1, n):
    rng = room.rng
    for _ in range(n):
        p = room.free_point(x0 + 0.5, y0 + 0.5, x1 - 0.5, y1 - 0.5, 0.3)
        if p is None:
            return
        yaw = rng.choice([0, math.pi / 2]) + rng.uniform(-0.2, 0.2)
        kind = rng.choice(["table", "cabinet", "sofa", "chair", "shelf", "box"])
        if kind == "table":
            room.table(*p, rng.uniform(0.6, 1.4), rng.uniform(0.6, 0.9), rng.uniform(0.7, 0.78), yaw)
        elif kind == "cabinet":
            room.cabinet(*p, rng.uniform(0.4, 0.9), rng.uniform(0.4, 0.6), rng.uniform(0.8, 2.0), yaw)
        elif kind == "sofa":
            room.sofa(*p, rng.uniform(1.4, 2.0), rng.uniform(0.8, 0.95), yaw)
        elif kind == "chair":
            room.chair(*p, yaw + rng.uniform(-1, 1))
        elif kind == "shelf":
            room.shelf(*p, rng.uniform(0.6, 1.0), rng.uniform(0.3, 0.4), 1.8, [0.4, 0.8, 1.2, 1.6],
                       yaw)
        else:
            size = rng.uniform(0.3, 0.6)
            room.add("box", [p[0], p[1], size / 2], [size, size, size], yaw, color="metal")


def start_and_goal(room, x0, y0, x1, y1, dims, goal=True):
    clear = dims["width"] / 2 + 0.1
    s = room.free_point(x0 + 0.5, y0 + 0.5, x0 + 1.2, y1 - 0.5, clear)
    g = room.free_point(x1 - 1.2, y0 + 0.5, x1 - 0.5, y1 - 0.5, clear) if goal else (0, 0)
    if s is None or g is None:
        return False
    room.start = [s[0], s[1], room.rng.uniform(-math.pi, math.pi)]
    if goal:
        room.goal = [g[0], g[1], room.rng.uniform(-math.pi, math.pi)]
    return True


def furnished(room, dims):
    rng = room.rng
    L, W = rng.uniform(4.0, 5.5), rng.uniform(3.0, 4.5)
    room.walls(-L / 2, -W / 2, L / 2, W / 2)
    furniture(room, -L / 2 + 1.2, -W / 2, L / 2 - 1.2, W / 2, rng.randint(3, 7))
    start_and_goal(room, -L / 2, -W / 2, L / 2, W / 2, dims)


def hand_table(room, dims):
    rng = room.rng
    L, W = rng.uniform(4.0, 5.0), rng.uniform(3.0, 4.0)
    room.walls(-L / 2, -W / 2, L / 2, W / 2)
    sx, sy, h = rng.uniform(0.8, 1.4), rng.uniform(0.6, 0.9), rng.uniform(0.7, 0.8)
    x, y = rng.uniform(0.3, L / 2 - 1.0), rng.uniform(-W / 2 + 1.0, W / 2 - 1.0)
    room.table(x, y, sx, sy, h)
    for _ in range(rng.randint(0, 2)):
        room.chair(x + rng.choice([-1, 1]) * (sx / 2 + 0.35), y + rng.uniform(-0.2, 0.2),
                   rng.uniform(-math.pi, math.pi))
    furniture(room, -L / 2 + 1.5, -W / 2, x - sx / 2 - 0.8, W / 2, rng.randint(0, 3))
    edge = rng.choice(["near", "side"])  # the edge the hand reaches over
    inset = rng.uniform(0.1, 0.25)
    if edge == "near":
        room.hand = [x - sx / 2 + inset, y + rng.uniform(-sy / 3, sy / 3), h + rng.uniform(0.12, 0.2)]
    else:
        sgn = rng.choice([-1, 1])
        room.hand = [x + rng.uniform(-sx / 3, sx / 3), y + sgn * (sy / 2 - inset),
                     h + rng.uniform(0.12, 0.2)]
    start_and_goal(room, -L / 2, -W / 2, L / 2, W / 2, dims, goal=False)


def hand_shelf(room, dims):
    rng = room.rng
    L, W = rng.uniform(4.0, 5.0), rng.uniform(3.0, 4.0)
    room.walls(-L / 2, -W / 2, L / 2, W / 2)
    sx, sy = rng.uniform(0.6, 1.0), rng.uniform(0.3, 0.4)
    x = rng.uniform(0.0, L / 2 - 1.0)
    levels = [0.4, 0.75, 1.1, 1.45, 1.8]
    room.shelf(x, W / 2 - sy / 2, sx, sy, 1.82, levels, yaw=math.pi)
    k = rng.choice([1, 2])  # the cubby from 0.75 or 1.1 up
    room.hand = [x + rng.uniform(-sx / 4, sx / 4), W / 2 - sy + rng.uniform(0.08, 0.18),
                 levels[k] + rng.uniform(0.1, 0.18)]
    furniture(room, -L / 2 + 1.5, -W / 2, L / 2, W / 2 - sy - 1.0, rng.randint(0, 3))
    start_and_goal(room, -L / 2, -W / 2, L / 2, W / 2, dims, goal=False)


def corridor_with(room, dims, across):
    """A straight corridor 1.1-1.6 m wide with `across(x, w)` laid across it at x."""
    rng = room.rng
    L, w = rng.uniform(4.0, 5.0), rng.uniform(1.1, 1.6)
    room.walls(-L / 2, -w / 2, L / 2, w / 2)
    across(rng.uniform(-0.6, 0.6), w)
    room.start = [-L / 2 + 0.6, rng.uniform(-0.1, 0.1), rng.uniform(-0.2, 0.2)]
    room.goal = [L / 2 - 0.6, rng.uniform(-0.1, 0.1), rng.uniform(-0.2, 0.2)]


def sill(room, dims):
    """A doorway 0.9-1.1 m wide in a wall across the room, a sill across its floor."""
    rng = room.rng
    L, W = rng.uniform(4.0, 5.0), rng.uniform(2.4, 3.2)
    room.walls(-L / 2, -W / 2, L / 2, W / 2)
    d, x = rng.uniform(0.9, 1.1), rng.uniform(-0.4, 0.4)
    c = rng.uniform(-W / 2 + 0.4 + d / 2, W / 2 - 0.4 - d / 2)
    room.add("wall", [x, (c + d / 2 + W / 2) / 2, WALL_H / 2], [WALL_T, W / 2 - c - d / 2, WALL_H],
             color="wall")
    room.add("wall", [x, (c - d / 2 - W / 2) / 2, WALL_H / 2], [WALL_T, c - d / 2 + W / 2, WALL_H],
             color="wall")
    h, deep = rng.uniform(0.015, 0.05), rng.uniform(0.05, 0.12)
    room.add("sill", [x, c, h / 2], [deep, d, h])
    room.start = [-L / 2 + 0.7, rng.uniform(-W / 2 + 0.6, W / 2 - 0.6), rng.uniform(-0.4, 0.4)]
    room.goal = [L / 2 - 0.7, rng.uniform(-W / 2 + 0.6, W / 2 - 0.6), rng.uniform(-0.4, 0.4)]


def cable(room, dims):
    def across(x, w):
        h, deep = room.rng.uniform(0.02, 0.06), room.rng.uniform(0.05, 0.13)
        room.add("cable_protector", [x, 0, h / 2], [deep, w, h], room.rng.uniform(-0.2, 0.2),
                 color="metal")
    corridor_with(room, dims, across)


def floor_board(room, dims):
    def across(x, w):  # a board, or now and then a crate too high to step over
        h = room.rng.choice([0.03, 0.04, 0.05, 0.08, 0.25])
        deep = room.rng.uniform(0.06, 0.2)
        room.add("board", [x, 0, h / 2], [deep, w, h], room.rng.uniform(-0.15, 0.15))
    corridor_with(room, dims, across)


def stepped_over(box, step_over):
    """Whether the robot's feet cross the box in one step (check-robot's step_over)."""
    top = box.top()
    if top > step_over["height"]:
        return False
    for c in step_over["crossing"]:
        if c["lift"] >= top + step_over["clearance"] - 1e-9:
            return min(box.size[0], box.size[1]) <= c["depth"]
    return False


def feasible(room, dims):
    """A channel of the robot's body width (plus CHANNEL) from start to goal on the floor."""
    x0, y0, x1, y1 = room.bounds
    duck = dims["height"] * (1 - DUCK)
    blocking = [b for b in room.boxes
                if b.bottom() < duck and not stepped_over(b, dims["step_over"])]
    r = (dims["body_width"] + CHANNEL) / 2
    nx, ny = int((x1 - x0) / CELL) + 1, int((y1 - y0) / CELL) + 1

    def free(i, j):
        x, y = x0 + i * CELL, y0 + j * CELL
        return all(b.distance2d(x, y) >= r for b in blocking)

    def cell(p):
        return (min(nx - 1, max(0, round((p[0] - x0) / CELL))),
                min(ny - 1, max(0, round((p[1] - y0) / CELL))))

    start = cell(room.start)
    if not free(*start):
        return False, "the start is closer to an obstacle than half the channel"
    if room.hand:
        target = room.hand
        done = lambda i, j: math.hypot(x0 + i * CELL - target[0], y0 + j * CELL - target[1]) <= REACH
        if not 0.55 <= target[2] <= 1.35:
            return False, f"the hand target's height {target[2]:.2f} m is out of reach"
    else:
        goal = cell(room.goal)
        if not free(*goal):
            return False, "the goal is closer to an obstacle than half the channel"
        done = lambda i, j: (i, j) == goal
    seen, todo = {start}, deque([start])
    while todo:
        i, j = todo.popleft()
        if done(i, j):
            return True, "a channel of the body's width joins start and goal"
        for a, b in ((i + 1, j), (i - 1, j), (i, j + 1), (i, j - 1)):
            if 0 <= a < nx and 0 <= b < ny and (a, b) not in seen and free(a, b):
                seen.add((a, b))
                todo.append((a, b))
    return False, "no channel of the body's width joins start and goal"


def write_scene(path, name, robot_rel, room, kind, check):
    lines = [f"# Corpus scene ({kind}), written by scripts/make_corpus.py. Generator check: {check}.",
             f"name: {name}", f"robot: {robot_rel}", "environment:"]
    lines += [b.yaml() for b in room.boxes]
    lines.append(f"start: {{ base: {[round(v, 4) for v in room.start]} }}")
    if room.hand:
        lines.append(f"goal: {{ hand: right, position: {[round(v, 4) for v in room.hand]} }}")
    else:
        lines.append(f"goal: {{ base: {[round(v, 4) for v in room.goal]} }}")
    x0, y0, x1, y1 = room.bounds
    lines.append(f"planner: {{ seed: 1, clearance: 0.003, timeout: 20, "
                 f"bounds: {[round(v, 4) for v in (x0, y0, x1, y1)]} }}")
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        f.write("\n".join(lines) + "\n")
    os.replace(tmp, path)


def robot_dims(cli, profile):
    out = json.loads(subprocess.run([cli, "check-robot", profile, "--json"], check=True,
                                    capture_output=True, text=True).stdout)
    return dict(out["extent"], step_over=out["step_over"])


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", required=True)
    ap.add_argument("--count", type=int, default=200)
    ap.add_argument("--floor-count", type=int, default=36,
                    help="then this many scenes with things on the floor to step over")
    ap.add_argument("--seed", type=int, default=1, help="the corpus's seed; scene k draws from it and k")
    ap.add_argument("--cli", default="build/app/cli/glissade-cli")
    ap.add_argument("--robots", nargs="+", default=ROBOTS)
    args = ap.parse_args()
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    os.makedirs(args.out, exist_ok=True)
    dims = {}
    for r in args.robots:
        profile = r if os.path.isabs(r) else os.path.join(root, r)
        dims[profile] = robot_dims(args.cli, profile)
    profiles = list(dims)
    manifest = {"generator": "scripts/make_corpus.py", "seed": args.seed, "check": __doc__.strip(),
                "robots": {os.path.relpath(p, root): d for p, d in dims.items()}, "scenes": []}
    for k in range(1, args.count + args.floor_count + 1):
        rng = random.Random(args.seed * 1_000_003 + k)
        floor = k > args.count
        kinds, i = (FLOOR_KINDS, k - args.count) if floor else (KINDS, k)
        kind = kinds[(i - 1) // 2 % len(kinds)]
        block = 2 * len(kinds)
        profile = profiles[(k - 1) % len(profiles)]
        room = Room(rng)
        globals()[kind](room, dims[profile])
        if room.start is None:
            print(f"scene {k}: no free start in the room; skipped", file=sys.stderr)
            continue
        ok, why = feasible(room, dims[profile])
        robot_name = os.path.splitext(os.path.basename(profile))[0]
        name = f"c{k:03d}_{kind}_{robot_name}"
        path = os.path.join(args.out, name + ".yaml")
        write_scene(path, name, os.path.relpath(profile, os.path.abspath(args.out)), room, kind, why)
        manifest["scenes"].append({"file": name + ".yaml", "kind": kind, "robot": robot_name,
                                   "half": "dev" if (i - 1) // block % 2 == 0 else "held", "feasible": ok,
                                   "check": why})
    with open(os.path.join(args.out, "corpus.json.tmp"), "w") as f:
        json.dump(manifest, f, indent=1)
    os.replace(os.path.join(args.out, "corpus.json.tmp"), os.path.join(args.out, "corpus.json"))
    n = len(manifest["scenes"])
    f = sum(s["feasible"] for s in manifest["scenes"])
    print(f"{n} scenes in {args.out}: {f} feasible by the generator's check, {n - f} not")


if __name__ == "__main__":
    main()
