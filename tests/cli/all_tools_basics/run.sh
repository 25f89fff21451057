# Every binary answers --help (exit 0, exit codes listed, on stdout), --version
# (exit 0, "NAME VERSION"), and refuses an unknown option with exit 2 and a
# "NAME: error: usage: ..." line on stderr, writing nothing to stdout.
for t in crackgrow cracklayer crackenclose crackvolumize crackmesh crackgen fracture crackview crackdiff crackdata; do
  out=$($t --help 2>/dev/null); rc=$?
  [ $rc -eq 0 ] || echo "$t --help: exit $rc"
  grep -q '^Exit codes:' <<<"$out" || echo "$t --help: no exit codes listed"
  grep -q '4  cannot write output' <<<"$out" || echo "$t --help: exit code 4 not listed"
  v=$($t --version 2>&1); rc=$?
  [ $rc -eq 0 ] || echo "$t --version: exit $rc"
  [[ "$v" =~ ^$t\ [0-9]+\.[0-9]+\.[0-9]+$ ]] || echo "$t --version: '$v'"
  out=$($t --no-such-option 2>err); rc=$?
  [ $rc -eq 2 ] || echo "$t --no-such-option: exit $rc, expected 2"
  [ -z "$out" ] || echo "$t --no-such-option: wrote to stdout"
  head -n1 err | grep -q "^$t: error: usage: " || echo "$t --no-such-option: stderr '$(head -n1 err)'"
  cfg=$($t --print-config 2>&1); rc=$?
  [ $rc -eq 0 ] || echo "$t --print-config: exit $rc"
  python3 -c 'import json,sys; json.loads(sys.stdin.read())' <<<"$cfg" || echo "$t --print-config: not JSON"
done
echo checked
