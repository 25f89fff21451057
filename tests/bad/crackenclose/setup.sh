# A real LAYERS.json (crackgrow + cracklayer on a bundled texture, small grid),
# then every bad variant of it, and files of other tools.
set -e
source "$SRC/tests/bad/common.sh"
good_inputs layers
foreign_files scene.json
head -c 900 layers.json > truncated.json
python3 - <<'P'
import json
g = json.load(open("layers.json"))
def var(name, f):
    d = json.loads(json.dumps(g)); f(d)
    open(name, "w").write(json.dumps(d, indent=2, sort_keys=True) + "\n")
var("newer.json", lambda d: d.update(version=9))
var("no_layers.json", lambda d: d.pop("layers"))
var("layers_empty.json", lambda d: d.update(layers=[]))
var("cracks_string.json", lambda d: d["layers"][0].update(cracks="none"))
var("node_outside.json", lambda d: d["layers"][1]["cracks"][0]["path"].append([500, 500]))
var("layer_lost_crack.json", lambda d: d["layers"][1]["cracks"].pop())
def cross(d):
    # Layer 1: the first crack's first step replaced by a diagonal that crosses another crack's step.
    for L in d["layers"]:
        L["cracks"] = [{"id": 0, "kind": "root", "parent": None, "start": [2, 2], "path": [[2, 2], [3, 3]], "end": "exhausted", "junction": None, "force": 1.0},
                       {"id": 1, "kind": "root", "parent": None, "start": [3, 2], "path": [[3, 2], [2, 3]], "end": "exhausted", "junction": None, "force": 1.0}]
var("crossing.json", cross)
var("grid_huge.json", lambda d: d.update(grid=[100000000, 100000000]))
var("depth_negative.json", lambda d: d.update(depth=-1.0))
var("impact_outside.json", lambda d: d.update(impact=[-5, 3]))
open("number_overflow.json", "w").write(open("layers.json").read().replace('"depth": 0.0', '"depth": -1e999', 1))
P
