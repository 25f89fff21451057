# A character modelled as artists do: torso, head, arms and legs, each its own
# closed box pushed into the torso (six parts that intersect one another,
# their seams a rounding error apart), broken by impacts on the head (a weak
# one, its cracks near the top), the shoulder, the chest and a leg, through
# the bundled grid pattern and through a library; then as Assimp exports it
# to COLLADA (one node per part). Each time: the target's fixes
# (weld_near, self_intersections), every piece closed (the manifest, and by
# position in the GLB: tests/gltf/closed_by_position.py), and the pieces'
# volumes adding up to the exact volume of the parts' union (1.4436) rather
# than the sum of the parts (1.5168; COLLADA's floats: to 1e-6).
D=$SRC/tests/cli/fracture_data
python3 character.py
check() {  # NAME [TOLERANCE]: the manifest NAME.json and pieces NAME.glb
  python3 - "$1" "${2:-1e-9}" <<'PY'
import json, sys
sys.path.insert(0, ".")
import character
name, tol = sys.argv[1], float(sys.argv[2])
j = json.load(open(name + ".json"))
t, p = j["target"], j["pieces"]
union = character.union_volume()
print(name, "repairs", [r["kind"] for r in t["repairs"]], "pieces > 3", len(p) > 3, "all closed", all(x["closed"] for x in p),
      "volume = union", abs(t["volume"] - union) < tol and abs(sum(x["volume"] for x in p) - t["volume"]) < 1e-9,
      "not the parts' sum", abs(character.shell_volume() - union) > 0.05)
PY
  python3 "$SRC/tests/gltf/closed_by_position.py" "$1.glb"
}
fracture character.obj --pattern "$D/grid3.json" --ray 0.05,3,0.03,0,-1,0 --force 0.3 --spin 10 -o head.glb --manifest head.json -q
echo "head, weak: exit $?"; check head
fracture character.obj --pattern "$D/grid3.json" --impact 0.45,1.5,0 --spin 10 -o shoulder.glb --manifest shoulder.json -q
echo "shoulder: exit $?"; check shoulder
fracture character.obj --library "$D/library.json" --texture plate --impact 0,0.7,0.25 --spin 10 -o chest.glb --manifest chest.json -q
echo "chest, library: exit $?"; check chest
fracture character.obj --library "$D/library.json" --texture plate --impact -0.25,-0.6,0.18 --spin 10 -o leg.glb --manifest leg.json -q
echo "leg, library: exit $?"; check leg
node "$SRC/tests/gltf/validate.js" chest.glb
assimp export character.obj character.dae -fcollada >/dev/null 2>&1 || echo "assimp export -fcollada failed"
fracture character.dae --pattern "$D/grid3.json" --impact 0,0.7,0.25 --spin 10 -o dae.glb --manifest dae.json -q
echo "dae: exit $?"; check dae 1e-6  # COLLADA keeps floats
