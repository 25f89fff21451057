# --force drives the impact model (docs/crackgrow.md): on fig 3.5's texture,
# glass, the radial count and the rings rise with force (means over seeds),
# a hard hit crushes a small disc to seat more than 8 radials, --roots
# overrides the count at any force, and stone grows fewer radials and no rings.
cp "$DATA/textures/fig35.png" .
for f in 0.5 2 8; do
  for s in 1 2 3 4 5 6; do crackgrow fig35.png -q -o g_${f}_$s.json --grid 129x129 --force $f --seed $s || echo "exit $?"; done
done
crackgrow fig35.png -q -o roots.json --grid 129x129 --force 8 --roots 3 || echo "exit $?"
crackgrow fig35.png -q -o stone.json --grid 129x129 --force 2 --material stone || echo "exit $?"
python3 - <<'PY'
import json
def load(n): return json.load(open(n))
mean = {}
for f in ("0.5", "2", "8"):
    ds = [load(f"g_{f}_{s}.json") for s in range(1, 7)]
    roots = [sum(c["kind"] == "root" for c in d["cracks"]) for d in ds]
    rings = [sum(bool(c.get("ring")) for c in d["cracks"]) for d in ds]
    assert all(d["model"]["radials"] == r for d, r in zip(ds, roots))
    assert all(d["parameters"]["roots"] is None and d["model"]["radials_from"] == "force" for d in ds)
    mean[f] = (sum(roots) / 6, sum(rings) / 6, any(d["model"]["crush_auto"] for d in ds))
print("radials rise with force:", mean["0.5"][0] < mean["2"][0] < mean["8"][0])
print("rings rise with force:", mean["0.5"][1] < mean["2"][1] < mean["8"][1])
print("more than 8 radials at force 8, on a crushed disc:", mean["8"][0] > 8 and mean["8"][2])
d = load("roots.json")
print("--roots 3 at force 8:", sum(c["kind"] == "root" for c in d["cracks"]), d["model"]["radials_from"], d["parameters"]["roots"])
s = load("stone.json")
print("stone: radials", s["model"]["radials"], "rings", s["stats"]["rings"], s["model"]["rings"])
PY
