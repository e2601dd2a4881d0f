#!/usr/bin/env python3
"""Writes worlds/thesis-map1.yaml ... thesis-map5.yaml from ../shared/thesis/maps.yaml.

A start (section1, section6, team) is written into a map only when the thesis robot's
collision disc (radius 0.078 m) placed there is clear of every wall, box and the arena
boundary; src/world/thesis_worlds_test.cpp checks the same property on the result.
Run from the repository root: python3 scripts/thesis_worlds.py
"""
import math
import yaml

ROBOT_RADIUS = 0.078  # m, the Webots robot's largest bounding cylinder (RobotDiferencial.wbt)

src = yaml.safe_load(open("../shared/thesis/maps.yaml"))
arena, wall, box = src["arena"], src["wall"], src["box"]


def rect_distance(p, c, yaw, length, thick):
    dx, dy = p[0] - c[0], p[1] - c[1]
    lx = math.cos(yaw) * dx + math.sin(yaw) * dy
    ly = -math.sin(yaw) * dx + math.cos(yaw) * dy
    qx, qy = max(abs(lx) - length / 2, 0.0), max(abs(ly) - thick / 2, 0.0)
    return math.hypot(qx, qy)


def free(p, walls, boxes):
    hx, hy = arena["size_x"] / 2, arena["size_y"] / 2
    if min(hx - abs(p[0]), hy - abs(p[1])) < ROBOT_RADIUS:
        return False
    for w in walls:
        if rect_distance(p, w[:2], w[2], w[3], wall["thickness"]) < ROBOT_RADIUS:
            return False
    for b in boxes:
        if rect_distance(p, b[:2], b[2], box["size"], box["size"]) < ROBOT_RADIUS:
            return False
    return True


def fmt(x):
    return repr(float(x))


for i in range(1, 6):
    m = src["maps"][f"map{i}"]
    out = [f"# Thesis map {i}, transcribed from ../shared/thesis/maps.yaml by scripts/thesis_worlds.py.",
           "# Frame: x east, y north, metres, radians, origin at the arena centre.",
           f"name: thesis-map{i}",
           f"arena: {{center: [0, 0], size: [{fmt(arena['size_x'])}, {fmt(arena['size_y'])}], "
           f"wall_thickness: {fmt(arena['wall_thickness'])}, wall_height: {fmt(arena['wall_height'])}}}",
           "walls:"]
    for k, w in enumerate(m["walls"]):
        out.append(f"  - {{name: \"wall({k})\", center: [{fmt(w[0])}, {fmt(w[1])}], yaw: {fmt(w[2])}, "
                   f"length: {fmt(w[3])}, thickness: {fmt(wall['thickness'])}, height: {fmt(wall['height'])}}}")
    out.append("boxes:")
    for k, b in enumerate(m["boxes"]):
        out.append(f"  - {{name: \"BOX_{k}\", center: [{fmt(b[0])}, {fmt(b[1])}], yaw: {fmt(b[2])}, "
                   f"size: {fmt(box['size'])}, height: {fmt(box['size'])}}}")
    if i == 1:
        out.append("# The nine sections of map 1 (map1-sections.png); APPROXIMATE to a few centimetres.")
        out.append("sections:")
        for name, r in src["sections_map1"].items():
            out.append(f"  - {{name: \"{name}\", rect: [{', '.join(fmt(v) for v in r)}]}}")
    starts = []
    for name in ("section1", "section6"):
        p = src["starts"][name]
        if free(p, m["walls"], m["boxes"]):
            starts.append(f"  {name}: [{', '.join(fmt(v) for v in p)}]")
        else:
            out.insert(2, f"# start {name} is not free in this map and is left out")
    team = src["starts"]["team"]
    if all(free(p, m["walls"], m["boxes"]) for p in team):
        starts.append("  team:")
        starts += [f"    - [{', '.join(fmt(v) for v in p)}]" for p in team]
    else:
        out.insert(2, "# the team starts are not all free in this map and are left out")
    if starts:
        out.append("starts:")
        out += starts
    if i == 1:
        c = src["checkpoint"]
        out.append("goals:")
        out.append(f"  checkpoint: {{center: [{fmt(c['x'])}, {fmt(c['y'])}], radius: {fmt(c['radius'])}}}")
    open(f"worlds/thesis-map{i}.yaml", "w").write("\n".join(out) + "\n")
