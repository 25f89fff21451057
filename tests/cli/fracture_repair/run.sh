# Repair on read: a box turned inside out with its seams unwelded and
# jittered (1e-7), two triangles repeated, is repaired (each fix a warning and
# a manifest entry) and breaks into closed pieces that conserve its volume;
# with --no-repair it is refused as before. A clean mesh gives the same bytes
# with repair on or off.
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
