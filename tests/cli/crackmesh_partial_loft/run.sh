# --walls auto on a library entry whose full loft crossed itself before
# crackmesh kept crossing chains at the route of the layer above (radial
# texture, stone, impact at 0.75,0.25, 4 layers, as `make lib` makes it):
# now every layer lofts, the pattern says how many chain layers kept their
# route, and it fractures a closed box into closed pieces that conserve its
# volume. Under a tight wall budget crackmesh lofts through the first layers
# only (2 of 4) instead of falling back to straight walls, and says so.
# (--roots 4 pins the entry as it was grown before the impact model set the
# radial count: stone at force 1 grows 3 on average.)
crackgrow -q $DATA/textures/radial.png -o grow.json --grid 257x257 --impact 0.75,0.25 --material $DATA/materials/stone.json --roots 4 &&
cracklayer -q grow.json -o layers.json --layers 4 --depth 0.1 &&
crackenclose -q layers.json -o pslg.json --mode clockwise --fallback extend &&
crackvolumize -q pslg.json -o cells.json || echo "stages: exit $?"
crackmesh cells.json -o pattern.obj 2>warn.txt || echo "crackmesh: exit $?"
cat warn.txt
crackmesh cells.json -o tight.obj --wall-budget 120 2>warn.txt || echo "crackmesh tight: exit $?"
cat warn.txt
python3 - <<'P'
import json
for f in ("pattern.json", "tight.json"):
    d = json.load(open(f))
    print(f, "walls", d["walls"], "through", d["walls_layers"], "of", len(d["layer_depths"]), "layers; reason given:",
          "walls_reason" in d, "routes kept:", d["walls_routes_kept"] > 0, "levels", len(d["levels_z"]))
P
fracture -q $DATA/meshes/box.obj --pattern pattern.json --ray 0.1,5,0.05,0,-1,0 -o pieces.glb --manifest pieces.json || echo "fracture: exit $?"
python3 - <<'P'
import json
m = json.load(open("pieces.json"))
t, tot = m["target"], m["totals"]
print("closed target", t["closed"], "closed pieces", all(p["closed"] for p in m["pieces"]))
print("volume conserved", abs(tot["volume"] - t["volume"]) <= 1e-9 * t["volume"], "pieces > 1", tot["pieces"] > 1)
P
