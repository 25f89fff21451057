# A real PSLG.json (crackgrow + cracklayer + crackenclose, small grid), then
# every bad variant of it, and files of other tools.
set -e
source "$SRC/tests/bad/common.sh"
good_inputs pslg
foreign_files scene.json
head -c 900 pslg.json > truncated.json
python3 - <<'P'
import json
g = json.load(open("pslg.json"))
def var(name, f):
    d = json.loads(json.dumps(g)); f(d)
    open(name, "w").write(json.dumps(d, indent=2, sort_keys=True) + "\n")
L0 = lambda d: d["layers"][0]
var("newer.json", lambda d: d.update(version=2))
var("no_layers.json", lambda d: d.pop("layers"))
var("no_vertices.json", lambda d: L0(d).pop("vertices"))
var("edges_string.json", lambda d: L0(d).update(edges="0-1"))
var("vertex_string.json", lambda d: L0(d)["vertices"].__setitem__(0, "16,16"))
var("edge_index.json", lambda d: L0(d)["edges"].append([0, 9999]))
var("edge_zero_length.json", lambda d: L0(d)["edges"].append([3, 3]))
var("edges_none.json", lambda d: L0(d).update(edges=[]))
var("edge_duplicate.json", lambda d: L0(d)["edges"].append(list(L0(d)["edges"][0])))
def crossing(d):
    # An edge from the first vertex to the far corner of the bounding box crosses the cracks.
    L = L0(d); vs = L["vertices"]
    far = max(range(len(vs)), key=lambda i: (vs[i][0] - vs[0][0]) ** 2 + (vs[i][1] - vs[0][1]) ** 2)
    L["edges"].append([0, far])
var("edge_crossing.json", crossing)
var("chain_unknown.json", lambda d: L0(d)["edges"][0].__setitem__(2, 9999))
var("chain_twice.json", lambda d: d["chains"].append(dict(d["chains"][0])))
var("depth_order.json", lambda d: d["layers"][1].update(depth=0.0) if len(d["layers"]) > 1 else None)
var("vertex_huge.json", lambda d: L0(d)["vertices"].__setitem__(1, [1e300, -1e300]))
var("grid_huge.json", lambda d: d.update(grid=[2000000000, 2000000000]))
var("depth_zero.json", lambda d: d.update(depth=0.0))
open("number_overflow.json", "w").write(open("pslg.json").read().replace('16.0', '1e999', 1))
P
