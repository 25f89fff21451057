#!/usr/bin/env bash
# crackview frame times under Xvfb / Mesa llvmpipe (make bench; $BIN, $OUTDIR).
#  1. a 1M-triangle target (the generated slab at --slab 500: 1,004,000
#     triangles), static, then cracked by a 14 x 14 (196-volume) pattern and
#     animated: median frame times and their ratio (target: animated <= 1.2x
#     static, since a frame only sets one model matrix per piece);
#  2. the bundled plate: time from Crack to the first animated frame (target
#     16 ms; it includes the in-process fracture), with the library from
#     `make lib` when it exists ($LIBRARY, default out/lib/library.json), else
#     the hand-made grid pattern of the crackview tests.
# Figures go to stdout and $OUTDIR/crackview.txt (bench/run.sh tees them).
set -euo pipefail
BIN=${BIN:-build/bin}
OUTDIR=${OUTDIR:-out/bench}
mkdir -p "$OUTDIR"
src=$(cd "$(dirname "$0")/.." && pwd)
source "$src/tests/cli/crackview_lib.sh"
export PATH="$BIN:$PATH"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
FRAMES=${FRAMES:-60}
make_pattern "$work/grid14" 14
make_pattern "$work/grid6" 6

run_bench() {  # label, args...
  local label=$1
  shift
  shot --bench --frames "$FRAMES" "$@" >"$work/out.txt" || { echo "$label: crackview failed"; return 1; }
  sed "s/^/$label /" "$work/out.txt"
}

echo "crackview under $(xvfb-run -a glxinfo -B 2>/dev/null | sed -n 's/^OpenGL renderer string: //p' | head -1), $FRAMES frames each"
run_bench slab1M --slab 500 --library "$work/grid14/library.json" --impact 0,0.05,0 --crack --hide-pattern --samples 0
plate=$src/data/meshes/plate.obj
lib=${LIBRARY:-$src/out/lib/library.json}
[ -f "$lib" ] || lib=$work/grid6/library.json
echo "plate library: ${lib#$src/}"
run_bench plate "$plate" --library "$lib" --impact 0.2,0.1,0.1 --crack --hide-pattern --samples 0
