#!/usr/bin/env bash
# The schema hook of the shell tests (tests/schemas/README.md):
#   bash tests/schemas/collect.sh DIR DEST [SKIP_FILE]
# copies every *.json file under DIR (what a case or a pipeline run wrote, and
# the inputs it was given) to DEST, same relative paths, for the ctest case
# schemas.outputs, which validates them all in one process against
# docs/schemas/ (scripts/validate-json). DEST is emptied first. SKIP_FILE
# (optional) lists shell patterns of paths under DIR to leave out, one a line,
# `#` comments: the deliberately broken or foreign files a case makes to test
# refusals. Never fails the caller: a file it cannot read is left out.
set -uo pipefail
dir=$1; dest=$2; skip=${3:-}
pats=()
if [ -n "$skip" ] && [ -f "$skip" ]; then
  while IFS= read -r line || [ -n "$line" ]; do
    line=${line%%#*}; line=${line%"${line##*[![:space:]]}"}; line=${line#"${line%%[![:space:]]*}"}
    [ -n "$line" ] && pats+=("$line")
  done <"$skip"
fi
rm -rf "$dest" && mkdir -p "$dest" || exit 0
[ -d "$dir" ] || exit 0
(cd "$dir" && find . -name '*.json' -type f -print0 2>/dev/null) | while IFS= read -r -d '' f; do
  f=${f#./}
  for p in ${pats[@]+"${pats[@]}"}; do
    # shellcheck disable=SC2053  # a pattern, on purpose
    [[ $f == $p ]] && continue 2
  done
  mkdir -p "$dest/$(dirname "$f")" && cp "$dir/$f" "$dest/$f" 2>/dev/null
done
exit 0
