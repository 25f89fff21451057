#!/usr/bin/env bash
# make fuzz: builds crackkit's libFuzzer targets (fuzz/) with clang under
# ASan+UBSan in build-fuzz/ and runs each for a bounded time.
#   bash scripts/fuzz.sh                    every target, FUZZ_SECONDS (20) each
#   FUZZ_SECONDS=300 bash scripts/fuzz.sh fuzz_grow fuzz_mesh_obj
# Installs clang and libclang-rt-14-dev (Debian 12) when they are missing:
# they are needed only here, so make deps / make test do not pay for them.
# First replays every saved regression input (fuzz/regressions/<target>/*),
# then fuzzes from the seeds (fuzz/corpus/<target>/ + what earlier runs kept
# in build-fuzz/corpus/<target>/). Crashing inputs land in
# build-fuzz/crashes/<target>/; the run exits 1 when any target crashed,
# leaked, hung or broke an invariant, 0 otherwise. Logs: build-fuzz/logs/.
set -uo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${FUZZ_BUILD:-$root/build-fuzz}
secs=${FUZZ_SECONDS:-20}
jobs=${FUZZ_JOBS:-2}

pkgs=(clang libclang-rt-14-dev)
missing=()
for p in "${pkgs[@]}"; do
  [ "$(dpkg-query -W -f='${db:Status-Status}' "$p" 2>/dev/null)" = installed ] || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "fuzz: installing ${missing[*]} (about 40 s)" >&2
  SUDO=; [ "$(id -u)" -ne 0 ] && SUDO=sudo
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq && $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null ||
    { echo "fuzz: error: cannot install ${missing[*]}" >&2; exit 2; }
fi
bash "$root/scripts/deps.sh" || exit 2

if [ ! -f "$build/build.ninja" ]; then
  cmake -S "$root/fuzz" -B "$build" -G Ninja -DCMAKE_CXX_COMPILER=clang++ >/dev/null || exit 2
fi
echo "fuzz: building the targets in $build" >&2
cmake --build "$build" -j "$jobs" >"$build/build.log" 2>&1 || { tail -n 30 "$build/build.log"; exit 2; }

targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  for b in "$build"/bin/fuzz_*; do targets+=("$(basename "$b")"); done
fi
mkdir -p "$build/logs" "$build/tmp"
export CRACKKIT_FUZZ_TMP="$build/tmp"
# Third-party libraries (OIIO, OpenMesh) are not instrumented: leaks in their
# static state would drown ours, so leak checking stays on only for our code
# through the suppressions file.
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$root/fuzz/lsan.supp}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1}
status=0
printf '%-18s %8s %7s %7s %s\n' target execs cov corpus result
for t in "${targets[@]}"; do
  bin="$build/bin/$t"
  [ -x "$bin" ] || { echo "fuzz: no target $t (its stage may not have landed)"; status=1; continue; }
  seeds="$root/fuzz/corpus/$t"; case "$t" in fuzz_mesh_*) seeds="$root/fuzz/corpus/mesh" ;; esac
  work="$build/corpus/$t"; crashes="$build/crashes/$t"; log="$build/logs/$t.log"
  mkdir -p "$work" "$crashes"
  dict=(); case "$t" in fuzz_mesh_obj|fuzz_mesh_off|fuzz_mesh_ply|fuzz_mesh_stl) ;; *) dict=(-dict="$root/fuzz/json.dict") ;; esac
  result=ok
  # Known findings first: each saved input must no longer crash.
  reg="$root/fuzz/regressions/$t"
  if [ -d "$reg" ] && [ -n "$(ls -A "$reg")" ]; then
    if ! "$bin" -runs=1 "$reg"/* >"$build/logs/$t.regressions.log" 2>&1; then
      result="REGRESSION (see logs/$t.regressions.log)"; status=1
    fi
  fi
  before=$(ls "$crashes" | wc -l)
  seed_dirs=(); [ -d "$seeds" ] && seed_dirs=("$seeds")
  "$bin" -fork=1 -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1 -max_total_time="$secs" -timeout=10 \
    -rss_limit_mb=2048 -max_len=65536 -print_funcs=0 -artifact_prefix="$crashes/" "${dict[@]}" "$work" "${seed_dirs[@]}" \
    >"$log" 2>&1
  after=$(ls "$crashes" | wc -l)
  execs=$(grep -o '^#[0-9]*' "$log" | tail -n1 | tr -d '#')
  cov=$(grep -o 'cov: [0-9]*' "$log" | tail -n1 | grep -o '[0-9]*$')
  if [ "$after" -gt "$before" ]; then
    result="$((after - before)) NEW CRASH INPUT(S) in crashes/$t/"; status=1
  elif [ "$after" -gt 0 ] && [ "$result" = ok ]; then
    result="ok ($after old crash input(s) kept in crashes/$t/)"
  fi
  printf '%-18s %8s %7s %7s %s\n' "$t" "${execs:-?}" "${cov:-?}" "$(ls "$work" | wc -l)" "$result"
done
for d in "$build"/crashes/*/; do
  for f in "$d"*; do
    [ -f "$f" ] || continue
    t=$(basename "$d"); echo "== $t: $(basename "$f")"
    "$build/bin/$t" "$f" 2>&1 | grep -m1 -E 'ERROR: |finding: |runtime error: |deadly signal|Timeout' | sed 's/^/   /'
  done
done
exit $status
