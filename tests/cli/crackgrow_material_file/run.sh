# A material given as a file: every field is taken from it and recorded.
cp "$DATA/textures/fig35.png" "$DATA/materials/stone.json" .
sed -e 's/"name": "stone"/"name": "granite"/' -e 's/"cost": 2.0/"cost": 9.0/' stone.json >granite.json
crackgrow fig35.png -o g.json --material ./granite.json
crackgrow fig35.png -o s.json --material stone
python3 -c '
import json
g, s = json.load(open("g.json")), json.load(open("s.json"))
print(g["material"]["name"], g["material"]["cost"], g["parameters"]["material"])
print("granite shorter than stone:", g["stats"]["length"] < s["stats"]["length"])'
