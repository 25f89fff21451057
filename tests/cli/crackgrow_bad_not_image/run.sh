# A file that is no image: exit 1.
echo "not an image" >text.png
crackgrow text.png -o out.json
rc=$?
[ -e out.json ] && echo "output file left behind"
ls .*.tmp* 2>/dev/null && echo "temporary file left behind"
exit $rc
