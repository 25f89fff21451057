# A junction that points at the wrong node: exit 1.
cp "$DATA/textures/fig35.png" .; crackgrow fig35.png -o g.json --grid 65x65; python3 -c "
import json; d = json.load(open(\"g.json\"))
c = next(c for c in d[\"cracks\"] if c[\"junction\"]); c[\"junction\"][\"node\"] = 0
json.dump(d, open(\"t.json\", \"w\"))"
cracklayer t.json -o out.json
rc=$?
[ -e out.json ] && echo "output file left behind"
ls .*.tmp* 2>/dev/null && echo "temporary file left behind"
exit $rc
