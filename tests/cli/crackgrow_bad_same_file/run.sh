# Writing over the input: exit 2, the input untouched.
cp "$DATA/textures/fig35.png" out.json
crackgrow out.json -o out.json; rc=$?; cmp -s out.json "$DATA/textures/fig35.png" && echo "input untouched"; rm -f out.json; (exit $rc)
rc=$?
[ -e out.json ] && echo "output file left behind"
ls .*.tmp* 2>/dev/null && echo "temporary file left behind"
exit $rc
