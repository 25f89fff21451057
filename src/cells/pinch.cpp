// Pinch resolution before volumize (FINDINGS F14): a bounded face of a PSLG
// that meets one vertex in two or more separate wedges (a hole touching its
// outer ring, or two holes touching each other) cannot be lofted into a
// 2-manifold volume: its walls meet along the vertex's line four at a time,
// and fracture's corefinement (rightly) refuses such a volume.
//
// The fix is local and keeps the partition exact. At such a vertex v, the
// wedges between the face's own ones (the gaps: other faces, such as the
// touching hole) are each pulled a small step ε into themselves: every edge
// of the gap is moved to end at a new vertex v_g along the gap's bisector,
// and a short "pinch" edge v-v_g is added. That edge has the pinched face on
// both sides (it is dangling), so the face's wedges join into one around
// it: a touching hole becomes an ordinary hole ε away from the ring. The
// pulled faces each give the face a sliver ε wide; nothing is left uncovered
// and nothing overlaps, and a gap holding the outside is never pulled, so
// the graph's outline and its enclosed area do not change.
//
// The same graph in every layer has the same pinches, so each layer is
// resolved on its own, and pinches are ordered and labelled by the chains
// that meet there: the new chains get the same ids in every layer.
#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <optional>
#include <set>

#include "crackkit/cells.hpp"
#include "crackkit/volumize.hpp"

namespace crackkit {

namespace {

using cells::PlanarMap;

// What names a PSLG edge across layers: its chain id, or its vertex pair.
using EdgeName = std::array<int, 2>;
EdgeName edge_name(const PslgEdge& e) {
  if (e.chain >= 0) return {e.chain, -1};
  return {std::min(e.a, e.b) + (1 << 29), std::max(e.a, e.b)};
}

struct Wedge {                  // a gap to pull
  std::vector<int> inputs;      // PSLG edges to move to the new vertex
  double angle = 0;             // of the bisector
  std::vector<EdgeName> names;  // sorted: identifies the wedge across layers
};

struct Pinch {
  Vec2 at;
  std::vector<EdgeName> names;  // sorted names of every PSLG edge at the vertex
  std::vector<Wedge> wedges;    // the gaps to pull there, sorted by names
};

bool same(Vec2 a, Vec2 b) { return a.x == b.x && a.y == b.y; }

double dist_point_segment(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a;
  const double L2 = dot(ab, ab);
  double t = L2 > 0 ? dot(p - a, ab) / L2 : 0;
  t = std::clamp(t, 0.0, 1.0);
  return length(p - (a + ab * t));
}

// Pinches of one layer; empty when the layer's edges cross (read_layer will
// say so) or when none of its pinches can be resolved here.
std::vector<Pinch> find_pinches(const PslgLayer& L) {
  std::vector<std::array<int, 2>> segs;
  for (const PslgEdge& e : L.edges) segs.push_back({e.a, e.b});
  PlanarMap m;
  if (cells::build_planar_map(L.vertices, segs, m)) return {};
  const int nv = static_cast<int>(m.points.size());
  std::vector<std::vector<int>> out(nv);
  for (int h = 0; h < static_cast<int>(m.half.size()); ++h) out[m.half[h].from].push_back(h);
  auto dir_angle = [&](int h) {
    Vec2 d = m.points[m.half[h].to] - m.points[m.half[h].from];
    return std::atan2(d.y, d.x);
  };
  std::vector<Pinch> pinches;
  for (int v = 0; v < nv; ++v) {
    auto& hs = out[v];
    if (hs.size() < 4) continue;
    std::sort(hs.begin(), hs.end(), [&](int a, int b) { return dir_angle(a) < dir_angle(b); });
    const size_t d = hs.size();
    auto dangling = [&](int h) { return m.half[h].face == m.half[h ^ 1].face; };
    // Wedge i runs counter-clockwise from hs[i] to hs[i + 1]; its face is on
    // the left of hs[i]. Runs of wedges of one face joined across dangling
    // edges are one wedge of that face.
    size_t start = d;
    for (size_t i = 0; i < d; ++i)
      if (!dangling(hs[i])) {
        start = i;
        break;
      }
    if (start == d) continue;  // only dangling edges: a tree, no face is pinched here
    struct Run {
      int face;
      size_t first, end;  // edges hs[first] .. hs[end] (cyclic) bound it
    };
    std::vector<Run> runs;  // counter-clockwise from hs[start]
    for (size_t k = 0; k < d;) {
      const size_t i = (start + k) % d;
      size_t j = k + 1;
      while (j < d && dangling(hs[(start + j) % d])) ++j;
      runs.push_back({m.half[hs[i]].face, i, (start + j) % d});
      k = j;
    }
    std::map<int, std::vector<size_t>> of_face;  // face -> its runs
    for (size_t r = 0; r < runs.size(); ++r) of_face[runs[r].face].push_back(r);
    std::optional<Pinch> here;
    for (const auto& [f, rs] : of_face) {
      if (m.faces[f].unbounded || rs.size() < 2) continue;
      Pinch p;
      p.at = m.points[v];
      bool ok = true;
      std::set<EdgeName> all;
      auto inputs_at_v = [&](int h, std::vector<int>& into) {
        for (int s : m.edge_inputs[h / 2]) {
          const PslgEdge& e = L.edges[s];
          // Only an input edge that ends at v can be moved (a T-junction
          // through v would need splitting first).
          if (!same(L.vertices[e.a], p.at) && !same(L.vertices[e.b], p.at)) ok = false;
          into.push_back(s);
        }
      };
      for (int h : hs) {
        std::vector<int> tmp;
        inputs_at_v(h, tmp);
        for (int s : tmp) all.insert(edge_name(L.edges[s]));
      }
      // The gaps between the face's own runs: each is pulled a step ε away
      // from v into itself, unless the outside is in it (the graph's
      // outline never moves; at most one gap holds the outside, since the
      // face's runs join around every other one).
      for (size_t q = 0; q < rs.size(); ++q) {
        const size_t r0 = rs[q], r1 = rs[(q + 1) % rs.size()];
        bool outside = false;
        for (size_t r = (r0 + 1) % runs.size(); r != r1; r = (r + 1) % runs.size())
          outside |= m.faces[runs[r].face].unbounded;
        if (outside) continue;
        Wedge w;
        const size_t i = runs[r0].end, j = runs[r1].first;
        for (size_t k = i;; k = (k + 1) % d) {
          inputs_at_v(hs[k], w.inputs);
          if (k == j) break;
        }
        double a0 = dir_angle(hs[i]), a1 = dir_angle(hs[j]);
        double span = a1 - a0;
        while (span <= 0) span += 2 * std::numbers::pi;
        w.angle = a0 + span / 2;
        for (int s : w.inputs) w.names.push_back(edge_name(L.edges[s]));
        std::sort(w.names.begin(), w.names.end());
        p.wedges.push_back(std::move(w));
      }
      if (!ok || p.wedges.empty()) continue;
      p.names.assign(all.begin(), all.end());
      std::sort(p.wedges.begin(), p.wedges.end(), [](const Wedge& a, const Wedge& b) { return a.names < b.names; });
      // One face per vertex and round (pulling one face's gaps can resolve
      // another's pinch there); the same one in every layer: the face whose
      // gaps have the smallest names.
      if (!here.has_value() || p.wedges.front().names < here->wedges.front().names) here = std::move(p);
    }
    if (here) pinches.push_back(std::move(*here));
  }
  std::sort(pinches.begin(), pinches.end(), [](const Pinch& a, const Pinch& b) {
    return std::tie(a.names, a.at.x, a.at.y) < std::tie(b.names, b.at.x, b.at.y);
  });
  return pinches;
}

// Applies the pinches to a copy of L with step eps_scale × (each pinch's own ε).
PslgLayer apply(const PslgLayer& L, const std::vector<Pinch>& pinches, const std::vector<std::vector<int>>& labels,
                double eps_scale) {
  PslgLayer R = L;
  for (size_t q = 0; q < pinches.size(); ++q) {
    const Pinch& p = pinches[q];
    // ε: a hundredth of the shortest edge at v, and under a quarter of the
    // distance to anything not at v, so the moved edges cannot reach another edge.
    double shortest = INFINITY, clearance = INFINITY;
    for (const PslgEdge& e : L.edges) {
      const Vec2 a = L.vertices[e.a], b = L.vertices[e.b];
      const bool at_a = a.x == p.at.x && a.y == p.at.y, at_b = b.x == p.at.x && b.y == p.at.y;
      if (at_a || at_b)
        shortest = std::min(shortest, length(b - a));
      else
        clearance = std::min(clearance, dist_point_segment(p.at, a, b));
    }
    const double eps = eps_scale * std::min(0.01 * shortest, 0.25 * clearance);
    const int center = static_cast<int>(R.vertices.size());
    R.vertices.push_back(p.at);
    for (size_t w = 0; w < p.wedges.size(); ++w) {
      const Wedge& wd = p.wedges[w];
      const int nv = static_cast<int>(R.vertices.size());
      R.vertices.push_back({p.at.x + eps * std::cos(wd.angle), p.at.y + eps * std::sin(wd.angle)});
      for (int s : wd.inputs) {
        PslgEdge& e = R.edges[s];
        if (same(R.vertices[e.a], p.at)) e.a = nv;
        else e.b = nv;
      }
      PslgEdge spoke;
      spoke.a = center;
      spoke.b = nv;
      spoke.chain = labels[q][w];
      R.edges.push_back(spoke);
    }
    // The other faces' edges at v now end at the centre (one index, even if
    // the input repeated the point).
    for (PslgEdge& e : R.edges) {
      if (same(R.vertices[e.a], p.at)) e.a = center;
      if (same(R.vertices[e.b], p.at)) e.b = center;
    }
  }
  return R;
}

}  // namespace

int resolve_pinches(Pslg& p) {
  bool labelled = false;
  int next_label = 0;
  for (const PslgChain& c : p.chains) next_label = std::max(next_label, c.id + 1);
  for (const PslgLayer& L : p.layers)
    for (const PslgEdge& e : L.edges) labelled |= e.chain >= 0;
  int resolved = 0;
  // Resolving one pinch can leave another (a vertex where two faces were
  // pinched): repeat, a bounded number of times.
  for (int round = 0; round < 8; ++round) {
    std::vector<std::vector<Pinch>> found;
    std::set<std::pair<std::vector<EdgeName>, std::vector<EdgeName>>> keys;  // (pinch, wedge) over all layers
    bool any = false;
    for (const PslgLayer& L : p.layers) {
      found.push_back(find_pinches(L));
      for (const Pinch& q : found.back())
        for (const Wedge& w : q.wedges) keys.insert({q.names, w.names});
      any |= !found.back().empty();
    }
    if (!any) break;
    std::map<std::pair<std::vector<EdgeName>, std::vector<EdgeName>>, int> label;
    for (const auto& k : keys) {
      const int id = labelled ? next_label++ : -1;
      label[k] = id;
      if (labelled) {
        PslgChain c;
        c.id = id;
        c.kind = "pinch";
        p.chains.push_back(c);
      }
    }
    size_t most = 0;
    for (size_t k = 0; k < p.layers.size(); ++k) {
      const auto& pin = found[k];
      most = std::max(most, pin.size());
      std::vector<std::vector<int>> labels;
      for (const Pinch& q : pin) {
        labels.emplace_back();
        for (const Wedge& w : q.wedges) labels.back().push_back(label[{q.names, w.names}]);
      }
      // A step small enough never crosses anything in theory; check exactly
      // anyway and halve it if it does.
      for (double s = 1; s > 1e-6; s /= 2) {
        PslgLayer R = apply(p.layers[k], pin, labels, s);
        std::vector<std::array<int, 2>> segs;
        for (const PslgEdge& e : R.edges) segs.push_back({e.a, e.b});
        cells::PlanarMap m;
        if (!cells::build_planar_map(R.vertices, segs, m)) {
          p.layers[k] = std::move(R);
          break;
        }
      }
    }
    resolved += static_cast<int>(most);
  }
  return resolved;
}

}  // namespace crackkit
