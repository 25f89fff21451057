# A grid beyond the memory limit: exit 2, the limit named.
cp "$DATA/textures/fig35.png" .
crackgrow fig35.png -o out.json --grid 5000x5000
rc=$?
[ -e out.json ] && echo "output file left behind"
ls .*.tmp* 2>/dev/null && echo "temporary file left behind"
exit $rc
