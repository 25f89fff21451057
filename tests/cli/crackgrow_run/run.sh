# A default run on fig 3.5's texture: GROW.json and the debug PNG are written,
# the bytes repeat, the texture is referenced relatively with its sha256.
cp "$DATA/textures/fig35.png" .
crackgrow fig35.png -o a.json --debug-png a.png || echo "exit $?"
crackgrow fig35.png -o b.json || echo "exit $?"
cmp -s a.json b.json && echo "same bytes"
[ -s a.png ] && echo "debug png written"
python3 - <<'PY'
import json, hashlib
d = json.load(open("a.json"))
print(d["format"], d["version"], d["generator"].split()[0])
print("grid", d["grid"], "impact", d["impact"], "crush", d["crush"])
print("texture", d["texture"]["path"], d["texture"]["sha256"] == hashlib.sha256(open("fig35.png", "rb").read()).hexdigest())
print("parameters", sorted(d["parameters"]))
print("roots", sum(c["kind"] == "root" for c in d["cracks"]))
ok = all(c["path"][0] == c["start"] and c["end"] in ("edge", "collision", "exhausted") for c in d["cracks"])
print("every crack starts at start and has an end reason:", ok)
for c in d["cracks"]:
    if c["junction"]:
        t = d["cracks"][c["junction"]["crack"]]
        assert t["path"][c["junction"]["node"]] == c["path"][-1], c["id"]
print("junctions point at real nodes")
PY
