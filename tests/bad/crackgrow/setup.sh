# Inputs for crackgrow's bad cases, made in the prepared directory: a good
# texture and material, and every bad variant of them.
set -e
cp "$DATA/textures/fig35.png" tex.png
cp "$DATA/materials/glass.json" glass.json
: > empty.png
head -c 300 tex.png > truncated.png
echo "this is not an image" > text.png
printf '{"name": "left-pad", "version": "1.3.0", "main": "index.js"}\n' > package.json
printf '{"type": "FeatureCollection", "features": []}\n' > roads.json
printf '{"asset": {"version": "2.0"}, "scenes": [{"nodes": []}], "scene": 0}\n' > scene.gltf
python3 - <<'P'
import json
g = json.load(open("glass.json"))
def put(name, d):
    open(name, "w").write(json.dumps(d, indent=2, sort_keys=True) + "\n")
d = dict(g); d["format"] = "crackkit.grow"; put("mat_wrong_format.json", d)
d = dict(g); d["version"] = 2; put("mat_newer.json", d)
d = dict(g); del d["cost"]; put("mat_missing.json", d)
d = dict(g); d["toughness"] = 3; put("mat_extra.json", d)
d = dict(g); d["cost"] = "high"; put("mat_type.json", d)
d = dict(g); d["floor"] = 2.0; put("mat_range.json", d)
d = dict(g); d["branch_depth"] = 2.5; put("mat_fraction.json", d)
d = dict(g); d["brittleness"] = 0; put("mat_brittleness_zero.json", d)
d = dict(g); d["ring_ratio"] = 0.9; put("mat_ring_ratio.json", d)
open("mat_huge.json", "w").write(open("glass.json").read().replace('"cost": 0.7', '"cost": 1e400'))
open("mat_nan.json", "w").write(open("glass.json").read().replace('"cost": 0.7', '"cost": NaN'))
P
