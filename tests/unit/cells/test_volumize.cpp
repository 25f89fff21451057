// crackvolumize on hand-made PSLGs with known answers, and on invalid ones.
#include <gtest/gtest.h>

#include "cells_check.hpp"
#include "crackkit/error.hpp"

using namespace crackkit;

namespace {
// A one-layer PSLG from vertex and edge lists.
Pslg one_layer(const std::vector<std::array<double, 2>>& v, const std::vector<std::array<int, 2>>& e) {
  Json j = {{"format", "crackkit.pslg"}, {"version", 1}, {"generator", "test 1"}};
  Json L;
  L["vertices"] = v;
  L["edges"] = e;
  j["layers"] = Json::array({L});
  return pslg_from_json(j, "hand.json");
}
std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), Exit::BadInput);
    return e.message();
  }
  return "(no error)";
}
std::vector<double> sorted_areas(const CellsDoc& d) {
  std::vector<double> a = d.layers[0].area;
  std::sort(a.begin(), a.end());
  return a;
}
// The square [0,4]^2 as four edges over vertices 0..3.
const std::vector<std::array<double, 2>> kSquare = {{0, 0}, {4, 0}, {4, 4}, {0, 4}};
}  // namespace

// A plus sign in a square: four cells of area 4, each with two neighbours.
TEST(Volumize, PlusInSquareGivesFourCells) {
  Pslg p = one_layer({{0, 0}, {4, 0}, {4, 4}, {0, 4}, {2, 0}, {2, 4}, {0, 2}, {4, 2}, {2, 2}},
                     {{0, 4}, {4, 1}, {1, 7}, {7, 2}, {2, 5}, {5, 3}, {3, 6}, {6, 0}, {4, 8}, {8, 5}, {6, 8}, {8, 7}});
  CellsDoc d = volumize(p, "hand.json");
  ASSERT_EQ(d.cells.size(), 4u);
  EXPECT_EQ(sorted_areas(d), (std::vector<double>{4, 4, 4, 4}));
  EXPECT_EQ(d.layers[0].enclosed_area, 16.0);
  for (const Cell& c : d.cells) {
    EXPECT_EQ(c.neighbours.size(), 2u);
    EXPECT_TRUE(c.outside);
    EXPECT_TRUE(c.holes.empty());
  }
  cells_check::cells_tile(d, "plus");
}

// A five-pointed star outline with spokes from its centre to the inner
// corners: five kite cells of equal area, summing to the star's area.
TEST(Volumize, StarGivesFiveEqualKites) {
  std::vector<std::array<double, 2>> v{{0, 0}};
  std::vector<std::array<int, 2>> e;
  for (int k = 0; k < 10; ++k) {
    double r = k % 2 == 0 ? 10.0 : 4.0, a = M_PI / 2 + k * M_PI / 5;
    v.push_back({r * std::cos(a), r * std::sin(a)});
    e.push_back({1 + k, 1 + (k + 1) % 10});
    if (k % 2 == 1) e.push_back({0, 1 + k});
  }
  CellsDoc d = volumize(one_layer(v, e), "hand.json");
  ASSERT_EQ(d.cells.size(), 5u);
  const double star = 0.5 * 10 * 4 * std::sin(M_PI / 5) * 10;  // 10 triangles centre-outer-inner
  EXPECT_NEAR(d.layers[0].enclosed_area, star, 1e-12 * star);
  for (double a : d.layers[0].area) EXPECT_NEAR(a, star / 5, 1e-9);
  cells_check::cells_tile(d, "star");
}

// Nested squares: the ring between them is one cell with a hole, the inner
// square another cell; the ring's hole borders the inner cell.
TEST(Volumize, NestedSquaresGiveACellWithAHole) {
  Pslg p = one_layer({{0, 0}, {6, 0}, {6, 6}, {0, 6}, {2, 2}, {4, 2}, {4, 4}, {2, 4}},
                     {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6}, {6, 7}, {7, 4}});
  CellsDoc d = volumize(p, "hand.json");
  ASSERT_EQ(d.cells.size(), 2u);
  const Cell* ring = d.cells[0].holes.empty() ? &d.cells[1] : &d.cells[0];
  const Cell* inner = ring == &d.cells[0] ? &d.cells[1] : &d.cells[0];
  ASSERT_EQ(ring->holes.size(), 1u);
  EXPECT_EQ(d.layers[0].area[ring->id], 32.0);
  EXPECT_EQ(d.layers[0].area[inner->id], 4.0);
  EXPECT_EQ(ring->holes[0].across, std::vector<int>(ring->holes[0].sides.size(), inner->id));
  EXPECT_FALSE(inner->outside);
  EXPECT_EQ(inner->neighbours, std::vector<int>{ring->id});
  cells_check::cells_tile(d, "nested");
}

// A T-junction: a segment ending inside another edge splits it; two cells.
TEST(Volumize, TJunctionSplitsTheEdge) {
  Pslg p = one_layer({{0, 0}, {4, 0}, {4, 4}, {0, 4}, {2, 0}, {2, 4}},
                     {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}});  // (2,0) and (2,4) lie inside edges 0 and 2
  CellsDoc d = volumize(p, "hand.json");
  ASSERT_EQ(d.cells.size(), 2u);
  EXPECT_EQ(sorted_areas(d), (std::vector<double>{8, 8}));
  EXPECT_EQ(d.cells[0].neighbours, std::vector<int>{1});
  cells_check::cells_tile(d, "tee");
}

// Collinear overlapping segments merge: the square's bottom given twice in
// overlapping pieces still bounds one cell of area 16.
TEST(Volumize, CollinearOverlapsMerge) {
  Pslg p = one_layer({{0, 0}, {3, 0}, {1, 0}, {4, 0}, {4, 4}, {0, 4}},
                     {{0, 1}, {2, 3}, {3, 4}, {4, 5}, {5, 0}, {0, 3}});
  CellsDoc d = volumize(p, "hand.json");
  ASSERT_EQ(d.cells.size(), 1u);
  EXPECT_EQ(d.layers[0].area[0], 16.0);
  EXPECT_TRUE(d.cells[0].dangling.empty());
  cells_check::cells_tile(d, "overlap");
}

// A dangling edge inside a face does not split it: listed for that cell.
// One touching the boundary and one floating free.
TEST(Volumize, DanglingEdgesAreListedNotSplit) {
  Pslg p = one_layer({{0, 0}, {4, 0}, {4, 4}, {0, 4}, {0, 2}, {2, 2}, {3, 3}, {3.5, 1}},
                     {{0, 1}, {1, 2}, {2, 3}, {3, 4}, {4, 0}, {4, 5}, {6, 7}});
  CellsDoc d = volumize(p, "hand.json");
  ASSERT_EQ(d.cells.size(), 1u);
  EXPECT_EQ(d.layers[0].area[0], 16.0);
  EXPECT_EQ(d.cells[0].dangling.size(), 2u);
  EXPECT_TRUE(d.cells[0].holes.empty());
  cells_check::cells_tile(d, "dangling");
}

// A triangle touching the square's boundary at one vertex pinches the
// square's face there: the face meets that vertex in two wedges. Lofted as it
// is, its walls would meet four at a time along the vertex's line (not a
// 2-manifold: fracture refused it, FINDINGS F14). resolve_pinches pulls the
// triangle's corner a small step into the triangle and joins it to the
// vertex by a pinch edge inside the square's cell: the triangle becomes an
// ordinary hole, the outline does not move, the cells still tile the square
// exactly, and every volume is a closed 2-manifold.
TEST(Volumize, HoleTouchingTheBoundaryAtAVertex) {
  Pslg p = one_layer({{0, 0}, {2, 0}, {4, 0}, {4, 4}, {0, 4}, {1, 2}, {3, 2}},
                     {{0, 1}, {1, 2}, {2, 3}, {3, 4}, {4, 0}, {1, 6}, {6, 5}, {5, 1}});
  CellsDoc d = volumize(p, "hand.json");
  EXPECT_EQ(d.pinches_resolved, 1);
  ASSERT_EQ(d.cells.size(), 2u);
  std::vector<double> a = sorted_areas(d);
  EXPECT_LT(a[0], 2);  // the triangle, less a sliver ε wide
  EXPECT_GT(a[0], 1.95);
  EXPECT_NEAR(a[0] + a[1], 16, 1e-12);
  const Cell& square = d.cells[0].holes.empty() ? d.cells[1] : d.cells[0];
  const Cell& triangle = d.cells[0].holes.empty() ? d.cells[0] : d.cells[1];
  EXPECT_EQ(square.holes.size(), 1u);
  EXPECT_EQ(square.dangling.size(), 1u);  // the pinch edge
  EXPECT_TRUE(square.outside);
  EXPECT_FALSE(triangle.outside);
  int pinch_chains = 0;
  for (const CellChain& c : d.chains) pinch_chains += c.kind == "pinch";
  EXPECT_EQ(pinch_chains, 0) << "a PSLG without chain ids gets unlabelled edges";
  cells_check::cells_tile(d, "pinch");
  cells_check::rings_simple(d, "pinch");
  for (bool straight : {false, true}) {
    LoftedPattern lp = loft_cells(d, "hand.json", straight);
    auto s = cells_check::loft_valid(lp, "pinch");
    EXPECT_NEAR(s.total, 16 * d.depth, 1e-12);
  }
}

// Two triangles inside a square touching each other at one vertex: the
// square's face meets it in two wedges (its two holes touch). Resolved, both
// corners are pulled back and the square has two separate holes.
TEST(Volumize, TwoHolesTouchingEachOther) {
  Pslg p = one_layer({{0, 0}, {6, 0}, {6, 6}, {0, 6}, {3, 3}, {1, 2}, {1, 4}, {5, 2}, {5, 4}},
                     {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6}, {6, 4}, {4, 7}, {7, 8}, {8, 4}});
  CellsDoc d = volumize(p, "hand.json");
  EXPECT_EQ(d.pinches_resolved, 1);
  ASSERT_EQ(d.cells.size(), 3u);
  int holes = 0;
  for (const Cell& c : d.cells) holes += static_cast<int>(c.holes.size());
  EXPECT_EQ(holes, 2);
  std::vector<double> a = sorted_areas(d);
  EXPECT_NEAR(a[0], 2, 0.05);
  EXPECT_NEAR(a[1], 2, 0.05);
  EXPECT_LT(a[1], 2);
  EXPECT_NEAR(a[0] + a[1] + a[2], 36, 1e-12);
  cells_check::cells_tile(d, "two holes");
  cells_check::rings_simple(d, "two holes");
  auto s = cells_check::loft_valid(loft_cells(d, "hand.json"), "two holes");
  EXPECT_NEAR(s.total, 36 * d.depth, 1e-12);
}

// The same pinch in two layers (other coordinates, labelled chains as
// crackenclose writes them): the same pinch chains in both, so the cells
// match and loft between the layers into 2-manifolds.
TEST(Volumize, PinchesMatchAcrossLayers) {
  Json j = {{"format", "crackkit.pslg"}, {"version", 1}, {"generator", "test 1"}, {"depth", 1.0}};
  j["chains"] = Json::array();
  for (int c = 0; c < 8; ++c) j["chains"].push_back({{"id", c}, {"kind", "crack"}, {"crack", c}});
  Json L0, L1;
  L0["vertices"] = {{0, 0}, {2, 0}, {4, 0}, {4, 4}, {0, 4}, {1, 2}, {3, 2}};
  L1["vertices"] = {{0, 0}, {2.5, 0}, {4, 0}, {4, 4}, {0, 4}, {1.5, 2.5}, {3, 1.5}};
  Json edges = Json::array();
  const std::vector<std::array<int, 2>> e = {{0, 1}, {1, 2}, {2, 3}, {3, 4}, {4, 0}, {1, 6}, {6, 5}, {5, 1}};
  for (size_t i = 0; i < e.size(); ++i) edges.push_back({e[i][0], e[i][1], static_cast<int>(i)});
  L0["edges"] = L1["edges"] = edges;
  L0["depth"] = 0.0;
  L1["depth"] = 1.0;
  j["layers"] = {L0, L1};
  CellsDoc d = volumize(pslg_from_json(j, "two.json"), "two.json");
  EXPECT_EQ(d.pinches_resolved, 1);
  ASSERT_EQ(d.cells.size(), 2u);
  int pinch_chains = 0;
  for (const CellChain& c : d.chains) pinch_chains += c.kind == "pinch";
  EXPECT_EQ(pinch_chains, 1);
  cells_check::cells_tile(d, "two layers");
  cells_check::rings_simple(d, "two layers");
  auto s = cells_check::loft_valid(loft_cells(d, "two.json"), "two layers");
  EXPECT_NEAR(s.total, 16.0, 1e-12);
}

// Two layers with the same topology and other coordinates: same cells, matched.
TEST(Volumize, LayersWithTheSameGraphShareCellIds) {
  Json j = {{"format", "crackkit.pslg"}, {"version", 1}, {"generator", "test 1"}, {"depth", 1.0}};
  Json L0, L1;
  L0["vertices"] = {{0, 0}, {4, 0}, {4, 4}, {0, 4}, {2, 0}, {2, 4}};
  L1["vertices"] = {{0, 0}, {4, 0}, {4, 4}, {0, 4}, {1, 0}, {3, 4}};
  L0["edges"] = L1["edges"] = {{0, 4}, {4, 1}, {1, 2}, {2, 5}, {5, 3}, {3, 0}, {4, 5}};
  L0["depth"] = 0.0;
  L1["depth"] = 1.0;
  j["layers"] = {L0, L1};
  CellsDoc d = volumize(pslg_from_json(j, "two.json"), "two.json");
  ASSERT_EQ(d.cells.size(), 2u);
  // The cell left of the cut: 8 in layer 0, 8 in layer 1 too (a trapezoid 1..3).
  EXPECT_EQ(d.layers[0].area[0] + d.layers[0].area[1], 16.0);
  EXPECT_EQ(d.layers[1].area[0] + d.layers[1].area[1], 16.0);
  EXPECT_EQ(d.layers[0].area[0], d.layers[1].area[0]);
  LoftedPattern lp = loft_cells(d, "two.json");
  auto s = cells_check::loft_valid(lp, "two layers");
  EXPECT_NEAR(s.total, 16.0, 1e-12);
  EXPECT_GT(s.shared_walls, 0);
  // Different topology in layer 1: refused, naming the chain.
  L1["edges"] = {{0, 4}, {4, 1}, {1, 2}, {2, 5}, {5, 3}, {3, 0}};
  j["layers"] = {L0, L1};
  EXPECT_EQ(error_of([&] { volumize(pslg_from_json(j, "two.json"), "two.json"); }),
            "two.json: layer 1: the edge between vertices 4 and 5 of layer 0 is missing (every layer must have the same graph to give the same cells)");
}

// Invalid PSLGs are refused with the reason.
TEST(Volumize, RefusesInvalidGraphs) {
  EXPECT_EQ(error_of([&] {
              volumize(one_layer({{0, 0}, {4, 0}, {4, 4}, {0, 4}}, {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {0, 2}, {1, 3}}),
                       "x.json");
            }),
            "x.json: layer 0: edges 4 and 5 cross at (2, 2) (a PSLG's edges may meet only at their end points)");
  EXPECT_EQ(error_of([&] { one_layer({{0, 0}, {0, 0}, {1, 1}}, {{0, 1}}); }),
            "hand.json: layers[0].edges[0]: zero-length edge (vertices 0 and 1 are at the same point)");
  EXPECT_EQ(error_of([&] { volumize(one_layer({{0, 0}, {4, 0}, {4, 4}}, {{0, 1}, {1, 2}}), "x.json"); }),
            "x.json: layer 0: the edges enclose no area (no cells): a PSLG needs at least one closed ring");
}
