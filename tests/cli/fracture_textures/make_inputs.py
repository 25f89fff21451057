"""Textured targets for tests/cli/fracture_textures, made at test time.

  python3 make_inputs.py BOX.obj
writes, in the current folder:
  in/tex/checker.png      a 16x16 RGB checker (zlib-compressed PNG)
  in/box.obj + box.mtl    the bundled box with map_Kd tex/checker.png
  in/missing.obj + .mtl   the same box, its map_Kd naming a file that does not exist
  emb/box.glb             the box with checker.png embedded (bufferView, image name
                          "checker.png") and a sampler: wrapS clamp, wrapT mirrored
  emb/box.gltf            the box with checker.png as a data: URI (no name)
"""
import base64, json, os, struct, sys, zlib


def png(w, h):
    rows = b""
    for y in range(h):
        rows += b"\x00" + b"".join(
            (b"\xd0\x40\x20" if (x // 4 + y // 4) % 2 else b"\x20\x60\xd0") for x in range(w))
    def chunk(t, d):
        return struct.pack(">I", len(d)) + t + d + struct.pack(">I", zlib.crc32(t + d) & 0xFFFFFFFF)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0)) +
            chunk(b"IDAT", zlib.compress(rows, 9)) + chunk(b"IEND", b""))


def read_obj(path):
    v, vt, vn, corners, tris = [], [], [], {}, []
    verts = []
    for line in open(path):
        t = line.split()
        if not t:
            continue
        if t[0] == "v": v.append([float(x) for x in t[1:4]])
        elif t[0] == "vt": vt.append([float(x) for x in t[1:3]])
        elif t[0] == "vn": vn.append([float(x) for x in t[1:4]])
        elif t[0] == "f":
            ids = []
            for c in t[1:]:
                if c not in corners:
                    p, q, n = (int(i) - 1 for i in c.split("/"))
                    corners[c] = len(verts)
                    verts.append((v[p], [vt[q][0], 1 - vt[q][1]], vn[n]))  # glTF UVs are v-down
                ids.append(corners[c])
            for i in range(1, len(ids) - 1):
                tris += [ids[0], ids[i], ids[i + 1]]
    return verts, tris


def gltf_box(verts, tris, image, binary):
    pos = b"".join(struct.pack("<3f", *p) for p, _, _ in verts)
    uv = b"".join(struct.pack("<2f", *t) for _, t, _ in verts)
    nrm = b"".join(struct.pack("<3f", *n) for _, _, n in verts)
    idx = struct.pack("<%dI" % len(tris), *tris)
    blobs = [pos, nrm, uv, idx] + ([image] if binary else [])
    buf, views = b"", []
    for i, b in enumerate(blobs):
        buf += b"\x00" * (-len(buf) % 4)
        view = {"buffer": 0, "byteOffset": len(buf), "byteLength": len(b)}
        if i < 3: view["target"] = 34962
        if i == 3: view["target"] = 34963
        views.append(view)
        buf += b
    buf += b"\x00" * (-len(buf) % 4)
    lo = [min(p[k] for p, _, _ in verts) for k in range(3)]
    hi = [max(p[k] for p, _, _ in verts) for k in range(3)]
    n = len(verts)
    doc = {
        "asset": {"version": "2.0", "generator": "make_inputs.py"},
        "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0, "name": "box"}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1, "TEXCOORD_0": 2},
                                    "indices": 3, "material": 0}]}],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": n, "type": "VEC3", "min": lo, "max": hi},
            {"bufferView": 1, "componentType": 5126, "count": n, "type": "VEC3"},
            {"bufferView": 2, "componentType": 5126, "count": n, "type": "VEC2"},
            {"bufferView": 3, "componentType": 5125, "count": len(tris), "type": "SCALAR"}],
        "bufferViews": views,
        "materials": [{"name": "checker", "pbrMetallicRoughness": {
            "baseColorFactor": [0.9, 0.85, 0.8, 1.0], "baseColorTexture": {"index": 0},
            "metallicFactor": 0.0}}],
        "textures": [{"source": 0, "sampler": 0}],
        "samplers": [{"wrapS": 33071, "wrapT": 33648}],
    }
    if binary:
        doc["images"] = [{"bufferView": 4, "mimeType": "image/png", "name": "checker.png"}]
        doc["buffers"] = [{"byteLength": len(buf)}]
        js = json.dumps(doc, separators=(",", ":")).encode()
        js += b" " * (-len(js) % 4)
        body = struct.pack("<II", len(js), 0x4E4F534A) + js + struct.pack("<II", len(buf), 0x004E4942) + buf
        return struct.pack("<III", 0x46546C67, 2, 12 + len(body)) + body
    doc["images"] = [{"uri": "data:image/png;base64," + base64.b64encode(image).decode()}]
    doc["buffers"] = [{"byteLength": len(buf),
                       "uri": "data:application/octet-stream;base64," + base64.b64encode(buf).decode()}]
    return json.dumps(doc, indent=1).encode()


box = sys.argv[1]
os.makedirs("in/tex", exist_ok=True)
os.makedirs("emb", exist_ok=True)
image = png(16, 16)
open("in/tex/checker.png", "wb").write(image)
obj = open(box).read()
for name, tex in (("box", "tex/checker.png"), ("missing", "tex/missing.png")):
    open("in/%s.obj" % name, "w").write(obj.replace("mtllib box.mtl", "mtllib %s.mtl" % name))
    open("in/%s.mtl" % name, "w").write("newmtl wood\nKd 0.55 0.37 0.2\nd 1\nmap_Kd %s\n" % tex)
verts, tris = read_obj(box)
open("emb/box.glb", "wb").write(gltf_box(verts, tris, image, True))
open("emb/box.gltf", "wb").write(gltf_box(verts, tris, image, False))
