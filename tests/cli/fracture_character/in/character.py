# A blocky character as artists model one: torso, head, two arms and two legs,
# each its own closed box (an OBJ object, 4 x 4 quads a face), pushed into the
# torso so that the parts intersect one another; no two overlapping parts
# share a face plane. Writes character.obj and prints nothing; union_volume()
# is the exact volume of the solid they bound (coordinate compression).
import itertools

BOXES = {
    "torso": ((-0.5, 0.0, -0.25), (0.5, 1.5, 0.25)),
    "head": ((-0.3, 1.4, -0.3), (0.3, 2.0, 0.3)),
    "arm_r": ((0.42, 1.0, -0.15), (1.4, 1.3, 0.15)),
    "arm_l": ((-1.4, 1.05, -0.12), (-0.42, 1.35, 0.18)),
    "leg_r": ((0.07, -1.2, -0.2), (0.43, 0.1, 0.2)),
    "leg_l": ((-0.43, -1.2, -0.22), (-0.07, 0.1, 0.18)),
}
N = 4


def box_mesh(lo, hi):
    V, F = [], []
    for axis in range(3):
        for side in (0, 1):
            u, v = (axis + 1) % 3, (axis + 2) % 3
            base = len(V)
            for j in range(N + 1):
                for i in range(N + 1):
                    p = [0.0, 0.0, 0.0]
                    p[axis] = (lo, hi)[side][axis]
                    p[u] = lo[u] + (hi[u] - lo[u]) * i / N
                    p[v] = lo[v] + (hi[v] - lo[v]) * j / N
                    V.append(p)
            for j in range(N):
                for i in range(N):
                    a = base + j * (N + 1) + i
                    b, c, d = a + 1, a + N + 2, a + N + 1
                    quad = [(a, b, c), (a, c, d)] if side else [(a, c, b), (a, d, c)]
                    F += quad
    return V, F


def union_volume(boxes=BOXES.values()):
    cuts = [sorted({b[s][k] for b in boxes for s in (0, 1)}) for k in range(3)]
    total = 0.0
    for i, j, k in itertools.product(*(range(len(c) - 1) for c in cuts)):
        mid = [(cuts[0][i] + cuts[0][i + 1]) / 2, (cuts[1][j] + cuts[1][j + 1]) / 2, (cuts[2][k] + cuts[2][k + 1]) / 2]
        if any(all(b[0][a] < mid[a] < b[1][a] for a in range(3)) for b in boxes):
            total += (cuts[0][i + 1] - cuts[0][i]) * (cuts[1][j + 1] - cuts[1][j]) * (cuts[2][k + 1] - cuts[2][k])
    return total


def shell_volume(boxes=BOXES.values()):
    return sum((b[1][0] - b[0][0]) * (b[1][1] - b[0][1]) * (b[1][2] - b[0][2]) for b in boxes)


if __name__ == "__main__":
    with open("character.obj", "w") as f:
        offset = 1
        for name, (lo, hi) in BOXES.items():
            V, F = box_mesh(lo, hi)
            f.write("o %s\n" % name)
            for p in V:
                f.write("v %.17g %.17g %.17g\n" % tuple(p))
            for t in F:
                f.write("f %d %d %d\n" % tuple(i + offset for i in t))
            offset += len(V)
