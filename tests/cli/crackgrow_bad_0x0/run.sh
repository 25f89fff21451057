# A PNG claiming 0x0 pixels: exit 1, one error line (libpng's own print is muted).
: # in/zero.png is copied in
crackgrow zero.png -o out.json
rc=$?
[ -e out.json ] && echo "output file left behind"
ls .*.tmp* 2>/dev/null && echo "temporary file left behind"
exit $rc
