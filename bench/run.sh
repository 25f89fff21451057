#!/usr/bin/env bash
# make bench: bench/run.sh BIN OUTDIR (docs/bench.md).
#  1. builds (or brings up to date) the shipped crack library, the one `make lib`
#     builds, in OUTDIR/lib (mk/pipeline.mk with OUT=OUTDIR; incremental, so a
#     second run costs seconds; LIBRARY=FILE uses that library instead);
#  2. runs every benchmark program (BIN/bench_*, built from bench/bench_*.cpp)
#     and every bench/*.bench.sh script; each one's figures go to stdout and to
#     OUTDIR/<name>.txt (programs also write OUTDIR/<name>.json);
#  3. gathers every "target ...: measured X, limit Y: PASS/MISS" line into
#     OUTDIR/targets.txt and prints them last.
# A missed target is reported, never an exit status; the exit status is 1 only
# when a program or script itself failed.
# BENCH_ONLY="bench_fracture_library crackview" runs only those (names without
# .bench.sh); the programs' own settings (CRACKKIT_BENCH_*) are in docs/bench.md.
# BENCH_COMMIT names the code measured when the tree is not a git checkout.
set -euo pipefail
bin=$(cd "$1" && pwd); outdir=$2; mkdir -p "$outdir"; outdir=$(cd "$outdir" && pwd)
src=$(cd "$(dirname "$0")/.." && pwd)
status=0
ran=()
only=${BENCH_ONLY:-}
wanted() { [ -z "$only" ] || [[ " $only " == *" $1 "* ]]; }

commit=${BENCH_COMMIT:-$(git -C "$src" describe --always --dirty --abbrev=12 2>/dev/null || echo unknown)}
started=$(date -u '+%Y-%m-%d %H:%M:%S UTC')
echo "crackkit bench, $started, commit $commit, $(nproc) cores ($(uname -m)), load average $(cut -d' ' -f1-3 /proc/loadavg)"

if [ -n "${LIBRARY:-}" ]; then
  lib=$(cd "$(dirname "$LIBRARY")" && pwd)/$(basename "$LIBRARY")
  echo "== library: $lib (LIBRARY)"
else
  lib=$outdir/lib/library.json
  echo "== library: make lib into $outdir/lib (incremental)"
  # A make of its own (not the caller's jobserver); the pictures are left out.
  if ! (cd "$src" && env -u MAKEFLAGS -u MFLAGS -u MAKELEVEL make --no-print-directory -j"${BENCH_JOBS:-$(nproc)}" \
          -f mk/pipeline.mk BIN="$bin" OUT="$outdir" LIB_DEBUG_PNG=0 library >"$outdir/lib.log" 2>&1); then
    echo "make lib failed (see $outdir/lib.log):"; tail -5 "$outdir/lib.log"; status=1
  fi
fi
export LIBRARY=$lib CRACKKIT_BENCH_LIBRARY=$lib CRACKKIT_BENCH_OUT=$outdir

for b in "$bin"/bench_*; do
  [ -x "$b" ] || continue
  name=$(basename "$b")
  wanted "$name" || continue
  echo "== $name"
  ran+=("$name")
  (cd "$src" && "$b" --benchmark_out="$outdir/$name.json" --benchmark_out_format=json) | tee "$outdir/$name.txt" || status=1
done
for s in "$src"/bench/*.bench.sh; do
  [ -f "$s" ] || continue
  name=$(basename "$s" .bench.sh)
  wanted "$name" || continue
  echo "== $name"
  ran+=("$name")
  (cd "$src" && BIN="$bin" OUTDIR="$outdir" bash "$s") | tee "$outdir/$name.txt" || status=1
done

{
  echo "crackkit bench targets, $started, commit $commit; load average at the end $(cut -d' ' -f1-3 /proc/loadavg)"
  for name in "${ran[@]}"; do
    grep -h '^target ' "$outdir/$name.txt" | sed "s|^|$name: |" || true
  done
} >"$outdir/targets.txt"
echo "== targets (also in $outdir/targets.txt)"
tail -n +2 "$outdir/targets.txt"
echo "figures written to $outdir"
exit $status
