# fracture reads meshes through the Assimp module: the bundled icosphere
# (closed, 1280 triangles, textured glass) exported by Assimp's own exporter
# to DirectX .x, COLLADA and (ASCII) FBX, then broken: several pieces, every
# one closed (the manifest, and the independent closed-by-position checker
# when the machine has it), their volumes summing to the target's, which is
# the OBJ's. A corrupt FBX: exit 1, one line naming it, no output.
D=$SRC/tests/cli/fracture_data
cp "$DATA"/meshes/icosphere.obj "$DATA"/meshes/icosphere.mtl .
CHECK=/work/shared/tools/closed-by-position
[ -x "$CHECK" ] || echo "note: $CHECK not on this machine: the pieces' closure is checked by the manifest only" >&2
for f in x:x collada:dae fbxa:fbx; do
  fmt=${f%%:*} ext=${f##*:}
  assimp export icosphere.obj ball.$ext -f$fmt >/dev/null 2>&1 || echo "assimp export -f$fmt failed"
  fracture ball.$ext --pattern "$D/grid3.json" --impact 0,0,1 --spin 30 -o ball_$ext.glb --manifest ball_$ext.json -q
  echo "$ext: exit $?"
  if [ -x "$CHECK" ]; then "$CHECK" ball_$ext.glb --quiet >/dev/null 2>&1 || echo "$ext: closed-by-position fails"; fi
done
python3 - <<'PY'
import json
for ext in ["x", "dae", "fbx"]:
    j = json.load(open("ball_%s.json" % ext))
    p = j["pieces"]
    vt = j["target"]["volume"]
    print(ext, "pieces > 2", len(p) > 2, "all closed", all(x["closed"] for x in p),
          "volume sum error < 1e-9", abs(sum(x["volume"] for x in p) - vt) / vt < 1e-9,
          "target volume = the OBJ's (2.1262) within 1e-4", abs(vt - 2.1262) < 1e-4)
PY
assimp export icosphere.obj good.fbx -ffbxa >/dev/null 2>&1
head -c 3000 good.fbx > corrupt.fbx
fracture corrupt.fbx --pattern "$D/grid3.json" --impact 0,0,1 -o bad.glb --manifest bad.json -q 2>err.txt
echo "corrupt: exit $?, error lines: $(grep -c "error:" err.txt), naming the file: $(grep -c "error: corrupt.fbx: not a readable fbx file (Assimp: " err.txt)"
[ -e bad.glb ] || [ -e bad.json ] && echo "corrupt: an output was written"
exit 0
