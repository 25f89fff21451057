# A grid under 3x3: exit 2.
cp "$DATA/textures/fig35.png" .
crackgrow fig35.png -o out.json --grid 2x2
rc=$?
[ -e out.json ] && echo "output file left behind"
ls .*.tmp* 2>/dev/null && echo "temporary file left behind"
exit $rc
