# Every crackgen mode's pattern fractures every bundled closed mesh into
# closed pieces (closed by position, tests/gltf/closed_by_position.py, and
# the manifest's own flag) whose volumes sum to the target's; the open bowl
# into pieces that cover its area. Impacts: a ray down through (nearly) the
# middle of each mesh's box.
python3 "$SRC/tests/cli/crackgen_modes/bitmaps.py" planks planks.png 96 96
crackgen voronoi -q -o voronoi.obj --cells 12 || echo "voronoi: exit $?"
crackgen clustered -q -o clustered.obj --cells 16 || echo "clustered: exit $?"
crackgen radial -q -o radial.obj --spokes 7 --rings 2 || echo "radial: exit $?"
crackgen slice -q -o slice.obj --cells 6 --crossed --noise 0.2 || echo "slice: exit $?"
crackgen cutout -q -o cutout.obj --image planks.png || echo "cutout: exit $?"
for mesh in plate bowl cup heart icosphere box open_bowl; do
  ray=$(python3 -c '
import sys
v = [tuple(map(float, l.split()[1:4])) for l in open(sys.argv[1]) if l.startswith("v ")]
lo = [min(p[k] for p in v) for k in range(3)]; hi = [max(p[k] for p in v) for k in range(3)]
print("%.6g,%.6g,%.6g,0,-1,0" % ((lo[0] + hi[0]) / 2 + 0.013 * (hi[0] - lo[0]), 2 * hi[1] - lo[1],
                                (lo[2] + hi[2]) / 2 + 0.021 * (hi[2] - lo[2])))
' "$DATA/meshes/$mesh.obj")
  for p in voronoi clustered radial slice cutout; do
    out=${mesh}_$p
    fracture "$DATA/meshes/$mesh.obj" --pattern $p.json --ray $ray -o $out.glb --manifest $out.json -q ||
      { echo "$out: fracture exit $?"; continue; }
    [ $mesh = open_bowl ] ||  # open pieces by design: the area check below
      python3 "$SRC/tests/gltf/closed_by_position.py" $out.glb >/dev/null || echo "$out: a piece is not closed by position"
    python3 - $out.json $mesh <<'P'
import json, sys
j = json.load(open(sys.argv[1]))
p = j["pieces"]
name = sys.argv[1][:-5]
if len(p) < 3:
    print(name, "only", len(p), "pieces")
if sys.argv[2] == "open_bowl":
    ta = j["target"]["area"]
    err = abs(sum(x["area"] for x in p) - ta) / ta
    if err > 1e-9: print(name, "areas off by", err)
else:
    if not all(x["closed"] for x in p): print(name, "a piece is not closed")
    vt = j["target"]["volume"]
    err = abs(sum(x["volume"] for x in p) - vt) / vt
    if err > 1e-9: print(name, "volumes off by", err)
P
  done
done
echo checked
