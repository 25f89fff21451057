# Bad input in headless mode: exit 1 with the message, no PNG written.
source "$SRC/tests/cli/crackview_lib.sh"
printf 'not a mesh\n' >broken.obj
printf '{"format": "crackkit.unknown", "version": 1}\n' >odd.json
printf '{"no": "format"}\n' >plain.json
printf 'hello\n' >notes.txt
for f in missing.obj broken.obj odd.json plain.json notes.txt; do
  shot "$f" --screenshot out.png 2>err.txt
  echo "$f: exit $? $(grep -c 'crackview: error: ' err.txt) error line(s)"
  [ -e out.png ] && echo "  out.png was written"
  sed -n 's/^crackview: error: //p' err.txt | sed "s|$PWD/||g"
done
xvfb-run -a -s "-screen 0 1280x720x24" crackview --size 10x10 --screenshot out.png 2>err.txt
echo "bad size: exit $?"
sed -n 's/^crackview: error: //p' err.txt
make_slab slab.obj
# In a window a bad file opens nothing, says why, and the window stays usable
# (here: it renders its frames and exits 0).
# (Sanitized runs: without the leak check, as shot runs the viewer: the
# Mesa driver's allocations outlive its dlclose, where no suppression can
# name it.)
[ "${CRACKKIT_SANITIZED:-}" = 1 ] && leaks=detect_leaks=0 || leaks=
ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}$leaks" \
  xvfb-run -a -s "-screen 0 1280x720x24" sh -c 'crackview missing.obj slab.obj --frames 5; echo $? >.rc' 2>err.txt
echo "window with a missing file: exit $(cat .rc) $(grep -c 'crackview: error: missing.obj: cannot open' err.txt) error line(s)"
shot slab.obj --library missing.json --screenshot out.png 2>err.txt
echo "missing library: exit $?"
[ -e out.png ] && echo "  out.png was written"
true
