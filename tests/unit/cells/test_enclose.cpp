// crackenclose on hand-made crack layers with known answers: the three modes,
// the report's figure 4.4 case (a join that would cross a crack), the crushed
// disc, and the refusals.
#include <gtest/gtest.h>

#include "cells_check.hpp"
#include "crackkit/enclose.hpp"
#include "crackkit/error.hpp"

using namespace crackkit;

namespace {
// A crack along straight 8-connected runs through the given waypoints.
EncloseCrack crack(int id, std::vector<EncloseNode> way, const std::string& end = "exhausted", bool branch = false,
                   int parent = -1) {
  EncloseCrack c;
  c.id = id;
  c.branch = branch;
  c.parent = parent;
  c.end = end;
  c.path.push_back(way[0]);
  for (size_t k = 1; k < way.size(); ++k) {
    EncloseNode p = c.path.back();
    while (p != way[k]) {
      p.i += (way[k].i > p.i) - (way[k].i < p.i);
      p.j += (way[k].j > p.j) - (way[k].j < p.j);
      c.path.push_back(p);
    }
  }
  return c;
}
LayersInput layers(int w, int h, EncloseNode impact, std::vector<std::vector<EncloseCrack>> per_layer) {
  LayersInput in;
  in.w = w;
  in.h = h;
  in.impact = impact;
  in.depth = 0.1;
  in.texture_name = "hand";
  in.material = "glass";
  for (size_t k = 0; k < per_layer.size(); ++k) {
    EncloseLayer L;
    L.index = static_cast<int>(k);
    L.depth = per_layer.size() > 1 ? 0.1 * k / (per_layer.size() - 1) : 0.0;
    L.mip = static_cast<int>(k);
    L.cracks = per_layer[k];
    in.layers.push_back(L);
  }
  return in;
}
// Four straight roots of length 5 from the centre of a 21 x 21 grid.
std::vector<EncloseCrack> plus_cracks() {
  return {crack(0, {{10, 10}, {15, 10}}), crack(1, {{10, 10}, {10, 15}}), crack(2, {{10, 10}, {5, 10}}),
          crack(3, {{10, 10}, {10, 5}})};
}
CellsDoc checked(const LayersInput& in, EncloseMode m, const std::string& what, EncloseStats* st = nullptr) {
  Pslg p = enclose(in, m, "layers.json", st);
  cells_check::pslg_planar(p, what);
  CellsDoc d = volumize(p, "pslg.json");
  cells_check::cells_tile(d, what);
  LoftedPattern lp = loft_cells(d, "cells.json");
  auto s = cells_check::loft_valid(lp, what);
  double enclosed = d.layers[0].enclosed_area * lp.scale * lp.scale;
  if (cells_check::outer_walls_vertical(d)) EXPECT_NEAR(s.total, enclosed * d.depth, 1e-9 * s.total) << what;
  return d;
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
}  // namespace

// Clockwise: the four tips joined in order make a diamond of area 2 r^2 = 50,
// split by the cracks into four triangles of 12.5.
TEST(Enclose, ClockwisePlusGivesFourTriangles) {
  EncloseStats st;
  CellsDoc d = checked(layers(21, 21, {10, 10}, {plus_cracks()}), EncloseMode::Clockwise, "plus", &st);
  ASSERT_EQ(d.cells.size(), 4u);
  EXPECT_EQ(d.layers[0].enclosed_area, 50.0);
  for (double a : d.layers[0].area) EXPECT_EQ(a, 12.5);
  EXPECT_EQ(st.tips, 4);
  EXPECT_EQ(st.joins_straight, 4);
  EXPECT_EQ(st.joins_routed, 0);
}

// Rect: one cell, the whole grid, with the four cracks dangling inside it.
TEST(Enclose, RectKeepsDanglingCracksInOneCell) {
  CellsDoc d = checked(layers(21, 21, {10, 10}, {plus_cracks()}), EncloseMode::Rect, "rect");
  ASSERT_EQ(d.cells.size(), 1u);
  EXPECT_EQ(d.layers[0].area[0], 400.0);
  EXPECT_EQ(d.cells[0].dangling.size(), 4u);
}

// Extend: every tip runs on to the boundary: four quadrants of 100.
TEST(Enclose, ExtendRunsTipsToTheBoundary) {
  EncloseStats st;
  CellsDoc d = checked(layers(21, 21, {10, 10}, {plus_cracks()}), EncloseMode::Extend, "extend", &st);
  ASSERT_EQ(d.cells.size(), 4u);
  for (double a : d.layers[0].area) EXPECT_EQ(a, 100.0);
  EXPECT_EQ(st.tips, 4);
  // A tip whose straight continuation meets another crack stops there.
  std::vector<EncloseCrack> cs = {crack(0, {{10, 10}, {18, 10}}, "exhausted"), crack(1, {{10, 10}, {10, 3}, {16, 3}}),
                                  crack(2, {{10, 10}, {3, 10}}), crack(3, {{10, 10}, {10, 17}})};
  // Crack 1 ends at (16,3) heading +i; crack 0 ends at (18,10) heading +i: both reach the boundary;
  // crack 2 reaches i = 0, crack 3 reaches j = 20.
  CellsDoc d2 = checked(layers(21, 21, {10, 10}, {cs}), EncloseMode::Extend, "extend hook");
  EXPECT_EQ(d2.cells.size(), 4u);
}

// The report's figure 4.4: crack 0 hooks back over the wedge, so the straight
// join from crack 3's tip to crack 0's tip would cut across crack 0. It is
// routed around the hook instead; still one cell per pair of tips.
TEST(Enclose, ClockwiseRoutesAJoinAroundAHook) {
  std::vector<EncloseCrack> cs = {crack(0, {{20, 20}, {32, 20}, {32, 8}, {24, 8}}), crack(1, {{20, 20}, {20, 2}}),
                                  crack(2, {{20, 20}, {8, 20}}), crack(3, {{20, 20}, {20, 32}})};
  EncloseStats st;
  CellsDoc d = checked(layers(41, 41, {20, 20}, {cs}), EncloseMode::Clockwise, "hook", &st);
  EXPECT_EQ(st.tips, 4);
  EXPECT_GE(st.joins_routed, 1);
  EXPECT_EQ(d.cells.size(), 4u);
  // Every crack chain lies inside: each borders two cells or a cell and the outside.
  for (const CellChain& c : d.chains)
    if (c.kind == "crack") {
      int sides = 0;
      for (const Cell& cell : d.cells)
        for (const ChainSide& s : cell.outer.sides) sides += s.chain == c.id;
      EXPECT_GE(sides, 1) << "crack chain " << c.id;
    }
  EXPECT_TRUE(d.layers[0].outside_dangling.empty());
}

// Two layers with the same topology and re-routed middles: same cells, walls
// lofted between them; a layer that lost a crack is refused.
TEST(Enclose, LayersShareCells) {
  std::vector<EncloseCrack> l0 = plus_cracks(), l1 = plus_cracks();
  l1[0] = crack(0, {{10, 10}, {12, 12}, {15, 10}});  // same ends, another route
  CellsDoc d = checked(layers(21, 21, {10, 10}, {l0, l1}), EncloseMode::Clockwise, "two layers");
  EXPECT_EQ(d.cells.size(), 4u);
  std::vector<EncloseCrack> l2 = plus_cracks();
  l2.pop_back();
  EXPECT_EQ(error_of([&] { enclose(layers(21, 21, {10, 10}, {l0, l2}), EncloseMode::Clockwise, "layers.json"); }),
            "layers.json: layer 1: its crack tips lie in another order around the pattern than in layer 0 (the layers' topologies differ)");
}

// A branch and a collision: the junctions cut chains; a closed cycle of
// cracks is a cell of its own.
TEST(Enclose, JunctionsAndCycles) {
  std::vector<EncloseCrack> cs = plus_cracks();
  // Branch from root 0 at (13,10) that runs up and collides with root 3 at (10,7).
  EncloseCrack b = crack(4, {{13, 10}, {13, 7}, {10, 7}}, "collision", true, 0);
  b.junction_crack = 3;
  b.junction_node = 3;
  cs.push_back(b);
  CellsDoc d = checked(layers(21, 21, {10, 10}, {cs}), EncloseMode::Clockwise, "cycle");
  EXPECT_EQ(d.cells.size(), 5u);  // four wedges, one split by the branch's square
  bool square = false;
  for (double a : d.layers[0].area) square |= a == 9.0;
  EXPECT_TRUE(square);
}

// The crushed disc of an area impact is its own cell around the impact.
TEST(Enclose, CrushedDiscIsACell) {
  LayersInput in = layers(41, 41, {20, 20},
                          {{crack(0, {{24, 20}, {34, 20}}), crack(1, {{20, 24}, {20, 34}}), crack(2, {{16, 20}, {6, 20}}),
                            crack(3, {{20, 16}, {20, 6}})}});
  in.crush = true;
  in.crush_ci = 20;
  in.crush_cj = 20;
  in.crush_radius = 3;
  CellsDoc d = checked(in, EncloseMode::Clockwise, "disc");
  EXPECT_EQ(d.cells.size(), 5u);
  int inner = 0;
  for (const Cell& c : d.cells) inner += !c.outside;
  EXPECT_EQ(inner, 1);
  for (const Cell& c : d.cells)
    if (!c.outside) EXPECT_EQ(c.neighbours.size(), 4u);
}

// Refusals: nothing to enclose, separate groups, crossing cracks.
TEST(Enclose, RefusesWhatItCannotEnclose) {
  EXPECT_EQ(error_of([&] { enclose(layers(21, 21, {10, 10}, {{}}), EncloseMode::Clockwise, "layers.json"); }),
            "layers.json: layer 0: no cracks to enclose (clockwise needs cracks; --mode rect makes the whole grid one cell)");
  CellsDoc d = checked(layers(21, 21, {10, 10}, {{}}), EncloseMode::Rect, "empty rect");
  EXPECT_EQ(d.cells.size(), 1u);
  EXPECT_EQ(error_of([&] {
              enclose(layers(21, 21, {10, 10}, {{crack(0, {{10, 10}, {15, 10}}), crack(1, {{2, 2}, {2, 6}})}}),
                      EncloseMode::Clockwise, "layers.json");
            }),
            "layers.json: layer 0: the cracks form 2 separate groups; clockwise joins one connected pattern (try --mode rect or extend)");
  EXPECT_EQ(error_of([&] {
              enclose(layers(21, 21, {10, 10}, {{crack(0, {{10, 10}, {14, 14}}), crack(1, {{10, 10}, {12, 10}, {12, 11}, {11, 12}, {8, 12}})}}),
                      EncloseMode::Rect, "layers.json");
            }),
            "layers.json: layer 0: the graph is not planar: edges 0 and 3 cross at (11.5, 11.5)");
}
