// The pattern through depth (report §3.3.1/§3.4.1, docs/cracklayer.md): the topology
// of layer 0 is kept, and every edge between two topology nodes is re-routed
// layer by layer on that layer's mip level.
//
// Why this keeps the cells: a re-routed edge keeps its two ends, avoids every
// other edge of the layer (nodes, shared edges and crossing diagonals), and is
// accepted only when the loop it forms with its old route encloses no node of
// any other edge (winding number 0). Swapping the route across an empty region
// is an isotopy of the drawing, so every layer has the same planar embedding,
// hence the same faces, and a cell can be lofted through the layers.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <queue>

#include "crackkit/error.hpp"
#include "crackkit/layer.hpp"

namespace crackkit {

namespace {

constexpr int DX[8] = {1, 1, 0, -1, -1, -1, 0, 1};
constexpr int DY[8] = {0, 1, 1, 1, 0, -1, -1, -1};
constexpr double SQ2 = 1.4142135623730951;
constexpr double LEN[8] = {1, SQ2, 1, SQ2, 1, SQ2, 1, SQ2};
inline int wrap8(int d) { return d & 7; }
int dir_of(int dx, int dy) {
  for (int d = 0; d < 8; ++d)
    if (DX[d] == dx && DY[d] == dy) return d;
  return -1;
}

struct Segment {
  int crack = 0;
  std::vector<GridPt> nodes;  // from one topology node to the next, both included
};

class Router {
 public:
  Router(int w, int h, const Crush& crush, const CrackMaterial& m) : w_(w), h_(h), m_(m) {
    size_t n = static_cast<size_t>(w) * h;
    occ_.assign(n, -1);
    edges_.assign(n, 0);
    blocked_.assign(n, 0);
    stamp_.assign(n, 0);
    corridor_.assign(n, 0);
    dist_.assign(n, 0);
    from_.assign(n, 0);
    // The crushed disc's rim (crackenclose) runs through the roots' start
    // nodes, R + 0.5 to R + 1.5 out, and points at R: a re-routed edge keeps
    // R + 2 away (but at its own ends), where no grid step can cross the rim.
    if (crush.on)
      for (int j = 0; j < h; ++j)
        for (int i = 0; i < w; ++i)
          if (std::hypot(i - crush.ci, j - crush.cj) < crush.radius + 2.0) blocked_[static_cast<size_t>(j) * w + i] = 1;
    const double grain = m.grain_angle * M_PI / 180.0;
    for (int d = 0; d < 8; ++d) {
      double a = std::atan2(DY[d], DX[d]) - grain;
      step_[d] = LEN[d] * (1.0 + m.grain_anisotropy * std::sin(a) * std::sin(a));
    }
  }

  // Re-routes every segment on strength grid g; returns how many moved.
  int route_all(std::vector<Segment>& segs, const StrengthGrid& g, int corridor) {
    std::fill(occ_.begin(), occ_.end(), -1);
    std::fill(edges_.begin(), edges_.end(), 0);
    for (size_t s = 0; s < segs.size(); ++s) place(segs, static_cast<int>(s), true);
    // The layer above as it stands, before any segment moves: a re-routed
    // segment keeps inside the corridor its neighbours leave there (the two
    // faces beside it one layer up), so its lofted wall never passes through
    // a neighbour's wall between the two layers.
    above_occ_ = occ_;
    above_edges_ = edges_;
    int moved = 0;
    for (size_t s = 0; s < segs.size(); ++s) {
      int sid = static_cast<int>(s);
      place(segs, sid, false);
      sid_ = sid;
      own_ = &segs[s].nodes;
      // A route that would swing round another part of the graph is refused;
      // a narrower corridor then tries to keep what can be kept.
      std::vector<GridPt> route;
      for (int r = corridor; r >= 1 && segs[s].nodes.size() > 2; r /= 2) {
        if (!shortest(segs[s].nodes, g, r, route) || route == segs[s].nodes) break;
        if (encloses_nothing(segs, sid, route)) {
          segs[s].nodes = std::move(route);
          ++moved;
          break;
        }
      }
      place(segs, sid, true);
    }
    return moved;
  }

 private:
  size_t at(GridPt p) const { return static_cast<size_t>(p.j) * w_ + p.i; }
  bool boundary(int i, int j) const { return i == 0 || j == 0 || i == w_ - 1 || j == h_ - 1; }

  // Puts a segment's interior nodes and edges on (or off) the grid. Its two
  // ends are topology nodes: marked -2 and never freed.
  void place(const std::vector<Segment>& segs, int sid, bool on) {
    const auto& n = segs[sid].nodes;
    for (size_t k = 0; k < n.size(); ++k) {
      size_t q = at(n[k]);
      if (k == 0 || k + 1 == n.size()) occ_[q] = -2;
      else occ_[q] = on ? sid : -1;
      if (k > 0) {
        int d = dir_of(n[k].i - n[k - 1].i, n[k].j - n[k - 1].j);
        size_t p = at(n[k - 1]);
        if (on) {
          edges_[p] |= static_cast<uint8_t>(1u << d);
          edges_[q] |= static_cast<uint8_t>(1u << wrap8(d + 4));
        } else {
          edges_[p] &= static_cast<uint8_t>(~(1u << d));
          edges_[q] &= static_cast<uint8_t>(~(1u << wrap8(d + 4)));
        }
      }
    }
  }

  // Least-resistance route (Dijkstra) between the segment's ends inside a
  // corridor around its old route, through free nodes only.
  bool shortest(const std::vector<GridPt>& old, const StrengthGrid& g, int corridor, std::vector<GridPt>& out) {
    ++tick_;
    if (tick_ == 0) {  // wrapped: clear the stamps once
      std::fill(stamp_.begin(), stamp_.end(), 0);
      std::fill(corridor_.begin(), corridor_.end(), 0);
      tick_ = 1;
    }
    for (GridPt p : old)
      for (int j = std::max(0, p.j - corridor); j <= std::min(h_ - 1, p.j + corridor); ++j)
        for (int i = std::max(0, p.i - corridor); i <= std::min(w_ - 1, p.i + corridor); ++i)
          corridor_[static_cast<size_t>(j) * w_ + i] = tick_;
    const size_t A = at(old.front()), B = at(old.back());
    using Item = std::pair<double, uint32_t>;
    heap_.clear();
    auto push = [&](double d, size_t n) {
      heap_.push_back({d, static_cast<uint32_t>(n)});
      std::push_heap(heap_.begin(), heap_.end(), std::greater<Item>());
    };
    stamp_[A] = tick_;
    dist_[A] = 0;
    push(0, A);
    bool found = false;
    while (!heap_.empty()) {
      std::pop_heap(heap_.begin(), heap_.end(), std::greater<Item>());
      Item it = heap_.back();
      heap_.pop_back();
      size_t p = it.second;
      if (it.first > dist_[p]) continue;
      if (p == B) {
        found = true;
        break;
      }
      int pi = static_cast<int>(p % w_), pj = static_cast<int>(p / w_);
      for (int d = 0; d < 8; ++d) {
        int qi = pi + DX[d], qj = pj + DY[d];
        if (qi < 0 || qj < 0 || qi >= w_ || qj >= h_) continue;
        size_t q = static_cast<size_t>(qj) * w_ + qi;
        if (corridor_[q] != tick_ && q != B) continue;
        if (q != B && (occ_[q] != -1 || blocked_[q] || boundary(qi, qj))) continue;
        if (q != B && above_occ_[q] >= 0 && above_occ_[q] != sid_) continue;  // another segment's node one layer up
        if (edges_[p] & (1u << d)) continue;
        if (d & 1) {
          size_t e = static_cast<size_t>(pj + DY[wrap8(d - 1)]) * w_ + (pi + DX[wrap8(d - 1)]);
          if (edges_[e] & (1u << wrap8(d + 2))) continue;
          // Nor across another segment's diagonal one layer up.
          if ((above_edges_[e] & (1u << wrap8(d + 2))) && above_occ_[e] != sid_ &&
              !(above_occ_[e] == -2 && own_diagonal(e, d)))
            continue;
        }
        double nd = it.first + step_[d] * (m_.floor + (1.0 - m_.floor) * (1.0 - g.s[q]));
        if (stamp_[q] != tick_ || nd < dist_[q]) {
          stamp_[q] = tick_;
          dist_[q] = nd;
          from_[q] = static_cast<uint8_t>(d);
          push(nd, q);
        }
      }
    }
    if (!found) return false;
    out.clear();
    size_t q = B;
    while (q != A) {
      out.push_back({static_cast<int>(q % w_), static_cast<int>(q / w_)});
      int d = from_[q];
      q = static_cast<size_t>(static_cast<int>(q / w_) - DY[d]) * w_ + (static_cast<int>(q % w_) - DX[d]);
    }
    out.push_back(old.front());
    std::reverse(out.begin(), out.end());
    return true;
  }

  // Whether the diagonal leaving topology node e in direction d + 2 is a step
  // of the segment being routed, one layer up (its own old wall may be crossed).
  bool own_diagonal(size_t e, int d) const {
    const auto& n = *own_;
    GridPt a{static_cast<int>(e % w_), static_cast<int>(e / w_)};
    GridPt b{a.i + DX[wrap8(d + 2)], a.j + DY[wrap8(d + 2)]};
    for (size_t k = 1; k < n.size(); ++k)
      if ((n[k - 1] == a && n[k] == b) || (n[k - 1] == b && n[k] == a)) return true;
    return false;
  }

  // True when the loop old route + reversed new route winds around no node and
  // no edge midpoint of any other segment: the swap then moves no part of the
  // graph across the route (not even a one-edge segment between the same two
  // ends), so the rotation at every node and hence every face stays the same.
  // Works in doubled coordinates so midpoints are integers too.
  bool encloses_nothing(const std::vector<Segment>& segs, int sid, const std::vector<GridPt>& route) {
    const auto& old = segs[sid].nodes;
    loop_.clear();
    loop_.insert(loop_.end(), old.begin(), old.end());
    loop_.insert(loop_.end(), route.rbegin() + 1, route.rend());  // back to A, closing the loop
    int ilo = w_, ihi = -1, jlo = h_, jhi = -1;
    for (GridPt p : loop_) {
      ilo = std::min(ilo, p.i);
      ihi = std::max(ihi, p.i);
      jlo = std::min(jlo, p.j);
      jhi = std::max(jhi, p.j);
    }
    // Signed crossings of the loop with the rays +x from every doubled row
    // (half-open in y): an edge a->b with a.y < b.y crosses rows 2a.y (at its
    // start) and 2a.y + 1 (at its midpoint).
    events_.clear();
    for (size_t k = 0; k + 1 < loop_.size(); ++k) {
      GridPt a = loop_[k], b = loop_[k + 1];
      if (a.j == b.j) continue;
      int sign = a.j < b.j ? +1 : -1;
      GridPt lo = a.j < b.j ? a : b;
      events_.push_back({2 * lo.j, 2 * lo.i, sign});
      events_.push_back({2 * lo.j + 1, a.i + b.i, sign});
    }
    std::sort(events_.begin(), events_.end());
    auto winds = [&](int X, int Y) {
      int wind = 0;
      for (auto e = std::lower_bound(events_.begin(), events_.end(), Event{Y, X + 1, -2});
           e != events_.end() && e->row == Y; ++e)
        wind += e->sign;
      return wind != 0;
    };
    const GridPt A = old.front(), B = old.back();
    for (size_t s = 0; s < segs.size(); ++s) {
      if (static_cast<int>(s) == sid) continue;
      const auto& n = segs[s].nodes;
      for (size_t k = 0; k < n.size(); ++k) {
        GridPt p = n[k];
        if (p.i < ilo - 1 || p.i > ihi + 1 || p.j < jlo - 1 || p.j > jhi + 1) continue;
        if (p != A && p != B && winds(2 * p.i, 2 * p.j)) return false;
        if (k > 0 && winds(p.i + n[k - 1].i, p.j + n[k - 1].j)) return false;
      }
    }
    return true;
  }

  struct Event {
    int row, x, sign;
    bool operator<(const Event& o) const { return row != o.row ? row < o.row : (x != o.x ? x < o.x : sign < o.sign); }
  };

  int w_, h_;
  const CrackMaterial& m_;
  double step_[8];
  std::vector<int32_t> occ_, above_occ_;
  std::vector<uint8_t> edges_, above_edges_, blocked_, from_;
  int sid_ = -1;                           // the segment being routed
  const std::vector<GridPt>* own_ = nullptr;  // its route one layer up
  std::vector<uint32_t> stamp_, corridor_;
  std::vector<double> dist_;
  uint32_t tick_ = 0;
  std::vector<std::pair<double, uint32_t>> heap_;
  std::vector<GridPt> loop_;
  std::vector<Event> events_;
};

}  // namespace

std::vector<std::vector<int>> topology_indices(const std::vector<Crack>& cracks, int w, int h) {
  std::vector<uint16_t> count(static_cast<size_t>(w) * h, 0);
  for (const Crack& c : cracks)
    for (GridPt p : c.path) {
      uint16_t& n = count[static_cast<size_t>(p.j) * w + p.i];
      if (n < 65535) ++n;
    }
  std::vector<std::vector<int>> out(cracks.size());
  for (size_t c = 0; c < cracks.size(); ++c) {
    const auto& p = cracks[c].path;
    int last = static_cast<int>(p.size()) - 1;
    for (int k = 0; k <= last; ++k)
      if (k == 0 || k == last || count[static_cast<size_t>(p[k].j) * w + p[k].i] > 1) out[c].push_back(k);
  }
  return out;
}

LayerResult build_layers(const GrowDoc& doc, const std::vector<StrengthGrid>& grids, const std::vector<int>& mips,
                         const LayerParams& params) {
  LayerResult res;
  const int n = params.layers;
  auto topo = topology_indices(doc.cracks, doc.w, doc.h);
  std::vector<Segment> segs;
  std::vector<std::vector<int>> crack_segs(doc.cracks.size());
  for (size_t c = 0; c < doc.cracks.size(); ++c)
    for (size_t t = 0; t + 1 < topo[c].size(); ++t) {
      Segment s;
      s.crack = static_cast<int>(c);
      s.nodes.assign(doc.cracks[c].path.begin() + topo[c][t], doc.cracks[c].path.begin() + topo[c][t + 1] + 1);
      crack_segs[c].push_back(static_cast<int>(segs.size()));
      segs.push_back(std::move(s));
    }
  Router router(doc.w, doc.h, doc.crush, doc.material);
  for (int k = 0; k < n; ++k) {
    Layer L;
    L.index = k;
    L.depth = n > 1 ? params.depth * (static_cast<double>(k) / (n - 1)) : 0.0;
    L.mip = mips[k];
    L.segments = static_cast<int>(segs.size());
    if (k > 0) L.rerouted = router.route_all(segs, grids[k], params.corridor);
    L.cracks = doc.cracks;
    for (size_t c = 0; c < doc.cracks.size(); ++c) {
      auto& path = L.cracks[c].path;
      path.clear();
      for (int s : crack_segs[c]) {
        const auto& nodes = segs[s].nodes;
        path.insert(path.end(), nodes.begin() + (path.empty() ? 0 : 1), nodes.end());
      }
    }
    // junction.node indexes the target's path in this layer.
    for (Crack& c : L.cracks)
      if (c.end == End::Collision) {
        const auto& tp = L.cracks[c.junction_crack].path;
        auto it = std::find(tp.begin(), tp.end(), c.path.back());
        if (it == tp.end()) throw Error(Exit::BadInput, "", "internal error: junction node lost in layer " + std::to_string(k));
        c.junction_node = static_cast<int>(it - tp.begin());
      }
    std::string problem = check_cracks(L.cracks, doc.w, doc.h);
    if (!problem.empty())
      throw Error(Exit::BadInput, "", "internal error: layer " + std::to_string(k) + " is invalid: " + problem);
    res.layers.push_back(std::move(L));
  }

  // Links: every topology node, between each pair of consecutive layers.
  struct Topo {
    GridPt p;
    int crack;
    int topo_slot;
    std::string kind;
  };
  std::vector<Topo> nodes;
  std::vector<int> seen(static_cast<size_t>(doc.w) * doc.h, -1);
  auto kind_rank = [](const std::string& k) {
    const char* order[] = {"impact", "branch", "junction", "edge", "tip", "start"};
    for (int i = 0; i < 6; ++i)
      if (k == order[i]) return i;
    return 9;
  };
  auto add = [&](GridPt p, int crack, int slot, const std::string& kind) {
    size_t q = static_cast<size_t>(p.j) * doc.w + p.i;
    if (seen[q] < 0) {
      seen[q] = static_cast<int>(nodes.size());
      nodes.push_back({p, crack, slot, kind});
    } else if (kind_rank(kind) < kind_rank(nodes[seen[q]].kind)) {
      nodes[seen[q]].kind = kind;
    }
  };
  for (size_t c = 0; c < doc.cracks.size(); ++c) {
    const Crack& cr = doc.cracks[c];
    for (size_t t = 0; t < topo[c].size(); ++t) {
      int k = topo[c][t];
      GridPt p = cr.path[k];
      std::string kind = "branch";
      if (p == doc.impact && !doc.crush.on) kind = "impact";
      else if (k == 0) kind = cr.branch ? "branch" : "start";
      else if (k + 1 == static_cast<int>(cr.path.size()))
        kind = cr.end == End::Collision ? "junction" : (cr.end == End::Edge ? "edge" : "tip");
      else kind = "junction";  // another crack ends here, or a branch starts here
      add(p, static_cast<int>(c), static_cast<int>(t), kind);
    }
  }
  // A branch's origin on its parent reads as a branch, not a junction.
  for (const Crack& cr : doc.cracks)
    if (cr.branch) {
      size_t q = static_cast<size_t>(cr.path.front().j) * doc.w + cr.path.front().i;
      if (seen[q] >= 0 && nodes[seen[q]].kind != "impact") nodes[seen[q]].kind = "branch";
    }
  for (int k = 0; k + 1 < n; ++k)
    for (const Topo& t : nodes) {
      Link l;
      l.layer = k;
      l.point = t.p;
      l.crack = t.crack;
      auto idx = [&](int layer) {
        const auto& path = res.layers[layer].cracks[t.crack].path;
        return static_cast<int>(std::find(path.begin(), path.end(), t.p) - path.begin());
      };
      l.node_a = idx(k);
      l.node_b = idx(k + 1);
      l.kind = t.kind;
      res.links.push_back(l);
    }
  return res;
}

}  // namespace crackkit
