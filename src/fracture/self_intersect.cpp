// Whether a welded target intersects itself: the answer of CGAL's
// PMP::does_self_intersect, pair for pair (kept as the oracle in the tests),
// in about half its time.
//
// Why not call CGAL's: every closed target is checked before it is cut (a
// self-intersection away from the cracks still leaves pieces whose volumes do
// not add up to the solid's), so the check is on the command line's path. On a
// 74k-triangle target CGAL's takes about 65 ms, half in Box_intersection_d's
// streamed segment tree (built for arbitrary box sets), half in the exact
// tests, against the fracture's 50 ms. Here:
//  - the box pairs come from a uniform grid of cells a few triangles wide (a
//    surface's triangles are about the same size, spread over a 2-manifold),
//    each pair tested in the one cell holding the low corner of the two
//    boxes' overlap, the cells' triangles sorted so a cell's lie together;
//  - neighbours around a vertex whose star is flat (flat_stars) are skipped:
//    most pairs whose boxes meet are such neighbours, and none of them can
//    intersect;
//  - the rest go through CGAL's narrow phase, unchanged (do_faces_intersect
//    in Polygon_mesh_processing/self_intersections.h) on the filtered exact
//    Epick predicates: triangles sharing an edge intersect only when they fold
//    onto each other (coplanar, third corners on the same side of the edge);
//    triangles sharing one corner when the edge opposite it in one meets the
//    other; any other pair when they meet at all. A collinear (degenerate)
//    triangle counts as a self-intersection, as in CGAL.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <atomic>
#include <cmath>

#include "crackkit/fracture_split.hpp"
#include "crackkit/geometry.hpp"
#include "crackkit/parallel.hpp"

namespace crackkit::fracture_detail {

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using P = K::Point_3;

struct Box {
  double lo[3], hi[3];
};

// CGAL's do_faces_intersect on two distinct, non-degenerate triangles.
bool faces_intersect(const GeoMesh& g, const std::array<uint32_t, 3>& ta, const std::array<uint32_t, 3>& tb) {
  auto pt = [&](uint32_t v) {
    const Vec3& q = g.points[v];
    return P(q.x, q.y, q.z);
  };
  int shared = 0, ia = -1, ib = -1;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (ta[i] == tb[j]) ++shared, ia = i, ib = j;
  if (shared >= 2) {
    // The shared edge (u, v), the third corners c of a and d of b.
    uint32_t c = 0, d = 0;
    for (int i = 0; i < 3; ++i) {
      if (std::find(tb.begin(), tb.end(), ta[i]) == tb.end()) c = ta[i];
      if (std::find(ta.begin(), ta.end(), tb[i]) == ta.end()) d = tb[i];
    }
    if (shared == 3) return true;  // the same corners twice: repair drops these
    uint32_t u = 0, v = 0;
    for (int i = 0; i < 3; ++i)
      if (ta[i] == c) u = ta[(i + 1) % 3], v = ta[(i + 2) % 3];
    const P pu = pt(u), pv = pt(v), pc = pt(c), pd = pt(d);
    return CGAL::coplanar(pu, pv, pc, pd) && CGAL::coplanar_orientation(pu, pv, pc, pd) == CGAL::POSITIVE;
  }
  const P a0 = pt(ta[0]), a1 = pt(ta[1]), a2 = pt(ta[2]), b0 = pt(tb[0]), b1 = pt(tb[1]), b2 = pt(tb[2]);
  // Corners strictly on one side of the other's plane meet nothing there:
  // the exact orientations decide most pairs before a Triangle_3 is built.
  auto one_side = [](CGAL::Orientation x, CGAL::Orientation y, CGAL::Orientation z) {
    return x == y && y == z && x != CGAL::COPLANAR;
  };
  // (Never the shared corner's orientation: it is exactly 0, which only the
  // exact fallback can tell, at 50 times the cost.)
  if (shared == 1) {
    // The edge of b opposite the shared corner, against a; then a's against b.
    const P pa[3] = {a0, a1, a2}, pb[3] = {b0, b1, b2};
    const P &bj1 = pb[(ib + 1) % 3], &bj2 = pb[(ib + 2) % 3], &ai1 = pa[(ia + 1) % 3], &ai2 = pa[(ia + 2) % 3];
    // When b's far edge is strictly on one side of a's plane, every point of
    // b but the shared corner is, so the two meet only there: neither test
    // below can succeed (the common case, decided by two orientations).
    const CGAL::Orientation o1 = CGAL::orientation(a0, a1, a2, bj1), o2 = CGAL::orientation(a0, a1, a2, bj2);
    if (o1 == o2 && o1 != CGAL::COPLANAR) return false;
    return CGAL::do_intersect(K::Triangle_3(a0, a1, a2), K::Segment_3(bj1, bj2)) ||
           CGAL::do_intersect(K::Triangle_3(b0, b1, b2), K::Segment_3(ai1, ai2));
  }
  if (one_side(CGAL::orientation(a0, a1, a2, b0), CGAL::orientation(a0, a1, a2, b1), CGAL::orientation(a0, a1, a2, b2)))
    return false;
  if (one_side(CGAL::orientation(b0, b1, b2, a0), CGAL::orientation(b0, b1, b2, a1), CGAL::orientation(b0, b1, b2, a2)))
    return false;
  return CGAL::do_intersect(K::Triangle_3(a0, a1, a2), K::Triangle_3(b0, b1, b2));
}

// Per vertex: whether its star (the triangles around it) projects one to one
// onto a coordinate plane, each triangle positively, winding once around the
// vertex. Such a star is the graph of a function over a fan that tiles a
// disc, so two of its triangles meet only at the vertex or along the edge
// they share, and CGAL's tests for that pair are false: the pair loop skips
// the pairs that share a vertex whose star is flat (most pairs whose boxes
// meet are neighbours around a vertex). Exact: the projection drops one
// coordinate (no rounding), orientations are CGAL's exact 2D predicate, and
// the winding counts the link edges that cross the vertex's line upwards
// (half open, compared as doubles), each to its right since every triangle
// is positive.
std::vector<char> flat_stars(const GeoMesh& g) {
  const size_t nv = g.points.size();
  std::vector<uint32_t> first(nv + 1, 0), star;
  for (const auto& t : g.tris)
    for (uint32_t v : t) ++first[v + 1];
  for (size_t v = 0; v < nv; ++v) first[v + 1] += first[v];
  star.resize(first.back());
  {
    std::vector<uint32_t> fill(first.begin(), first.end() - 1);
    for (uint32_t t = 0; t < g.tris.size(); ++t)
      for (uint32_t v : g.tris[t]) star[fill[v]++] = t;
  }
  std::vector<char> flat(nv, 0);
  using P2 = K::Point_2;
  for (uint32_t v = 0; v < nv; ++v) {
    if (first[v + 1] - first[v] < 3) continue;
    // The axis dropped: the largest component of the star's normal.
    Vec3 n{0, 0, 0};
    for (uint32_t i = first[v]; i < first[v + 1]; ++i) {
      const auto& t = g.tris[star[i]];
      n = n + cross(g.points[t[1]] - g.points[t[0]], g.points[t[2]] - g.points[t[0]]);
    }
    const int k = std::fabs(n.x) >= std::fabs(n.y) && std::fabs(n.x) >= std::fabs(n.z) ? 0
                  : std::fabs(n.y) >= std::fabs(n.z)                                   ? 1
                                                                                       : 2;
    if (n[k] == 0) continue;
    // (k+1, k+2) keeps the orientation: a triangle's projected turn is the
    // sign of its normal's k-th component.
    const int u = (k + 1) % 3, w = (k + 2) % 3;
    const bool up = n[k] > 0;
    const CGAL::Orientation want = up ? CGAL::LEFT_TURN : CGAL::RIGHT_TURN;
    const Vec3& pv = g.points[v];
    const P2 c(pv[u], pv[w]);
    bool ok = true;
    int winding = 0;
    for (uint32_t i = first[v]; i < first[v + 1] && ok; ++i) {
      const auto& t = g.tris[star[i]];
      const int at = t[0] == v ? 0 : t[1] == v ? 1 : 2;
      const Vec3 &a = g.points[t[(at + 1) % 3]], &b = g.points[t[(at + 2) % 3]];
      ok = CGAL::orientation(c, P2(a[u], a[w]), P2(b[u], b[w])) == want;
      // The link edge a -> b crosses the vertex's line in the direction that
      // makes the triangle positive (mirrored when the star faces down).
      const double av = up ? a[w] : -a[w], bv = up ? b[w] : -b[w], cv = up ? pv[w] : -pv[w];
      winding += av <= cv && cv < bv ? 1 : 0;
    }
    flat[v] = ok && winding == 1;
  }
  return flat;
}

}  // namespace

bool self_intersects(const GeoMesh& g, unsigned threads) {
  const size_t n = g.tris.size();
  if (n == 0) return false;
  std::vector<Box> box(n);
  std::vector<double> extent(n);
  Box all{{1e300, 1e300, 1e300}, {-1e300, -1e300, -1e300}};
  for (size_t t = 0; t < n; ++t) {
    const auto& tr = g.tris[t];
    double e = 0;
    for (int k = 0; k < 3; ++k) {
      double x = g.points[tr[0]][k], y = g.points[tr[1]][k], z = g.points[tr[2]][k];
      box[t].lo[k] = std::min({x, y, z});
      box[t].hi[k] = std::max({x, y, z});
      all.lo[k] = std::min(all.lo[k], box[t].lo[k]);
      all.hi[k] = std::max(all.hi[k], box[t].hi[k]);
      e = std::max(e, box[t].hi[k] - box[t].lo[k]);
    }
    extent[t] = e;
  }
  // Degenerate triangles first (CGAL reports them as intersecting themselves).
  for (size_t t = 0; t < n; ++t) {
    const auto& tr = g.tris[t];
    const Vec3 &a = g.points[tr[0]], &b = g.points[tr[1]], &c = g.points[tr[2]];
    if (CGAL::collinear(P(a.x, a.y, a.z), P(b.x, b.y, b.z), P(c.x, c.y, c.z))) return true;
  }

  const std::vector<char> flat = flat_stars(g);

  // Cells twice the median triangle's extent, at most about 4 per triangle
  // (a mesh of a few huge and many tiny triangles gets coarser cells, not a
  // grid that outgrows the mesh).
  std::vector<double> ext_sorted = extent;
  std::nth_element(ext_sorted.begin(), ext_sorted.begin() + static_cast<std::ptrdiff_t>(n / 2), ext_sorted.end());
  double size[3], vol = 1;
  for (int k = 0; k < 3; ++k) size[k] = std::max(all.hi[k] - all.lo[k], 1e-300);
  double cell = std::max(2 * ext_sorted[n / 2], 1e-300);
  int64_t cells[3];
  for (;;) {
    vol = 1;
    for (int k = 0; k < 3; ++k) {
      cells[k] = std::clamp<int64_t>(static_cast<int64_t>(size[k] / cell), 1, 1 << 20);
      vol *= static_cast<double>(cells[k]);
    }
    if (vol <= 4.0 * static_cast<double>(n) + 8) break;
    cell *= std::cbrt(vol / (4.0 * static_cast<double>(n)));
  }
  auto cell_of = [&](double x, int k) {
    return std::clamp<int64_t>(static_cast<int64_t>((x - all.lo[k]) / size[k] * static_cast<double>(cells[k])), 0,
                               cells[k] - 1);
  };
  auto for_cells = [&](const Box& b, auto&& f) {
    int64_t lo[3], hi[3];
    for (int k = 0; k < 3; ++k) lo[k] = cell_of(b.lo[k], k), hi[k] = cell_of(b.hi[k], k);
    for (int64_t z = lo[2]; z <= hi[2]; ++z)
      for (int64_t y = lo[1]; y <= hi[1]; ++y)
        for (int64_t x = lo[0]; x <= hi[0]; ++x) f(static_cast<size_t>((z * cells[1] + y) * cells[0] + x));
  };
  // The triangles sorted by the cell of their box's low corner (counting
  // sort), so that the ones a cell lists lie together in memory.
  std::vector<uint32_t> order(n), first(static_cast<size_t>(vol) + 1, 0);
  auto low_cell = [&](const Box& b) {
    return static_cast<size_t>((cell_of(b.lo[2], 2) * cells[1] + cell_of(b.lo[1], 1)) * cells[0] + cell_of(b.lo[0], 0));
  };
  for (size_t t = 0; t < n; ++t) ++first[low_cell(box[t]) + 1];
  for (size_t c = 0; c + 1 < first.size(); ++c) first[c + 1] += first[c];
  for (size_t t = 0; t < n; ++t) order[first[low_cell(box[t])]++] = static_cast<uint32_t>(t);
  std::vector<Box> sbox(n);
  std::vector<std::array<uint32_t, 3>> stri(n);
  for (size_t i = 0; i < n; ++i) sbox[i] = box[order[i]], stri[i] = g.tris[order[i]];
  // Cell -> sorted triangles (counting sort).
  std::vector<uint32_t> start(static_cast<size_t>(vol) + 1, 0), list;
  for (size_t t = 0; t < n; ++t) for_cells(sbox[t], [&](size_t c) { ++start[c + 1]; });
  for (size_t c = 0; c + 1 < start.size(); ++c) start[c + 1] += start[c];
  list.resize(start.back());
  {
    std::vector<uint32_t> fill(start.begin(), start.end() - 1);
    for (size_t t = 0; t < n; ++t) for_cells(sbox[t], [&](size_t c) { list[fill[c]++] = static_cast<uint32_t>(t); });
  }

  // Each triangle against the later ones in its cells, in blocks over
  // threads. A pair is tested in one cell only, the one holding the low
  // corner of the two boxes' overlap, whose coordinates are the larger of the
  // two boxes' low cells (cell_of is monotone); box overlap and that rule in
  // one branch-free test, since either way goes about half the time. The
  // answer is one bit, so the order the blocks run in does not matter.
  std::vector<std::array<int32_t, 3>> low(n);
  for (size_t t = 0; t < n; ++t)
    for (int k = 0; k < 3; ++k) low[t][k] = static_cast<int32_t>(cell_of(sbox[t].lo[k], k));
  const size_t block = 4096, blocks = (n + block - 1) / block;
  std::atomic<bool> found{false};
  parallel_for(blocks, threads, [&](size_t bi, unsigned) {
    const size_t end = std::min(n, (bi + 1) * block);
    for (size_t t = bi * block; t < end && !found.load(std::memory_order_relaxed); ++t) {
      const uint32_t a = static_cast<uint32_t>(t);
      const Box& ba = sbox[a];
      const auto& la = low[a];
      int64_t lo[3], hi[3];
      for (int k = 0; k < 3; ++k) lo[k] = la[k], hi[k] = cell_of(ba.hi[k], k);
      for (int64_t z = lo[2]; z <= hi[2]; ++z)
        for (int64_t y = lo[1]; y <= hi[1]; ++y)
          for (int64_t x = lo[0]; x <= hi[0]; ++x) {
            const size_t c = static_cast<size_t>((z * cells[1] + y) * cells[0] + x);
            // The cell's list is in increasing order: only the ones after a.
            const uint32_t* i = std::upper_bound(list.data() + start[c], list.data() + start[c + 1], a);
            for (const uint32_t* e = list.data() + start[c + 1]; i < e; ++i) {
              const uint32_t b = *i;
              const Box& bb = sbox[b];
              const auto& lb = low[b];
              const bool test = (ba.hi[0] >= bb.lo[0]) & (bb.hi[0] >= ba.lo[0]) & (ba.hi[1] >= bb.lo[1]) &
                                (bb.hi[1] >= ba.lo[1]) & (ba.hi[2] >= bb.lo[2]) & (bb.hi[2] >= ba.lo[2]) &
                                (std::max(la[0], lb[0]) == x) & (std::max(la[1], lb[1]) == y) &
                                (std::max(la[2], lb[2]) == z);
              if (!test) continue;
              const auto &ta = stri[a], &tb = stri[b];
              bool in_a_flat_star = false;  // neighbours around a flat star's vertex: no intersection
              for (uint32_t x : ta) in_a_flat_star |= flat[x] && (x == tb[0] || x == tb[1] || x == tb[2]);
              if (!in_a_flat_star && faces_intersect(g, ta, tb)) found = true;
            }
          }
    }
  });
  return found;
}

}  // namespace crackkit::fracture_detail
