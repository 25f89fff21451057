# --impact-radius crushes a disc: recorded in grid units, no crack inside it,
# roots start on its rim.
cp "$DATA/textures/plate.png" .
crackgrow plate.png -o g.json --grid 201x201 --impact 0.4,0.6 --impact-radius 0.05 --roots 10 --debug-png g.png
python3 - <<'PY'
import json, math
d = json.load(open("g.json"))
c = d["crush"]; print("crush", c, "impact", d["impact"])
r = [math.dist(p, c["centre"]) for k in d["cracks"] for p in k["path"]]
print("closest crack node", min(r) >= c["radius"] + 0.5)
starts = [math.dist(k["start"], c["centre"]) for k in d["cracks"] if k["kind"] == "root"]
print(len(starts), "roots on the rim", all(c["radius"] + 0.5 <= s <= c["radius"] + 1.5 for s in starts))
PY
