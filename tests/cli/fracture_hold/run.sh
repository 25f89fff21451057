# Cracks that hold (docs/fracture.md): a hit under the breaking force cracks
# the slab and leaves it whole (every piece at rest, every interface bonded,
# the pieces closed by position and summing to the slab's volume); a later
# hit at or over it breaks every bond and the pieces move; --break-force
# overrides the material's (0: every hit breaks); one --force per impact or
# one for all, else a usage error; the same arguments give the same bytes.
D=$SRC/tests/cli/fracture_data
hit() { fracture "$D/slab.obj" --pattern "$D/grid3.json" --ray -0.6,-0.6,2,0,0,-1 --spin 10 -q "$@"; }
hit --force 0.1 -o weak.glb --manifest weak.json || echo "weak: exit $?"
mkdir again
(cd again && hit --force 0.1 -o weak.glb --manifest weak.json) || echo "again: exit $?"
cmp -s weak.glb again/weak.glb && cmp -s weak.json again/weak.json || echo "the same arguments gave other bytes"
hit --impact 0.5,0.5,0.1 --force 0.1 --force 2 -o strong.glb --manifest strong.json || echo "strong: exit $?"
hit --force 0.1 --break-force 0 -o never.glb --manifest never.json || echo "never: exit $?"
hit --force 1 --break-force 5 -o tough.glb --manifest tough.json || echo "tough: exit $?"
for f in weak strong; do
  python3 "$SRC/tests/gltf/closed_by_position.py" $f.glb >/dev/null || echo "$f: a piece is not closed by position"
done
python3 - <<'P'
import json
def speed(p): return sum(c * c for c in p["velocity"]) ** 0.5
for name in ("weak", "strong", "never", "tough"):
    j = json.load(open(name + ".json"))
    moving = sum(speed(p) > 0 for p in j["pieces"])
    bonded = sum(a["bonded"] for a in j["adjacency"])
    total = sum(p["volume"] for p in j["pieces"])
    conserved = abs(total - j["target"]["volume"]) <= 1e-9 * j["target"]["volume"]
    hits = ", ".join("force %g against %g: %s" % (i["force"], i["break_force"], "held" if i["held"] else "broke")
                     for i in j["impacts"])
    print("%s: %s; held %s; pieces > 1 %s; moving %s; bonds %s; volume conserved %s" % (
        name, hits, j["held"], len(j["pieces"]) > 1, "none" if moving == 0 else "some",
        "all" if bonded == len(j["adjacency"]) else "none" if bonded == 0 else "some", conserved))
w, s = json.load(open("weak.json")), json.load(open("strong.json"))
print("the later hit cracks further:", len(s["pieces"]) > len(w["pieces"]))
P
hit --impact 0.5,0.5,0.1 --force 0.1 --force 2 --force 3 -o bad.glb 2>err.txt
echo "three forces for two impacts: exit $?"
head -1 err.txt
ls bad.glb 2>/dev/null
