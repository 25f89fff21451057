#!/usr/bin/env bash
# Determinism of the whole pipeline (docs/testing.md):
#   bash tests/determinism/run.sh BIN_DIR SOURCE_DIR
# 1. runs the pipeline's file rules (mk/pipeline.mk: `library demo`, what
#    `make lib demo` runs) on a private copy of mk/ and data/ three times into
#    fresh output folders: twice one job, once with -j4;
# 2. compares the sha256 of every output of the three runs (byte-identical);
# 3. touches one texture and checks, by modification times, that make
#    rebuilds exactly what make itself says depends on it (make -n -W
#    --debug=b), that this is not everything (every other texture's library
#    entry stays), and that the rebuilt files have the same bytes again.
# Small settings come from the environment (the pipeline's make variables are
# ?= defaults, e.g. LIB_TEXTURES, LIB_IMPACTS, LIB_GROW_OPTS; see
# tests/cli/pipeline_determinism/run.sh); DETERMINISM_TARGETS (default
# "library demo") the pipeline targets made.
# Prints one line per check; exit 0 when all pass.
set -uo pipefail
bin=$(cd "$1" && pwd); src=$(cd "$2" && pwd)
read -r -a targets <<<"${DETERMINISM_TARGETS:-library demo}"
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
tree="$work/tree"; mkdir -p "$tree"
cp -r "$src/mk" "$src/data" "$tree/"
[ -d "$src/tests/gltf" ] && mkdir -p "$tree/tests" && cp -r "$src/tests/gltf" "$tree/tests/"
cd "$tree"
fail=0
pipeline() {  # OUT [make flags...]
  local out=$1; shift
  make --no-print-directory -f mk/pipeline.mk BIN="$bin" OUT="$out" "$@" "${targets[@]}" >"$work/make_$out.log" 2>&1
}
hashes() { (cd "$1" && find . -type f -print0 | LC_ALL=C sort -z | xargs -0 -r sha256sum); }
mtimes() { (cd "$1" && find . -type f -printf '%T@ %p\n' | LC_ALL=C sort -k2); }

for run in "out1" "out2" "out3 -j4"; do
  set -- $run
  start=$(date +%s)
  if ! pipeline "$@"; then
    echo "FAIL: the pipeline ($*) failed:"; tail -n 20 "$work/make_$1.log"; exit 1
  fi
  echo "pipeline $*: $(find "$1" -type f | wc -l) files in $(( $(date +%s) - start )) s" >&2
done
n=$(find out1 -type f | wc -l)
[ "$n" -gt 0 ] || { echo "FAIL: the pipeline wrote nothing"; exit 1; }
hashes out1 >"$work/h1"; hashes out2 >"$work/h2"; hashes out3 >"$work/h3"
if cmp -s "$work/h1" "$work/h2"; then echo "ok: two runs give identical bytes"; else
  echo "FAIL: two runs differ:"; diff "$work/h1" "$work/h2" | head -n 10; fail=1; fi
if cmp -s "$work/h1" "$work/h3"; then echo "ok: make -j4 gives identical bytes"; else
  echo "FAIL: make -j4 differs:"; diff "$work/h1" "$work/h3" | head -n 10; fail=1; fi

# What depends on each texture, from make's own database (make -p): every
# target reachable from it through the rules, restricted to output files.
make --no-print-directory -f mk/pipeline.mk BIN="$bin" OUT=out1 -p -q "${targets[@]}" >"$work/db" 2>/dev/null
remade() {  # TEXTURE -> the output files (under out1/, prefix removed) that depend on it, sorted
  python3 - "$work/db" "$1" <<'P'
import sys, collections
db, tex = sys.argv[1], sys.argv[2]
users = collections.defaultdict(set)
for line in open(db, errors="replace"):
    if line.startswith(("#", "\t", " ")) or ":" not in line or "=" in line.split(":")[0]:
        continue
    target, _, deps = line.partition(":")
    if deps.startswith("="):  # a variable assignment (:=)
        continue
    for d in deps.replace("|", " ").split():
        for t in target.split():
            users[d].add(t)
seen, frontier = set(), [tex]
while frontier:
    for u in users.get(frontier.pop(), ()):
        if u not in seen:
            seen.add(u); frontier.append(u)
for t in sorted(seen):
    if t.startswith("out1/"):
        print(t[len("out1/"):])
P
}
used=()
for t in data/textures/*.png; do
  remade "$t" | while read -r f; do [ -f "out1/$f" ] && echo "$f"; done >"$work/dep_$(basename "$t")"
  [ -s "$work/dep_$(basename "$t")" ] && used+=("$t")
done
if [ ${#used[@]} -eq 0 ]; then echo "FAIL: no output depends on any texture"; exit 1; fi
T=${used[0]}; dep="$work/dep_$(basename "$T")"
# A rule that forgot the texture would not show here at all: the texture's own
# library entry (a folder named after it) must be among what depends on it.
grep -q "/$(basename "$T" .png)/" "$dep" || { echo "FAIL: no library entry of $T depends on it"; fail=1; }
others_ok=1
for t in "${used[@]:1}"; do
  own=$(LC_ALL=C comm -23 "$work/dep_$(basename "$t")" "$dep" | wc -l)
  if [ "$own" -eq 0 ]; then echo "FAIL: everything that depends on $t also depends on $T"; others_ok=0; fail=1; fi
done
[ $others_ok = 1 ] && echo "ok: each of the ${#used[@]} textures used has outputs of its own"

mtimes out1 >"$work/m_before"
sleep 1
touch "$T"
pipeline out1 || { echo "FAIL: rebuilding after touching $T failed"; tail -n 20 "$work/make_out1.log"; exit 1; }
mtimes out1 >"$work/m_after"
LC_ALL=C join -1 2 -2 2 "$work/m_before" "$work/m_after" | awk '$2 != $3 {print $1}' | sed 's#^\./##' |
  LC_ALL=C sort >"$work/changed"
# Files no rule names (--debug-png pictures written beside a rule's target)
# count as that rule's: they may change only beside a rebuilt target.
grep -o '^out1/[^:]*' "$work/db" | sed 's#^out1/##' | LC_ALL=C sort -u >"$work/all_targets"
LC_ALL=C comm -12 "$work/changed" "$work/all_targets" >"$work/changed_targets"
side_bad=$(LC_ALL=C comm -23 "$work/changed" "$work/all_targets" | while read -r f; do
  grep -q "^$(dirname "$f")/" "$dep" || echo "$f"; done)
if cmp -s "$work/changed_targets" "$dep" && [ -z "$side_bad" ]; then
  echo "ok: touching $T rebuilt exactly the $(wc -l <"$dep") targets that depend on it (of $n files)"
else
  echo "FAIL: touching $T rebuilt other files than those depending on it (- expected, + rebuilt):"
  diff "$dep" "$work/changed_targets" | grep '^[<>]' | sed 's/^</-/; s/^>/+/' | head -n 20
  [ -n "$side_bad" ] && echo "  and beside no rebuilt target: $side_bad"
  fail=1
fi
# The JSON files of one run go to the ctest case schemas.outputs (tests/schemas/README.md).
[ -n "${CRACKKIT_JSON_COLLECT:-}" ] && bash "$src/tests/schemas/collect.sh" out1 "$CRACKKIT_JSON_COLLECT/determinism"
hashes out1 >"$work/h1b"
if cmp -s "$work/h1" "$work/h1b"; then echo "ok: the rebuilt files have the same bytes"; else
  echo "FAIL: rebuilding changed bytes:"; diff "$work/h1" "$work/h1b" | head -n 10; fail=1; fi
exit $fail
