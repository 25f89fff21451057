// The target's self-intersection check (src/fracture/self_intersect.cpp)
// against its oracle, CGAL's PMP::does_self_intersect: the same answer on
// clean closed meshes (every bundled one, fine and coarse spheres), on meshes
// broken on purpose in each way the pair tests tell apart (overlapping
// shells, a vertex pushed through the far side, a fold onto a neighbour
// across an edge, a star folded through its corner, shells touching face to
// face, a degenerate triangle), on random perturbations, and for 1 and 2
// threads. Then a self-intersection away from the cracks: the target is cut
// as the solid it bounds, its pieces closed and their volumes its union's.
#include <gtest/gtest.h>

#include "crackkit/error.hpp"
#include "crackkit/fracture.hpp"
#include "crackkit/fracture_split.hpp"
#include "crackkit/geometry.hpp"
#include "crackkit/mesh.hpp"
#include "crackkit/rng.hpp"
#include "fracture_checks.hpp"
#include "fracture_fixtures.hpp"

using namespace crackkit;
using namespace crackkit::fracture_detail;

namespace {

using fixtures::welded;

GeoMesh join(GeoMesh a, const GeoMesh& b) {
  const uint32_t o = static_cast<uint32_t>(a.points.size());
  a.points.insert(a.points.end(), b.points.begin(), b.points.end());
  for (auto t : b.tris) a.tris.push_back({t[0] + o, t[1] + o, t[2] + o});
  return a;
}

void expect_agrees(const GeoMesh& g, const std::string& what) {
  const bool oracle = self_intersects_cgal(g);
  EXPECT_EQ(self_intersects(g, 1), oracle) << what;
  EXPECT_EQ(self_intersects(g, 2), oracle) << what << " (2 threads)";
}

// The vertex of g nearest p.
uint32_t nearest(const GeoMesh& g, Vec3 p) {
  uint32_t best = 0;
  for (uint32_t v = 1; v < g.points.size(); ++v)
    if (length(g.points[v] - p) < length(g.points[best] - p)) best = v;
  return best;
}

}  // namespace

TEST(SelfIntersect, CleanMeshesAgreeWithCgal) {
  for (const char* name : {"box", "plate", "icosphere", "cup", "bowl", "heart", "open_bowl"}) {
    GeoMesh g = welded(read_mesh(fixtures::bundled_mesh(name)));
    expect_agrees(g, name);
    EXPECT_FALSE(self_intersects(g, 1)) << name;
  }
  for (int level : {0, 1, 4, 6}) expect_agrees(welded(fixtures::icosphere(level)), "icosphere " + std::to_string(level));
  // Two boxes a gap apart far smaller than a triangle: they share cells.
  expect_agrees(join(welded(fixtures::box({0, 0, 0}, {1, 1, 1})), welded(fixtures::box({1.001, 0, 0}, {2, 1, 1}))),
                "boxes a gap apart");
}

TEST(SelfIntersect, BrokenMeshesAgreeWithCgal) {
  const GeoMesh sphere = welded(fixtures::icosphere(3));
  {
    GeoMesh g = join(sphere, welded(fixtures::icosphere(3, 1.0, {1.2, 0.3, 0.1})));
    expect_agrees(g, "overlapping spheres");
    EXPECT_TRUE(self_intersects(g, 1));
  }
  {
    GeoMesh g = join(sphere, welded(fixtures::icosphere(2, 0.3, {0.1, 0, 0})));
    expect_agrees(g, "a sphere inside another (a cavity, no intersection)");
    EXPECT_FALSE(self_intersects(g, 1));
  }
  {
    GeoMesh g = sphere;  // one vertex pushed through the far side
    uint32_t v = nearest(g, {0, 0, 1});
    g.points[v] = {0.01, 0.02, -1.3};
    expect_agrees(g, "vertex pushed through");
    EXPECT_TRUE(self_intersects(g, 1));
  }
  {
    GeoMesh g = sphere;  // one vertex pulled into its own star: a local fold
    uint32_t v = nearest(g, {1, 0, 0});
    g.points[v] = g.points[v] * 0.2;
    expect_agrees(g, "star folded inwards");
  }
  {
    // Two boxes sharing a face region (coplanar overlap, different shells).
    GeoMesh g = join(welded(fixtures::box({0, 0, 0}, {1, 1, 1})), welded(fixtures::box({1, 0.2, 0.2}, {2, 0.8, 0.8})));
    expect_agrees(g, "boxes touching face to face");
    EXPECT_TRUE(self_intersects(g, 1));
  }
  {
    // A fold across an edge: the quad's second triangle turned onto the first.
    GeoMesh g = welded(fixtures::box({0, 0, 0}, {1, 1, 1}));
    g.points.push_back({0.5, 0.25, 1});
    g.tris[0] = {g.tris[0][0], g.tris[0][1], static_cast<uint32_t>(g.points.size() - 1)};
    expect_agrees(g, "fold across an edge");
  }
  {
    GeoMesh g = welded(fixtures::box({0, 0, 0}, {1, 1, 1}));
    g.points.push_back((g.points[g.tris[0][0]] + g.points[g.tris[0][1]]) * 0.5);
    g.tris.push_back({g.tris[0][0], g.tris[0][1], static_cast<uint32_t>(g.points.size() - 1)});
    expect_agrees(g, "degenerate triangle");
    EXPECT_TRUE(self_intersects(g, 1));
  }
}

TEST(SelfIntersect, RandomPerturbationsAgreeWithCgal) {
  // Coarse spheres with vertices moved at random by up to half, then up to
  // twice, an edge's length: a mix of clean and folded surfaces.
  Pcg32 rng(5);
  int intersecting = 0, clean = 0;
  for (int k = 0; k < 60; ++k) {
    GeoMesh g = welded(fixtures::icosphere(2));
    const double amount = k < 30 ? 0.1 : 0.5;
    for (int m = 0; m < 4; ++m) {
      uint32_t v = rng.below(static_cast<uint32_t>(g.points.size()));
      g.points[v] = g.points[v] + Vec3{rng.uniform(-amount, amount), rng.uniform(-amount, amount),
                                       rng.uniform(-amount, amount)};
    }
    const bool oracle = self_intersects_cgal(g);
    (oracle ? intersecting : clean) += 1;
    EXPECT_EQ(self_intersects(g, 1), oracle) << "case " << k;
    EXPECT_EQ(self_intersects(g, 2), oracle) << "case " << k << " (2 threads)";
  }
  EXPECT_GT(intersecting, 5);
  EXPECT_GT(clean, 5);
  // Finer spheres (5k triangles, edges ~0.05) with 40 vertices moved by up to
  // ~0.5 and ~2 edge lengths: stars folded here and there among flat ones.
  for (int k = 0; k < 20; ++k) {
    GeoMesh g = welded(fixtures::icosphere(4));
    const double amount = k < 10 ? 0.025 : 0.1;
    for (int m = 0; m < 40; ++m) {
      uint32_t v = rng.below(static_cast<uint32_t>(g.points.size()));
      g.points[v] = g.points[v] + Vec3{rng.uniform(-amount, amount), rng.uniform(-amount, amount),
                                       rng.uniform(-amount, amount)};
    }
    EXPECT_EQ(self_intersects(g, 1), self_intersects_cgal(g)) << "fine case " << k;
  }
}

TEST(SelfIntersect, AwayFromTheCracksCutAsTheSolid) {
  // A unit cube, and far from it (x from 4) two more overlapping by
  // 0.25 x 0.75 x 0.75; the pattern is placed on the first: the cracks never
  // reach the overlap.
  Mesh a = fixtures::box({0, 0, 0}, {1, 1, 1});
  Mesh b = fixtures::box({4, 0, 0}, {5, 1, 1});
  Mesh c = fixtures::box({4.75, 0.25, 0.25}, {5.75, 1.25, 1.25});
  Mesh target = merge_parts({{"a", a, {}, {}}, {"b", b, {}, {}}, {"c", c, {}, {}}});
  Pattern pattern = fixtures::loft(fixtures::jittered_grid(3, 0.8, 3), 0.5);
  FractureTarget prepared(target);
  Placement pl;
  pl.origin = {0.5, 0.5, 1};
  pl.direction = {0, 0, -1};
  pl.axis_x = {1, 0, 0};
  pl.axis_y = {0, 1, 0};
  pl.scale_xy = 1;
  pl.scale_z = 1;
  FractureOptions opt;
  FractureResult r = fracture(prepared, FracturePattern(pattern), pl, opt);
  EXPECT_TRUE(r.resolved_self_intersections);
  double volume = 0;
  for (const Piece& p : r.pieces) {
    EXPECT_TRUE(p.closed);
    EXPECT_TRUE(checks::closed_2manifold(p.mesh)) << "piece " << p.source_volume;
    volume += p.volume;
  }
  EXPECT_NEAR(volume, 1 + 2 - 0.25 * 0.75 * 0.75, 1e-9);  // the union: the cube apart and the two joined
  EXPECT_GT(r.pieces.size(), 2u);

  FractureOptions refuse = opt;
  refuse.resolve_self_intersections = false;
  try {
    fracture(prepared, FracturePattern(pattern), pl, refuse);
    ADD_FAILURE() << "a self-intersecting target was cut as it is";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), "the target intersects itself (repair it first, e.g. with PMP::autorefine)");
  }
}
