# fracture a closed slab (library choice by UV) and a sphere: every piece
# closed, volumes sum to the target's, interfaces listed, glTF valid, bytes stable.
D=$SRC/tests/cli/fracture_data
cp "$D"/slab.obj "$D"/sphere.obj .
fracture slab.obj --library "$D/library.json" --impact 0.1,0.1,0.1 -o a.glb --manifest a.json -q || echo "run 1 failed"
mkdir again && cp slab.obj again/
(cd again && fracture slab.obj --library "$D/library.json" --impact 0.1,0.1,0.1 -o a.glb --manifest a.json -q) || echo "run 2 failed"
cmp -s a.glb again/a.glb || echo "GLB bytes differ between two runs"
cmp -s a.json again/a.json || echo "manifests differ between two runs"
fracture sphere.obj --pattern "$D/grid3.json" --impact 0.3,0.5,1 --spin 30 -o s.gltf --manifest s.json -q || echo "sphere failed"
fracture sphere.obj --pattern "$D/grid3.json" --impact 0.3,0.5,1 --spin 30 -o s.obj -q || echo "sphere obj failed"
[ -f s.mtl ] || echo "no s.mtl beside s.obj"
echo "objects in s.obj: $(grep -c '^o piece_' s.obj)"
python3 - <<'PY'
import json
for name in ["a.json", "s.json"]:
    j = json.load(open(name))
    assert j["format"] == "crackkit.pieces" and j["version"] == 1
    p = j["pieces"]
    vt = j["target"]["volume"]
    err = abs(sum(x["volume"] for x in p) - vt) / vt
    print(name, "pieces", len(p), "all closed", all(x["closed"] for x in p),
          "volume error < 1e-9", err < 1e-9, "rest pieces", sum(x["source_volume"] == -1 for x in p),
          "adjacent pairs > 0", len(j["adjacency"]) > 0,
          "caps on cracked pieces", all(x["interior_area"] > 0 for x in p if x["source_volume"] >= 0),
          "entry", j["impacts"][0]["entry"] and j["impacts"][0]["entry"]["index"],
          "mass = volume", all(abs(x["mass"] - x["volume"]) < 1e-15 for x in p))
PY
node "$SRC/tests/gltf/validate.js" a.glb s.gltf
