// Chain simplification (crackkit/simplify.hpp) on hand-made cells: ends
// fixed, points only removed, within tolerance, no new crossing or touch, the
// same cells in every layer (re-volumized from the simplified points), and
// the lofted volumes still closed and summing to the enclosed area x depth.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "cells_check.hpp"
#include "crackkit/simplify.hpp"

using namespace crackkit;

namespace {

using Poly = std::vector<Vec2>;

// A grid staircase from (x0, y0) along the line of slope k (> 0): a
// horizontal step, then the vertical steps that catch the line up; `shift`
// moves its middle up or down by whole steps (another layer's route).
Poly staircase(int x0, int y0, int x1, double k, int shift = 0) {
  Poly p{{double(x0), double(y0)}};
  int y = y0;
  for (int x = x0 + 1; x <= x1; ++x) {
    // The last column's catch-up steps are taken before the last horizontal
    // one: the path must not run along the border it ends on.
    const bool last = x == x1;
    if (!last) p.push_back({double(x), double(y)});
    // The shift stays clear of the last columns so no column turns back.
    const int target = y0 + int(std::lround(k * (x - x0))) + (x + 3 <= x1 ? shift : 0);
    while (y != target) {
      y += target > y ? 1 : -1;
      p.push_back({double(last ? x - 1 : x), double(y)});
    }
    if (last) p.push_back({double(x), double(y)});
  }
  return p;
}

// The square [0, n]^2's border as four chains split at the given points,
// every grid step a point (collinear runs the simplifier must straighten).
std::vector<Poly> border(int n, const std::vector<Vec2>& on_left, const std::vector<Vec2>& on_right,
                         const std::vector<Vec2>& on_bottom = {}) {
  auto run = [](Vec2 a, Vec2 b) {
    Poly p;
    const int steps = int(std::lround(std::max(std::fabs(b.x - a.x), std::fabs(b.y - a.y))));
    for (int s = 0; s <= steps; ++s) p.push_back(a + (b - a) * (double(s) / steps));
    return p;
  };
  std::vector<Poly> out;
  std::vector<Vec2> ring{{0, 0}};
  for (Vec2 q : on_bottom) ring.push_back(q);
  ring.push_back({double(n), 0});
  for (Vec2 q : on_right) ring.push_back(q);
  ring.push_back({double(n), double(n)});
  ring.push_back({0, double(n)});
  for (auto it = on_left.rbegin(); it != on_left.rend(); ++it) ring.push_back(*it);
  for (size_t i = 0; i < ring.size(); ++i) out.push_back(run(ring[i], ring[(i + 1) % ring.size()]));
  return out;
}

Pslg make_pslg(const std::vector<std::vector<Poly>>& layers, int n) {
  Pslg p;
  p.has_grid = true;
  p.grid_w = p.grid_h = n + 1;
  p.depth = 0.1;
  for (size_t c = 0; c < layers[0].size(); ++c) p.chains.push_back({static_cast<int>(c), "crack"});
  for (size_t k = 0; k < layers.size(); ++k)
    p.layers.push_back(
        cells_check::layer_of(layers[k], static_cast<int>(k), 0.1 * k / std::max<size_t>(1, layers.size() - 1)));
  return p;
}

// The simplified cells' points as a PSLG again (one chain per cells chain).
Pslg pslg_of(const CellsDoc& d) {
  std::vector<std::vector<Poly>> layers;
  for (const CellsLayer& L : d.layers) layers.push_back(L.chain_points);
  return make_pslg(layers, d.grid_w - 1);
}

double dist_to_segment(Vec2 p, Vec2 a, Vec2 b) {
  Vec2 ab = b - a;
  double t = std::clamp(dot(p - a, ab) / dot(ab, ab), 0.0, 1.0);
  return length(p - a - ab * t);
}

// Every invariant of a simplification of `before` into `after` with tolerance tol.
void check_simplified(const CellsDoc& before, const CellsDoc& after, double tol, const std::string& what) {
  ASSERT_EQ(before.layers.size(), after.layers.size());
  for (size_t l = 0; l < before.layers.size(); ++l)
    for (size_t c = 0; c < before.chains.size(); ++c) {
      const Poly &P = before.layers[l].chain_points[c], &Q = after.layers[l].chain_points[c];
      ASSERT_GE(Q.size(), 2u) << what;
      EXPECT_EQ(Q.front(), P.front()) << what << ": chain " << c << " moved its start";
      EXPECT_EQ(Q.back(), P.back()) << what << ": chain " << c << " moved its end";
      // A subsequence of the original points, each removed point within tol of its replacement.
      size_t i = 0;
      for (size_t q = 0; q + 1 < Q.size(); ++q) {
        while (i < P.size() && P[i] != Q[q]) ++i;
        ASSERT_LT(i, P.size()) << what << ": a point that was not in chain " << c;
        size_t j = i + 1;
        while (j < P.size() && P[j] != Q[q + 1]) {
          EXPECT_LE(dist_to_segment(P[j], Q[q], Q[q + 1]), tol + 1e-12) << what;
          ++j;
        }
        ASSERT_LT(j, P.size()) << what;
        i = j;
      }
    }
  // No crossing, overlap or touch (exact), and the very same cells: the
  // simplified points volumize into cells of the areas the rings give.
  Pslg p = pslg_of(after);
  cells_check::pslg_planar(p, what);
  CellsDoc again = volumize(p, "simplified");
  ASSERT_EQ(again.cells.size(), after.cells.size()) << what;
  for (size_t l = 0; l < after.layers.size(); ++l) {
    std::vector<double> a = again.layers[l].area, b = after.layers[l].area;
    std::sort(a.begin(), a.end());
    std::sort(b.begin(), b.end());
    for (size_t i = 0; i < a.size(); ++i) EXPECT_NEAR(a[i], b[i], 1e-9 * b[i]) << what << " layer " << l;
    EXPECT_NEAR(again.layers[l].enclosed_area, after.layers[l].enclosed_area, 1e-9) << what;
  }
  cells_check::cells_tile(after, what);
  // Lofted: closed, outward, shared walls exact, volumes = enclosed area x depth.
  LoftedPattern lp = loft_cells(after, "simplified");
  auto s = cells_check::loft_valid(lp, what);
  if (cells_check::outer_walls_vertical(after)) {
    const double enclosed = after.layers[0].enclosed_area * lp.scale * lp.scale;
    EXPECT_NEAR(s.total, enclosed * after.depth, 1e-9 * s.total) << what;
  }
}

}  // namespace

// A staircase across a square becomes a few segments; the border's collinear
// grid steps become one segment per side; ends stay; cells stay.
TEST(Simplify, StaircaseBecomesAFewSegments) {
  const int n = 20;
  Poly crack0 = staircase(0, 2, n, 0.8), crack1 = staircase(0, 2, n, 0.8, 1);  // layer 1 bulges a step up
  auto b = border(n, {{0, 2}}, {{double(n), 18}});
  std::vector<Poly> l0 = b, l1 = b;
  l0.push_back(crack0);
  l1.push_back(crack1);
  CellsDoc d = volumize(make_pslg({l0, l1}, n), "test");
  ASSERT_EQ(d.cells.size(), 2u);
  CellsDoc s = d;
  SimplifyStats st = simplify_chains(s, 1.5);
  check_simplified(d, s, 1.5, "staircase");
  EXPECT_LT(st.points_after * 4, st.points_before);
  EXPECT_LE(st.max_deviation, 1.5);
  for (size_t c = 0; c < s.chains.size(); ++c)
    if (d.layers[0].chain_points[c].size() > 2 && d.layers[0].chain_points[c].front().x == d.layers[0].chain_points[c].back().x)
      EXPECT_EQ(s.layers[0].chain_points[c].size(), 2u) << "a straight border side is one segment";
  // The border is the same in both layers, so it is simplified the same way:
  // the outer walls stay vertical and the volumes fill the slab exactly.
  EXPECT_TRUE(cells_check::outer_walls_vertical(s));
  // Fewer wall triangles than the staircase gives.
  EXPECT_LT(loft_cells(s, "s").wall_triangles * 4, loft_cells(d, "d").wall_triangles);
  // Tolerance 0: nothing changes.
  CellsDoc z = d;
  SimplifyStats st0 = simplify_chains(z, 0);
  EXPECT_EQ(st0.points_after, st0.points_before);
  for (size_t c = 0; c < d.chains.size(); ++c) EXPECT_EQ(z.layers[1].chain_points[c], d.layers[1].chain_points[c]);
}

// A layer routed on mip level k is simplified 2^k times as coarsely: the
// same two-unit bump stays in layer 0 (mip 0, tolerance 1.5) and goes in
// layer 1 (mip 1: 3); layer 0 is what it would be alone.
TEST(Simplify, DeeperMipLevelsSimplifyCoarser) {
  const int n = 20;
  Poly crack0{{0, 10}, {5, 10}, {5, 12}, {10, 12}, {10, 10}, {20, 10}};
  Poly crack1{{0, 10}, {4, 10}, {4, 12}, {9, 12}, {9, 10}, {20, 10}};
  auto b = border(n, {{0, 10}}, {{double(n), 10}});
  std::vector<Poly> l0 = b, l1 = b;
  l0.push_back(crack0);
  l1.push_back(crack1);
  CellsDoc d = volumize(make_pslg({l0, l1}, n), "test");
  d.layers[0].mip = 0;
  d.layers[1].mip = 1;
  const size_t c = d.chains.size() - 1;  // the crack
  ASSERT_EQ(d.layers[1].chain_points[c], crack1);
  CellsDoc s = d, flat = d;
  flat.layers[1].mip = 0;
  SimplifyStats st = simplify_chains(s, 1.5);
  simplify_chains(flat, 1.5);
  check_simplified(d, s, 3.0, "mip");
  EXPECT_EQ(s.layers[0].chain_points[c], flat.layers[0].chain_points[c]) << "layer 0 as at mip 0 throughout";
  EXPECT_GT(s.layers[0].chain_points[c].size(), 2u) << "layer 0 keeps some of its two-unit bump";
  EXPECT_GT(flat.layers[1].chain_points[c].size(), 2u) << "so would layer 1 at mip 0";
  EXPECT_EQ(s.layers[1].chain_points[c], (Poly{{0, 10}, {20, 10}})) << "at mip 1 the bump is within tolerance";
  EXPECT_GT(st.max_deviation, 1.5);
  EXPECT_LE(st.max_deviation, 3.0);
}

// An island (a closed chain: a cell inside the upper cell) sits between a
// bump of the crack and the bump's shortcut. Taking the shortcut would touch
// nothing but would move the island into the lower cell: refused.
TEST(Simplify, ShortcutThatWouldSwallowAnIslandIsRefused) {
  const int n = 20;
  Poly crack{{0, 10}, {5, 10}, {5, 11}, {10, 11}, {10, 10}, {20, 10}};
  Poly island{{6, 10.25}, {9, 10.25}, {9, 10.75}, {6, 10.75}, {6, 10.25}};
  auto b = border(n, {{0, 10}}, {{double(n), 10}});
  std::vector<Poly> l0 = b;
  l0.push_back(crack);
  l0.push_back(island);
  CellsDoc d = volumize(make_pslg({l0}, n), "test");
  ASSERT_EQ(d.cells.size(), 3u);
  CellsDoc s = d;
  SimplifyStats st = simplify_chains(s, 2.0);
  EXPECT_GE(st.refused, 1u);
  check_simplified(d, s, 2.0, "island");
  // The bump keeps the corners that hold the island above the crack.
  size_t crack_chain = 0;
  for (size_t c = 0; c < d.chains.size(); ++c)
    if (d.layers[0].chain_points[c].front() == Vec2{0, 10} && d.layers[0].chain_points[c].back() == Vec2{20, 10})
      crack_chain = c;
  EXPECT_GE(s.layers[0].chain_points[crack_chain].size(), 4u);
}

// A crack with a tall bump, and a dangling crack from the bottom whose tip
// lies exactly on the bump's shortcut (but not on the crack): the shortcut
// would touch it, and is refused; the tip one step higher, inside the bump,
// is refused as a vertex inside the loop. Either way the layer stays strict.
TEST(Simplify, ShortcutThatWouldTouchATipIsRefused) {
  const int n = 30;
  auto line = [](Vec2 a, Vec2 b, Poly& p) {
    const int steps = int(std::lround(std::max(std::fabs(b.x - a.x), std::fabs(b.y - a.y))));
    for (int s = p.empty() ? 0 : 1; s <= steps; ++s) p.push_back(a + (b - a) * (double(s) / steps));
  };
  Poly bump;
  line({0, 8}, {10, 8}, bump);
  line({10, 8}, {10, 14}, bump);
  line({10, 14}, {20, 14}, bump);
  line({20, 14}, {20, 8}, bump);
  line({20, 8}, {30, 8}, bump);
  for (double tip : {8.0, 9.0}) {
    Poly dangling;
    line({15, 0}, {15, tip}, dangling);
    std::vector<Poly> l0 = border(n, {{0, 8}}, {{double(n), 8}}, {{15, 0}});
    l0.push_back(bump);
    l0.push_back(dangling);
    CellsDoc d = volumize(make_pslg({l0}, n), "test");
    ASSERT_EQ(d.cells.size(), 2u);
    CellsDoc s = d;
    SimplifyStats st = simplify_chains(s, 10.0);
    EXPECT_GE(st.refused, 1u) << "tip at " << tip;
    check_simplified(d, s, 10.0, "tip at " + std::to_string(tip));
    // Without the dangling crack the bump becomes one segment.
    std::vector<Poly> free = border(n, {{0, 8}}, {{double(n), 8}}, {{15, 0}});
    free.push_back(bump);
    CellsDoc f = volumize(make_pslg({free}, n), "test");
    simplify_chains(f, 10.0);
    for (const auto& cp : f.layers[0].chain_points) EXPECT_EQ(cp.size(), 2u);
  }
}

// Two staircases one step apart, and a coarse tolerance: each alone would
// become one segment, but shortcuts that cross or touch the other crack are
// refused, so the layer stays a planar graph with the same cells.
TEST(Simplify, CloseCracksNeverCrossOrTouch) {
  const int n = 30;
  // Two steps apart (a, b: three), each layer moving one crack a step.
  Poly a = staircase(0, 5, n, 0.5), b = staircase(0, 8, n, 0.5), c = staircase(0, 10, n, 0.5);
  auto brd = border(n, {{0, 5}, {0, 8}, {0, 10}}, {{double(n), 20}, {double(n), 23}, {double(n), 25}});
  std::vector<Poly> l0 = brd, l1 = brd, l2 = brd;
  l0.insert(l0.end(), {a, b, c});
  l1.insert(l1.end(), {a, staircase(0, 8, n, 0.5, -1), c});
  l2.insert(l2.end(), {staircase(0, 5, n, 0.5, 1), b, c});
  CellsDoc d = volumize(make_pslg({l0, l1, l2}, n), "test");
  for (double tol : {0.5, 1.0, 1.5, 3.0, 10.0}) {
    CellsDoc s = d;
    simplify_chains(s, tol);
    check_simplified(d, s, tol, "close cracks at tolerance " + std::to_string(tol));
  }
}

// The same input gives the same points (crackmesh output bytes depend on it).
TEST(Simplify, Deterministic) {
  const int n = 30;
  auto brd = border(n, {{0, 5}}, {{double(n), 20}});
  std::vector<Poly> l0 = brd, l1 = brd;
  l0.push_back(staircase(0, 5, n, 0.5));
  l1.push_back(staircase(0, 5, n, 0.5, 2));
  CellsDoc d = volumize(make_pslg({l0, l1}, n), "test");
  CellsDoc s1 = d, s2 = d;
  simplify_chains(s1, 1.5);
  simplify_chains(s2, 1.5);
  for (size_t l = 0; l < d.layers.size(); ++l)
    for (size_t c = 0; c < d.chains.size(); ++c) EXPECT_EQ(s1.layers[l].chain_points[c], s2.layers[l].chain_points[c]);
}
