# A file that is not JSON: exit 1.
echo "hello" >g.json
cracklayer g.json -o out.json
rc=$?
[ -e out.json ] && echo "output file left behind"
ls .*.tmp* 2>/dev/null && echo "temporary file left behind"
exit $rc
