# Hand-made PSLGs with known answers: cells, holes, dangling chains, areas.
H='"format": "crackkit.pslg", "version": 1, "generator": "hand 1"'
run() {
  crackvolumize $1.json -o $1.cells.json || { echo "$1: exit $?"; return; }
  echo "== $1: $(sed -n '/"stats": {/,/}/p' $1.cells.json | tr -d ' \n')"
  grep '"areas"' $1.cells.json | tr -d ' '
  crackmesh $1.cells.json -o $1.pattern.obj || echo "$1: crackmesh exit $?"
  grep '"total_volume"' $1.pattern.json | tr -d ' '
}
echo "{$H, \"layers\": [{\"vertices\": [[0,0],[4,0],[4,4],[0,4],[2,0],[2,4],[0,2],[4,2],[2,2]], \"edges\": [[0,4],[4,1],[1,7],[7,2],[2,5],[5,3],[3,6],[6,0],[4,8],[8,5],[6,8],[8,7]]}]}" > plus.json
echo "{$H, \"layers\": [{\"vertices\": [[0,0],[6,0],[6,6],[0,6],[2,2],[4,2],[4,4],[2,4]], \"edges\": [[0,1],[1,2],[2,3],[3,0],[4,5],[5,6],[6,7],[7,4]]}]}" > nested.json
echo "{$H, \"layers\": [{\"vertices\": [[0,0],[4,0],[4,4],[0,4],[2,0],[2,4]], \"edges\": [[0,1],[1,2],[2,3],[3,0],[4,5]]}]}" > tee.json
echo "{$H, \"layers\": [{\"vertices\": [[0,0],[3,0],[1,0],[4,0],[4,4],[0,4]], \"edges\": [[0,1],[2,3],[3,4],[4,5],[5,0],[0,3]]}]}" > overlap.json
echo "{$H, \"layers\": [{\"vertices\": [[0,0],[4,0],[4,4],[0,4],[0,2],[2,2],[3,3],[3.5,1]], \"edges\": [[0,1],[1,2],[2,3],[3,4],[4,0],[4,5],[6,7]]}]}" > dangling.json
for c in plus nested tee overlap dangling; do run $c; done
crackvolumize plus.json -o again.json && cmp -s again.json plus.cells.json || echo "not byte-stable"
# The side file's default name must not overwrite another stage's file.
crackmesh plus.cells.json -o plus.obj 2>err; echo "side file over the PSLG: exit $? $(head -n1 err)"
[ -e plus.obj ] && echo "plus.obj left"
echo done
