# A hand-edited path that jumps: exit 1, crack and nodes named.
cp "$DATA/textures/fig35.png" .; crackgrow fig35.png -o g.json --grid 65x65; python3 -c "
import json; d = json.load(open(\"g.json\")); d[\"cracks\"][0][\"path\"][1] = [60, 3]; json.dump(d, open(\"t.json\", \"w\"))"
cracklayer t.json -o out.json
rc=$?
[ -e out.json ] && echo "output file left behind"
ls .*.tmp* 2>/dev/null && echo "temporary file left behind"
exit $rc
