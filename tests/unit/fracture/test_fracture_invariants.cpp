// The fracture contract (docs/formats.md, "Contracts between stages", issue 5) on meshes and patterns made in
// code: closed pieces, conserved volume, no overlaps, source attributes kept,
// interior material on caps only, open targets split without caps, bytes stable.
#include <gtest/gtest.h>

#include <unordered_map>

#include "crackkit/error.hpp"
#include "crackkit/fracture.hpp"
#include "fracture_checks.hpp"
#include "fracture_fixtures.hpp"

using namespace crackkit;
using namespace checks;

namespace {

fixtures::Partition grid(int n) { return fixtures::jittered_grid(n, 1.0, 11, {0.05, -0.03}); }

std::vector<Case> closed_cases() {
  std::vector<Case> cs;
  cs.push_back({"box_grid3", fixtures::box({-1, -1, -0.2}, {1, 1, 0.2}), fixtures::loft(grid(3), 0.3), {0.1, 0.05, 0.2}, 10});
  cs.push_back({"box_radial", fixtures::box({-1, -1, -0.1}, {1, 1, 0.1}), fixtures::loft(fixtures::radial(3, 7, 0.5), 0.2, 3), {0.0, 0.0, 0.1}, 33});
  cs.push_back({"box_corner", fixtures::box({-1, -0.5, -0.3}, {1, 0.5, 0.3}), fixtures::loft(grid(4), 0.4), {0.95, 0.45, 0.3}, 0});
  cs.push_back({"sphere_grid", fixtures::icosphere(3), fixtures::loft(grid(4), 0.3), {0.2, 0.3, 1.0}, 5});
  cs.push_back({"sphere_radial", fixtures::icosphere(3, 2.0), fixtures::loft(fixtures::radial(2, 9, 0.5), 0.5), {-2, 0.1, 0}, 71});
  cs.push_back({"sphere_side", fixtures::icosphere(2), fixtures::loft(grid(2), 0.5, 1), {0.0, -1.0, 0.1}, 45});
  return cs;
}

}  // namespace

// Every piece closed, volumes sum, no overlaps, several pieces (issue 5 Tests 1).
TEST(FractureInvariants, ClosedTargetsAndPatterns) {
  for (const Case& c : closed_cases()) check_closed_invariants(c, run(c));
}

// Interior material is on caps only and caps lie inside the target; source
// normals and UVs survive on the split surface (sphere: normals point out).
TEST(FractureInvariants, AttributesSurviveAndCapsAreInterior) {
  Case c = closed_cases()[3];
  FractureResult r = run(c);
  Mesh src = c.target;
  size_t caps = 0;
  for (const Piece& p : r.pieces) {
    int interior = material_index(p.mesh, "interior");
    ASSERT_GE(interior, 0);
    ASSERT_EQ(p.mesh.normals.size(), p.mesh.positions.size());
    ASSERT_EQ(p.mesh.uvs.size(), p.mesh.positions.size());
    for (size_t i = 0; i < p.mesh.triangles.size(); ++i) {
      auto& t = p.mesh.triangles[i];
      Vec3 cen = (p.mesh.positions[t[0]] + p.mesh.positions[t[1]] + p.mesh.positions[t[2]]) / 3;
      if (p.mesh.tri_material[i] == interior) {
        ++caps;
        EXPECT_TRUE(inside(src, cen)) << "a cap lies inside the target";
        EXPECT_GT(snap_to_surface(src, cen).distance, 1e-9) << "a cap is not on the target's surface";
      } else {
        EXPECT_EQ(p.mesh.materials[p.mesh.tri_material[i]].name, "surface");
        EXPECT_LT(snap_to_surface(src, cen).distance, 1e-9) << "a surface triangle lies on the target's surface";
        for (int k = 0; k < 3; ++k) {
          Vec3 q = p.mesh.positions[t[k]], n = p.mesh.normals[t[k]];
          EXPECT_GT(dot(n, normalized(q)), 0.995);  // interpolated smooth normal
          Vec2 uv = p.mesh.uvs[t[k]];
          // the fixture's UVs are spherical angles: interpolation stays close
          // except across the atan2 seam (u jumps), so compare v only.
          double v = 0.5 + std::asin(std::clamp(normalized(q).z, -1.0, 1.0)) / M_PI;
          EXPECT_NEAR(uv.y, v, 0.02);
        }
      }
    }
  }
  EXPECT_GT(caps, 0u);
}

// An open target is split along the walls, no caps, surface area conserved.
TEST(FractureInvariants, OpenBowlSplitWithoutCaps) {
  Case c{"open_bowl", fixtures::open_bowl(3), fixtures::loft(grid(4), 0.3), {0.1, 0.0, -1.0}, 20};
  FractureResult r = run(c);
  EXPECT_FALSE(r.closed_target);
  EXPECT_GT(r.pieces.size(), 2u);
  double sum = 0;
  for (const Piece& p : r.pieces) {
    EXPECT_EQ(p.interior_area, 0);
    for (int m : p.mesh.tri_material) EXPECT_NE(p.mesh.materials[m].name, "interior");
    sum += area_of(p.mesh);
  }
  EXPECT_NEAR(sum / area_of(c.target), 1.0, 1e-9);
}

// A pattern placed away from the target: one piece, the target unchanged, a warning.
TEST(FractureInvariants, PatternThatMissesGivesTheTarget) {
  Mesh t = fixtures::box({-1, -1, -1}, {1, 1, 1});
  Pattern pat = fixtures::loft(grid(2), 0.2);
  FractureOptions opt;
  opt.spin_deg = 0;
  SurfaceHit hit = snap_to_surface(t, {0, 0, 1});
  Placement pl = place_pattern(t, pat, hit, std::nullopt, opt);
  pl.origin = {50, 50, 50};  // far away
  FractureResult r = fracture(t, pat, pl, opt);
  EXPECT_TRUE(r.pattern_missed);
  ASSERT_EQ(r.pieces.size(), 1u);
  EXPECT_EQ(r.pieces[0].mesh.positions.size(), t.positions.size());
  EXPECT_EQ(r.pieces[0].mesh.triangles, t.triangles);
  ASSERT_EQ(r.warnings.size(), 1u);
}

// Same inputs, same pieces, bit for bit.
TEST(FractureInvariants, Deterministic) {
  Case c = closed_cases()[1];
  FractureResult a = run(c), b = run(c);
  ASSERT_EQ(a.pieces.size(), b.pieces.size());
  for (size_t i = 0; i < a.pieces.size(); ++i) {
    EXPECT_EQ(a.pieces[i].mesh.triangles, b.pieces[i].mesh.triangles);
    ASSERT_EQ(a.pieces[i].mesh.positions.size(), b.pieces[i].mesh.positions.size());
    EXPECT_EQ(0, std::memcmp(a.pieces[i].mesh.positions.data(), b.pieces[i].mesh.positions.data(),
                             a.pieces[i].mesh.positions.size() * sizeof(Vec3)));
  }
}

// The naive CGAL booleans give the same volumes piece source by source.
TEST(FractureInvariants, AgreesWithNaiveBooleans) {
  Case c = closed_cases()[0];
  FractureOptions opt;
  opt.spin_deg = c.spin;
  SurfaceHit hit = snap_to_surface(c.target, c.impact);
  Placement pl = place_pattern(c.target, c.pattern, hit, std::nullopt, opt);
  FractureResult r = fracture(c.target, c.pattern, pl, opt);
  std::vector<double> naive = fracture_naive_volumes(c.target, c.pattern, pl);
  ASSERT_EQ(naive.size(), c.pattern.volumes.size() + 1);
  std::map<int, double> by_source;
  for (const Piece& p : r.pieces) by_source[p.source_volume] += p.volume;
  for (size_t i = 0; i < c.pattern.volumes.size(); ++i)
    EXPECT_NEAR(by_source[c.pattern.volumes[i].id], naive[i], 1e-9 * volume_of(c.target)) << "volume " << i;
  EXPECT_NEAR(by_source[-1], naive.back(), 1e-9 * volume_of(c.target));
}
