#!/usr/bin/env python3
"""Closed by position, as an engine sees a piece: for every mesh of a GLB
(each node's mesh, all its triangle primitives together), weld the vertices
by their float coordinates, then every undirected edge must be used by
exactly two triangles, once each way, and no triangle may have zero area
(or repeat). Independent of crackkit's code: plain Python, the GLB read with
struct. Usage: closed_by_position.py PIECES.glb [--manifest PIECES.json];
prints one line per failing mesh and a summary; exit 0 when all pass, 1
otherwise, 2 when a file cannot be read. With the manifest, the pieces it
marks open ("closed": false: what crackkit keeps whole on purpose, matched by
the node's extras "id") are left out."""
import json
import struct
import sys

COMPONENTS = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4}
FORMATS = {5121: "B", 5123: "H", 5125: "I", 5126: "f"}


def read_glb(path):
    with open(path, "rb") as f:
        data = f.read()
    magic, version, length = struct.unpack_from("<4sII", data, 0)
    if magic != b"glTF" or version != 2 or length != len(data):
        raise ValueError("not a glTF 2.0 binary")
    doc, binary, at = None, b"", 12
    while at < len(data):
        size, kind = struct.unpack_from("<II", data, at)
        chunk = data[at + 8:at + 8 + size]
        if kind == 0x4E4F534A:
            doc = json.loads(chunk)
        elif kind == 0x004E4942:
            binary = chunk
        at += 8 + size
    return doc, binary


def accessor(doc, binary, index):
    a = doc["accessors"][index]
    view = doc["bufferViews"][a["bufferView"]]
    n, fmt = COMPONENTS[a["type"]], FORMATS[a["componentType"]]
    size = struct.calcsize("<" + fmt)
    stride = view.get("byteStride", size * n)
    base = view.get("byteOffset", 0) + a.get("byteOffset", 0)
    return [struct.unpack_from("<%d%s" % (n, fmt), binary, base + i * stride) for i in range(a["count"])]


def check_mesh(doc, binary, mesh):
    points, tris = {}, []
    for prim in mesh["primitives"]:
        if prim.get("mode", 4) != 4:
            continue
        pos = accessor(doc, binary, prim["attributes"]["POSITION"])
        ids = [points.setdefault(p, len(points)) for p in pos]
        idx = [i[0] for i in accessor(doc, binary, prim["indices"])] if "indices" in prim else list(range(len(pos)))
        for k in range(0, len(idx) - 2, 3):
            tris.append((ids[idx[k]], ids[idx[k + 1]], ids[idx[k + 2]]))
    where = {v: p for p, v in points.items()}
    problems, directed, seen = [], {}, set()
    for t in tris:
        a, b, c = (where[v] for v in t)
        u = [b[i] - a[i] for i in range(3)]
        w = [c[i] - a[i] for i in range(3)]
        cross = (u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0])
        if cross == (0.0, 0.0, 0.0):
            problems.append("zero-area triangle %s" % (t,))
        key = tuple(sorted(t))
        if key in seen:
            problems.append("triangle repeated %s" % (t,))
        seen.add(key)
        for e in ((t[0], t[1]), (t[1], t[2]), (t[2], t[0])):
            directed[e] = directed.get(e, 0) + 1
    for (a, b), n in directed.items():
        if n != 1 or directed.get((b, a), 0) != 1:
            problems.append("edge %d-%d used %d times this way, %d the other" % (a, b, n, directed.get((b, a), 0)))
            break
    return len(tris), problems


def main():
    args, open_ids = sys.argv[1:], set()
    if len(args) == 3 and args[1] == "--manifest":
        try:
            open_ids = {p["id"] for p in json.load(open(args[2]))["pieces"] if not p["closed"]}
        except (OSError, ValueError, KeyError) as e:
            print("%s: cannot read: %s" % (args[2], e), file=sys.stderr)
            return 2
        args = args[:1]
    if len(args) != 1:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    try:
        doc, binary = read_glb(args[0])
    except (OSError, ValueError, struct.error, KeyError) as e:
        print("%s: cannot read: %s" % (args[0], e), file=sys.stderr)
        return 2
    failed = checked = 0
    for node in doc.get("nodes", []):
        if "mesh" not in node or node.get("extras", {}).get("id") in open_ids:
            continue
        n, problems = check_mesh(doc, binary, doc["meshes"][node["mesh"]])
        checked += 1
        if problems:
            failed += 1
            print("%s: %s (%d triangles): %s" % (args[0], node.get("name", "?"), n, problems[0]))
    print("%s: %d of %d meshes closed by position" % (args[0], checked - failed, checked))
    return 1 if failed or checked == 0 else 0


if __name__ == "__main__":
    sys.exit(main())
