# crackgen, every mode through the tool: the pattern read back by crackmesh
# --library (read_pattern's checks), volumes closed and tiling their box
# (tiling_check.py: independent of crackkit's code), byte-identical for a
# seed, different for another, a debug picture, and crackmesh's contracts on
# the side file (no overwrite of another stage's file).
python3 "$SRC/tests/cli/crackgen_modes/bitmaps.py" bricks bricks.png 128 64
gen() {  # gen NAME MODE ARGS... (seed 3; seed 4 must differ)
  local name=$1; shift
  crackgen "$@" --seed 3 -q -o $name.obj --debug-png $name.png || echo "$name: exit $?"
  mkdir -p again other
  cp bricks.png again/
  (cd again && crackgen "$@" --seed 3 -q -o $name.obj) || echo "$name again: exit $?"
  cmp -s $name.obj again/$name.obj || echo "$name: OBJ differs between two runs"
  if [ "$1" != cutout ]; then
    crackgen "$@" --seed 4 -q -o other/$name.obj || echo "$name seed 4: exit $?"
    cmp -s $name.obj other/$name.obj && echo "$name: seeds 3 and 4 gave the same pattern"
  fi
  python3 "$SRC/tests/cli/crackgen_modes/tiling_check.py" $name.json || echo "$name: tiling check failed"
  [ -s $name.png ] || echo "$name: no debug picture"
  echo "$name: $(grep -c '^o volume_' $name.obj) volumes"
}
gen voronoi voronoi --cells 25
gen clustered clustered --cells 40
gen radial radial --spokes 9 --rings 3
gen slice slice --cells 5
gen crossed slice --cells 9 --crossed --noise 0.2
gen cutout cutout --image bricks.png --name bricks
crackmesh --library -o lib.json voronoi.json clustered.json radial.json slice.json crossed.json cutout.json || echo "library: exit $?"
grep -c '"pattern": ' lib.json
python3 - <<'P'
import json
for f in ["voronoi", "clustered", "radial", "slice", "crossed", "cutout"]:
    j = json.load(open(f + ".json"))
    print(f, j["mode"], j["generator"].split()[0], j["texture"], j["walls"], "levels", len(j["levels_z"]),
          "volumes", len(j["volumes"]), "total", round(j["total_volume"], 12))
P
echo '{"format": "crackkit.cells"}' > taken.json
crackgen voronoi -q -o taken.obj; echo "side file of another stage: exit $?"
[ -f taken.obj ] && echo "taken.obj written"
echo checked
