# An area impact (fracture --impact-radius, with --grow): the pattern is grown
# with crackgrow's crushed disc around the hit, which becomes one piece (the
# crushed zone: a piece whose centroid lies within the radius of the hit);
# the pieces are closed by position and sum to the plate's volume; a disc near
# the texture's border shrinks to fit instead of failing; without --grow the
# option is a usage error and nothing is written.
plate=$DATA/meshes/plate.obj
tex=$DATA/textures/plate.png
for r in 0.1 0.2; do
  for at in 0,0.1,0 0.8,0.1,0.8; do
    fracture "$plate" --grow "$tex" --impact $at --impact-radius $r -o a.glb --manifest a.json -q || echo "r $r at $at: exit $?"
    python3 "$SRC/tests/gltf/closed_by_position.py" a.glb >/dev/null || echo "r $r at $at: a piece is not closed by position"
    R=$r python3 - <<'P'
import json, math, os
j = json.load(open("a.json"))
imp = j["impacts"][0]
r = float(os.environ["R"])
total = sum(p["volume"] for p in j["pieces"])
crushed = [p for p in j["pieces"] if math.dist(p["centroid"], imp["point"]) < r]
print("radius %g: recorded %s; a crushed piece %s; closed %s; volume conserved %s" % (
    r, imp["grown"]["impact_radius"] == r, len(crushed) >= 1, all(p["closed"] for p in j["pieces"]),
    abs(total - j["target"]["volume"]) <= 1e-9 * j["target"]["volume"]))
P
  done
done
fracture "$plate" --pattern "$SRC/tests/cli/fracture_data/grid3.json" --impact 0,0.1,0 --impact-radius 0.1 -o lib.glb 2>err.txt
echo "without --grow: exit $?"
head -1 err.txt
ls lib.glb 2>/dev/null
