# --layers 1: one layer, the grown pattern itself (straight walls), no links.
cp "$DATA/textures/radial.png" .
crackgrow radial.png -o g.json --grid 129x129
cracklayer g.json -o l.json --layers 1
python3 -c '
import json
d, g = json.load(open("l.json")), json.load(open("g.json"))
print(len(d["layers"]), d["layers"][0]["depth"], d["layers"][0]["mip"], len(d["links"]), d["layers"][0]["cracks"] == g["cracks"])'
