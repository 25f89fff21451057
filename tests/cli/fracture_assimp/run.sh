# fracture reads meshes through the Assimp importer: the bundled icosphere
# (closed, 1280 triangles, textured glass) exported by Assimp's own exporter
# to DirectX .x (text), COLLADA, ASCII FBX, binary FBX and 3DS, plus the text
# .x re-encoded by in/x_binary.py as binary .x ("xof 0303bin 0032") and as
# MSZIP-compressed binary .x ("xof 0303bzip0032"), then broken: several
# pieces, every one closed (the manifest, and the repository's independent
# checker tests/gltf/closed_by_position.py on each GLB, whose summary line is
# recorded), their volumes summing to the target's, which is the OBJ's.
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
python3 x_binary.py ball.x ballbin.x ballbzip.x || echo "x_binary.py failed"
broken x-bin ballbin.x
broken x-bzip ballbzip.x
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
for label in ["x", "dae", "fbx", "3ds", "x-bin", "x-bzip", "fbx-bin"]:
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
