# Every bad PSLG: exit code, the first stderr line, and no output left.
try() {
  name=$1; shift
  crackvolumize "$@" -o out.json 2>err; rc=$?
  echo "$name: exit $rc: $(head -n1 err)"
  [ -e out.json ] && { echo "$name: output left"; rm -f out.json; }
}
H='"format": "crackkit.pslg", "version": 1, "generator": "hand 1"'
SQ='[[0,0],[4,0],[4,4],[0,4]'
echo "{$H, \"layers\": [{\"vertices\": $SQ], \"edges\": [[0,1],[1,2],[2,3],[3,0],[0,2],[1,3]]}]}" > crossing.json
echo "{$H, \"layers\": [{\"vertices\": $SQ,[0,0]], \"edges\": [[0,1],[1,2],[2,3],[3,0],[0,4]]}]}" > zero.json
echo "{$H, \"layers\": [{\"vertices\": $SQ,[1e999,0]], \"edges\": [[0,1],[1,2],[2,3],[3,0]]}]}" > inf.json
echo "{$H, \"layers\": [{\"vertices\": $SQ], \"edges\": [[0,1],[1,2],[2,3],[3,0]]}], \"depth\": NaN}" > nan.json
echo "{$H, \"layers\": [{\"vertices\": $SQ], \"edges\": [[0,1],[1,2],[2,3],[3,9]]}]}" > index.json
echo "{$H, \"layers\": [{\"vertices\": $SQ], \"edges\": [[0,1],[1,2]]}]}" > open.json
echo "{$H, \"layers\": [{\"vertices\": $SQ], \"edges\": []}]}" > no_edges.json
echo "{$H, \"layers\": []}" > no_layers.json
echo "{$H}" > missing.json
echo "{\"format\": \"crackkit.cells\", \"version\": 1, \"generator\": \"x\"}" > wrong.json
echo "{\"format\": \"crackkit.pslg\", \"version\": 9, \"generator\": \"x\"}" > newer.json
echo "{$H, \"chains\": [{\"id\": 0}], \"layers\": [{\"vertices\": $SQ], \"edges\": [[0,1,0],[1,2,0],[2,3,0],[3,0,7]]}]}" > chain.json
echo "{$H, \"layers\": [{\"vertices\": $SQ,[1,0],[3,4]], \"edges\": [[0,4],[4,1],[1,2],[2,5],[5,3],[3,0],[4,5]], \"depth\": 0.0},
  {\"vertices\": $SQ,[1,0],[3,4]], \"edges\": [[0,4],[4,1],[1,2],[2,5],[5,3],[3,0]], \"depth\": 0.1}]}" > layers_differ.json
try crossing crossing.json
try zero_length zero.json
try infinite inf.json
try nan nan.json
try index index.json
try no_cells open.json
try no_edges no_edges.json
try no_layers no_layers.json
try missing_layers missing.json
try wrong_format wrong.json
try newer newer.json
try unknown_chain chain.json
try layers_differ layers_differ.json
try no_file nothing.json
try usage
echo done
