# Crack in headless mode: a slab with a hand-made 4x4 pattern library. The
# impact shows the pattern; --crack --time 0.5 fractures in-process and
# advances the simulation: the picture differs from the intact one and the
# pieces have moved apart (the count crackview reports with -v). The same
# crack twice gives the same picture (fixed time step).
source "$SRC/tests/cli/crackview_lib.sh"
make_slab slab.obj
make_pattern lib 4
shot slab.obj --screenshot before.png || echo "crackview failed"
shot slab.obj --library lib/library.json --impact 0,0.05,0 --screenshot preview.png || echo "crackview failed"
shot slab.obj --library lib/library.json --impact 0,0.05,0 --crack --time 0.5 --screenshot after.png -v 2>log.txt ||
  { echo "crackview failed"; cat log.txt; }
shot slab.obj --library lib/library.json --impact 0,0.05,0 --crack --time 0.5 --screenshot after2.png ||
  echo "crackview failed"
echo "preview differs from before: $(differ before.png preview.png)"
echo "after differs from before: $(differ before.png after.png)"
echo "after twice: $(differ after.png after2.png)"
line=$(grep -o 't = [0-9.]* s: [0-9]* pieces, [0-9]* moved' log.txt)
echo "$line" | awk '{ printf "t = %s s, pieces > 4: %s, moved > 4: %s\n", $3, ($5 > 4 ? "yes" : "no " $5), ($7 > 4 ? "yes" : "no " $7) }'
# A click in the middle of the viewport hits the slab (the ray pick) and
# shows the same preview as the impact there; a click on the sky hits nothing.
shot slab.obj --library lib/library.json --click 490,360 --screenshot click.png -v 2>log.txt ||
  { echo "click failed"; cat log.txt; }
grep -o 'impact at ([-0-9.]*, 0.050000, [-0-9.]*): pattern grid/glass' log.txt | sed 's/([^,]*,/(X,/; s/, [-0-9.]*)/, Z)/'
echo "click preview differs from before: $(differ before.png click.png)"
shot slab.obj --library lib/library.json --click 490,20 --screenshot sky.png 2>err.txt
echo "click on the sky: exit $? $(sed -n 's/^crackview: error: //p' err.txt)"
[ -e sky.png ] && echo "sky.png was written"
# The impact must be on the object: far from it, exit 1 and no picture.
shot slab.obj --library lib/library.json --impact 0,5,0 --crack --screenshot miss.png 2>/dev/null
echo "far impact exit $?"
[ -e miss.png ] && echo "miss.png was written"
# --crack needs a library: usage error.
shot slab.obj --impact 0,0.05,0 --crack --screenshot nolib.png 2>/dev/null
echo "no library exit $?"
true
