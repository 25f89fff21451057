# Every bad input: exit code, the first stderr line, and no output left.
try() {  # try NAME ARGS...: runs crackenclose ARGS -o out.json
  name=$1; shift
  crackenclose "$@" -o out.json 2>err; rc=$?
  echo "$name: exit $rc: $(head -n1 err)"
  [ -e out.json ] && { echo "$name: output left"; rm -f out.json; }
}
L='{"format": "crackkit.layers", "version": 1, "generator": "hand 1", "grid": [21, 21], "impact": [10, 10]'
echo '{"format": "crackkit.pslg", "version": 1, "generator": "x"}' > wrong_format.json
echo "$L"', "version": 2}' | sed 's/"version": 1, //' > newer.json
echo "$L}" > no_layers.json
echo "$L"', "layers": [{"depth": 0.0, "cracks": [{"id": 0, "path": [[10,10],[11,1e999]]}]}]}' > inf.json
echo "$L"', "layers": [{"depth": 0.0, "cracks": [{"id": 0, "path": [[10,10],[12,10]]}]}]}' > jump.json
echo "$L"', "layers": [{"depth": 0.0, "cracks": [{"id": 0, "path": [[10,10],[30,10]]}]}]}' > outside.json
echo "$L"', "layers": [{"depth": 0.0, "cracks": []}]}' > empty.json
echo "$L"', "layers": [{"depth": 0.0, "cracks": [{"id": 0, "path": [[10,10],[11,11],[12,12]]}, {"id": 1, "path": [[10,10],[11,10],[12,10],[12,11],[11,12],[10,12]]}]}]}' > crossing.json
echo "$L"', "layers": [{"depth": 0.0, "cracks": [{"id": 0, "path": [[10,10],[11,10],[12,10]]}, {"id": 1, "path": [[2,2],[2,3],[2,4]]}]}]}' > apart.json
echo 'not json' > garbage.json
try missing no_such.json
try garbage garbage.json
try wrong_format wrong_format.json
try newer newer.json
try no_layers no_layers.json
try infinite inf.json
try not_8_connected jump.json
try outside_grid outside.json
try no_cracks empty.json --fallback none
try crossing crossing.json --mode rect
try separate_groups apart.json --fallback none
try bad_mode empty.json --mode spiral
try fallback_only_rect_extend empty.json --fallback clockwise
crackenclose empty.json -o out.json --mode rect 2>err && echo "no cracks, rect: exit 0, $(grep -c '"kind": "border"' out.json) border chains"
rm -f out.json
crackenclose empty.json -o no/such/dir/out.json --mode rect 2>err; echo "unwritable: exit $? $(head -n1 err)"
crackenclose empty.json -o empty.json --mode rect 2>err; echo "same file: exit $? $(head -n1 err)"
# By default clockwise falls back by itself (extend, then rect): a warning on
# stderr, exit 0, and PSLG.json says why and which mode enclosed.
for f in empty apart; do
  crackenclose $f.json -o out.json 2>err; rc=$?
  echo "$f, default fallback: exit $rc: $(head -n1 err)"
  python3 -c "
import json; d = json.load(open('out.json'))
print('  mode used', d['pattern']['mode'], 'fallback', d['parameters']['fallback'], 'reason recorded', 'fallback_reason' in d)"
  rm -f out.json
done
echo done
