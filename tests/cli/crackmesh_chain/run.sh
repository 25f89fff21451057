# The whole chain on a bundled texture at a small grid: stats of each stage,
# byte-stable outputs, the pattern read back into a library, and the OBJ's
# objects matching PATTERN.json's triangle ranges.
chain() {  # chain DIR
  mkdir -p $1
  crackgrow -q $DATA/textures/fig35.png -o $1/grow.json --grid 129x129 --impact 0.25,0.75 &&
  cracklayer -q $1/grow.json -o $1/layers.json --layers 3 &&
  crackenclose -q $1/layers.json -o $1/pslg.json &&
  crackvolumize -q $1/pslg.json -o $1/cells.json &&
  crackmesh -q $1/cells.json -o $1/pattern.obj || echo "chain $1: exit $?"
}
chain a
chain b
for f in pslg.json cells.json pattern.obj pattern.json; do cmp -s a/$f b/$f || echo "$f differs between runs"; done
grep -q '"obj": "pattern.obj"' a/pattern.json || echo "pattern.json does not name its OBJ relatively"
grep -q '"texture": "fig35"' a/pattern.json || echo "texture name lost"
grep -q '"impact_uv": \[0.25,0.75\]' a/pattern.json || echo "impact uv lost"
grep -q '"source": {' a/pattern.json || echo "no source"
n_obj=$(grep -c '^o volume_' a/pattern.obj)
n_json=$(grep -c '"triangles": \[' a/pattern.json)
[ "$n_obj" = "$n_json" ] && [ "$n_obj" -gt 1 ] || echo "objects $n_obj vs volumes $n_json"
crackmesh --library -o lib.json b/pattern.json a/pattern.json || echo "library: exit $?"
grep '"pattern": ' lib.json | tr -d ' '
grep -c '"texture": "fig35"' lib.json
echo checked
