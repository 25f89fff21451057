# 16-bit greyscale, RGBA (strength from alpha), --channel and --invert.
cp "$DATA/textures/fbm16.png" "$DATA/textures/flat2.png" .
crackgrow fbm16.png -o a.json --grid 65x65 && echo "16-bit ok"
crackgrow flat2.png -o b.json --grid 65x65 && echo "rgba ok"
crackgrow flat2.png -o c.json --grid 65x65 --channel luma --invert && echo "luma inverted ok"
python3 -c '
import json
for f in "abc": t = json.load(open(f + ".json"))["texture"]; print(f, t["channel"], t["invert"], t["size"])'
