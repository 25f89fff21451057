# A 1x1 image: exit 1, too small to grow on.
: # in/one.png is copied in
crackgrow one.png -o out.json
rc=$?
[ -e out.json ] && echo "output file left behind"
ls .*.tmp* 2>/dev/null && echo "temporary file left behind"
exit $rc
