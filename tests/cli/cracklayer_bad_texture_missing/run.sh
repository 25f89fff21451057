# The texture GROW.json names is gone: exit 1.
cp "$DATA/textures/fig35.png" .; crackgrow fig35.png -o g.json --grid 65x65; rm fig35.png
cracklayer g.json -o out.json
rc=$?
[ -e out.json ] && echo "output file left behind"
ls .*.tmp* 2>/dev/null && echo "temporary file left behind"
exit $rc
