# --texture finds a texture that moved (same bytes); GROW.json from stdin needs it.
cp "$DATA/textures/fbm.png" .
crackgrow fbm.png -o g.json --grid 129x129
mkdir moved && mv fbm.png moved/
cracklayer g.json -o a.json --texture moved/fbm.png && echo "moved texture ok"
cracklayer - -o b.json --texture moved/fbm.png <g.json && echo "stdin ok"
python3 -c '
import json
a, b = json.load(open("a.json")), json.load(open("b.json"))
print(a["parameters"]["texture"], b["grow"]["path"], a["layers"] == b["layers"])'
