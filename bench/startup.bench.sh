#!/usr/bin/env bash
# Start-up cost of every tool and the wall time of the pipeline's make rules
# (make bench; $BIN, $OUTDIR; issue 12). For each tool in $BIN: the shared
# libraries it loads (ldd), the median wall time and the peak memory of
# `TOOL --version` over RUNS (20) runs; crackgrow on a 257x257 grid (the
# library's grid); `make lib` and `make demo` (mk/pipeline.mk) each into a
# fresh OUT with -j$MAKE_JOBS (2). Targets: every stage binary --version
# <= 10 ms, crackgrow 257x257 <= 20 ms, make lib <= 8 s, make demo <= 30 s.
# STARTUP_MAKE=0 leaves the two make runs out. Figures go to stdout (bench/run.sh
# tees them to $OUTDIR/startup.txt), one "target ..." line per target; a miss
# is reported, not an exit status.
set -euo pipefail
BIN=${BIN:-build/bin}
BIN=$(cd "$BIN" && pwd)
OUTDIR=${OUTDIR:-out/bench}
mkdir -p "$OUTDIR"
src=$(cd "$(dirname "$0")/.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
RUNS=${RUNS:-20}
MAKE_JOBS=${MAKE_JOBS:-2}

target() {  # NAME MEASURED LIMIT UNIT
  local verdict
  if awk -v x="$2" -v l="$3" 'BEGIN { exit !(x <= l) }'; then verdict=PASS; else verdict=MISS; fi
  echo "target $1: measured $2$4, limit $3$4: $verdict"
}

# median_ms RUNS CMD...: the median wall time of CMD (stdout/stderr dropped),
# then its peak resident memory in MB.
median_ms() {
  python3 - "$@" <<'PY'
import resource, statistics, subprocess, sys, time
runs = int(sys.argv[1]); cmd = sys.argv[2:]
ts = []
for _ in range(runs):
    t = time.perf_counter()
    rc = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL).returncode
    ts.append(time.perf_counter() - t)
    if rc != 0:
        sys.exit("failed (exit %d): %s" % (rc, " ".join(cmd)))
print("%.1f %.0f" % (statistics.median(ts) * 1000, resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024))
PY
}

STAGES="crackgrow cracklayer crackenclose crackvolumize crackmesh fracture"
echo "tool           libs  --version median ms  peak MB   ($RUNS runs each)"
for t in $STAGES crackview crackdiff crackdata; do
  [ -x "$BIN/$t" ] || continue
  libs=$(ldd "$BIN/$t" | wc -l)
  read -r ms mb < <(median_ms "$RUNS" "$BIN/$t" --version)
  printf '%-14s %4d  %8s             %5s\n' "$t" "$libs" "$ms" "$mb"
  eval "ms_$t=$ms"
done
for t in $STAGES; do
  v=ms_$t
  [ -n "${!v:-}" ] && target "$t --version wall" "${!v}" 10 " ms"
done

# crackgrow on the library's grid, as make lib runs it.
read -r ms mb < <(median_ms "$RUNS" "$BIN/crackgrow" -q "$src/data/textures/fig35.png" -o "$work/grow.json" \
  --grid 257x257 --impact 0.5,0.5 --material "$src/data/materials/glass.json")
echo "crackgrow fig35 --grid 257x257: median $ms ms, peak $mb MB"
target "crackgrow 257x257 wall" "$ms" 20 " ms"

if [ "${STARTUP_MAKE:-1}" != 0 ]; then
  for goal in library demo; do
    out="$work/$goal"
    t0=$(date +%s.%N)
    if (cd "$src" && env -u MAKEFLAGS -u MFLAGS -u MAKELEVEL make --no-print-directory -j"$MAKE_JOBS" \
          -f mk/pipeline.mk BIN="$BIN" OUT="$out" "$goal" >"$work/$goal.log" 2>&1); then
      s=$(awk -v a="$t0" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }')
      runs=$(grep -c "^$BIN/" "$work/$goal.log" || true)
      name=lib; [ "$goal" = demo ] && name=demo
      echo "make $name into a fresh OUT, -j$MAKE_JOBS: $s s wall ($runs tool runs)"
      limit=8; [ "$goal" = demo ] && limit=30
      target "make $name wall (fresh OUT, -j$MAKE_JOBS)" "$s" "$limit" " s"
    else
      echo "make $goal failed:"; tail -5 "$work/$goal.log"; exit 1
    fi
  done
fi
