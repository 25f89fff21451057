# An unknown material name: exit 2, the built-in names listed.
cp "$DATA/textures/fig35.png" .
crackgrow fig35.png -o out.json --material rubber
rc=$?
[ -e out.json ] && echo "output file left behind"
ls .*.tmp* 2>/dev/null && echo "temporary file left behind"
exit $rc
