#!/usr/bin/env bash
# The bad-input corpus of one tool (tests/bad/README.md):
#   bash tests/bad/run_bad.sh tests/bad/<tool> <bin dir> <source dir>
# Prepares a directory once (a copy of <tool>/in/, then <tool>/setup.sh run in
# it), then runs every case of <tool>/cases in its own fresh copy of it and
# checks: the exit code, the exact first stderr line, nothing on stdout, no
# file created (no output, no temporary left behind), no file changed or
# removed (sha256 of every file before and after).
# BAD_SHOW=1 prints what each case actually gave (to write a new case; read it
# before pinning it). BAD_ONLY=name runs one case.
set -uo pipefail
tool_dir=$(cd "$1" && pwd); bin=$(cd "$2" && pwd); src=$(cd "$3" && pwd)
tool=$(basename "$tool_dir")
export PATH="$bin:$PATH" DATA="$src/data" SRC="$src" LC_ALL=C
work=$(mktemp -d); trap 'chmod -R u+rwX "$work" 2>/dev/null; rm -rf "$work"' EXIT
prep="$work/prep"; mkdir "$prep"
[ -d "$tool_dir/in" ] && cp -r "$tool_dir/in/." "$prep/"
if [ -f "$tool_dir/setup.sh" ]; then
  if ! (cd "$prep" && bash "$tool_dir/setup.sh") >"$work/setup.log" 2>&1; then
    echo "bad.$tool: setup.sh failed:"; cat "$work/setup.log"; exit 1
  fi
fi

# Every file and folder under the current directory, with the sha256 of each file.
snapshot() {
  { find . -mindepth 1 -type d -printf 'dir %p\n'; find . -mindepth 1 ! -type d ! -type f -printf 'other %p\n'
    find . -mindepth 1 -type f -print0 | xargs -0 -r sha256sum; } | LC_ALL=C sort
}

total=0; passed=0; xfailed=0; failed=0; xpassed=0
declare -A kinds=()
run_case() {  # uses name, kind, pre, cmd, want_exit, want_err, err_prefix, xfail, stdout_any
  [ -n "${BAD_ONLY:-}" ] && [ "$BAD_ONLY" != "$name" ] && return
  total=$((total + 1))
  [ -n "$kind" ] && kinds["$kind"]=$(( ${kinds["$kind"]:-0} + 1 ))
  local dir="$work/case"; chmod -R u+rwX "$dir" 2>/dev/null; rm -rf "$dir"; cp -a "$prep" "$dir"
  local problems=()
  (cd "$dir" && eval "$pre") >"$work/pre.log" 2>&1 || problems+=("pre failed: $(head -c 300 "$work/pre.log")")
  local before after rc got_err
  before=$(cd "$dir" && snapshot)
  (cd "$dir" && timeout 300 bash -c "$cmd") >"$work/stdout" 2>"$work/stderr"
  rc=$?
  after=$(cd "$dir" && snapshot)
  got_err=$(head -n1 "$work/stderr" | sed "s#$src#SRC#g")
  if [ "${BAD_SHOW:-0}" = 1 ]; then
    echo "case $name: exit $rc"; echo "  stderr: $got_err"
  fi
  [ "$rc" = "$want_exit" ] || problems+=("exit $rc, expected $want_exit$( [ $rc -ge 124 ] && echo ' (timeout, crash or signal)')")
  if [ "$err_prefix" = 1 ]; then
    [[ "$got_err" == "$want_err"* ]] || problems+=("first stderr line: '$got_err', expected it to start with '$want_err'")
  else
    [ "$got_err" = "$want_err" ] || problems+=("first stderr line: '$got_err', expected '$want_err'")
  fi
  if [ "$stdout_any" != 1 ] && [ -s "$work/stdout" ]; then
    problems+=("wrote $(wc -c <"$work/stdout") bytes to stdout: $(head -c 120 "$work/stdout" | tr '\n' ' ')")
  fi
  if [ "$before" != "$after" ]; then
    local d; d=$(diff <(echo "$before") <(echo "$after") | grep '^[<>]' | head -n 5 | tr '\n' ';')
    problems+=("files changed (< before, > after): $d")
  fi
  if [ ${#problems[@]} -eq 0 ]; then
    if [ -n "$xfail" ]; then
      xpassed=$((xpassed + 1)); echo "XPASS $name: passes now, remove its xfail line ($xfail)"
    else
      passed=$((passed + 1)); echo "ok    $name"
    fi
  elif [ -n "$xfail" ]; then
    xfailed=$((xfailed + 1)); echo "xfail $name: $xfail"
    for p in "${problems[@]}"; do echo "        ($p)"; done
  else
    failed=$((failed + 1)); echo "FAIL  $name"
    for p in "${problems[@]}"; do echo "        $p"; done
    echo "        command: $cmd"; echo "        stderr:"; head -n 5 "$work/stderr" | sed 's/^/          /'
  fi
}

# cases: blocks that start with "== name", then "key: value" lines.
name=""
flush() { [ -n "$name" ] && run_case; name=""; }
while IFS= read -r line || [ -n "$line" ]; do
  case "$line" in
    "#"*|"") continue ;;
    "== "*) flush; name=${line#== }; kind=""; pre=":"; cmd=""; want_exit=""; want_err=""; xfail=""; stdout_any=0; err_prefix=0 ;;
    kind:*) kind=${line#kind: } ;;
    pre:*) pre=${line#pre: } ;;
    run:*) cmd=${line#run: } ;;
    exit:*) want_exit=${line#exit: } ;;
    stderr:*) want_err=${line#stderr: } ;;
    stderr-starts:*) want_err=${line#stderr-starts: }; err_prefix=1 ;;
    xfail:*) xfail=${line#xfail: } ;;
    stdout:*) [ "${line#stdout: }" = any ] && stdout_any=1 ;;
    *) echo "bad.$tool: cases: cannot read line: $line"; exit 1 ;;
  esac
done <"$tool_dir/cases"
flush

echo "bad.$tool: $total cases: $passed ok, $xfailed expected failures (see tests/bad/FINDINGS.md), $xpassed xpass, $failed failed"
kl=""; for k in "${!kinds[@]}"; do kl+="$k ${kinds[$k]}, "; done
[ -n "$kl" ] && echo "bad.$tool: kinds: $(echo "${kl%, }" | tr ',' '\n' | sed 's/^ //' | sort | paste -sd, - | sed 's/,/, /g')"
[ $failed -eq 0 ] && [ $total -gt 0 ]
