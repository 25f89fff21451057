// crackvolumize: every bounded face of each layer's arrangement becomes a cell
// (docs/crackvolumize.md): the cells of that graph, every one, always, from
// an exact 2D arrangement rather than a hand-written tracer. The arrangement
// itself is CGAL's
// (src/cells/arrangement.cpp); here its faces are read into cells:
//  - edges with the same face on both sides are dangling (cracks that end
//    inside a cell, or bridges to a hole): listed, not part of any ring;
//  - a face's boundary, without them, falls into loops: counter-clockwise ones
//    are lobes (one cell each: two lobes touching at a vertex are two pieces),
//    clockwise ones holes;
//  - rings are written as sequences of chain sides, so a cell is the same in
//    every layer and is matched across layers by the chains that bound it.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>

#include "crackkit/cells.hpp"
#include "crackkit/error.hpp"
#include "crackkit/files.hpp"
#include "crackkit/volumize.hpp"

namespace crackkit {

using cells::PlanarMap;

namespace {

std::string fmt_pt(Vec2 p) {
  char b[96];
  std::snprintf(b, sizeof b, "(%.17g, %.17g)", p.x, p.y);
  return b;
}

// What identifies a chain across layers before it has an id.
struct ChainKey {
  int label = -1;
  int a = -1, b = -1;  // vertex pair when label < 0
  int ordinal = 0;
  auto tie() const { return std::tie(label, a, b, ordinal); }
  bool operator<(const ChainKey& o) const { return tie() < o.tie(); }
  bool operator==(const ChainKey& o) const { return tie() == o.tie(); }
};

std::string key_text(const ChainKey& k, const Pslg& p) {
  if (k.label >= 0) {
    for (const PslgChain& c : p.chains)
      if (c.id == k.label) {
        std::string s = "chain " + std::to_string(c.id) + " (" + c.kind;
        if (c.crack >= 0) s += " of crack " + std::to_string(c.crack);
        s += ")";
        if (k.ordinal > 0) s += " part " + std::to_string(k.ordinal);
        return s;
      }
    return "chain " + std::to_string(k.label);
  }
  return "the edge between vertices " + std::to_string(k.a) + " and " + std::to_string(k.b) +
         (k.ordinal > 0 ? " part " + std::to_string(k.ordinal) : "");
}

// One layer read out of its arrangement, before ids are shared across layers.
struct LayerCells {
  PlanarMap m;
  std::vector<int> edge_chain;    // per arrangement edge: local chain index
  std::vector<int> edge_pos;      // its position along the chain
  std::vector<int> edge_forward;  // halfedge 2e runs along the chain's direction?
  struct LocalChain {
    ChainKey key;
    std::vector<int> halfs;  // in the chain's direction
    int first_seg = 0;
    double start_param = 0;
  };
  std::vector<LocalChain> chains;
  struct Loop {
    std::vector<int> halfs;
    double area = 0;
    std::vector<Vec2> pts;
  };
  struct Lobe {
    Loop outer;
    std::vector<Loop> holes;
    std::vector<int> dangling;  // local chains
  };
  std::vector<Lobe> lobes;
  double enclosed = 0;
  std::vector<int> outside_dangling;  // local chains
};

int side_dir(const LayerCells& lc, int h) {
  int e = h / 2;
  bool along = (h % 2 == 0) == (lc.edge_forward[e] != 0);
  return along ? 1 : -1;
}

// Splits a CCB (without its dangling halfedges) into closed loops.
std::vector<std::vector<int>> split_loops(const PlanarMap& m, const std::vector<int>& kept) {
  std::vector<std::vector<int>> loops;
  const size_t n = kept.size();
  std::vector<char> used(n, 0);
  for (size_t s = 0; s < n; ++s) {
    if (used[s]) continue;
    std::vector<int> loop;
    size_t cur = s;
    used[cur] = 1;
    loop.push_back(kept[cur]);
    const int start_vertex = m.half[kept[s]].from;
    while (m.half[kept[cur]].to != start_vertex) {
      const int v = m.half[kept[cur]].to;
      size_t nxt = n;
      for (size_t step = 1; step <= n; ++step) {
        size_t q = (cur + step) % n;
        if (!used[q] && m.half[kept[q]].from == v) {
          nxt = q;
          break;
        }
      }
      if (nxt == n) throw std::logic_error("a face boundary does not close");
      cur = nxt;
      used[cur] = 1;
      loop.push_back(kept[cur]);
    }
    // A loop that passes a vertex twice (a pinch) is several loops touching
    // there: split it, so that which halfedge the walk started on does not matter.
    std::vector<int> stack;
    std::map<int, size_t> at;  // vertex -> stack position of the halfedge leaving it
    for (int h : loop) {
      at.emplace(m.half[h].from, stack.size());
      stack.push_back(h);
      auto it = at.find(m.half[h].to);
      if (it != at.end()) {
        size_t p0 = it->second;
        std::vector<int> piece(stack.begin() + static_cast<long>(p0), stack.end());
        for (int q : piece) at.erase(m.half[q].from);
        stack.resize(p0);
        loops.push_back(std::move(piece));
      }
    }
    if (!stack.empty()) throw std::logic_error("a face boundary loop does not close");
  }
  return loops;
}

// Even-odd point in polygon (points of our loops are exact input doubles).
bool inside(const std::vector<Vec2>& poly, Vec2 p) {
  bool in = false;
  for (size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Vec2 a = poly[i], b = poly[j];
    if ((a.y > p.y) != (b.y > p.y)) {
      double x = a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y);
      if (p.x < x) in = !in;
    }
  }
  return in;
}

LayerCells read_layer(const Pslg& p, const PslgLayer& L, const std::string& file, const std::string& where) {
  LayerCells lc;
  std::vector<std::array<int, 2>> segs;
  segs.reserve(L.edges.size());
  for (const PslgEdge& e : L.edges) segs.push_back({e.a, e.b});
  if (auto x = cells::build_planar_map(L.vertices, segs, lc.m))
    fail_input(file, where + ": edges " + std::to_string(x->seg_a) + " and " + std::to_string(x->seg_b) +
                         " cross at " + fmt_pt(x->at) + " (a PSLG's edges may meet only at their end points)");
  PlanarMap& m = lc.m;
  const int ne = static_cast<int>(m.edge_inputs.size());
  const int nv = static_cast<int>(m.points.size());
  auto label_of = [&](int e) {
    const PslgEdge& in = L.edges[m.edge_inputs[e][0]];
    ChainKey k;
    if (in.chain >= 0) {
      k.label = in.chain;
    } else {
      k.a = std::min(in.a, in.b);
      k.b = std::max(in.a, in.b);
    }
    return k;
  };
  std::vector<ChainKey> label(ne);
  for (int e = 0; e < ne; ++e) label[e] = label_of(e);
  std::vector<std::vector<int>> out(nv);  // outgoing halfedges
  for (int h = 0; h < 2 * ne; ++h) out[m.half[h].from].push_back(h);
  auto is_break = [&](int v) {
    if (out[v].size() != 2) return true;
    ChainKey a = label[out[v][0] / 2], b = label[out[v][1] / 2];
    a.ordinal = b.ordinal = 0;
    return !(a == b);
  };
  // Does halfedge h run from its input segment's a towards its b?
  auto along_input = [&](int h) {
    const PslgEdge& in = L.edges[m.edge_inputs[h / 2][0]];
    Vec2 d = m.points[m.half[h].to] - m.points[m.half[h].from];
    Vec2 s = L.vertices[in.b] - L.vertices[in.a];
    return dot(d, s) > 0;
  };
  lc.edge_chain.assign(ne, -1);
  lc.edge_pos.assign(ne, 0);
  lc.edge_forward.assign(ne, 0);
  auto walk = [&](int h0) {
    std::vector<int> hs{h0};
    int h = h0;
    while (true) {
      int v = m.half[h].to;
      if (is_break(v)) break;
      int nxt = out[v][0] / 2 == h / 2 ? out[v][1] : out[v][0];
      if (nxt == h0) break;  // a closed chain
      hs.push_back(nxt);
      h = nxt;
    }
    return hs;
  };
  auto add_chain = [&](std::vector<int> hs) {
    std::vector<int> rev;
    for (auto it = hs.rbegin(); it != hs.rend(); ++it) rev.push_back(*it ^ 1);
    auto score = [&](const std::vector<int>& s) {
      return std::make_tuple(along_input(s[0]) ? 0 : 1, m.edge_inputs[s[0] / 2][0], m.point_input[m.half[s[0]].from]);
    };
    if (score(rev) < score(hs)) hs = rev;
    LayerCells::LocalChain c;
    c.key = label[hs[0] / 2];
    c.first_seg = 1 << 30;
    for (int h : hs) c.first_seg = std::min(c.first_seg, m.edge_inputs[h / 2][0]);
    const PslgEdge& in = L.edges[c.first_seg];
    c.start_param = length(m.points[m.half[hs[0]].from] - L.vertices[in.a]);
    const int id = static_cast<int>(lc.chains.size());
    for (size_t i = 0; i < hs.size(); ++i) {
      lc.edge_chain[hs[i] / 2] = id;
      lc.edge_pos[hs[i] / 2] = static_cast<int>(i);
      lc.edge_forward[hs[i] / 2] = hs[i] % 2 == 0 ? 1 : 0;
    }
    c.halfs = std::move(hs);
    lc.chains.push_back(std::move(c));
  };
  for (int v = 0; v < nv; ++v) {
    if (!is_break(v)) continue;
    for (int h : out[v])
      if (lc.edge_chain[h / 2] < 0) add_chain(walk(h));
  }
  // Closed chains with no break vertex: start at the vertex with the smallest input index.
  for (int e = 0; e < ne; ++e) {
    if (lc.edge_chain[e] >= 0) continue;
    std::vector<int> cyc = walk(2 * e);
    int best = 0;
    for (size_t i = 1; i < cyc.size(); ++i)
      if (m.point_input[m.half[cyc[i]].from] < m.point_input[m.half[cyc[best]].from]) best = static_cast<int>(i);
    std::rotate(cyc.begin(), cyc.begin() + best, cyc.end());
    add_chain(cyc);
  }
  // Ordinals among chains of one label, in order along it.
  {
    std::map<ChainKey, std::vector<int>> by_label;
    for (size_t c = 0; c < lc.chains.size(); ++c) by_label[lc.chains[c].key].push_back(static_cast<int>(c));
    for (auto& [k, ids] : by_label) {
      std::sort(ids.begin(), ids.end(), [&](int x, int y) {
        const auto& a = lc.chains[x];
        const auto& b = lc.chains[y];
        return std::tie(a.first_seg, a.start_param) < std::tie(b.first_seg, b.start_param);
      });
      for (size_t i = 0; i < ids.size(); ++i) lc.chains[ids[i]].key.ordinal = static_cast<int>(i);
    }
  }
  // Faces into lobes, holes and dangling chains.
  auto ccb = [&](int start) {
    std::vector<int> hs;
    int h = start;
    do {
      hs.push_back(h);
      h = m.half[h].next;
    } while (h != start);
    return hs;
  };
  auto loop_of = [&](std::vector<int> hs) {
    LayerCells::Loop l;
    for (int h : hs) l.pts.push_back(m.points[m.half[h].from]);
    l.area = cells::exact_loop_area(l.pts);
    l.halfs = std::move(hs);
    return l;
  };
  for (size_t f = 0; f < m.faces.size(); ++f) {
    const PlanarMap::Face& F = m.faces[f];
    std::vector<int> starts = F.inner;
    if (!F.unbounded) starts.insert(starts.begin(), F.outer);
    std::vector<LayerCells::Loop> pos, neg;
    std::set<int> dangling;
    for (int s : starts) {
      std::vector<int> kept;
      for (int h : ccb(s)) {
        if (m.half[h ^ 1].face == static_cast<int>(f))
          dangling.insert(lc.edge_chain[h / 2]);
        else
          kept.push_back(h);
      }
      if (kept.empty()) continue;
      for (auto& hs : split_loops(m, kept)) {
        LayerCells::Loop l = loop_of(std::move(hs));
        if (l.area > 0)
          pos.push_back(std::move(l));
        else if (l.area < 0)
          neg.push_back(std::move(l));
        else
          throw std::logic_error("a face boundary loop has zero area");
      }
    }
    if (F.unbounded) {
      for (const auto& l : neg) lc.enclosed -= l.area;
      if (!pos.empty()) throw std::logic_error("the outside has a counter-clockwise boundary");
      lc.outside_dangling.assign(dangling.begin(), dangling.end());
      continue;
    }
    if (pos.empty()) throw std::logic_error("a bounded face without an outer boundary");
    std::vector<LayerCells::Lobe> lobes(pos.size());
    for (size_t i = 0; i < pos.size(); ++i) lobes[i].outer = pos[i];
    auto lobe_of = [&](Vec2 probe, const std::vector<Vec2>& own) {
      if (lobes.size() == 1) return size_t{0};
      for (size_t i = 0; i < lobes.size(); ++i) {
        bool on_boundary = false;
        for (const Vec2& q : lobes[i].outer.pts) on_boundary |= (q.x == probe.x && q.y == probe.y);
        (void)own;
        if (!on_boundary && inside(lobes[i].outer.pts, probe)) return i;
      }
      return size_t{0};
    };
    for (auto& h : neg) {
      // Probe with a hole vertex that no lobe shares, if any.
      Vec2 probe = h.pts[0];
      for (const Vec2& q : h.pts) {
        bool shared = false;
        for (const auto& lb : lobes)
          for (const Vec2& r : lb.outer.pts) shared |= (q.x == r.x && q.y == r.y);
        if (!shared) {
          probe = q;
          break;
        }
      }
      lobes[lobe_of(probe, h.pts)].holes.push_back(std::move(h));
    }
    for (int c : dangling) {
      const int h = lc.chains[c].halfs[0];
      Vec2 mid = (m.points[m.half[h].from] + m.points[m.half[h].to]) * 0.5;
      lobes[lobe_of(mid, {})].dangling.push_back(c);
    }
    for (auto& lb : lobes) lc.lobes.push_back(std::move(lb));
  }
  (void)p;
  return lc;
}

// Loop halfedges into chain sides, rotated to start at the smallest side.
std::vector<ChainSide> loop_sides(const LayerCells& lc, const std::vector<int>& halfs,
                                  const std::vector<int>& local_to_global) {
  std::vector<ChainSide> s;
  for (int h : halfs) {
    ChainSide cs{local_to_global[lc.edge_chain[h / 2]], side_dir(lc, h)};
    if (s.empty() || !(s.back() == cs)) s.push_back(cs);
  }
  while (s.size() > 1 && s.front() == s.back()) s.pop_back();
  auto mn = std::min_element(s.begin(), s.end());
  std::rotate(s.begin(), mn, s.end());
  return s;
}

}  // namespace

std::vector<Vec2> ring_points(const CellsLayer& L, const CellRing& r) {
  std::vector<Vec2> pts;
  for (const ChainSide& s : r.sides) {
    const auto& cp = L.chain_points[s.chain];
    if (s.dir > 0)
      for (size_t i = 0; i + 1 < cp.size(); ++i) pts.push_back(cp[i]);
    else
      for (size_t i = cp.size() - 1; i > 0; --i) pts.push_back(cp[i]);
  }
  return pts;
}

CellsDoc volumize(const Pslg& input, const std::string& file) {
  Pslg p = input;
  CellsDoc d;
  d.pinches_resolved = resolve_pinches(p);
  d.info = p.info;
  d.has_grid = p.has_grid;
  d.grid_w = p.grid_w;
  d.grid_h = p.grid_h;
  d.impact = p.impact;
  d.depth = p.depth;
  std::vector<LayerCells> lcs;
  for (size_t k = 0; k < p.layers.size(); ++k)
    lcs.push_back(read_layer(p, p.layers[k], file, "layer " + std::to_string(p.layers[k].index)));

  // Chain ids from layer 0's keys; every layer must have the same chains.
  std::vector<ChainKey> keys;
  for (const auto& c : lcs[0].chains) keys.push_back(c.key);
  std::sort(keys.begin(), keys.end());
  std::map<ChainKey, int> chain_id;
  for (size_t i = 0; i < keys.size(); ++i) chain_id[keys[i]] = static_cast<int>(i);
  std::vector<std::vector<int>> to_global(lcs.size());
  for (size_t k = 0; k < lcs.size(); ++k) {
    const std::string where = "layer " + std::to_string(p.layers[k].index);
    std::set<ChainKey> here;
    for (const auto& c : lcs[k].chains) {
      auto it = chain_id.find(c.key);
      if (it == chain_id.end())
        fail_input(file, where + ": " + key_text(c.key, p) +
                             " is not in layer " + std::to_string(p.layers[0].index) +
                             " (every layer must have the same graph to give the same cells)");
      to_global[k].push_back(it->second);
      here.insert(c.key);
    }
    for (const ChainKey& key : keys)
      if (!here.count(key))
        fail_input(file, where + ": " + key_text(key, p) + " of layer " + std::to_string(p.layers[0].index) +
                             " is missing (every layer must have the same graph to give the same cells)");
  }
  for (size_t i = 0; i < keys.size(); ++i) {
    CellChain c;
    c.id = static_cast<int>(i);
    c.label = keys[i].label;
    c.edge = {keys[i].a, keys[i].b};
    c.ordinal = keys[i].ordinal;
    for (const PslgChain& pc : p.chains)
      if (pc.id == c.label) {
        c.kind = pc.kind;
        c.crack = pc.crack;
      }
    d.chains.push_back(c);
  }

  // Cells: layer 0's lobes, ordered by their smallest chain side.
  struct Cand {
    CellRing outer;
    std::vector<CellRing> holes;
    std::vector<int> dangling;
    std::vector<ChainSide> signature;
    size_t lobe;
  };
  auto candidates = [&](size_t k) {
    std::vector<Cand> cs;
    const LayerCells& lc = lcs[k];
    for (size_t i = 0; i < lc.lobes.size(); ++i) {
      const auto& lb = lc.lobes[i];
      Cand c;
      c.lobe = i;
      c.outer.sides = loop_sides(lc, lb.outer.halfs, to_global[k]);
      for (const auto& h : lb.holes) c.holes.push_back({loop_sides(lc, h.halfs, to_global[k]), {}});
      std::sort(c.holes.begin(), c.holes.end(),
                [](const CellRing& a, const CellRing& b) { return a.sides < b.sides; });
      for (int lcn : lb.dangling) c.dangling.push_back(to_global[k][lcn]);
      std::sort(c.dangling.begin(), c.dangling.end());
      c.signature = c.outer.sides;
      for (const auto& h : c.holes) c.signature.insert(c.signature.end(), h.sides.begin(), h.sides.end());
      for (int dc : c.dangling) {
        c.signature.push_back({dc, 1});
        c.signature.push_back({dc, -1});
      }
      std::sort(c.signature.begin(), c.signature.end());
      cs.push_back(std::move(c));
    }
    std::sort(cs.begin(), cs.end(), [](const Cand& a, const Cand& b) { return a.signature[0] < b.signature[0]; });
    return cs;
  };
  std::vector<Cand> base = candidates(0);
  if (base.empty())
    fail_input(file, "layer " + std::to_string(p.layers[0].index) +
                         ": the edges enclose no area (no cells): a PSLG needs at least one closed ring");
  std::map<ChainSide, int> side_cell;
  for (size_t i = 0; i < base.size(); ++i)
    for (const ChainSide& s : base[i].signature) side_cell[s] = static_cast<int>(i);
  for (size_t i = 0; i < base.size(); ++i) {
    Cell c;
    c.id = static_cast<int>(i);
    c.outer = base[i].outer;
    c.holes = base[i].holes;
    c.dangling = base[i].dangling;
    std::set<int> nb;
    auto fill_across = [&](CellRing& r) {
      r.across.clear();
      for (const ChainSide& s : r.sides) {
        auto it = side_cell.find({s.chain, -s.dir});
        int other = it == side_cell.end() ? -1 : it->second;
        r.across.push_back(other);
        if (other < 0)
          c.outside = true;
        else if (other != c.id)
          nb.insert(other);
      }
    };
    fill_across(c.outer);
    for (auto& h : c.holes) fill_across(h);
    c.neighbours.assign(nb.begin(), nb.end());
    d.cells.push_back(std::move(c));
  }

  for (size_t k = 0; k < lcs.size(); ++k) {
    const std::string where = "layer " + std::to_string(p.layers[k].index);
    const LayerCells& lc = lcs[k];
    std::vector<Cand> cs = k == 0 ? base : candidates(k);
    CellsLayer L;
    L.index = p.layers[k].index;
    L.depth = p.layers[k].depth;
    L.mip = p.layers[k].mip;
    L.enclosed_area = lc.enclosed;
    L.chain_points.resize(keys.size());
    for (size_t c = 0; c < lc.chains.size(); ++c) {
      auto& pts = L.chain_points[to_global[k][c]];
      const auto& hs = lc.chains[c].halfs;
      pts.push_back(lc.m.points[lc.m.half[hs[0]].from]);
      for (int h : hs) pts.push_back(lc.m.points[lc.m.half[h].to]);
    }
    for (int c : lc.outside_dangling) L.outside_dangling.push_back(to_global[k][c]);
    std::sort(L.outside_dangling.begin(), L.outside_dangling.end());
    if (cs.size() != base.size())
      fail_input(file, where + ": " + std::to_string(cs.size()) + " cells, but layer " +
                           std::to_string(p.layers[0].index) + " has " + std::to_string(base.size()) +
                           " (every layer must have the same cells)");
    L.area.assign(base.size(), 0);
    L.centroid.assign(base.size(), {});
    for (const Cand& c : cs) {
      auto it = side_cell.find(c.signature[0]);
      if (it == side_cell.end() || !(base[it->second].signature == c.signature) ||
          !(base[it->second].outer.sides == c.outer.sides) || base[it->second].holes.size() != c.holes.size())
        fail_input(file, where + ": the cell bounded by " + key_text(keys[c.signature[0].chain], p) +
                             " is bounded differently in layer " + std::to_string(p.layers[0].index) +
                             " (every layer must have the same cells)");
      for (size_t h = 0; h < c.holes.size(); ++h)
        if (!(c.holes[h].sides == base[it->second].holes[h].sides))
          fail_input(file, where + ": the holes of cell " + std::to_string(it->second) + " differ from layer " +
                               std::to_string(p.layers[0].index));
      const int id = it->second;
      const auto& lb = lc.lobes[c.lobe];
      std::vector<std::vector<Vec2>> loops{lb.outer.pts};
      for (const auto& h : lb.holes) loops.push_back(h.pts);
      L.area[id] = cells::exact_loops_area(loops);
      // Centroid of the polygon with holes (signed sums).
      double a2 = 0, cx = 0, cy = 0;
      for (const auto& loop : loops)
        for (size_t i = 0; i < loop.size(); ++i) {
          Vec2 u = loop[i], v = loop[(i + 1) % loop.size()];
          double w = u.x * v.y - v.x * u.y;
          a2 += w;
          cx += (u.x + v.x) * w;
          cy += (u.y + v.y) * w;
        }
      L.centroid[id] = {cx / (3 * a2), cy / (3 * a2)};
    }
    d.layers.push_back(std::move(L));
  }
  return d;
}

}  // namespace crackkit
