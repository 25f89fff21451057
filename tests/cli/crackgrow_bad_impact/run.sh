# An impact outside [0,1]^2: exit 2.
cp "$DATA/textures/fig35.png" .
crackgrow fig35.png -o out.json --impact 1.5,0.5
rc=$?
[ -e out.json ] && echo "output file left behind"
ls .*.tmp* 2>/dev/null && echo "temporary file left behind"
exit $rc
