#!/usr/bin/env python3
"""Independent check of a crackkit pattern (PATTERN.json + its OBJ), plain
Python: every volume closed and consistently oriented (each directed edge
once, its reverse once, vertices welded by position), positive; every
triangle shared by two volumes used once each way; the volumes' sum equal to
the volume of their bounding box's region (the box of the pattern: its
extent) and random points of the box inside exactly one volume (ray parity).
Exit 0 when it holds, 1 with a line naming what fails."""
import json, os, random, sys

def main(path):
    j = json.load(open(path))
    obj = os.path.join(os.path.dirname(path), j["obj"])
    v, faces = [], []
    for line in open(obj):
        t = line.split()
        if not t: continue
        if t[0] == "v": v.append(tuple(float(x) for x in t[1:4]))
        elif t[0] == "f": faces.append(tuple(int(x.split("/")[0]) - 1 for x in t[1:4]))
    weld = {}
    w = [weld.setdefault(p, len(weld)) for p in v]
    vols, users, total = [], {}, 0.0
    for vol in j["volumes"]:
        first, count = vol["triangles"]
        tris = [tuple(w[i] for i in faces[k]) for k in range(first, first + count)]
        edges = {}
        for a, b, c in tris:
            for e in ((a, b), (b, c), (c, a)):
                edges[e] = edges.get(e, 0) + 1
        for e, n in edges.items():
            if n != 1 or edges.get((e[1], e[0])) != 1:
                return "volume %d is not closed and consistently oriented" % vol["id"]
        pts = list(weld)
        s = 0.0
        for a, b, c in tris:
            A, B, C = pts[a], pts[b], pts[c]
            s += (A[0] * (B[1] * C[2] - B[2] * C[1]) - A[1] * (B[0] * C[2] - B[2] * C[0]) + A[2] * (B[0] * C[1] - B[1] * C[0])) / 6
        if not s > 0: return "volume %d is not positive" % vol["id"]
        total += s
        for t in tris:
            k = min((t, t[1:] + t[:1], t[2:] + t[:2]))
            r = min(((t[0], t[2], t[1]), (t[2], t[1], t[0]), (t[1], t[0], t[2])))
            users.setdefault(min(k, r), []).append((vol["id"], k < r if k != r else 0))
        vols.append((vol["id"], [tuple(pts[i] for i in t) for t in tris]))
    for key, u in users.items():
        if len(u) > 2: return "a triangle is used by %d volumes" % len(u)
        if len(u) == 2 and u[0][1] == u[1][1]: return "a shared triangle has the same orientation twice"
    lo, hi = j["extent"]["min"], j["extent"]["max"]
    box = (hi[0] - lo[0]) * (hi[1] - lo[1]) * (hi[2] - lo[2])
    if abs(total - box) > 1e-9 * box: return "volumes sum to %.17g, the box is %.17g" % (total, box)
    rng = random.Random(5)
    for _ in range(60):
        p = [rng.uniform(lo[k], hi[k]) for k in range(3)]
        inside = 0
        for vid, tris in vols:
            crossings = 0
            for A, B, C in tris:  # ray along +x (a slightly tilted direction: no edge hits)
                d = (1.0, 1e-7, 2e-7)
                e1 = [B[i] - A[i] for i in range(3)]; e2 = [C[i] - A[i] for i in range(3)]
                h = [d[1] * e2[2] - d[2] * e2[1], d[2] * e2[0] - d[0] * e2[2], d[0] * e2[1] - d[1] * e2[0]]
                a = sum(e1[i] * h[i] for i in range(3))
                if abs(a) < 1e-300: continue
                s_ = [p[i] - A[i] for i in range(3)]
                u = sum(s_[i] * h[i] for i in range(3)) / a
                if u < 0 or u > 1: continue
                q = [s_[1] * e1[2] - s_[2] * e1[1], s_[2] * e1[0] - s_[0] * e1[2], s_[0] * e1[1] - s_[1] * e1[0]]
                vv = sum(d[i] * q[i] for i in range(3)) / a
                if vv < 0 or u + vv > 1: continue
                if sum(e2[i] * q[i] for i in range(3)) / a > 0: crossings += 1
            inside += crossings % 2
        if inside != 1: return "point %s lies in %d volumes" % (p, inside)
    return None

problem = main(sys.argv[1])
if problem:
    print(sys.argv[1] + ": " + problem)
    sys.exit(1)
