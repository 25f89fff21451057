# A malformed material file: exit 1.
cp "$DATA/textures/fig35.png" .; printf "{\"format\": \"crackkit.material\", \"version\": 1,\n" >broken.json
crackgrow fig35.png -o out.json --material broken.json
rc=$?
[ -e out.json ] && echo "output file left behind"
ls .*.tmp* 2>/dev/null && echo "temporary file left behind"
exit $rc
