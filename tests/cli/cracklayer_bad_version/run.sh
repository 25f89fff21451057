# A GROW.json of a newer version: exit 1.
cp "$DATA/textures/fig35.png" .; crackgrow fig35.png -o g.json --grid 65x65; sed "s/\"version\": 1/\"version\": 2/" g.json >v.json
cracklayer v.json -o out.json
rc=$?
[ -e out.json ] && echo "output file left behind"
ls .*.tmp* 2>/dev/null && echo "temporary file left behind"
exit $rc
