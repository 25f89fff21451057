# --impact-px picks the impact in texture pixels; a non-square grid; stdout.
cp "$DATA/textures/fbm.png" .
crackgrow fbm.png -o - --impact-px 64,191.25 --grid 129x65 --material stone | python3 -c '
import json, sys
d = json.load(sys.stdin)
print("impact_uv", d["impact_uv"], "impact", d["impact"], "grid", d["grid"], "material", d["material"]["name"])'
