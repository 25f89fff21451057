# Repair on read: a box turned inside out with its seams unwelded and
# jittered (1e-7), two triangles repeated, is repaired (each fix a warning and
# a manifest entry) and breaks into closed pieces that conserve its volume;
# with --no-repair it is refused as before. A clean mesh gives the same bytes
# with repair on or off. Two overlapping cubes are cut as their union; a
# component that is no 2-manifold is kept whole beside the cut ones.
D=$SRC/tests/cli/fracture_data
cp "$D/grid3.json" "$D/grid3.obj" "$D/slab.obj" .
python3 - <<'PY'
import random
random.seed(7)
V, F = [], []
for axis in range(3):
    for side in (1, -1):
        u, v = (axis + 1) % 3, (axis + 2) % 3
        base = len(V)
        for j in range(4):
            for i in range(4):
                p = [0.0, 0.0, 0.0]
                p[axis] = side; p[u] = -1 + 2 * i / 3; p[v] = -1 + 2 * j / 3
                V.append([c + random.uniform(-1e-7, 1e-7) for c in p])
        for j in range(3):
            for i in range(3):
                a = base + j * 4 + i; b = a + 1; c = a + 5; d = a + 4
                tris = [(a, b, c), (a, c, d)] if side > 0 else [(a, c, b), (a, d, c)]
                F += [(x, z, y) for x, y, z in tris]  # inside out
F += [F[4], F[60]]
with open("broken.obj", "w") as f:
    for p in V: f.write("v %.17g %.17g %.17g\n" % tuple(p))
    for t in F: f.write("f %d %d %d\n" % tuple(i + 1 for i in t))
PY
fracture broken.obj --pattern grid3.json --impact 0.1,0.2,1 --spin 10 -o broken.glb --manifest broken.json 2>warn.txt
echo "repaired: exit $?"
sed 's/within [0-9.e-]* /within T /' warn.txt
python3 - <<'PY'
import json
j = json.load(open("broken.json"))
t, p = j["target"], j["pieces"]
print("repairs", [(r["kind"], r["count"]) for r in t["repairs"]])
print("closed target", t["closed"], "pieces > 4", len(p) > 4, "all closed", all(x["closed"] for x in p),
      "volume conserved", abs(sum(x["volume"] for x in p) - t["volume"]) <= 1e-9 * t["volume"],
      "volume ~ 8", abs(t["volume"] - 8) < 1e-5)
PY
node "$SRC/tests/gltf/validate.js" broken.glb
fracture broken.obj --no-repair --pattern grid3.json --impact 0.1,0.2,1 -o refused.glb -q
echo "--no-repair: exit $? $(ls refused.glb 2>/dev/null || echo no output)"
mkdir on off
(cd on && fracture ../slab.obj --pattern ../grid3.json --impact 0,0,0.1 -o p.glb --manifest p.json -q) &&
  (cd off && fracture ../slab.obj --no-repair --pattern ../grid3.json --impact 0,0,0.1 -o p.glb --manifest p.json -q)
cmp -s on/p.glb off/p.glb && cmp -s on/p.json off/p.json && echo "clean mesh: same bytes with repair on and off" ||
  echo "clean mesh: outputs differ"
python3 -c "import json; print('clean mesh repairs', json.load(open('on/p.json'))['target']['repairs'])"
# Two unit cubes overlapping by an eighth: a self-intersecting target, cut as
# the solid it bounds (their union, volume 2 - 1/8) into closed pieces.
python3 - <<'PY'
from unit_cube import V, F, write_obj
write_obj("overlap.obj", V + [(x + 0.5, y + 0.5, z + 0.5) for x, y, z in V], F + [(a + 8, b + 8, c + 8) for a, b, c in F])
PY
fracture overlap.obj --pattern grid3.json --impact 0.75,0.75,1.5 --spin 10 -o overlap.glb --manifest overlap.json
echo "self-intersecting: exit $?"
python3 - <<'PY'
import json
j = json.load(open("overlap.json"))
t, p = j["target"], j["pieces"]
print("repairs", [r["kind"] for r in t["repairs"]], "pieces > 4", len(p) > 4, "all closed", all(x["closed"] for x in p),
      "volume = union", abs(sum(x["volume"] for x in p) - 1.875) < 1e-9, abs(t["volume"] - 1.875) < 1e-9)
PY
node "$SRC/tests/gltf/validate.js" overlap.glb
fracture overlap.obj --no-repair --pattern grid3.json --impact 0.75,0.75,1.5 -o refused.glb -q
echo "self-intersecting, --no-repair: exit $?"
# A box and, beside it, a fin of three triangles on one edge (no 2-manifold):
# the box is cut, the fin kept whole as the last piece, with a warning.
python3 - <<'PY'
from unit_cube import V, F, write_obj
write_obj("fin.obj", V + [(5, 0, 0), (5, 1, 0), (6, 0, 0), (5, 0, 1), (4, 0, 0)], F + [(8, 9, 10), (8, 9, 11), (8, 9, 12)])
PY
fracture fin.obj --pattern grid3.json --impact 0.5,0.5,1 --spin 10 -o fin.glb --manifest fin.json
echo "broken component: exit $?"
python3 - <<'PY'
import json
j = json.load(open("fin.json"))
p = j["pieces"]
print("pieces > 2", len(p) > 2, "cut pieces closed", all(x["closed"] for x in p[:-1]), "last kept whole (not closed)",
      not p[-1]["closed"], "box volume conserved", abs(sum(x["volume"] for x in p[:-1]) - 1) < 1e-9)
PY
node "$SRC/tests/gltf/validate.js" fin.glb
fracture fin.obj --no-repair --pattern grid3.json --impact 0.5,0.5,1 -o refused.glb -q
echo "broken component, --no-repair: exit $?"
# The unit cube with a cap on its top: the diagonal (0,0,1)-(1,1,1) split at
# its middle by one of its triangles, and a zero-area triangle on the three
# points closing the gap. Repaired by flipping its long edge (a warning and a
# zero_area entry), then cut into closed pieces of volume 1; without repair
# the cap counts as a self-intersection and the target is refused.
python3 - <<'PY'
from unit_cube import V, F, write_obj
F2 = [t for t in F if t != (4, 6, 7)] + [(4, 8, 7), (8, 6, 7), (4, 6, 8)]
write_obj("cap.obj", V + [(0.5, 0.5, 1)], F2)
PY
fracture cap.obj --pattern grid3.json --impact 0.3,0.6,1 --spin 10 -o cap.glb --manifest cap.json 2>warn.txt
echo "cap: exit $?"
cat warn.txt
python3 - <<'PY'
import json
j = json.load(open("cap.json"))
t, p = j["target"], j["pieces"]
print("repairs", [(r["kind"], r["count"]) for r in t["repairs"]], "pieces > 2", len(p) > 2,
      "all closed", all(x["closed"] for x in p), "volume 1", abs(sum(x["volume"] for x in p) - 1) < 1e-12)
PY
python3 "$SRC/tests/gltf/closed_by_position.py" cap.glb
fracture cap.obj --no-repair --pattern grid3.json --impact 0.3,0.6,1 -o refused.glb 2>&1 | head -1
