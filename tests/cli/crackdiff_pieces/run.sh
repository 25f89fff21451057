# crackdiff on fracture's outputs: a pieces manifest (crackkit.pieces) and the
# GLB it names. Two runs with the same options in two folders are the same
# (exit 0, manifest and GLB); another seed differs in both, the summary naming
# the manifest's entity lists and, indented, the GLB's parts and volumes. Only
# the shape of the summary is pinned here (its numbers belong to fracture).
D="$SRC/tests/cli/fracture_data"
for d in A B C; do
  mkdir $d; cp "$D/slab.obj" "$D/grid3.json" "$D/grid3.obj" "$D/library.json" $d/
  seed=1; [ $d = C ] && seed=2
  (cd $d && fracture slab.obj --library library.json --impact 0,0,0.1 --seed $seed -o pieces.glb --manifest pieces.json -q) ||
    echo "fracture in $d failed"
done
crackdiff A/pieces.json B/pieces.json; echo "same options: exit $?"
crackdiff A/pieces.glb B/pieces.glb; echo "same options, GLB alone: exit $?"
crackdiff A/pieces.json C/pieces.json > diff.txt; echo "other seed: exit $?"
grep -c '^A/pieces.json C/pieces.json: differ (crackkit.pieces, ' diff.txt
grep -c '^  pieces: [0-9]* vs [0-9]*$' diff.txt
grep -c '^  A/pieces.glb C/pieces.glb: differ (mesh, ' diff.txt
grep -c '^    parts: [0-9]* vs [0-9]*$' diff.txt
grep -c '^    volume: ' diff.txt
crackdiff -q --no-follow A/pieces.json C/pieces.json; echo "quiet, no follow: exit $?"
