# The default chain never fails on a valid texture (issue 17, part 6):
# crackgrow -> cracklayer -> crackenclose -> crackvolumize -> crackmesh, every
# tool with its default options (only the texture, the impact, the seed and
# the force vary), over generated textures (noise, stripes, dots, flat,
# extreme contrast, all black, all white: make_textures.py), impacts at the
# centre, the four quadrants and near the border and corners, several seeds
# and forces. Every chain must succeed, and its result must hold: the cells
# of every layer tile the enclosed area (areas sum to it; every chain side is
# used by one cell, and a chain's two sides are two different cells or a cell
# and the outside, matching `across`), and every volume in the OBJ is a
# closed, consistently oriented 2-manifold with positive volume, one per cell.
# Fallbacks (crackenclose's warning, PSLG mode) are allowed and counted on
# stderr; two runs of one chain give the same bytes. Two chains at a time.
python3 "$SRC/tests/cli/chain_sweep/make_textures.py" .
IMPACTS="0.5,0.5 0.25,0.25 0.75,0.25 0.25,0.75 0.75,0.75 0.02,0.5 0.5,0.99 0.98,0.02 0.01,0.99"
chain() {  # chain DIR TEXTURE IMPACT SEED FORCE
  local d=$1
  mkdir -p "$d"
  { crackgrow "$2.tga" -o "$d/grow.json" --impact "$3" --seed "$4" --force "$5" &&
    cracklayer "$d/grow.json" -o "$d/layers.json" &&
    crackenclose "$d/layers.json" -o "$d/pslg.json" &&
    crackvolumize "$d/pslg.json" -o "$d/cells.json" &&
    crackmesh "$d/cells.json" -o "$d/pattern.obj"; } 2>"$d/err" || echo "FAILED $2 impact $3 seed $4 force $5: $(grep error "$d/err" | head -n1)"
}
n=0
jobs_list=()
for t in noise stripes dots flat contrast black white; do
  for imp in $IMPACTS; do
    n=$((n + 1))
    seed=$(( (n * 7) % 11 + 1 )); force=$(echo "0.5 1 2 4" | cut -d' ' -f$(( n % 4 + 1 )))
    jobs_list+=("c$n $t $imp $seed $force")
  done
done
# Two at a time (CI has 2 cores).
for ((k = 0; k < ${#jobs_list[@]}; k += 2)); do
  chain ${jobs_list[k]} &
  [ $((k + 1)) -lt ${#jobs_list[@]} ] && chain ${jobs_list[k+1]} &
  wait
done
echo "chains: ${#jobs_list[@]}"
# The same chain twice gives the same bytes.
chain again ${jobs_list[3]#c4 }
for f in grow.json layers.json pslg.json cells.json pattern.obj pattern.json; do cmp -s c4/$f again/$f || echo "$f differs between two runs"; done
python3 - "${#jobs_list[@]}" <<'P'
import json, sys
from collections import Counter
n = int(sys.argv[1])
bad, modes, walls, cells_total = 0, Counter(), Counter(), 0
def fail(d, msg):
    global bad
    bad += 1
    print(f"BAD {d}: {msg}")
for k in range(1, n + 1):
    d = f"c{k}"
    try:
        c = json.load(open(f"{d}/cells.json")); p = json.load(open(f"{d}/pattern.json"))
        pslg = json.load(open(f"{d}/pslg.json"))
    except OSError:
        continue  # already reported as FAILED
    modes[pslg["pattern"]["mode"]] += 1
    walls[p["walls"]] += 1
    cells = c["cells"]; cells_total += len(cells)
    if not cells: fail(d, "no cells")
    for L in c["layers"]:
        s = sum(L["areas"])
        if abs(s - L["enclosed_area"]) > 1e-9 * max(1.0, L["enclosed_area"]):
            fail(d, f"layer {L['index']}: cell areas sum to {s}, enclosed {L['enclosed_area']}")
        if min(L["areas"]) <= 0: fail(d, f"layer {L['index']}: a cell of area {min(L['areas'])}")
    # Every chain side belongs to one cell; the two sides of a chain are two
    # different cells, or one cell with the outside across.
    side = {}
    for cell in cells:
        rings = [(cell["outer"], cell["across"])] + list(zip(cell["holes"], cell["holes_across"]))
        for ring, across in rings:
            for (ch, dr), ac in zip(ring, across):
                if (ch, dr) in side: fail(d, f"chain {ch} side {dr} in cells {side[(ch, dr)][0]} and {cell['id']}")
                side[(ch, dr)] = (cell["id"], ac)
    for (ch, dr), (cid, ac) in side.items():
        other = side.get((ch, -dr))
        if other is None:
            if ac != -1: fail(d, f"chain {ch}: cell {cid} says cell {ac} is across, which does not use it")
        elif other[0] != ac or other[0] == cid:
            fail(d, f"chain {ch}: cells {cid} and {other[0]} disagree (across {ac})")
    # The OBJ: one object per cell, each closed, oriented, of positive volume.
    vs, objs, cur = [], {}, None
    for line in open(f"{d}/pattern.obj"):
        if line.startswith("v "): vs.append(tuple(map(float, line.split()[1:4])))
        elif line.startswith("o "): cur = line.split()[1]; objs[cur] = []
        elif line.startswith("f "): objs[cur].append([int(x.split("/")[0]) - 1 for x in line.split()[1:]])
    if len(objs) != len(cells): fail(d, f"{len(objs)} volumes for {len(cells)} cells")
    for name, tris in objs.items():
        e = Counter()
        vol = 0.0
        for a, b, cc in tris:
            e[(a, b)] += 1; e[(b, cc)] += 1; e[(cc, a)] += 1
            (x1, y1, z1), (x2, y2, z2), (x3, y3, z3) = vs[a], vs[b], vs[cc]
            vol += (x1 * (y2 * z3 - y3 * z2) - x2 * (y1 * z3 - y3 * z1) + x3 * (y1 * z2 - y2 * z1)) / 6
        if any(m != 1 or e[(b, a)] != 1 for (a, b), m in e.items()):
            fail(d, f"{name} is not a closed, consistently oriented 2-manifold"); continue
        if vol <= 0: fail(d, f"{name} has volume {vol}")
print(f"checked: {bad} bad results")
print(f"cells closed and tiling in every pattern: {bad == 0}", file=sys.stdout)
print(f"modes {dict(sorted(modes.items()))} walls {dict(sorted(walls.items()))} cells {cells_total}", file=sys.stderr)
P
echo done
