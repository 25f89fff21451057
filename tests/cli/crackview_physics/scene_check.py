"""Reads crackview's --save-scene GLB (plain Python, struct) and prints what
the physics case asserts: the scene's extras.ground_y, how many bodies, how
many asleep, the lowest world point of any body against the ground (node
rotation and translation applied), and whether every body touches the
ground or another body's box (a body hanging in the air touches neither)."""
import json
import math
import struct
import sys

sys.path.insert(0, sys.argv[2])
from closed_by_position import read_glb, accessor  # noqa: E402


def rotate(q, v):
    x, y, z, w = q
    # v + 2 w (q x v) + 2 q x (q x v)
    tx, ty, tz = 2 * (y * v[2] - z * v[1]), 2 * (z * v[0] - x * v[2]), 2 * (x * v[1] - y * v[0])
    return (v[0] + w * tx + (y * tz - z * ty), v[1] + w * ty + (z * tx - x * tz), v[2] + w * tz + (x * ty - y * tx))


doc, binary = read_glb(sys.argv[1])
scene = doc["scenes"][doc.get("scene", 0)]
ground = scene["extras"]["ground_y"]
boxes, asleep, fixed = [], 0, 0
for ni in scene["nodes"]:
    node = doc["nodes"][ni]
    q, t = node.get("rotation", [0, 0, 0, 1]), node.get("translation", [0, 0, 0])
    lo, hi = [math.inf] * 3, [-math.inf] * 3
    for prim in doc["meshes"][node["mesh"]]["primitives"]:
        for p in accessor(doc, binary, prim["attributes"]["POSITION"]):
            w = rotate(q, p)
            w = (w[0] + t[0], w[1] + t[1], w[2] + t[2])
            lo = [min(a, b) for a, b in zip(lo, w)]
            hi = [max(a, b) for a, b in zip(hi, w)]
    boxes.append((lo, hi))
    asleep += node["extras"]["asleep"]
    fixed += node["extras"]["fixed"]
tol = 0.004
lowest = min(b[0][1] for b in boxes)
hanging = 0
for i, (lo, hi) in enumerate(boxes):
    if lo[1] < ground + tol:
        continue
    touch = any(j != i and all(lo[k] <= b[1][k] + tol and b[0][k] <= hi[k] + tol for k in range(3))
                for j, b in enumerate(boxes))
    hanging += not touch
print("ground_y %.4f, %d bodies, %d asleep, %d fixed, lowest point %s the ground, %d hanging" %
      (ground, len(boxes), asleep, fixed, "above" if lowest >= ground - tol else "BELOW", hanging))
