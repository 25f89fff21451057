#!/usr/bin/env bash
# crackview frame times under Xvfb / Mesa llvmpipe (make bench; $BIN, $OUTDIR).
#  1. a 1M-triangle target (the generated slab at --slab 500: 1,004,000
#     triangles), static, then cracked by a 14 x 14 (196-volume) pattern and
#     animated: median frame times and their ratio (target: animated <= 1.2x
#     static, since a frame only sets one model matrix per piece);
#  2. the bundled plate: time from Crack to the first animated frame, with its
#     fracture part (crack_to_first_frame_ms ... (fracture ...)), with the
#     library of `make bench` / `make lib` ($LIBRARY, which bench/run.sh sets;
#     default out/lib/library.json), else the hand-made grid pattern of the
#     crackview tests; PLATE_RUNS (3) fresh runs, medians for the targets
#     (issue 11): fracture <= 8 ms, crack to first frame <= 33 ms (the
#     fracture is made with the impact's preview, Crack shows it);
#  3. the plate's static frame with the pattern preview over without it
#     (<= 1.3x), and the physics' share of slab1M's animated frame;
#  4. the plate's click with --grow: the pattern grown for the impact, then
#     its fracture (a figure, no target).
# Figures go to stdout and $OUTDIR/crackview.txt (bench/run.sh tees them),
# with one "target ...: measured X, limit Y: PASS/MISS" line per target; a miss
# is reported, not an exit status.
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
  shot --bench --frames "$FRAMES" "$@" >"$work/$label.txt" || { echo "$label: crackview failed"; return 1; }
  sed "s/^/$label /" "$work/$label.txt"
}

# target NAME MEASURED LIMIT UNIT [le|ge]: one target line (an empty MEASURED: not measured).
target() {
  local name=$1 x=$2 limit=$3 unit=$4 op=${5:-le} verdict
  if [ -z "$x" ]; then
    echo "target $name: measured -, limit $limit$unit: not measured"
    return
  fi
  if awk -v x="$x" -v l="$limit" -v op="$op" 'BEGIN { exit !(op == "le" ? x <= l : x >= l) }'; then verdict=PASS; else verdict=MISS; fi
  echo "target $name: measured $x$unit, limit $limit$unit: $verdict"
}

echo "crackview under $(xvfb-run -a glxinfo -B 2>/dev/null | sed -n 's/^OpenGL renderer string: //p' | head -1), $FRAMES frames each"
slab_ok=1
run_bench slab1M --slab 500 --library "$work/grid14/library.json" --impact 0,0.05,0 --crack --hide-pattern --samples 0 || slab_ok=0
plate=$src/data/meshes/plate.obj
lib=${LIBRARY:-$src/out/lib/library.json}
[ -f "$lib" ] || lib=$work/grid6/library.json
echo "plate library: ${lib#$src/}"
# The plate's Crack, PLATE_RUNS times (each its own crackview: the first crack
# of a fresh process, as a user meets it); the targets take the medians.
PLATE_RUNS=${PLATE_RUNS:-3}
plate_ok=0
: >"$work/plate_all.txt"
for k in $(seq 1 "$PLATE_RUNS"); do
  run_bench plate "$plate" --library "$lib" --impact 0.2,0.1,0.1 --crack --hide-pattern --samples 0 || plate_ok=1
  grep '^crack_to_first_frame_ms\|^impact_to_preview_ms' "$work/plate.txt" >>"$work/plate_all.txt" || true
done
median() { sort -g | awk '{ v[NR] = $1 } END { if (NR) printf "%.3f\n", (NR % 2 ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2) }'; }
# "crack_to_first_frame_ms 530.1 (fracture 505.2, pieces to GPU + bodies ..., first frame ...)"
c2f=$(sed -n 's/^crack_to_first_frame_ms \([0-9.]*\) .*/\1/p' "$work/plate_all.txt" | median)
# The fracture is made with the impact's preview (which draws its cut), Crack shows it:
# "impact_to_preview_ms 9.1 (fracture 7.4: ...)".
frac=$(sed -n 's/^impact_to_preview_ms .*(fracture \([0-9.]*\):.*/\1/p' "$work/plate_all.txt" | median)
pv=$(sed -n 's/^impact_to_preview_ms \([0-9.]*\) .*/\1/p' "$work/plate_all.txt" | median)
echo "plate crack_to_first_frame_ms median of $PLATE_RUNS runs: ${c2f:--}; impact_to_preview_ms ${pv:--} (fracture ${frac:--})"
ratio=$(sed -n 's/^animated_over_static \([0-9.]*\).*/\1/p' "$work/slab1M.txt" 2>/dev/null | head -1)
physics=$(sed -n 's/^physics_frame_ms mean [0-9.]* median \([0-9.]*\) .*/\1/p' "$work/slab1M.txt" 2>/dev/null | head -1)
echo "slab1M physics_frame_ms median: ${physics:--} (4 Bullet steps; bodies in the slab1M line above)"
# The pattern preview's cost: the plate's static frames with the impact's
# preview shown (its cut through the object, the cracks on the surface) and
# hidden, the same impact.
run_bench plate_preview "$plate" --library "$lib" --impact 0.2,0.1,0.1 --samples 0 || plate_ok=1
run_bench plate_nopreview "$plate" --library "$lib" --impact 0.2,0.1,0.1 --hide-pattern --samples 0 || plate_ok=1
on=$(sed -n 's/^static_frame_ms mean [0-9.]* median \([0-9.]*\) .*/\1/p' "$work/plate_preview.txt" | head -1)
off=$(sed -n 's/^static_frame_ms mean [0-9.]* median \([0-9.]*\) .*/\1/p' "$work/plate_nopreview.txt" | head -1)
preview_ratio=$(awk -v a="$on" -v b="$off" 'BEGIN { if (a != "" && b > 0) printf "%.3f", a / b }')
echo "plate static frame median with the preview ${on:--} ms, without ${off:--} ms"
# The same click with the pattern grown for it (--grow, the plate's texture):
# the growth is part of the preview.
run_bench plate_grow "$plate" --grow "$src/data/textures/plate.png" --impact 0.2,0.1,0.1 --crack --hide-pattern \
  --samples 0 >/dev/null || plate_ok=1
grow_pv=$(sed -n 's/^impact_to_preview_ms \([0-9.]*\) .*(fracture \([0-9.]*\):.*/\1 (fracture \2)/p' "$work/plate_grow.txt" | head -1)
echo "plate --grow impact_to_preview_ms ${grow_pv:--} (growing the pattern for the click, then its fracture)"
echo
target "crackview plate: fracture in process (crackview's Crack)" "$frac" 8 " ms"
target "crackview plate: crack to first frame under Xvfb/llvmpipe" "$c2f" 33 " ms"
target "crackview slab1M: animated / static median frame time" "$ratio" 1.2 "x"
target "crackview plate: frame with the pattern preview / without" "$preview_ratio" 1.3 "x"
[ "$slab_ok" = 1 ] && [ "$plate_ok" = 0 ]
