# A material value out of range: exit 1, the field named.
cp "$DATA/textures/fig35.png" .; sed "s/\"floor\": 0.08/\"floor\": 3/" "$DATA/materials/glass.json" >glass3.json
crackgrow fig35.png -o out.json --material ./glass3.json
rc=$?
[ -e out.json ] && echo "output file left behind"
ls .*.tmp* 2>/dev/null && echo "temporary file left behind"
exit $rc
