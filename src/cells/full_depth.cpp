// Walls through every layer (docs/crackmesh.md, "Lofted walls"): where two
// lofted walls of one volume cross between two levels, the chains that made
// them keep, in the deeper layer, the route they had one layer up.
//
// Why walls cross although every layer is planar: each layer's graph is an
// isotopy of the layer above's (cracklayer re-routes an edge only across a
// region free of the rest of the graph, and simplify_chains shortcuts the
// same way), but a wall is the ruled strip between a chain's two routes,
// stitched by arc length. Where a route swings far (a hook smoothed away one
// layer down, a join routed afresh on a coarser mip level, a shortcut at the
// deeper layer's coarser tolerance) the strip's rulings leave the region
// between the two routes and pass through a neighbour's strip.
//
// Why keeping the route above is safe: the swap of a chain's route in layer
// k + 1 for its route in layer k is taken only when the loop the two routes
// close holds no vertex of any other chain of layer k + 1 and the new route
// meets no other edge there but at its own ends (the test simplify_chains
// makes, exact predicates). Layer k + 1 then keeps its planar embedding and
// its cells, and the chain's wall between k and k + 1 is vertical: its strip
// is the quad band over one polyline, which no other wall of the two cells
// beside it can pierce without crossing that polyline in one of the layers.
#include <algorithm>
#include <set>
#include <utility>

#include "crackkit/cells.hpp"
#include "crackkit/crackmesh.hpp"

namespace crackkit {

namespace {

bool same_points(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (a[i].x != b[i].x || a[i].y != b[i].y) return false;
  return true;
}

// The chains of layer `to`, outside `group`, in the way of chain c taking
// the route `route` there: an edge of theirs meets the new route but at its
// ends, or a vertex of theirs lies in the loop the old and new routes close.
// None: the swap keeps the layer's planar graph (the same cells).
void blockers(const CellsDoc& d, size_t c, size_t to, const std::vector<Vec2>& route, const std::vector<char>& group,
              std::vector<size_t>& out) {
  const auto& chains = d.layers[to].chain_points;
  const std::vector<Vec2>& old = chains[c];
  std::vector<Vec2> loop(route.begin(), route.end());
  loop.insert(loop.end(), old.rbegin() + 1, old.rend() - 1);
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (Vec2 p : loop) x0 = std::min(x0, p.x), y0 = std::min(y0, p.y), x1 = std::max(x1, p.x), y1 = std::max(y1, p.y);
  auto near = [&](Vec2 p) { return p.x >= x0 && p.x <= x1 && p.y >= y0 && p.y <= y1; };
  auto is_end = [&](Vec2 p) {
    return (p.x == route.front().x && p.y == route.front().y) || (p.x == route.back().x && p.y == route.back().y);
  };
  for (size_t e = 0; e < chains.size(); ++e) {
    if (group[e]) continue;
    const auto& Q = chains[e];
    bool in_way = false;
    for (size_t k = 0; k < Q.size() && !in_way; ++k) {
      if (!is_end(Q[k]) && near(Q[k]) && cells::winding(loop.data(), loop.size(), Q[k]) != 0) in_way = true;
      if (in_way || k + 1 == Q.size() || std::max(Q[k].x, Q[k + 1].x) < x0 || std::min(Q[k].x, Q[k + 1].x) > x1 ||
          std::max(Q[k].y, Q[k + 1].y) < y0 || std::min(Q[k].y, Q[k + 1].y) > y1)
        continue;  // the loop's box holds both routes
      for (size_t i = 0; i + 1 < route.size() && !in_way; ++i)
        in_way = cells::edges_conflict(route[i], route[i + 1], Q[k], Q[k + 1]);
    }
    if (in_way) out.push_back(e);
  }
}

// The smallest group of chains, c first and then every chain in the way,
// that can take their routes of layer `below - 1` in layer `below` together.
// It always exists: all chains together give layer below - 1 again, planar.
std::vector<size_t> swap_group(const CellsDoc& d, size_t c, size_t below) {
  std::vector<char> in(d.chains.size(), 0);
  std::vector<size_t> group{c}, frontier{c}, found;
  in[c] = 1;
  while (!frontier.empty()) {
    // A member's blockers only shrink as the group grows: the ones it had
    // joined when it did, so only the newest members need asking.
    found.clear();
    for (size_t g : frontier)
      blockers(d, g, below, d.layers[below - 1].chain_points[g], in, found);
    frontier.clear();
    for (size_t e : found)
      if (!in[e]) in[e] = 1, frontier.push_back(e), group.push_back(e);
  }
  return group;
}

}  // namespace

FullDepthLoft loft_full_depth(CellsDoc& d, const std::string& file) {
  FullDepthLoft r;
  r.lp = loft_cells(d, file);
  // Every round keeps at least one more chain layer at the route above, and
  // there are finitely many: the loop ends. Rounds re-check only the volumes
  // a kept route touched.
  std::vector<char> check(r.lp.volumes.size(), 1);
  std::vector<std::vector<size_t>> volumes_of(d.chains.size());
  for (size_t v = 0; v < d.cells.size(); ++v) {
    std::vector<const CellRing*> rings{&d.cells[v].outer};
    for (const CellRing& h : d.cells[v].holes) rings.push_back(&h);
    for (const CellRing* ring : rings)
      for (const ChainSide& s : ring->sides) volumes_of[s.chain].push_back(v);
  }
  for (;;) {
    std::set<std::pair<size_t, size_t>> keep;  // (chain, deeper layer)
    int crossed = -1;
    for (size_t v = 0; v < r.lp.volumes.size(); ++v) {
      if (!check[v]) continue;
      const auto& vol = r.lp.volumes[v];
      const auto pairs = cells::volume_self_intersections(r.lp.vertices, r.lp.triangles, vol.first, vol.count);
      check[v] = !pairs.empty();  // a volume still crossing is checked again
      for (const auto& [a, b] : pairs) {
        if (crossed < 0) crossed = vol.id;
        for (size_t t : {a, b}) {
          const int32_t c = r.lp.triangle_chain[t];
          if (c < 0) continue;
          const uint32_t l = r.lp.triangle_level[t];
          const size_t above = r.lp.level_layer[l], below = r.lp.level_layer[l + 1];
          if (above != below) keep.insert({static_cast<size_t>(c), below});
        }
      }
    }
    r.crossed = crossed;
    if (crossed < 0) return r;
    size_t kept = 0;
    for (const auto& [c, below] : keep) {
      if (same_points(d.layers[below - 1].chain_points[c], d.layers[below].chain_points[c])) continue;
      for (size_t g : swap_group(d, c, below)) {
        std::vector<Vec2>& route = d.layers[below].chain_points[g];
        if (same_points(route, d.layers[below - 1].chain_points[g])) continue;
        route = d.layers[below - 1].chain_points[g];
        ++kept;
        for (size_t v : volumes_of[g]) check[v] = 1;
      }
    }
    r.kept += kept;
    if (kept == 0) return r;  // the crossing walls cannot keep their routes: the caller falls back
    r.lp = loft_cells(d, file);
  }
}

}  // namespace crackkit
