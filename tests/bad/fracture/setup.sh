# fracture's inputs: the fracture CLI tests' slab, 3x3 pattern and library,
# then broken targets (geometry the issue lists), broken libraries/patterns,
# and files of other tools.
set -e
D="$SRC/tests/cli/fracture_data"
cp "$D/slab.obj" "$D/grid3.json" "$D/grid3.obj" "$D/library.json" .
python3 - <<'P'
import json, struct
# A unit box, outward, as OBJ text with extra lines.
V = [(0,0,0),(1,0,0),(1,1,0),(0,1,0),(0,0,1),(1,0,1),(1,1,1),(0,1,1)]
F = [(1,4,3),(1,3,2),(5,6,7),(5,7,8),(1,2,6),(1,6,5),(2,3,7),(2,7,6),(3,4,8),(3,8,7),(4,1,5),(4,5,8)]
def obj(name, verts=V, faces=F, extra=""):
    with open(name, "w") as o:
        for v in verts: o.write("v %r %r %r\n" % v)
        for f in faces: o.write("f %d %d %d\n" % f)
        o.write(extra)
obj("box.obj")
obj("degenerate.obj", V + [(0.5, 0.5, 0.5)], F + [(9, 9, 9)])          # a triangle with one corner three times
obj("duplicate.obj", V, F + [F[0]])                                    # a face twice
obj("flipped.obj", V, [F[0][::-1]] + F[1:])                             # one face wound the other way
obj("open_fan.obj", V, F[:-1])                                          # a hole: one face missing
# Two boxes sharing one edge: the shared edge has four faces (non-manifold).
V2 = V + [(x + 1, y + 1, z) for x, y, z in V]
F2 = F + [(a + 8, b + 8, c + 8) for a, b, c in F]
V2e = V2[:]
obj("nonmanifold_edge.obj", V2, F2)
# Two boxes that pass through each other: a self-intersecting target.
obj("self_intersecting.obj", V + [(x + 0.5, y + 0.5, z + 0.5) for x, y, z in V], F + [(a + 8, b + 8, c + 8) for a, b, c in F])
# Two boxes far apart: several components.
obj("two_components.obj", V + [(x + 5, y, z) for x, y, z in V], F + [(a + 8, b + 8, c + 8) for a, b, c in F])
obj("huge.obj", [(x * 1e300, y * 1e300, z * 1e300) for x, y, z in V])
open("box_inf.obj", "w").write(open("box.obj").read().replace("v 1 1 1", "v 1 inf 1"))
open("empty.obj", "w").write("")
open("utf8.obj", "wb").write(open("box.obj", "rb").read().replace(b"f 1 4 3", b"usemtl \xff\xfeglass\nf 1 4 3"))
open("truncated.obj", "w").write(open("box.obj").read()[:-20])
# A glTF sample that is valid glTF but holds no triangles (points only).
pos = b"".join(struct.pack("<3f", *p) for p in V)
import base64
g = {"asset": {"version": "2.0", "generator": "Khronos sample"}, "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
     "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "mode": 0}]}],
     "buffers": [{"byteLength": len(pos), "uri": "data:application/octet-stream;base64," + base64.b64encode(pos).decode()}],
     "bufferViews": [{"buffer": 0, "byteLength": len(pos)}],
     "accessors": [{"bufferView": 0, "componentType": 5126, "count": 8, "type": "VEC3", "min": [0,0,0], "max": [1,1,1]}]}
open("points.gltf", "w").write(json.dumps(g))
open("truncated.glb", "wb").write(b"glTF\x02\x00\x00\x00\x00\x10\x00\x00\x20\x00\x00\x00JSON{\"asset\":")
open("package.json", "w").write('{"name": "left-pad", "version": "1.3.0", "main": "index.js"}\n')
open("roads.json", "w").write('{"type": "FeatureCollection", "features": []}\n')
lib = json.load(open("library.json"))
def var(name, f):
    d = json.loads(json.dumps(lib)); f(d); open(name, "w").write(json.dumps(d, indent=1, sort_keys=True))
var("lib_newer.json", lambda d: d.update(version=5))
var("lib_no_entries.json", lambda d: d.pop("entries"))
var("lib_zero_entries.json", lambda d: d.update(entries=[]))
var("lib_impact_string.json", lambda d: d["entries"][0].update(impact="centre"))
var("lib_absolute.json", lambda d: d["entries"][0].update(pattern="/nonexistent/grid3.json"))
pat = json.load(open("grid3.json"))
def pvar(name, f):
    d = json.loads(json.dumps(pat)); f(d); open(name, "w").write(json.dumps(d, indent=1, sort_keys=True))
pvar("pat_range.json", lambda d: d["volumes"][0].update(triangles=[0, 100000]))
pvar("pat_no_obj.json", lambda d: d.update(obj="missing.obj"))
pvar("pat_extra_volume.json", lambda d: d["volumes"].append(dict(d["volumes"][0], id=99)))
pvar("pat_nan.json", lambda d: d.update(depth=None))
P
# An ASCII FBX that embeds its texture, as Assimp itself exports it: Assimp
# 5.2.5's importer frees twice and aborts on it; a corrupt binary FBX.
python3 "$SRC/tests/cli/fracture_textures/make_inputs.py" "$SRC/data/meshes/box.obj" >/dev/null
assimp export emb/box.glb crashes_assimp.fbx -ffbxa >/dev/null
head -c 2000 crashes_assimp.fbx > truncated.fbx
rm -rf emb in
