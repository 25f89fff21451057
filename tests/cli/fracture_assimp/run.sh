# fracture reads meshes through the Assimp importer: the bundled icosphere
# (closed, 1280 triangles, textured glass) exported by Assimp's own exporter
# to DirectX .x (text), COLLADA, ASCII FBX, binary FBX and 3DS, plus the text
# .x re-encoded by in/x_binary.py as binary .x ("xof 0303bin 0032") and as
# MSZIP-compressed binary .x ("xof 0303bzip0032") and text .x
# ("xof 0303tzip0032"), then broken: several
# pieces, every one closed (the manifest, and the repository's independent
# checker tests/gltf/closed_by_position.py on each GLB, whose summary line is
# recorded), their volumes summing to the target's, which is the OBJ's; the
# binary and compressed ones' pieces identical to the text file's.
# Assimp 5.2.5 writes binary FBX without the null records that end nested
# node lists (assimp issue #4686, fixed after 5.2.5) and its own reader
# refuses that file, so: the file as exported must be either read or refused
# cleanly (exit 1, one error line naming it, no output), and the one that is
# fractured is that file with its null records put back by
# in/fbx_null_records.py (nothing else changed). 3DS reads back as a closed
# mesh, so it is checked like the others.
# A corrupt FBX: exit 1, one line naming it, no output.
D=$SRC/tests/cli/fracture_data
cp "$DATA"/meshes/icosphere.obj "$DATA"/meshes/icosphere.mtl .
broken() {  # broken LABEL FILE: fracture FILE into ball_LABEL.glb/.json
  fracture "$2" --pattern "$D/grid3.json" --impact 0,0,1 --spin 30 -o ball_$1.glb --manifest ball_$1.json -q
  echo "$1: exit $?"
  python3 "$SRC/tests/gltf/closed_by_position.py" ball_$1.glb 2>&1 || echo "$1: closed-by-position fails"
}
for f in x:x collada:dae fbxa:fbx 3ds:3ds; do
  fmt=${f%%:*} ext=${f##*:}
  assimp export icosphere.obj ball.$ext -f$fmt >/dev/null 2>&1 || echo "assimp export -f$fmt failed"
  broken $ext ball.$ext
done
python3 x_binary.py ball.x ballbin.x ballbzip.x balltzip.x || echo "x_binary.py failed"
broken x-bin ballbin.x
broken x-bzip ballbzip.x
broken x-tzip balltzip.x
# The binary and compressed files hold the text file's numbers as the same
# 32-bit floats Assimp parses the text into: the same pieces, bit for bit.
# (The GLB's asset header names its input file, and Assimp names an unnamed
# material after its line in the file, "material<line>", which a binary file
# does not have: those two differ.)
python3 - <<'PY'
import json, struct
def glb(path):  # (the JSON without its asset header, the BIN chunk)
    b = open(path, "rb").read()
    n = struct.unpack("<I", b[12:16])[0]
    j = json.loads(b[20:20 + n])
    j.pop("asset")
    for m in j.get("materials", []):
        if m["name"].startswith("material"): m.pop("name")
    return j, b[20 + n + 8:]
ref = json.load(open("ball_x.json"))["pieces"]
for label in ["x-bin", "x-bzip", "x-tzip"]:
    same_pieces = json.load(open("ball_%s.json" % label))["pieces"] == ref
    print(label, "pieces identical to the text .x's", same_pieces,
          "GLB nodes, meshes, materials and buffer bytes identical", glb("ball_x.glb") == glb("ball_%s.glb" % label))
PY
assimp export icosphere.obj exported.fbx -ffbx >/dev/null 2>&1 || echo "assimp export -ffbx failed"
fracture exported.fbx --pattern "$D/grid3.json" --impact 0,0,1 -o exported.glb --manifest exported.json -q 2>exported.txt
rc=$?
[ $rc = 0 ] || { [ $rc = 1 ] && [ "$(grep -c "error:" exported.txt)" = 1 ] &&
  grep -q "error: exported.fbx: not a readable fbx file (Assimp: " exported.txt &&
  ! [ -e exported.glb ] && ! [ -e exported.json ]; } || echo "fbx-bin as exported: exit $rc, not refused cleanly"
python3 fbx_null_records.py exported.fbx ballbin.fbx || echo "fbx_null_records.py failed"
broken fbx-bin ballbin.fbx
python3 - <<'PY'
import json
for label in ["x", "dae", "fbx", "3ds", "x-bin", "x-bzip", "x-tzip", "fbx-bin"]:
    j = json.load(open("ball_%s.json" % label))
    p = j["pieces"]
    vt = j["target"]["volume"]
    print(label, "pieces > 2", len(p) > 2, "all closed", all(x["closed"] for x in p),
          "volume sum error < 1e-9", abs(sum(x["volume"] for x in p) - vt) / vt < 1e-9,
          "target volume = the OBJ's (2.1262) within 1e-4", abs(vt - 2.1262) < 1e-4)
PY
assimp export icosphere.obj good.fbx -ffbxa >/dev/null 2>&1
head -c 3000 good.fbx > corrupt.fbx
fracture corrupt.fbx --pattern "$D/grid3.json" --impact 0,0,1 -o bad.glb --manifest bad.json -q 2>err.txt
echo "corrupt: exit $?, error lines: $(grep -c "error:" err.txt), naming the file: $(grep -c "error: corrupt.fbx: not a readable fbx file (Assimp: " err.txt)"
[ -e bad.glb ] || [ -e bad.json ] && echo "corrupt: an output was written"
exit 0
