# A GROW.json that does not exist: exit 1.
:
cracklayer nothere.json -o out.json
rc=$?
[ -e out.json ] && echo "output file left behind"
ls .*.tmp* 2>/dev/null && echo "temporary file left behind"
exit $rc
