# A texture that does not exist: exit 1, named.
:
crackgrow nothere.png -o out.json
rc=$?
[ -e out.json ] && echo "output file left behind"
ls .*.tmp* 2>/dev/null && echo "temporary file left behind"
exit $rc
