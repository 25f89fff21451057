# Each mode on a hand-made two-layer plus: the PSLG's stats, then the cells
# and volumes it leads to; the same bytes on a second run.
for m in clockwise rect extend; do
  crackenclose plus.layers.json -o $m.pslg.json --mode $m --debug-png $m.png || echo "enclose $m: exit $?"
  crackvolumize $m.pslg.json -o $m.cells.json || echo "volumize $m: exit $?"
  crackmesh $m.cells.json -o $m.obj || echo "mesh $m: exit $?"
  echo "== $m"
  sed -n '/"stats": {/,/}/p' $m.pslg.json
  sed -n '/"stats": {/,/}/p' $m.cells.json
  grep -c '^o volume_' $m.obj
  grep '"total_volume"' $m.json
  [ -s $m.png ] || echo "no debug png"
  crackenclose plus.layers.json -o again.json --mode $m && cmp -s again.json $m.pslg.json || echo "$m: not byte-stable"
done
echo done
