#!/usr/bin/env bash
# make bench: runs every benchmark program (bench_* built from bench/bench_*.cpp)
# and every bench/*.bench.sh script; prints the figures and writes them under OUTDIR.
set -euo pipefail
bin=$(cd "$1" && pwd); outdir=$2; mkdir -p "$outdir"; outdir=$(cd "$outdir" && pwd)
src=$(cd "$(dirname "$0")/.." && pwd)
status=0
for b in "$bin"/bench_*; do
  [ -x "$b" ] || continue
  name=$(basename "$b")
  echo "== $name"
  (cd "$src" && "$b" --benchmark_out="$outdir/$name.json" --benchmark_out_format=json) | tee "$outdir/$name.txt" || status=1
done
for s in "$src"/bench/*.bench.sh; do
  [ -f "$s" ] || continue
  name=$(basename "$s" .bench.sh)
  echo "== $name"
  (cd "$src" && BIN="$bin" OUTDIR="$outdir" bash "$s") | tee "$outdir/$name.txt" || status=1
done
echo "figures written to $outdir"
exit $status
