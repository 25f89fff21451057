# Rough walls (docs/crackmesh.md, "Roughness") on a lofted pattern: the
# relief is recorded in PATTERN.json and stays within the wall budget; the
# default (off) and --roughness 0 write the same flat walls (no roughness
# field); the same seed
# gives the same bytes, another seed others; the total volume is the flat
# pattern's; a bad amplitude is a usage error; and the rough pattern
# fractures a closed box into closed pieces that conserve its volume.
crackgrow -q $DATA/textures/fig35.png -o grow.json --grid 129x129 --impact 0.25,0.75 --material $DATA/materials/ceramic.json &&
cracklayer -q grow.json -o layers.json --layers 3 &&
crackenclose -q layers.json -o pslg.json &&
crackvolumize -q pslg.json -o cells.json || echo "stages: exit $?"
crackmesh -q cells.json -o rough.obj --roughness 0.01 || echo "crackmesh: exit $?"
crackmesh -q cells.json -o again.obj --roughness 0.01 || echo "crackmesh again: exit $?"
crackmesh -q cells.json -o seed2.obj --roughness 0.01 --roughness-seed 2 || echo "crackmesh seed 2: exit $?"
crackmesh -q cells.json -o flat.obj || echo "crackmesh flat: exit $?"
crackmesh -q cells.json -o off.obj --roughness 0 || echo "crackmesh off: exit $?"
cmp -s <(grep -v '^#' flat.obj) <(grep -v '^#' off.obj) || echo "--roughness 0 is not the default's walls"
cmp -s rough.obj again.obj || echo "the same seed gave other bytes"
cmp -s rough.obj seed2.obj && echo "another seed gave the same bytes"
cmp -s rough.obj flat.obj && echo "the rough pattern is flat"
python3 - <<'P'
import json
r, f = json.load(open("rough.json")), json.load(open("flat.json"))
print("flat has roughness:", "roughness" in f)
g = r["roughness"]
print("rough:", sorted(g), "displaced > 0:", g["displaced"] > 0, "splits > 0:", g["splits"] > 0)
print("within budget:", r["stats"]["wall_triangles_unique"] <= r["simplify"]["wall_budget"],
      "more wall triangles:", r["stats"]["wall_triangles"] > f["stats"]["wall_triangles"])
print("max displacement within amplitude:", g["max_displacement"] <= g["amplitude"])
print("total volume kept:", abs(r["total_volume"] - f["total_volume"]) <= 1e-9 * f["total_volume"])
print("same volumes:", [v["id"] for v in r["volumes"]] == [v["id"] for v in f["volumes"]])
P
crackmesh -q cells.json -o bad.obj --roughness -1 2>/dev/null; echo "negative amplitude: exit $?"
crackmesh -q cells.json -o bad.obj --roughness-scale 0 2>/dev/null; echo "zero scale: exit $?"
fracture -q $DATA/meshes/box.obj --pattern rough.json --ray 0.1,5,0.05,0,-1,0 -o pieces.glb --manifest pieces.json || echo "fracture: exit $?"
python3 - <<'P'
import json
m = json.load(open("pieces.json"))
t, tot = m["target"], m["totals"]
print("closed target", t["closed"], "closed pieces", all(p["closed"] for p in m["pieces"]))
print("volume conserved", abs(tot["volume"] - t["volume"]) <= 1e-9 * t["volume"], "pieces > 1", tot["pieces"] > 1)
P
