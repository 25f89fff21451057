# Wireframe differs from shaded; hiding the panel changes the right side only
# (the viewport grows), the pattern preview can be hidden.
source "$SRC/tests/cli/crackview_lib.sh"
shot --slab 24 --screenshot shaded.png || echo "crackview failed"
shot --slab 24 --wireframe --screenshot wire.png || echo "crackview failed"
shot --slab 24 --hide-panel --screenshot nopanel.png || echo "crackview failed"
echo "wireframe vs shaded: $(differ shaded.png wire.png)"
echo "no panel vs panel: $(differ shaded.png nopanel.png)"
echo "slab visible: $(gt "$(bright shaded.png)" 0.02)"
