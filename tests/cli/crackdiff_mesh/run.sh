# crackdiff on meshes and on a PATTERN.json that names its OBJ: counts,
# volume/area/bounds, the first differing part; the same box as OBJ, OFF,
# PLY, STL and glTF compares geometrically; a difference only in the OBJ a
# PATTERN.json names is found by following it (--no-follow stops there).
box() {  # box NAME TOP: a unit box, outward, whose top is at z = TOP
  printf 'o %s\n' "$1"
  printf 'v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 %s\nv 1 0 %s\nv 1 1 %s\nv 0 1 %s\n' "$2" "$2" "$2" "$2"
}
faces() {  # faces OFFSET
  for f in "1 4 3" "1 3 2" "5 6 7" "5 7 8" "1 2 6" "1 6 5" "2 3 7" "2 7 6" "3 4 8" "3 8 7" "4 1 5" "4 5 8"; do
    set -- $f; echo "f $(($1+$OFF)) $(($2+$OFF)) $(($3+$OFF))"
  done
}
{ box volume_0 1; OFF=0 faces; box volume_1 2 | sed 's/^v 0 /v 2 /; s/^v 1 /v 3 /'; OFF=8 faces; } > a.obj
{ box volume_0 1; OFF=0 faces; box volume_1 2.5 | sed 's/^v 0 /v 2 /; s/^v 1 /v 3 /'; OFF=8 faces; } > b.obj
{ box volume_0 1; OFF=0 faces; } > one.obj
echo "== same"; crackdiff a.obj a.obj; echo "exit $?"
echo "== taller second volume"; crackdiff a.obj b.obj; echo "exit $?"
echo "== a volume missing"; crackdiff a.obj one.obj; echo "exit $?"
# One box in four other formats (no materials there, so compare the geometry
# of the OBJ-less formats with each other and with a materialless glTF).
{ echo OFF; echo "8 12 0"; box x 1 | sed -n 's/^v //p'; OFF=-1 faces | sed 's/^f /3 /'; } > box.off
{ echo ply; echo "format ascii 1.0"; echo "element vertex 8"; echo "property float x"; echo "property float y"
  echo "property float z"; echo "element face 12"; echo "property list uchar int vertex_indices"; echo end_header
  box x 1 | sed -n 's/^v //p'; OFF=-1 faces | sed 's/^f /3 /'; } > box.ply
python3 - <<'P'
import base64, json, struct
v = [(0,0,0),(1,0,0),(1,1,0),(0,1,0),(0,0,1),(1,0,1),(1,1,1),(0,1,1)]
f = [(1,4,3),(1,3,2),(5,6,7),(5,7,8),(1,2,6),(1,6,5),(2,3,7),(2,7,6),(3,4,8),(3,8,7),(4,1,5),(4,5,8)]
def gltf(name, v, f):
  pos = b"".join(struct.pack("<3f", *p) for p in v)
  idx = b"".join(struct.pack("<3I", a-1, b-1, c-1) for a, b, c in f)
  buf = pos + idx
  g = {"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
     "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
     "buffers": [{"byteLength": len(buf), "uri": "data:application/octet-stream;base64," + base64.b64encode(buf).decode()}],
     "bufferViews": [{"buffer": 0, "byteLength": len(pos)}, {"buffer": 0, "byteOffset": len(pos), "byteLength": len(idx)}],
     "accessors": [{"bufferView": 0, "componentType": 5126, "count": 8, "type": "VEC3", "min": [0,0,0], "max": [1,1,1]},
                   {"bufferView": 1, "componentType": 5125, "count": 36, "type": "SCALAR"}]}
  open(name, "w").write(json.dumps(g))
gltf("box.gltf", v, f)
# The same box, vertices numbered backwards, triangles reversed and rotated.
gltf("box_reordered.gltf", v[::-1], [(9 - b, 9 - c, 9 - a) for a, b, c in f[::-1]])
with open("box.stl", "w") as s:
    s.write("solid box\n")
    for a, b, c in f:
        s.write(" facet normal 0 0 0\n  outer loop\n")
        for i in (a, b, c): s.write("   vertex %g %g %g\n" % v[i-1])
        s.write("  endloop\n endfacet\n")
    s.write("endsolid box\n")
P
echo "== OFF vs PLY"; crackdiff box.off box.ply; echo "exit $?"
echo "== OFF vs glTF"; crackdiff box.off box.gltf; echo "exit $?"
echo "== glTF vs the same surface in another order"; crackdiff box.gltf box_reordered.gltf; echo "exit $?"
echo "== STL (unwelded corners) vs OFF"; crackdiff -q box.stl box.off; echo "exit $?"
echo "== mesh vs JSON"; echo '{}' > x.json; crackdiff a.obj x.json 2>err; echo "exit $?"; head -n1 err
echo "== broken OBJ"; printf 'v 0 0 0\nf 1 2 3\n' > broken.obj; crackdiff a.obj broken.obj 2>err; echo "exit $?"; head -n1 err
# PATTERN.json pairs: identical JSON, different OBJ beside it.
mkdir A B
for d in A B; do
  echo '{"format": "crackkit.pattern", "version": 1, "generator": "crackmesh 0.1.0", "obj": "pattern.obj",
   "volumes": [{"id": 0, "triangles": [0, 12]}, {"id": 1, "triangles": [12, 12]}]}' > $d/pattern.json
done
cp a.obj A/pattern.obj; cp b.obj B/pattern.obj
echo "== pattern, OBJ followed"; crackdiff A/pattern.json B/pattern.json; echo "exit $?"
echo "== pattern, --no-follow"; crackdiff --no-follow A/pattern.json B/pattern.json; echo "exit $?"
rm B/pattern.obj
echo "== pattern, OBJ missing beside B"; crackdiff A/pattern.json B/pattern.json; echo "exit $?"
