#!/usr/bin/env bash
# Golden regression of the whole pipeline (docs/testing.md):
#   bash tests/golden/run.sh BIN_DIR [--refresh]
# Runs every stage on two bundled textures (small grid, two layers) and
# fractures two bundled meshes with the library they make, in a temporary
# folder, then compares every output with tests/golden/ref/ through crackdiff
# (tolerance 1e-6; byte equality would break across compilers). --refresh
# rewrites ref/ from this run instead (read `git diff --stat tests/golden/ref`
# before committing). Prints one line per file; exit 0 when all are the same.
set -uo pipefail
bin=$(cd "$1" && pwd); refresh=${2:-}
here=$(cd "$(dirname "$0")" && pwd); src=$(cd "$here/../.." && pwd)
ref="$here/ref"
export PATH="$bin:$PATH" LC_ALL=C
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
out="$work/out"; mkdir -p "$out/lib"
step() {  # runs a stage quietly; on failure prints its stderr and stops
  if ! "$@" -q 2>"$work/err"; then echo "FAIL: $*"; sed 's/^/  /' "$work/err"; exit 1; fi
}
# Two textures, each a library entry grown from the centre and one from off-centre.
TEXTURES=(fig35 plate)
for t in "${TEXTURES[@]}"; do
  cp "$src/data/textures/$t.png" "$out/lib/$t.png"
  for imp in 0.5,0.5 0.3,0.6; do
    e="$out/lib/${t}_${imp/,/_}"
    step crackgrow "$out/lib/$t.png" --grid 33x33 --impact "$imp" --seed 3 -o "$e.grow.json"
    step cracklayer "$e.grow.json" --layers 2 -o "$e.layers.json"
    step crackenclose "$e.layers.json" -o "$e.pslg.json"
    step crackvolumize "$e.pslg.json" -o "$e.cells.json"
    step crackmesh "$e.cells.json" -o "$e.pattern.obj" --json "$e.pattern.json"
  done
done
step crackmesh --library -o "$out/lib/library.json" "$out"/lib/*.pattern.json
# Two meshes: the bundled plate (closed, thin) and box, each hit from above
# (GOLDEN_MESHES="" leaves fracture out: see tests/cli/pipeline_golden).
read -r -a MESHES <<<"${GOLDEN_MESHES-plate box}"
for m in "${MESHES[@]}"; do
  cp "$src/data/meshes/$m.obj" "$out/$m.obj"
  [ -f "$src/data/meshes/$m.mtl" ] && cp "$src/data/meshes/$m.mtl" "$out/$m.mtl"
  step fracture "$out/$m.obj" --library "$out/lib/library.json" --ray 0.1,5,0.05,0,-1,0 --seed 1 \
    -o "$out/$m.pieces.glb" --manifest "$out/$m.pieces.json"
done
rm -f "$out"/*.obj "$out"/*.mtl "$out"/lib/*.png  # inputs, not outputs
# The JSON files go to the ctest case schemas.outputs (tests/schemas/README.md).
[ -n "${CRACKKIT_JSON_COLLECT:-}" ] && bash "$src/tests/schemas/collect.sh" "$out" "$CRACKKIT_JSON_COLLECT/golden"

if [ "$refresh" = --refresh ]; then
  rm -rf "$ref"; mkdir -p "$ref"; cp -r "$out/." "$ref/"
  echo "refreshed $(find "$ref" -type f | wc -l) files in tests/golden/ref"; exit 0
fi
[ -d "$ref" ] || { echo "FAIL: no references: run bash tests/golden/run.sh BIN --refresh"; exit 1; }
status=0
# Every reference must be made again and be the same; no output may be new.
while IFS= read -r f; do
  rel=${f#"$ref"/}
  if [ ! -e "$out/$rel" ]; then echo "MISSING $rel"; status=1; continue; fi
  case "$rel" in *.json|*.obj|*.glb|*.gltf) ;; *) cmp -s "$f" "$out/$rel" || { echo "DIFFERS $rel"; status=1; }; continue ;; esac
  crackdiff --no-follow --tol 1e-6 "$f" "$out/$rel" >"$work/diff" 2>&1
  case $? in
    0) echo "same    $rel" ;;
    1) echo "DIFFERS $rel"; sed 's/^/  /' "$work/diff" | head -n 12; status=1 ;;
    *) echo "BROKEN  $rel"; sed 's/^/  /' "$work/diff" | head -n 5; status=1 ;;
  esac
done < <(find "$ref" -type f | LC_ALL=C sort)
while IFS= read -r f; do
  rel=${f#"$out"/}
  [ -e "$ref/$rel" ] || { echo "NEW     $rel (not in ref/: refresh?)"; status=1; }
done < <(find "$out" -type f | LC_ALL=C sort)
exit $status
