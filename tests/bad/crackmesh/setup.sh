# A real CELLS.json and PATTERN.json (the stages before, small grid), then
# every bad variant of the cells, and files of other tools.
set -e
source "$SRC/tests/bad/common.sh"
good_inputs pattern
foreign_files scene.json
head -c 900 cells.json > truncated.json
python3 - <<'P'
import json
g = json.load(open("cells.json"))
def var(name, f):
    d = json.loads(json.dumps(g)); f(d)
    open(name, "w").write(json.dumps(d, indent=2, sort_keys=True) + "\n")
var("newer.json", lambda d: d.update(version=3))
var("no_cells.json", lambda d: d.pop("cells"))
var("outer_string.json", lambda d: d["cells"][0].update(outer="ring"))
var("outer_chain.json", lambda d: d["cells"][0]["outer"].__setitem__(0, [99999, 1]))
var("outer_empty.json", lambda d: d["cells"][0].update(outer=[]))
var("layer_chains_short.json", lambda d: d["layers"][1]["chains"].pop())
var("layers_none.json", lambda d: d.update(layers=[]))
var("cell_id_twice.json", lambda d: d["cells"][1].update(id=d["cells"][0]["id"]))
var("neighbour_unknown.json", lambda d: d["cells"][0]["neighbours"].append(4242))
var("chain_point_huge.json", lambda d: d["layers"][0]["chains"][0].__setitem__(1, [1e300, 1e300]))
var("depth_zero.json", lambda d: d.update(depth=0.0))
open("number_overflow.json", "w").write(open("cells.json").read().replace('16.0', '1e999', 1))
P
