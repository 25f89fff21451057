# crackview --grow: the impact's pattern grown for it on the plate's strength
# texture (no library), then Crack and 10 s of simulation: the scene checks of
# crackview_physics (asleep, above the ground, supported), the same bytes
# twice; with a library too, a usage error and no picture.
source "$SRC/tests/cli/crackview_lib.sh"
check() { python3 "$SRC/tests/cli/crackview_physics/scene_check.py" "$1" "$SRC/tests/gltf"; }
plate=$DATA/meshes/plate.obj
for k in 1 2; do
  shot "$plate" --grow "$DATA/textures/plate.png" --impact 0.2,0.1,0.1 --crack --time 10 --save-scene grown$k.glb \
    --screenshot grown$k.png || echo "crackview failed"
done
check grown1.glb
cmp -s grown1.glb grown2.glb && echo "same scene twice" || echo "the scene differs from run to run"
shot "$plate" --grow "$DATA/textures/plate.png" --library lib.json --impact 0.2,0.1,0.1 --screenshot x.png 2>err.txt
echo "with a library: exit $? $(sed -n 's/^crackview: error: //p' err.txt)"
[ -e x.png ] && echo "x.png was written"
true
