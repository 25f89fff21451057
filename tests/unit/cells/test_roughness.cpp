// Rough walls (crackkit/roughness.hpp) on the golden library's cells (straight
// walls, 33 x 33 grids) and on a hand-made three-layer pattern (lofted walls):
// the volumes still tile exactly (the same total volume, every volume closed
// by position, shared walls the same triangles both ways), none crosses
// itself, the caps and the walls on the uncracked rest do not move, the wall
// budget holds, the same seed gives the same bytes and amplitude 0 the flat
// pattern's bytes.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

#include "cells_check.hpp"
#include "crackkit/cells.hpp"
#include "crackkit/error.hpp"
#include "crackkit/manifold.hpp"
#include "crackkit/roughness.hpp"

using namespace crackkit;

namespace {

CellsDoc golden_cells(const std::string& name) {
  return read_cells(std::string(CRACKKIT_SOURCE_DIR) + "/tests/golden/ref/lib/" + name + ".cells.json");
}

// Three layers of a square cut by two cracks that move a little from layer
// to layer, and a border made of grid steps (lofted walls, several levels).
CellsDoc lofted_cells() {
  const int n = 32;
  auto line = [](Vec2 a, Vec2 b, int steps) {
    std::vector<Vec2> p;
    for (int s = 0; s <= steps; ++s) p.push_back(a + (b - a) * (double(s) / steps));
    return p;
  };
  Pslg p;
  p.has_grid = true;
  p.grid_w = p.grid_h = n + 1;
  p.depth = 0.1;
  for (int c = 0; c < 10; ++c) p.chains.push_back({c, "crack"});
  for (int k = 0; k < 3; ++k) {
    // Border: (0,0) -> (n,0) -> (n,10+k) -> (n,22-k) -> (n,n) -> (0,n) -> (0,20) -> (0,12) -> (0,0).
    const double r1 = 10 + k, r2 = 22 - k, l1 = 12, l2 = 20;
    std::vector<std::vector<Vec2>> chains = {
        line({0, 0}, {double(n), 0}, 8),       line({double(n), 0}, {double(n), r1}, 4),
        line({double(n), r1}, {double(n), r2}, 4), line({double(n), r2}, {double(n), double(n)}, 4),
        line({double(n), double(n)}, {0, double(n)}, 8), line({0, double(n)}, {0, l2}, 4),
        line({0, l2}, {0, l1}, 4),             line({0, l1}, {0, 0}, 4)};
    // Two cracks across, bent in the middle by the layer.
    chains.push_back({{0, l1}, {double(n) / 2, 12.0 + k}, {double(n), r1}});
    chains.push_back({{0, l2}, {double(n) / 2, 20.0 - k}, {double(n), r2}});
    p.layers.push_back(cells_check::layer_of(chains, k, 0.05 * k));
  }
  return volumize(p, "lofted");
}

bool is_cap(const LoftedPattern& lp, const std::array<uint32_t, 3>& t) {
  return lp.vertices[t[0]].z == lp.vertices[t[1]].z && lp.vertices[t[1]].z == lp.vertices[t[2]].z;
}

// Every property of a rough pattern against the flat one it was made from.
void check_rough(const LoftedPattern& flat, const LoftedPattern& rough, const RoughnessStats& st, double amplitude,
                 size_t budget, const std::string& what) {
  ASSERT_EQ(rough.volumes.size(), flat.volumes.size()) << what;
  EXPECT_GT(st.displaced, 0u) << what << ": nothing moved";
  EXPECT_LE(st.max_displacement, amplitude * (1 + 1e-12)) << what;
  if (budget > 0 && flat.unique_wall_triangles <= budget) {
    EXPECT_LE(rough.unique_wall_triangles, budget) << what;
  }
  EXPECT_GE(rough.unique_wall_triangles, flat.unique_wall_triangles + st.splits) << what;
  EXPECT_GE(rough.wall_triangles, flat.wall_triangles + 2 * st.splits) << what;
  // The volumes tile as before: closed, shared walls exact, the same total.
  auto s = cells_check::loft_valid(rough, what);
  double total_flat = 0;
  for (const auto& v : flat.volumes) total_flat += v.volume;
  EXPECT_NEAR(s.total, total_flat, 1e-9 * total_flat) << what;
  bool moved_a_volume = false;
  for (size_t i = 0; i < rough.volumes.size(); ++i) {
    const auto& v = rough.volumes[i];
    std::vector<std::array<uint32_t, 3>> tris(rough.triangles.begin() + v.first,
                                              rough.triangles.begin() + v.first + v.count);
    PositionTopology pt = topology_by_position(rough.vertices, tris);
    EXPECT_TRUE(pt.closed()) << what << ": volume " << v.id << " is not closed by position";
    EXPECT_EQ(pt.zero_area, 0u) << what << ": volume " << v.id;
    const bool crossed_flat = cells::volume_self_intersects(flat.vertices, flat.triangles, flat.volumes[i].first,
                                                            flat.volumes[i].count);
    if (!crossed_flat) {
      EXPECT_FALSE(cells::volume_self_intersects(rough.vertices, rough.triangles, v.first, v.count))
          << what << ": volume " << v.id << " crosses itself";
    }
    moved_a_volume = moved_a_volume || std::fabs(v.volume - flat.volumes[i].volume) > 1e-12 * flat.volumes[i].volume;
    EXPECT_EQ(v.top_area, flat.volumes[i].top_area) << what;
  }
  EXPECT_TRUE(moved_a_volume) << what;
  // Caps: in the same two planes, each volume's covering the same area (its
  // cap triangles halved at most where a wall edge on the cap was split).
  const double ztop = flat.level_z.front(), zbot = flat.level_z.back();
  for (size_t i = 0; i < rough.volumes.size(); ++i)
    for (double z : {ztop, zbot}) {
      auto area = [&](const LoftedPattern& lp) {
        double a = 0;
        const auto& v = lp.volumes[i];
        for (size_t t = v.first; t < v.first + v.count; ++t) {
          const auto& T = lp.triangles[t];
          if (!is_cap(lp, T) || lp.vertices[T[0]].z != z) continue;
          const Vec3 A = lp.vertices[T[0]], B = lp.vertices[T[1]], C = lp.vertices[T[2]];
          a += 0.5 * length(cross(B - A, C - A));
        }
        return a;
      };
      EXPECT_NEAR(area(rough), area(flat), 1e-12 * area(flat)) << what << ": volume " << i << "'s cap at " << z;
    }
  for (const auto& t : rough.triangles)
    if (is_cap(rough, t)) {
      const double z = rough.vertices[t[0]].z;
      EXPECT_TRUE(z == ztop || z == zbot) << what << ": a horizontal triangle off the caps";
    }
  // The walls on the uncracked rest (one volume) keep their vertices.
  std::map<std::array<uint32_t, 3>, int> users;
  for (const auto& t : flat.triangles) {
    auto k = t;
    std::sort(k.begin(), k.end());
    ++users[k];
  }
  size_t hull_vertices = 0;
  for (const auto& [k, n] : users) {
    if (n != 1) continue;
    for (uint32_t v : k) {
      ++hull_vertices;
      EXPECT_TRUE(rough.vertices[v] == flat.vertices[v]) << what << ": a vertex of the uncracked rest's walls moved";
    }
  }
  EXPECT_GT(hull_vertices, 0u) << what;
}

std::string obj(const LoftedPattern& lp) { return pattern_obj_bytes(lp, {}); }

}  // namespace

TEST(Roughness, GoldenEntriesTileAndStayValid) {
  for (const char* name : {"plate_0.5_0.5", "plate_0.3_0.6", "fig35_0.5_0.5", "fig35_0.3_0.6"}) {
    CellsDoc d = golden_cells(name);
    MeshParams flat_p;
    flat_p.roughness.amplitude = 0;
    MeshedPattern flat = mesh_pattern(d, name, flat_p);
    for (double amp : {0.004, 0.02}) {
      MeshParams p;
      p.roughness = {amp, 0.05, 7};
      MeshedPattern rough = mesh_pattern(d, name, p);
      check_rough(flat.lp, rough.lp, rough.rough, amp, p.wall_budget,
                  std::string(name) + " amplitude " + std::to_string(amp));
    }
  }
}

TEST(Roughness, LoftedWallsTileAndStayValid) {
  CellsDoc d = lofted_cells();
  LoftedPattern flat = loft_cells(d, "lofted");
  ASSERT_GT(flat.level_z.size(), 2u);
  for (size_t budget : {size_t{0}, flat.unique_wall_triangles + 40, flat.unique_wall_triangles}) {
    RoughnessStats st;
    LoftedPattern rough = roughen_walls(flat, {0.01, 0.05, 3}, budget, &st);
    check_rough(flat, rough, st, 0.01, budget, "lofted, budget " + std::to_string(budget));
    if (budget == flat.unique_wall_triangles) {
      EXPECT_EQ(st.splits, 0u);
    }
    if (budget == 0) {
      EXPECT_GT(st.splits, 10u);
    }
    // Every triangle still lies between two levels (fracture's top band is
    // an affine map of the band between the first two).
    for (const auto& t : rough.triangles) {
      double lo = 1e300, hi = -1e300;
      for (uint32_t v : t) lo = std::min(lo, rough.vertices[v].z), hi = std::max(hi, rough.vertices[v].z);
      bool within = false;
      for (size_t l = 0; l + 1 < rough.level_z.size(); ++l)
        within = within || (hi <= rough.level_z[l] && lo >= rough.level_z[l + 1]);
      EXPECT_TRUE(within) << "a triangle spans more than one band";
    }
  }
}

TEST(Roughness, DeterministicAndOffIsFlat) {
  CellsDoc d = golden_cells("fig35_0.5_0.5");
  MeshParams off;
  off.roughness.amplitude = 0;
  const std::string flat = obj(mesh_pattern(d, "f", off).lp);
  LoftedPattern lp = mesh_pattern(d, "f", off).lp;
  EXPECT_EQ(obj(roughen_walls(lp, {0, 0.05, 1}, 1500)), flat);
  MeshParams a, b, c;
  a.roughness = b.roughness = {0.01, 0.05, 11};
  c.roughness = {0.01, 0.05, 12};
  const std::string ra = obj(mesh_pattern(d, "f", a).lp);
  EXPECT_EQ(ra, obj(mesh_pattern(d, "f", b).lp));
  EXPECT_NE(ra, obj(mesh_pattern(d, "f", c).lp));
  EXPECT_NE(ra, flat);
}

TEST(Roughness, BadParameters) {
  LoftedPattern lp = loft_cells(lofted_cells(), "lofted");
  auto message = [&](Roughness r) {
    try {
      roughen_walls(lp, r, 0);
    } catch (const Error& e) {
      return e.message();
    }
    return std::string("no error");
  };
  EXPECT_EQ(message({-1, 0.05, 1}), "the roughness amplitude must be a finite number >= 0 (pattern units)");
  EXPECT_EQ(message({NAN, 0.05, 1}), "the roughness amplitude must be a finite number >= 0 (pattern units)");
  EXPECT_EQ(message({0.01, 0, 1}), "the roughness scale must be a finite number > 0 (pattern units)");
}
