# An open (single-sided) sheet is split along the walls without caps; the
# pieces' areas sum to the sheet's.
D=$SRC/tests/cli/fracture_data
fracture "$D/sheet.obj" --pattern "$D/grid3.json" --impact 0.2,-0.1,0.05 --spin 15 -o o.glb --manifest o.json -q
echo "exit $?"
python3 - <<'PY'
import json
j = json.load(open("o.json"))
p = j["pieces"]
print("closed target", j["target"]["closed"], "pieces", len(p), "no caps", all(x["interior_area"] == 0 for x in p),
      "area error < 1e-9", abs(sum(x["area"] for x in p) - j["target"]["area"]) / j["target"]["area"] < 1e-9)
PY
node "$SRC/tests/gltf/validate.js" o.glb
