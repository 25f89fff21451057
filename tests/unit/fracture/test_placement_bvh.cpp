// The BVH-backed surface queries (TargetQueries) against the scans they
// replace: snap_to_surface, ray_hit and place_pattern give the same triangle
// and the same bits on random queries over every bundled mesh and icospheres,
// including queries aimed exactly at vertices and edges (where several
// triangles tie), axis-parallel rays (zero direction components), points on
// the surface and far from it, and a mesh whose tree is deeper than any fixed
// traversal stack.
#include <gtest/gtest.h>

#include <cstring>
#include <string>

#include "crackkit/bvh.hpp"
#include "crackkit/error.hpp"
#include "crackkit/fracture.hpp"
#include "crackkit/geometry.hpp"
#include "crackkit/mesh.hpp"
#include "crackkit/rng.hpp"
#include "fracture_fixtures.hpp"

using namespace crackkit;

namespace {

std::string mesh_path(const std::string& name) { return std::string(CRACKKIT_SOURCE_DIR) + "/data/meshes/" + name + ".obj"; }

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
bool same_bits(Vec3 a, Vec3 b) { return same_bits(a.x, b.x) && same_bits(a.y, b.y) && same_bits(a.z, b.z); }

::testing::AssertionResult same_hit(const SurfaceHit& a, const SurfaceHit& b) {
  if (a.triangle != b.triangle)
    return ::testing::AssertionFailure() << "triangle " << a.triangle << " vs " << b.triangle << " (distance "
                                         << a.distance << " vs " << b.distance << ")";
  if (!same_bits(a.point, b.point) || !same_bits(a.barycentric, b.barycentric) || !same_bits(a.normal, b.normal) ||
      !same_bits(a.distance, b.distance))
    return ::testing::AssertionFailure() << "same triangle, different bits";
  return ::testing::AssertionSuccess();
}

struct Target {
  std::string name;
  Mesh mesh;
};

std::vector<Target> targets() {
  std::vector<Target> out;
  for (const char* name : {"plate", "bowl", "cup", "heart", "icosphere", "box", "open_bowl"})
    out.push_back({name, read_mesh(mesh_path(name))});
  for (int level : {0, 1, 3, 4}) out.push_back({"icosphere level " + std::to_string(level), fixtures::icosphere(level)});
  out.push_back({"offset icosphere", fixtures::icosphere(3, 0.01, {1000, -20, 3})});
  out.push_back({"box", fixtures::box({-1, -0.5, 0}, {2, 0.5, 0.25})});
  return out;
}

// Points to snap or aim at: every kind of place a query can tie on.
std::vector<Vec3> probe_points(const Mesh& m, Pcg32& rng, int n) {
  Bounds b = bounds_of(m.positions);
  Vec3 lo = b.lo, hi = b.hi, ext = hi - lo;
  std::vector<Vec3> pts;
  auto tri = [&](size_t t, int k) { return m.positions[m.triangles[t][k]]; };
  for (int i = 0; i < n; ++i) {
    size_t t = rng.below(static_cast<uint32_t>(m.triangles.size()));
    switch (i % 6) {
      case 0:  // anywhere in (and around) the box
        pts.push_back({rng.uniform(lo.x - 0.2 * ext.x, hi.x + 0.2 * ext.x), rng.uniform(lo.y - 0.2 * ext.y, hi.y + 0.2 * ext.y),
                       rng.uniform(lo.z - 0.2 * ext.z, hi.z + 0.2 * ext.z)});
        break;
      case 1:  // exactly a vertex
        pts.push_back(tri(t, static_cast<int>(rng.below(3))));
        break;
      case 2: {  // an edge's midpoint
        int k = static_cast<int>(rng.below(3));
        pts.push_back((tri(t, k) + tri(t, (k + 1) % 3)) * 0.5);
        break;
      }
      case 3: {  // inside a triangle
        double u = rng.uniform(), v = rng.uniform() * (1 - u);
        pts.push_back(tri(t, 0) + (tri(t, 1) - tri(t, 0)) * u + (tri(t, 2) - tri(t, 0)) * v);
        break;
      }
      case 4: {  // just off a vertex along its triangle's normal
        Vec3 nrm = normalized(cross(tri(t, 1) - tri(t, 0), tri(t, 2) - tri(t, 0)));
        pts.push_back(tri(t, 0) + nrm * (rng.uniform(-0.05, 0.05) * length(ext)));
        break;
      }
      default:  // far away
        pts.push_back((lo + hi) * 0.5 + normalized(Vec3{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)}) *
                                            (3 * length(ext)));
    }
  }
  return pts;
}

}  // namespace

TEST(PlacementBvh, SnapEqualsTheScan) {
  Pcg32 rng(11);
  for (const Target& tg : targets()) {
    TargetQueries q(tg.mesh);
    ASSERT_EQ(q.bvh().triangle_count(), tg.mesh.triangles.size());
    int n = 0;
    for (Vec3 p : probe_points(tg.mesh, rng, 240)) {
      SurfaceHit a = snap_to_surface(tg.mesh, p), b = snap_to_surface(q, p);
      EXPECT_TRUE(same_hit(a, b)) << tg.name << " query " << n << " at " << p.x << "," << p.y << "," << p.z;
      ++n;
    }
  }
}

TEST(PlacementBvh, RayHitEqualsTheScan) {
  Pcg32 rng(12);
  for (const Target& tg : targets()) {
    TargetQueries q(tg.mesh);
    Bounds bb = bounds_of(tg.mesh.positions);
    double diag = length(bb.hi - bb.lo);
    Vec3 c = (bb.lo + bb.hi) * 0.5;
    std::vector<Vec3> aims = probe_points(tg.mesh, rng, 240);
    int hits = 0;
    for (size_t i = 0; i < aims.size(); ++i) {
      Vec3 o, d;
      switch (i % 4) {
        case 0:  // from outside, at the aim (often a vertex or an edge)
          o = c + normalized(Vec3{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)}) * diag;
          d = aims[i] - o;
          break;
        case 1: {  // axis-parallel through the aim: two zero components
          int k = static_cast<int>(rng.below(3));
          d = Vec3{};
          d[k] = rng.below(2) ? 1.0 : -1.0;
          o = aims[i] - d * diag;
          break;
        }
        case 2:  // from the aim outward (a thickness ray starts on the surface)
          o = aims[i];
          d = aims[i] - c;
          break;
        default:  // random, not unit
          o = aims[i];
          d = Vec3{rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(-3, 3)};
      }
      auto a = ray_hit(tg.mesh, o, d), b = ray_hit(q, o, d);
      ASSERT_EQ(a.has_value(), b.has_value()) << tg.name << " ray " << i;
      if (!a) continue;
      ++hits;
      EXPECT_TRUE(same_hit(*a, *b)) << tg.name << " ray " << i;
    }
    EXPECT_GT(hits, 60) << tg.name;
  }
}

TEST(PlacementBvh, PlacementEqualsTheScan) {
  Pattern pat = fixtures::loft(fixtures::jittered_grid(3, 1.0, 3, {0.04, -0.02}), 0.3);
  Pcg32 rng(13);
  for (const Target& tg : targets()) {
    TargetQueries q(tg.mesh);
    for (Vec3 p : probe_points(tg.mesh, rng, 24)) {
      SurfaceHit hit = snap_to_surface(q, p);
      FractureOptions opt;
      opt.force = rng.uniform(0.5, 2.0);
      opt.seed = rng.next();
      std::optional<Vec3> dir;
      if (rng.below(2)) dir = Vec3{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)};
      Placement a, b;
      try {
        a = place_pattern(tg.mesh, pat, hit, dir, opt);
      } catch (const Error& e) {  // a degenerate normal: both must refuse alike
        EXPECT_THROW(place_pattern(q, pat, hit, dir, opt), Error);
        continue;
      }
      b = place_pattern(q, pat, hit, dir, opt);
      EXPECT_TRUE(same_bits(a.origin, b.origin) && same_bits(a.direction, b.direction) &&
                  same_bits(a.axis_x, b.axis_x) && same_bits(a.axis_y, b.axis_y) && same_bits(a.scale_xy, b.scale_xy) &&
                  same_bits(a.scale_z, b.scale_z) && same_bits(a.lift, b.lift) && same_bits(a.lift_top, b.lift_top) &&
                  same_bits(a.lift_below, b.lift_below) && same_bits(a.spin_deg, b.spin_deg))
          << tg.name;
      // With reference bounds too (later impacts).
      Bounds ref = bounds_of(tg.mesh.positions);
      ref.hi = ref.hi + (ref.hi - ref.lo);
      Placement c = place_pattern(tg.mesh, pat, hit, dir, opt, &ref), d = place_pattern(q, pat, hit, dir, opt, &ref);
      EXPECT_TRUE(same_bits(c.scale_z, d.scale_z) && same_bits(c.scale_xy, d.scale_xy)) << tg.name;
    }
    // surface_uv: the cached bounds are the scan's.
    SurfaceHit h = snap_to_surface(q, tg.mesh.positions[0]);
    Vec2 u1 = surface_uv(tg.mesh, h), u2 = surface_uv(q, h);
    EXPECT_TRUE(same_bits(u1.x, u2.x) && same_bits(u1.y, u2.y)) << tg.name;
  }
}

TEST(PlacementBvh, SnapRefusesAlike) {
  Mesh m = fixtures::icosphere(2);
  TargetQueries q(m);
  std::string a, b;
  try {
    snap_to_surface(m, {5, 0, 0}, 0.5);
  } catch (const Error& e) {
    a = e.what();
  }
  try {
    snap_to_surface(q, {5, 0, 0}, 0.5);
  } catch (const Error& e) {
    b = e.what();
  }
  EXPECT_FALSE(a.empty());
  EXPECT_EQ(a, b);
  Mesh empty;
  TargetQueries qe(empty);
  EXPECT_THROW(snap_to_surface(qe, {0, 0, 0}), Error);
  EXPECT_FALSE(ray_hit(qe, {0, 0, 0}, {1, 0, 0}));
  EXPECT_FALSE(qe.bvh().closest({0, 0, 0}));
}

// Nested triangles x + y + z = 4^-i (i < 400), sizes from 1 to 2^-798: the
// boxes' rounding margins and the float boxes at every scale, and a tree
// whose Morton codes coincide for most triangles.
TEST(PlacementBvh, NestedScalesLoseNothing) {
  Mesh m;
  for (int i = 0; i < 400; ++i) {
    double s = std::ldexp(1.0, -2 * i);
    uint32_t o = static_cast<uint32_t>(m.positions.size());
    m.positions.push_back({s, 0, 0});
    m.positions.push_back({0, s, 0});
    m.positions.push_back({0, 0, s});
    m.triangles.push_back({o, o + 1, o + 2});
  }
  TargetQueries q(m);
  Pcg32 rng(14);
  int hits = 0;
  for (int i = 0; i < 300; ++i) {
    double scale = std::ldexp(1.0, -2 * static_cast<int>(rng.below(120)));
    Vec3 p = Vec3{rng.uniform(), rng.uniform(), rng.uniform()} * scale;
    EXPECT_TRUE(same_hit(snap_to_surface(m, p), snap_to_surface(q, p))) << i;
    Vec3 d = Vec3{1 + rng.uniform(-0.1, 0.1), 1 + rng.uniform(-0.1, 0.1), 1} * (i % 2 ? 1.0 : -1.0);
    auto a = ray_hit(m, p, d), b = ray_hit(q, p, d);
    ASSERT_EQ(a.has_value(), b.has_value()) << i;
    if (!a) continue;
    ++hits;
    EXPECT_TRUE(same_hit(*a, *b)) << i;
  }
  EXPECT_GT(hits, 100);
}

// The tree's own closest query: the nearest triangle, ties to the lowest id,
// nothing beyond the limit.
TEST(PlacementBvh, ClosestQueryLimits) {
  Mesh m = fixtures::icosphere(3);
  TriangleBvh bvh(m);
  auto c = bvh.closest({0, 0, 3});
  ASSERT_TRUE(c);
  EXPECT_NEAR(c->distance2, 4.0, 1e-2);
  EXPECT_FALSE(bvh.closest({0, 0, 3}, 3.0));
  // A vertex: every triangle around it is at distance 0; the lowest id wins.
  Vec3 v = m.positions[m.triangles[57][1]];
  c = bvh.closest(v);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->distance2, 0.0);
  int lowest = -1;
  for (size_t t = 0; t < m.triangles.size() && lowest < 0; ++t)
    for (int k = 0; k < 3; ++k)
      if (m.positions[m.triangles[t][k]].x == v.x && m.positions[m.triangles[t][k]].y == v.y &&
          m.positions[m.triangles[t][k]].z == v.z)
        lowest = static_cast<int>(t);
  EXPECT_EQ(c->triangle, lowest);
}
