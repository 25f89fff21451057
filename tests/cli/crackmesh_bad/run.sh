# Bad CELLS.json and library inputs: exit code, first stderr line, no output left.
try() {
  name=$1; shift
  crackmesh "$@" 2>err; rc=$?
  echo "$name: exit $rc: $(head -n1 err)"
  for f in out.obj out.json lib.json; do [ -e $f ] && { echo "$name: $f left"; rm -f $f; }; done
}
H='"format": "crackkit.cells", "version": 1, "generator": "hand 1", "depth": 0.1'
echo "{$H, \"chains\": [], \"cells\": [], \"layers\": []}" > empty.json
echo "{\"format\": \"crackkit.pslg\", \"version\": 1, \"generator\": \"x\"}" > wrong.json
echo "{\"format\": \"crackkit.cells\", \"version\": 2, \"generator\": \"x\"}" > newer.json
echo "{$H, \"chains\": [{\"id\": 0}], \"cells\": [{\"id\": 0, \"outer\": [[0, 1]]}], \"layers\": [{\"index\": 0, \"depth\": 0.0, \"chains\": [[[0,0],[1,0],[1,1],[0,NaN]]]}]}" > nan.json
echo "{$H, \"chains\": [{\"id\": 0}, {\"id\": 1}], \"cells\": [{\"id\": 0, \"outer\": [[0, 1], [1, 1]]}], \"layers\": [{\"index\": 0, \"depth\": 0.0, \"chains\": [[[0,0],[1,0],[1,1]], [[2,2],[0,0]]]}]}" > open_ring.json
echo "{$H, \"chains\": [{\"id\": 0}], \"cells\": [{\"id\": 0, \"outer\": [[3, 1]]}], \"layers\": [{\"index\": 0, \"depth\": 0.0, \"chains\": [[[0,0],[1,0],[1,1],[0,0]]]}]}" > bad_chain.json
echo "{$H, \"chains\": [{\"id\": 0}], \"cells\": [{\"id\": 0, \"outer\": [[0, 1]]}], \"layers\": [{\"index\": 0, \"depth\": 0.0, \"chains\": [[[0,0],[1,0],[1,1],[0,0]]]}]}" > ok.json
try empty_cells empty.json -o out.obj
try wrong_format wrong.json -o out.obj
try newer newer.json -o out.obj
try nan nan.json -o out.obj
try ring_not_closed open_ring.json -o out.obj
try chain_out_of_range bad_chain.json -o out.obj
try stdout ok.json -o -
try json_is_obj ok.json -o out.obj --json out.obj
try two_inputs ok.json ok.json -o out.obj
try library_missing --library -o lib.json no_such/pattern.json
crackmesh ok.json -o out.obj && echo "triangle: exit 0, $(grep -c '^f ' out.obj) faces, $(grep '"total_volume"' out.json | tr -d ' ')"
rm -f out.obj out.json
try library_of_cells --library -o lib.json ok.json
echo done
