# A ray impact then a second impact on the pieces it made; small pieces merged.
D=$SRC/tests/cli/fracture_data
fracture "$D/slab.obj" --pattern "$D/grid3.json" --ray -0.6,-0.6,2,0,0,-1 --impact 0.5,0.5,0.1 --spin 10 -o m.glb --manifest m.json -q
echo "exit $?"
fracture "$D/slab.obj" --pattern "$D/grid3.json" --ray -0.6,-0.6,2,0,0,-1 --impact 0.5,0.5,0.1 --spin 10 --min-piece-volume 0.02 -o m2.glb --manifest m2.json -q
echo "exit $?"
python3 - <<'PY'
import json
for name in ["m.json", "m2.json"]:
    j = json.load(open(name))
    p = j["pieces"]
    vt = j["target"]["volume"]
    print(name, "impacts", len(j["impacts"]), "pieces", len(p), "by impact", [sum(x["impact"] == i for x in p) for i in range(2)],
          "all closed", all(x["closed"] for x in p),
          "volume error < 1e-9", abs(sum(x["volume"] for x in p) - vt) / vt < 1e-9,
          "smallest >= 0.02", min(x["volume"] for x in p) >= 0.02)
PY
node "$SRC/tests/gltf/validate.js" m.glb m2.glb
