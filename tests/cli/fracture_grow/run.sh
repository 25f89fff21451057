# fracture --grow: each impact's pattern grown in process on a strength
# texture, for the point it hits and the force. The pieces are closed by
# position (tests/gltf/closed_by_position.py and the manifest's flags) and
# their volumes sum to the plate's; the same arguments give the same bytes;
# a harder hit grows more volumes; a second impact grows its own pattern;
# --grow with --library is a usage error, a missing texture a one-line error
# with no output.
plate=$DATA/meshes/plate.obj
tex=$DATA/textures/plate.png
for f in 0.5 4; do
  fracture "$plate" --grow "$tex" --impact 0.2,0.1,0.1 --force $f -o f$f.glb --manifest f$f.json -q ||
    echo "force $f: exit $?"
  python3 "$SRC/tests/gltf/closed_by_position.py" f$f.glb >/dev/null || echo "force $f: a piece is not closed by position"
done
mkdir again
(cd again && fracture "$plate" --grow "$tex" --impact 0.2,0.1,0.1 --force 4 -o f4.glb --manifest f4.json -q)
cmp -s f4.glb again/f4.glb || echo "the same arguments gave other pieces"
python3 - <<'P'
import json
for f in ("0.5", "4"):
    j = json.load(open("f%s.json" % f))
    imp = j["impacts"][0]
    g = imp["grown"]
    assert imp["pattern"] is None and imp["entry"] is None, imp
    assert g["material"] == "glass" and g["grid"] == 129 and g["layers"] == 3 and g["force"] == float(f), g
    assert "grow" in j["inputs"] and j["inputs"]["grow"]["file"].endswith("plate.png"), j["inputs"]
    assert all(p["closed"] for p in j["pieces"]), f
    total = sum(p["volume"] for p in j["pieces"])
    assert abs(total - j["target"]["volume"]) <= 1e-9 * j["target"]["volume"], (total, j["target"]["volume"])
    print("force %s: %s pieces of a grown pattern" % (f, "several" if len(j["pieces"]) > 3 else "too few"))
a, b = (json.load(open("f%s.json" % f))["impacts"][0]["grown"]["volumes"] for f in ("0.5", "4"))
print("a harder hit grows more volumes" if b > a else "force 4 grew %d volumes, force 0.5 %d" % (b, a))
P
fracture "$plate" --grow "$tex" --impact 0.2,0.1,0.1 --impact -0.2,0.1,-0.1 -o two.glb --manifest two.json -q
python3 -c '
import json, sys
j = json.load(open("two.json"))
print("two impacts:", len(j["impacts"]), "grown patterns,", "closed" if all(p["closed"] for p in j["pieces"]) else "OPEN")'
fracture "$plate" --grow "$tex" --library lib.json --impact 0,0.1,0 -o x.glb 2>err; echo "exit $?"; head -1 err
fracture "$plate" --grow missing.png --impact 0,0.1,0 -o y.glb 2>err; echo "exit $?"; head -1 err
for f in x.glb y.glb; do [ ! -e $f ] || echo "left $f behind"; done
