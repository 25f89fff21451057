// Self-intersecting targets as artists ship them (selfx_fixtures.hpp), cut as
// the solid they bound (src/fracture/resolve_solid.cpp):
//  - a character of limbs (capsule torso, arms and legs, sphere head, nose and
//    hands, each its own closed surface pushed into the next), broken at the
//    head, a shoulder, the chest and a leg: every piece closed by position
//    (crackkit's topology_by_position, as doubles and as the floats a glTF
//    stores re-centred), the pieces' volumes the parts' union's, computed
//    apart by CGAL's boolean union of the parts, and not the parts' sum;
//  - every rule (FractureOptions::solid_rule) on the limbs, the blobs and the
//    cubes: the same solid's volume, the pieces closed; on a hollow ball the
//    winding rule keeps the cavity and the outer hull fills it.
#include <gtest/gtest.h>

#include "crackkit/error.hpp"
#include "crackkit/fracture.hpp"
#include "crackkit/fracture_split.hpp"
#include "crackkit/geometry.hpp"
#include "crackkit/manifold.hpp"
#include "crackkit/mesh.hpp"
#include "crackkit/repair.hpp"
#include "fracture_fixtures.hpp"
#include "selfx_fixtures.hpp"

using namespace crackkit;
using namespace crackkit::fracture_detail;

namespace {

using fixtures::welded;

double volume6(const GeoMesh& g) {
  double v = 0;
  for (const auto& t : g.tris) v += dot(g.points[t[0]], cross(g.points[t[1]], g.points[t[2]]));
  return v / 6;
}

// The volume of the parts' union by CGAL's boolean union (the reference).
double union_volume(const Mesh& m) {
  GeoMesh out;
  std::vector<int> src;
  EXPECT_TRUE(resolve_self_intersections(welded(m), out, src, SolidRule::ComponentUnion));
  return volume6(out);
}

// Closed by position as an engine that welds sees it: each edge used twice,
// once each way, no zero-area or repeated triangle, as doubles and as floats
// about the piece's centroid.
void expect_closed_by_position(const Piece& p, const std::string& what) {
  for (bool as_float : {false, true}) {
    PositionTopology t = topology_by_position(p.mesh.positions, p.mesh.triangles, as_float, p.centroid);
    EXPECT_EQ(t.boundary_edges, 0u) << what << (as_float ? " (floats)" : "");
    EXPECT_EQ(t.overused_edges, 0u) << what;
    EXPECT_EQ(t.misoriented_edges, 0u) << what;
    EXPECT_EQ(t.zero_area, 0u) << what << (as_float ? " (floats)" : "");
    EXPECT_EQ(t.duplicate_triangles, 0u) << what;
  }
}

// A 3 x 3 jittered grid from the front (+z) at (x, y), through the target.
Placement front(Vec3 at, double width, double depth) {
  Placement pl;
  pl.origin = at;
  pl.direction = {0, 0, -1};
  pl.axis_x = {1, 0, 0};
  pl.axis_y = {0, 1, 0};
  pl.scale_xy = width;
  pl.scale_z = depth / 0.5;
  return pl;
}

}  // namespace

TEST(SelfxSolid, LimbCharacterBreaksIntoClosedPiecesOfItsUnion) {
  const std::vector<Mesh> parts = fixtures::limb_parts(3);
  double parts_sum = 0;
  for (const Mesh& p : parts) {
    EXPECT_FALSE(self_intersects(welded(p))) << "a part alone must be clean";
    parts_sum += signed_volume(p);
  }
  Mesh target = fixtures::limb_character(3);
  EXPECT_TRUE(self_intersects(welded(target)));
  RepairReport rr;
  repair_mesh(target, RepairOptions{}, rr);
  EXPECT_FALSE(rr.changed()) << "limbs pushed into one another are no cavities";
  const double reference = union_volume(target);
  EXPECT_GT(parts_sum - reference, 0.02) << "the parts overlap by a visible amount";

  Pattern pattern = fixtures::loft(fixtures::jittered_grid(3, 0.8, 3), 0.5);
  FracturePattern fp(pattern);
  FractureTarget prepared(target);
  const struct {
    const char* what;
    Vec3 at;
    double width;
  } impacts[] = {{"head", {0.02, 1.6, 0.4}, 0.5},
                 {"shoulder", {0.3, 1.08, 0.4}, 0.6},
                 {"chest", {0.03, 0.7, 0.4}, 0.9},
                 {"leg", {0.19, -0.45, 0.4}, 0.4}};
  for (const auto& im : impacts) {
    FractureResult r = fracture(prepared, fp, front(im.at, im.width, 1.0), FractureOptions{});
    EXPECT_TRUE(r.resolved_self_intersections) << im.what;
    EXPECT_GT(r.pieces.size(), 3u) << im.what;
    double volume = 0;
    for (const Piece& p : r.pieces) {
      EXPECT_TRUE(p.closed) << im.what << " piece " << p.id;
      expect_closed_by_position(p, std::string(im.what) + " piece " + std::to_string(p.id));
      EXPECT_GT(p.volume, 0) << im.what;
      volume += p.volume;
    }
    EXPECT_NEAR(volume, reference, 1e-9 * reference) << im.what;
  }
}

TEST(SelfxSolid, EveryRuleGivesTheUnion) {
  struct Case {
    const char* what;
    Mesh mesh;
    double reference;
  };
  std::vector<Case> cases;
  cases.push_back({"cubes", fixtures::overlapping_cubes(), 2 - 0.5 * 0.7 * 0.8});
  cases.push_back({"limbs", fixtures::limb_character(2), 0});
  cases.push_back({"blobs", fixtures::blobs(3), 0});
  cases[1].reference = union_volume(cases[1].mesh);
  cases[2].reference = union_volume(cases[2].mesh);
  EXPECT_NEAR(cases[0].reference, union_volume(cases[0].mesh), 1e-12);
  Pattern pattern = fixtures::loft(fixtures::jittered_grid(3, 0.8, 5), 0.5);
  for (Case& c : cases) {
    RepairReport rr;
    repair_mesh(c.mesh, RepairOptions{}, rr);
    const Bounds b = bounds(c.mesh);
    const Vec3 ext = b.hi - b.lo;
    const Placement pl = front({(b.lo.x + b.hi.x) / 2 + 0.013 * ext.x, (b.lo.y + b.hi.y) / 2 - 0.021 * ext.y, b.hi.z},
                               std::max(ext.x, ext.y), 1.1 * ext.z);
    for (SolidRule rule : {SolidRule::Autorefine, SolidRule::Winding, SolidRule::OuterHull, SolidRule::ComponentUnion}) {
      const std::string what = std::string(c.what) + " rule " + std::to_string(static_cast<int>(rule));
      FractureOptions opt;
      opt.solid_rule = rule;
      FractureResult r = fracture(c.mesh, pattern, pl, opt);
      EXPECT_TRUE(r.resolved_self_intersections) << what;
      EXPECT_GT(r.pieces.size(), 2u) << what;
      double volume = 0;
      for (const Piece& p : r.pieces) {
        expect_closed_by_position(p, what + " piece " + std::to_string(p.id));
        volume += p.volume;
      }
      EXPECT_NEAR(volume, c.reference, 1e-9 * c.reference) << what;
    }
  }
}

TEST(SelfxSolid, WindingKeepsACavityTheOuterHullFillsIt) {
  const Mesh target = fixtures::hollow_ball_overlapped(2);
  const Mesh cavity = fixtures::icosphere(2, 0.4, {0.02, -0.01, 0.03});
  const double balls = union_volume(fixtures::merged({fixtures::icosphere(2, 1.0), fixtures::icosphere(2, 0.5, {1.2, 0.05, -0.03})}));
  GeoMesh winding, hull;
  std::vector<int> src;
  ASSERT_TRUE(resolve_self_intersections(welded(target), winding, src, SolidRule::Winding));
  ASSERT_TRUE(resolve_self_intersections(welded(target), hull, src, SolidRule::OuterHull));
  EXPECT_NEAR(volume6(winding), balls - signed_volume(cavity), 1e-9);
  EXPECT_NEAR(volume6(hull), balls, 1e-9);
  EXPECT_FALSE(resolve_self_intersections(welded(target), hull, src, SolidRule::ComponentUnion))
      << "a cavity is no operand of a union";
}
