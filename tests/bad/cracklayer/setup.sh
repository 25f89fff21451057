# A real GROW.json (crackgrow on a bundled texture, small grid), then every bad
# variant of it, and files of other tools.
set -e
source "$SRC/tests/bad/common.sh"
good_inputs grow
foreign_files scene.json
head -c 700 grow.json > truncated.json
python3 - <<'P'
import json
g = json.load(open("grow.json"))
def put(name, d):
    open(name, "w").write(json.dumps(d, indent=2, sort_keys=True) + "\n")
def var(name, f):
    d = json.loads(json.dumps(g)); f(d); put(name, d)
var("wrong_format.json", lambda d: d.update(format="crackkit.layers"))
var("newer.json", lambda d: d.update(version=2))
var("no_version.json", lambda d: d.pop("version"))
var("no_cracks.json", lambda d: d.pop("cracks"))
var("no_path.json", lambda d: d["cracks"][1].pop("path"))
var("path_string.json", lambda d: d["cracks"][1].update(path="[[1,2],[2,3]]"))
var("grid_string.json", lambda d: d.update(grid="33x33"))
var("grid_huge.json", lambda d: d.update(grid=[1e30, 33]))
var("grid_negative.json", lambda d: d.update(grid=[-33, 33]))
var("node_outside.json", lambda d: d["cracks"][0]["path"].append([99, 3]))
def jump(d):
    p = d["cracks"][0]["path"]; p[1] = [p[0][0] + 5, p[0][1]]
var("path_jump.json", jump)
def revisit(d):
    p = d["cracks"][0]["path"]; p.append(p[-2])
var("path_revisit.json", revisit)
def bad_junction(d):
    for c in d["cracks"]:
        if c["junction"]: c["junction"]["crack"] = 999; break
var("junction_missing.json", bad_junction)
def cross(d):
    # Two cracks of two nodes that cross diagonally in the middle of the grid, where nothing else is.
    d["cracks"] = [{"id": 0, "kind": "root", "parent": None, "start": [2, 2], "path": [[2, 2], [3, 3]], "end": "exhausted", "junction": None, "force": 1.0},
                   {"id": 1, "kind": "root", "parent": None, "start": [3, 2], "path": [[3, 2], [2, 3]], "end": "exhausted", "junction": None, "force": 1.0}]
var("crossing.json", cross)
var("parent_cycle.json", lambda d: d["cracks"][0].update(kind="branch", parent=0))
var("id_duplicate.json", lambda d: d["cracks"][1].update(id=0))
var("texture_sha.json", lambda d: d["texture"].update(sha256="0" * 64))
var("texture_gone.json", lambda d: d["texture"].update(path="nothere.png"))
open("huge_number.json", "w").write(open("grow.json").read().replace('"force": 1.0', '"force": 1e999', 1))
P
