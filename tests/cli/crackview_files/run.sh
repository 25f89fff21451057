# Other kinds of file open: a crack pattern (volumes in their own colours), a
# pieces file written by the fracture tool (animated: after --time 1 it
# differs from t = 0), and several files at once with --object choosing.
source "$SRC/tests/cli/crackview_lib.sh"
make_slab slab.obj
make_pattern lib 3
shot lib/pattern.json --screenshot pattern.png -v 2>log.txt || { echo "pattern failed"; cat log.txt; }
grep -o 'pattern.json: pattern grid/glass, 9 volumes' log.txt
echo "pattern visible: $(gt "$(bright pattern.png)" 0.02)"
fracture slab.obj --library lib/library.json --impact 0,0.05,0 -o pieces.glb --manifest pieces.json 2>/dev/null ||
  echo "fracture failed"
shot pieces.glb --screenshot p0.png -v 2>log.txt || { echo "pieces failed"; cat log.txt; }
grep -o 'pieces.glb: [0-9]* pieces' log.txt | sed 's/[0-9][0-9]* pieces/N pieces/'
shot pieces.glb --time 1 --screenshot p1.png || echo "pieces failed"
shot pieces.json --time 1 --screenshot m1.png || echo "manifest failed"
echo "pieces move: $(differ p0.png p1.png)"
echo "manifest opens the same pieces: $(differ p1.png m1.png)"
shot slab.obj lib/pattern.json --object 1 --screenshot second.png || echo "two files failed"
echo "--object 1 shows the pattern: $(differ pattern.png second.png)"
# A stage file is drawn flat: crack paths as lines (grow.json written here).
cat >grow.json <<'JSON'
{"format": "crackkit.grow", "version": 1, "generator": "hand 1", "grid": [33, 33],
 "cracks": [{"id": 0, "path": [[16, 16], [17, 15], [18, 14], [20, 12], [24, 8]]},
            {"id": 1, "path": [[16, 16], [15, 17], [12, 22], [8, 28]]}]}
JSON
shot grow.json --screenshot grow.png -v 2>log.txt || { echo "grow failed"; cat log.txt; }
grep -o 'grow.json: crackkit.grow, [0-9]* segments' log.txt
echo "flat view differs from the pattern view: $(differ grow.png pattern.png)"
