# Bullet's rigid bodies, seen through --save-scene: the slab, cracked from
# above and held a quarter of its width over the ground (--drop 0.25), after
# 6 s: every body asleep, none below the ground, none hanging in the air
# (the uncracked rest fell too); with --anchor-rest the rest stays where it
# was (one fixed body) and the same run twice writes the same bytes.
source "$SRC/tests/cli/crackview_lib.sh"
make_slab slab.obj
make_pattern lib 4
check() { python3 "$SRC/tests/cli/crackview_physics/scene_check.py" "$1" "$SRC/tests/gltf"; }
shot slab.obj --library lib/library.json --impact 0.1,0.05,0 --crack --time 6 --save-scene fall.glb \
  --screenshot fall.png || echo "crackview failed"
check fall.glb
shot slab.obj --library lib/library.json --impact 0.1,0.05,0 --crack --time 6 --anchor-rest --save-scene held.glb \
  --screenshot held.png || echo "crackview failed"
check held.glb
shot slab.obj --library lib/library.json --impact 0.1,0.05,0 --crack --time 6 --anchor-rest --save-scene held2.gltf \
  --screenshot held2.png || echo "crackview failed"
shot slab.obj --library lib/library.json --impact 0.1,0.05,0 --crack --time 6 --anchor-rest --save-scene held3.gltf \
  --screenshot held3.png || echo "crackview failed"
cmp -s held2.gltf held3.gltf && echo "same scene twice" || echo "the scene differs from run to run"
# Usage errors: no pieces to save, or not a glTF name; nothing written.
shot slab.obj --save-scene none.glb --screenshot none.png 2>err.txt
echo "no pieces: exit $? $(sed -n 's/^crackview: error: //p' err.txt)"
shot slab.obj --library lib/library.json --impact 0.1,0.05,0 --crack --save-scene scene.obj --screenshot x.png 2>err.txt
echo "obj: exit $? $(sed -n 's/^crackview: error: //p' err.txt)"
for f in none.glb scene.obj x.png none.png; do [ -e "$f" ] && echo "$f was written"; done
true
