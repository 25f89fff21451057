// Topology-preserving chain simplification (crackkit/simplify.hpp).
//
// Algorithm: Douglas-Peucker (D. Douglas, T. Peucker, "Algorithms for the
// reduction of the number of points required to represent a digitized line
// or its caricature", The Canadian Cartographer 10(2), 1973), made
// topology-preserving in the way of A. Saalfeld ("Topologically consistent
// line simplification with the Douglas-Peucker algorithm", Cartography and
// GIS 26(1), 1999): a shortcut within tolerance is still refused, and the
// range split at its farthest point, when taking it would change the planar
// graph. The test is exact (CGAL's filtered predicates through
// crackkit/cells.hpp): the shortcut may meet no other edge of the layer but
// at its two end points, and then not along it; and the loop it closes with
// the points it replaces may wind around no other vertex. With both, the old
// and the new route bound regions free of the rest of the graph, so the swap
// is an isotopy and every face (cell) keeps its boundary chain sides.
//
// Why here and not in cracklayer: layers are grid paths (crackenclose routes
// its joins on the grid, node indices link the layers); only the cells file
// has every chain of every layer (cracks, joins, borders, extensions, disc
// rims) and the cells they bound, so this is the one place where every wall
// polyline can be simplified and checked against the whole graph it lies in.
#include "crackkit/simplify.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

#include "crackkit/cells.hpp"

namespace crackkit {

namespace {

bool same(Vec2 a, Vec2 b) { return a.x == b.x && a.y == b.y; }

struct Box {
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  void add(Vec2 p) {
    x0 = std::min(x0, p.x), y0 = std::min(y0, p.y);
    x1 = std::max(x1, p.x), y1 = std::max(y1, p.y);
  }
  bool meets(const Box& o) const { return x0 <= o.x1 && o.x0 <= x1 && y0 <= o.y1 && o.y0 <= y1; }
  bool holds(Vec2 p) const { return x0 <= p.x && p.x <= x1 && y0 <= p.y && p.y <= y1; }
};

bool same(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](Vec2 p, Vec2 q) { return same(p, q); });
}

double seg_distance(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a, ap = p - a;
  const double l2 = dot(ab, ab);
  double t = l2 > 0 ? dot(ap, ab) / l2 : 0;
  t = std::clamp(t, 0.0, 1.0);
  const double dist = length(ap - ab * t);
  // Overflowing coordinates (a broken file) give NaN: such a point is never
  // within tolerance, so it stays and the file fails where it would have.
  return std::isnan(dist) ? HUGE_VAL : dist;
}

class Simplifier {
 public:
  Simplifier(CellsDoc& d, double tol, SimplifyStats& st) : d_(d), tol_(tol), st_(st) {
    // Simplification only removes points, so a chain's original box bounds
    // it throughout: a safe filter for the exact tests.
    box_.resize(d.layers.size());
    for (size_t l = 0; l < d.layers.size(); ++l)
      for (const auto& pts : d.layers[l].chain_points) {
        Box b;
        for (Vec2 p : pts) b.add(p);
        box_[l].push_back(b);
      }
  }

  void run() {
    const size_t nc = d_.chains.size();
    for (size_t c = 0; c < nc; ++c) {
      // Layers where the chain has the same points share one simplification.
      std::vector<char> done(d_.layers.size(), 0);
      for (size_t l = 0; l < d_.layers.size(); ++l) {
        if (done[l]) continue;
        std::vector<size_t> group;
        for (size_t m = l; m < d_.layers.size(); ++m)
          if (!done[m] && same(d_.layers[m].chain_points[c], d_.layers[l].chain_points[c])) {
            group.push_back(m);
            done[m] = 1;
          }
        simplify(c, group);
      }
    }
  }

 private:
  // Douglas-Peucker over one chain (the same points in every layer of group),
  // ranges taken depth first, left before right, so the result is the same
  // on every run.
  void simplify(size_t c, const std::vector<size_t>& group) {
    const std::vector<Vec2> P = d_.layers[group[0]].chain_points[c];
    // A route on mip level k followed a texture 2^k times coarser than the
    // grid: it is simplified 2^k times as coarsely (a chain several layers
    // share, as finely as the finest of them needs).
    double tol = HUGE_VAL;
    for (size_t l : group) tol = std::min(tol, tol_ * std::ldexp(1.0, std::max(0, d_.layers[l].mip)));
    const size_t n = P.size();
    if (n < 3) return;
    keep_.assign(n, 1);
    std::vector<std::pair<size_t, size_t>> ranges;
    if (same(P.front(), P.back())) {
      // A closed chain: its far point is fixed too, or the loop would close on
      // a zero-length shortcut.
      if (n < 5) return;
      size_t far = 1;
      for (size_t k = 2; k + 1 < n; ++k)
        if (length(P[k] - P[0]) > length(P[far] - P[0])) far = k;
      ranges = {{far, n - 1}, {0, far}};
    } else {
      ranges = {{0, n - 1}};
    }
    while (!ranges.empty()) {
      auto [i, j] = ranges.back();
      ranges.pop_back();
      if (j < i + 2) continue;
      size_t far = i + 1;
      double dmax = -1;
      for (size_t k = i + 1; k < j; ++k) {
        const double dk = seg_distance(P[k], P[i], P[j]);
        if (dk > dmax) dmax = dk, far = k;
      }
      if (dmax <= tol) {
        if (shortcut_ok(c, group, P, i, j)) {
          for (size_t k = i + 1; k < j; ++k) keep_[k] = 0;
          st_.max_deviation = std::max(st_.max_deviation, dmax);
          continue;
        }
        ++st_.refused;
      }
      ranges.push_back({far, j});
      ranges.push_back({i, far});
    }
    std::vector<Vec2> out;
    for (size_t k = 0; k < n; ++k)
      if (keep_[k]) out.push_back(P[k]);
    for (size_t l : group) d_.layers[l].chain_points[c] = out;
  }

  bool shortcut_ok(size_t c, const std::vector<size_t>& group, const std::vector<Vec2>& P, size_t i, size_t j) const {
    const Vec2 a = P[i], b = P[j];
    Box sb, lb;  // the shortcut's box, and the loop's (which holds it)
    sb.add(a), sb.add(b);
    for (size_t k = i; k <= j; ++k) lb.add(P[k]);
    auto vertex_inside = [&](Vec2 q) {
      return lb.holds(q) && !same(q, a) && !same(q, b) && cells::winding(P.data() + i, j - i + 1, q) != 0;
    };
    // The chain itself, as it stands outside the range.
    size_t prev = SIZE_MAX;
    for (size_t k = 0; k < P.size(); ++k) {
      if (!keep_[k] || (k > i && k < j)) continue;
      if (prev != SIZE_MAX && !(prev == i && k == j)) {
        Box eb;
        eb.add(P[prev]), eb.add(P[k]);
        if (eb.meets(sb) && cells::edges_conflict(a, b, P[prev], P[k])) return false;
      }
      if (k != i && k != j && vertex_inside(P[k])) return false;
      prev = k;
    }
    for (size_t l : group) {
      const auto& chains = d_.layers[l].chain_points;
      for (size_t e = 0; e < chains.size(); ++e) {
        if (e == c || !box_[l][e].meets(lb)) continue;
        const auto& Q = chains[e];
        for (size_t k = 0; k + 1 < Q.size(); ++k) {
          Box eb;
          eb.add(Q[k]), eb.add(Q[k + 1]);
          if (eb.meets(sb) && cells::edges_conflict(a, b, Q[k], Q[k + 1])) return false;
        }
        for (Vec2 q : Q)
          if (vertex_inside(q)) return false;
      }
    }
    return true;
  }

  CellsDoc& d_;
  double tol_;
  SimplifyStats& st_;
  std::vector<std::vector<Box>> box_;  // per layer, per chain
  std::vector<char> keep_;             // of the chain being simplified
};

size_t count_points(const CellsDoc& d) {
  size_t n = 0;
  for (const CellsLayer& L : d.layers)
    for (const auto& pts : L.chain_points) n += pts.size();
  return n;
}

}  // namespace

SimplifyStats simplify_chains(CellsDoc& d, double tolerance) {
  SimplifyStats st;
  st.tolerance = tolerance;
  st.points_before = count_points(d);
  if (tolerance > 0) {
    Simplifier(d, tolerance, st).run();
    // Cells keep their rings; only their areas and centroids change.
    for (CellsLayer& L : d.layers) {
      // A hand-written cells file may leave areas and centroids out.
      L.area.resize(d.cells.size());
      L.centroid.resize(d.cells.size());
      std::vector<std::vector<Vec2>> all;
      for (const Cell& cell : d.cells) {
        std::vector<std::vector<Vec2>> loops{ring_points(L, cell.outer)};
        for (const CellRing& h : cell.holes) loops.push_back(ring_points(L, h));
        L.area[cell.id] = cells::exact_loops_area(loops);
        double a2 = 0, cx = 0, cy = 0;
        for (const auto& loop : loops)
          for (size_t i = 0; i < loop.size(); ++i) {
            const Vec2 u = loop[i], v = loop[(i + 1) % loop.size()];
            const double w = u.x * v.y - v.x * u.y;
            a2 += w;
            cx += (u.x + v.x) * w;
            cy += (u.y + v.y) * w;
          }
        L.centroid[cell.id] = {cx / (3 * a2), cy / (3 * a2)};
        for (auto& loop : loops) all.push_back(std::move(loop));
      }
      L.enclosed_area = cells::exact_loops_area(all);
    }
  }
  st.points_after = count_points(d);
  return st;
}

}  // namespace crackkit
