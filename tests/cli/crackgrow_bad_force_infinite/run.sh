# An infinite force: exit 2.
cp "$DATA/textures/fig35.png" .
crackgrow fig35.png -o out.json --force inf
rc=$?
[ -e out.json ] && echo "output file left behind"
ls .*.tmp* 2>/dev/null && echo "temporary file left behind"
exit $rc
