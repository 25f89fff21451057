// The fracture contract on every bundled mesh (data/meshes, made by crackdata)
// x two patterns x two impacts (issue 5 Tests 1-2): closed pieces, volume
// conserved to 1e-9, no overlaps (sampled), several pieces; the open bowl is
// split without caps and its area is conserved.
#include <gtest/gtest.h>

#include "crackkit/fracture.hpp"
#include "crackkit/mesh.hpp"
#include "fracture_checks.hpp"
#include "fracture_fixtures.hpp"

using namespace crackkit;
using namespace checks;

namespace {
std::string mesh_path(const std::string& name) { return fixtures::bundled_mesh(name); }
std::vector<Pattern> patterns() { return fixtures::two_patterns(); }
// Two impacts per mesh: from above (+y, the meshes' up) and from the side (+x).
std::vector<Vec3> impacts(const Mesh& m) {
  Bounds b = bounds(m);
  Vec3 c = (b.lo + b.hi) * 0.5;
  return {{c.x + 0.07 * (b.hi.x - b.lo.x), b.hi.y, c.z + 0.05 * (b.hi.z - b.lo.z)},
          {b.hi.x, c.y + 0.1 * (b.hi.y - b.lo.y), c.z + 0.03}};
}
}  // namespace

TEST(FractureBundled, ClosedMeshesTimesPatternsTimesImpacts) {
  for (const char* name : {"plate", "bowl", "cup", "heart", "icosphere", "box"}) {
    Mesh m = read_mesh(mesh_path(name));
    ASSERT_TRUE(is_closed_manifold(m)) << name;
    int k = 0;
    for (const Pattern& pat : patterns())
      for (Vec3 imp : impacts(m)) {
        // snap the impact from just outside the box onto the surface
        Case c{std::string(name) + " pattern/impact " + std::to_string(k++), m, pat, imp, 17.0 * k};
        FractureOptions opt;
        opt.spin_deg = c.spin;
        Vec3 dir = k % 2 ? Vec3{0, -1, 0} : Vec3{-1, 0, 0};
        auto hit = ray_hit(m, imp - dir * 1.0, dir);
        ASSERT_TRUE(hit.has_value()) << c.name;
        Placement pl = place_pattern(m, pat, *hit, std::nullopt, opt);
        check_closed_invariants(c, fracture(m, pat, pl, opt));
      }
  }
}

TEST(FractureBundled, OpenBowlCoveredWithoutCaps) {
  Mesh m = read_mesh(mesh_path("open_bowl"));
  ASSERT_FALSE(is_closed_manifold(m));
  for (const Pattern& pat : patterns()) {
    FractureOptions opt;
    opt.spin_deg = 40;
    auto hit = ray_hit(m, {0.05, 2, 0.1}, {0, -1, 0});
    ASSERT_TRUE(hit.has_value());
    FractureResult r = fracture(m, pat, place_pattern(m, pat, *hit, std::nullopt, opt), opt);
    EXPECT_FALSE(r.closed_target);
    EXPECT_GT(r.pieces.size(), 2u);
    double sum = 0;
    for (const Piece& p : r.pieces) {
      EXPECT_EQ(p.interior_area, 0);
      EXPECT_EQ(material_index(p.mesh, "interior") < 0 || area_of(p.mesh, material_index(p.mesh, "interior")) == 0, true);
      sum += area_of(p.mesh);
    }
    EXPECT_NEAR(sum / surface_area(m), 1.0, 1e-9);
  }
}

// Several impacts: the second breaks the pieces it hits; the contract holds.
TEST(FractureBundled, SecondImpactOnThePieces) {
  Mesh m = read_mesh(mesh_path("plate"));
  Pattern pat = patterns()[0];
  FractureOptions opt;
  opt.spin_deg = 5;
  auto h1 = ray_hit(m, {0.1, 2, 0.1}, {0, -1, 0});
  ASSERT_TRUE(h1);
  FractureResult r1 = fracture(m, pat, place_pattern(m, pat, *h1, std::nullopt, opt), opt);
  auto h2 = ray_hit(m, {0.6, 2, -0.5}, {0, -1, 0});
  ASSERT_TRUE(h2);
  Bounds ref = bounds(m);
  FractureResult r2 = fracture_again(r1, pat, place_pattern(m, pat, *h2, std::nullopt, opt, &ref), opt, 1);
  EXPECT_GT(r2.pieces.size(), r1.pieces.size());
  double v = 0;
  int second = 0;
  for (const Piece& p : r2.pieces) {
    EXPECT_TRUE(closed_2manifold(p.mesh));
    v += p.volume;
    second += p.impact == 1;
  }
  EXPECT_GT(second, 1);
  EXPECT_NEAR(v / signed_volume(m), 1.0, 1e-9);
  EXPECT_FALSE(r2.adjacency.empty());
}

// --min-piece-volume: no piece below it (when it has a neighbour), volume kept.
TEST(FractureBundled, SmallPiecesMerge) {
  Mesh m = read_mesh(mesh_path("box"));
  Pattern pat = patterns()[1];
  FractureOptions opt;
  opt.spin_deg = 0;
  auto hit = ray_hit(m, {0.05, 2, 0.02}, {0, -1, 0});
  ASSERT_TRUE(hit);
  Placement pl = place_pattern(m, pat, *hit, std::nullopt, opt);
  FractureResult all = fracture(m, pat, pl, opt);
  double smallest = 1e300, biggest = 0;
  for (const Piece& p : all.pieces) smallest = std::min(smallest, p.volume), biggest = std::max(biggest, p.volume);
  opt.min_piece_volume = (smallest + biggest) / 8;
  FractureResult merged = fracture(m, pat, pl, opt);
  EXPECT_LT(merged.pieces.size(), all.pieces.size());
  double v = 0;
  for (const Piece& p : merged.pieces) {
    EXPECT_TRUE(closed_2manifold(p.mesh)) << p.id;
    EXPECT_GE(p.volume, opt.min_piece_volume) << p.id;
    v += p.volume;
  }
  EXPECT_NEAR(v / signed_volume(m), 1.0, 1e-9);
}
