# The unit cube [0, 1]^3, outward: corners V, triangles F (0-based), for the
# fracture_repair case's hand-made targets.
V = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (0, 0, 1), (1, 0, 1), (1, 1, 1), (0, 1, 1)]
F = [(0, 2, 1), (0, 3, 2), (4, 5, 6), (4, 6, 7), (0, 1, 5), (0, 5, 4), (1, 2, 6), (1, 6, 5), (2, 3, 7), (2, 7, 6),
     (3, 0, 4), (3, 4, 7)]


def write_obj(path, V, F):
    with open(path, "w") as f:
        for p in V:
            f.write("v %g %g %g\n" % tuple(p))
        for t in F:
            f.write("f %d %d %d\n" % tuple(i + 1 for i in t))
