# Four layers through depth on fig 3.5: the same cracks (ids, kinds, parents,
# starts, ends, junction cracks) in every layer, junction nodes indexing the
# target's path in that layer, deeper layers on coarser mips and re-routed,
# links at topology nodes; the bytes repeat.
cp "$DATA/textures/fig35.png" .
mkdir sub && crackgrow fig35.png -o sub/g.json
cracklayer sub/g.json -o l.json --layers 4 --depth 0.2 --debug-png l.png || echo "exit $?"
cracklayer sub/g.json -o l2.json --layers 4 --depth 0.2
cmp -s l.json l2.json && echo "same bytes"
[ -s l.png ] && echo "debug png written"
python3 - <<'PY'
import json
d = json.load(open("l.json")); g = json.load(open("sub/g.json"))
print(d["format"], d["version"], d["generator"].split()[0], "grow", d["grow"]["path"])
print([(l["index"], l["depth"], l["mip"]) for l in d["layers"]])
print("layer 0 is the grown pattern:", d["layers"][0]["cracks"] == g["cracks"])
same = True
for l in d["layers"]:
    for a, b in zip(g["cracks"], l["cracks"]):
        for k in ("id", "kind", "parent", "start", "end"):
            same &= a[k] == b[k]
        same &= a["path"][-1] == b["path"][-1]
        if b["junction"]:
            same &= b["junction"]["crack"] == a["junction"]["crack"]
            same &= l["cracks"][b["junction"]["crack"]]["path"][b["junction"]["node"]] == b["path"][-1]
print("same topology in every layer:", same)
print("deeper layers re-routed:", all(l["rerouted"] > 0 for l in d["layers"][1:]))
links = d["links"]
print("links between", sorted({tuple(k["layers"]) for k in links}))
print("links point at their node:", all(d["layers"][k["layers"][0]]["cracks"][k["crack"]]["path"][k["node"][0]] == k["point"] ==
      d["layers"][k["layers"][1]]["cracks"][k["crack"]]["path"][k["node"][1]] for k in links))
PY
