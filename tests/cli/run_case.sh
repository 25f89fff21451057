#!/usr/bin/env bash
# Runs one shell regression case: tests/cli/<case>/run.sh in a fresh temporary
# directory holding a copy of <case>/in/, with the built tools first on PATH,
# $DATA pointing at the bundled data/ and $SRC at the source tree.
# Compares stdout, stderr and the exit code with <case>/ref/{stdout,stderr,exit}
# (a missing ref file is not compared). UPDATE_REFS=1 rewrites the refs.
set -uo pipefail
case_dir=$(cd "$1" && pwd); bin=$(cd "$2" && pwd); src=$(cd "$3" && pwd)
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
[ -d "$case_dir/in" ] && cp -r "$case_dir/in/." "$tmp/"
cd "$tmp"
PATH="$bin:$PATH" DATA="$src/data" SRC="$src" LC_ALL=C bash "$case_dir/run.sh" >"$tmp/.stdout" 2>"$tmp/.stderr"
echo $? >"$tmp/.exit"
# Every JSON file the case leaves (and was given) goes to the ctest case
# schemas.outputs, which checks it against docs/schemas/ (tests/schemas/README.md);
# <case>/schema-skip names the broken or foreign files a case makes on purpose.
if [ -n "${CRACKKIT_JSON_COLLECT:-}" ]; then
  bash "$src/tests/schemas/collect.sh" "$tmp" "$CRACKKIT_JSON_COLLECT/cli/$(basename "$case_dir")" "$case_dir/schema-skip"
fi
fail=0
for f in stdout stderr exit; do
  ref="$case_dir/ref/$f"
  if [ "${UPDATE_REFS:-0}" = 1 ]; then
    mkdir -p "$case_dir/ref"; cp "$tmp/.$f" "$ref"; continue
  fi
  [ -f "$ref" ] || continue
  if ! diff -u "$ref" "$tmp/.$f" >"$tmp/.diff"; then
    echo "cli case $(basename "$case_dir"): $f differs from ref/$f:"; cat "$tmp/.diff"; fail=1
  fi
done
if [ $fail -ne 0 ]; then echo "--- stderr was:"; head -c 4000 "$tmp/.stderr"; fi
exit $fail
