// Mesh measures: volume, area, bounds, the closed-manifold check and the
// Euler characteristic, on shapes whose answers are known.
#include <gtest/gtest.h>

#include <cmath>

#include "crackkit/mesh.hpp"

using namespace crackkit;

namespace {
// Axis-aligned box [lo,hi], 8 shared corners, outward CCW.
Mesh box8(Vec3 lo, Vec3 hi) {
  Mesh m;
  for (int i = 0; i < 8; ++i) m.positions.push_back({i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z});
  const uint32_t q[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (auto& f : q) {
    m.triangles.push_back({f[0], f[1], f[2]});
    m.triangles.push_back({f[0], f[2], f[3]});
  }
  m.tri_material.assign(12, 0);
  m.materials = {Material{}};
  return m;
}
}  // namespace

// A box far from the origin: exact volume and area, bounds, closed.
TEST(MeshMeasure, BoxVolumeAreaBounds) {
  Mesh b = box8({1e6, 2e6, -3e6}, {1e6 + 2, 2e6 + 3, -3e6 + 4});
  EXPECT_DOUBLE_EQ(signed_volume(b), 24.0);
  EXPECT_DOUBLE_EQ(surface_area(b), 2 * (6 + 8 + 12));
  Bounds bb = bounds(b);
  EXPECT_EQ(bb.lo.x, 1e6);
  EXPECT_EQ(bb.hi.z, -3e6 + 4);
  EXPECT_FALSE(bb.empty());
  EXPECT_TRUE(bounds(Mesh{}).empty());
  EXPECT_TRUE(is_closed_manifold(b));
  EXPECT_EQ(euler_characteristic(b), 2);
}

// Turning every triangle inside out keeps it a closed manifold with negative
// volume; turning one breaks the orientation of its three edges.
TEST(MeshMeasure, OrientationMatters) {
  Mesh b = box8({0, 0, 0}, {1, 1, 1});
  Mesh inv = b;
  for (auto& t : inv.triangles) std::swap(t[1], t[2]);
  EXPECT_DOUBLE_EQ(signed_volume(inv), -1.0);
  EXPECT_TRUE(is_closed_manifold(inv));
  Mesh one = b;
  std::swap(one.triangles[0][1], one.triangles[0][2]);
  ManifoldReport r = check_manifold(one);
  EXPECT_FALSE(r.closed_manifold());
  EXPECT_EQ(r.misoriented_edges, 3u);
  EXPECT_EQ(r.boundary_edges, 0u);
}

// A missing triangle leaves three boundary edges; a duplicated one makes
// three edges non-manifold; a collapsed one is degenerate.
TEST(MeshMeasure, BoundaryNonManifoldDegenerate) {
  Mesh b = box8({0, 0, 0}, {1, 1, 1});
  Mesh open = b;
  open.triangles.pop_back();
  ManifoldReport r = check_manifold(open);
  EXPECT_EQ(r.boundary_edges, 3u);
  EXPECT_EQ(r.edges, 18u);
  EXPECT_FALSE(is_closed_manifold(open));
  Mesh dup = b;
  dup.triangles.push_back(dup.triangles[0]);
  EXPECT_EQ(check_manifold(dup).nonmanifold_edges, 3u);
  Mesh deg = b;
  deg.positions.push_back(deg.positions[0]);  // a second vertex at corner 0
  deg.triangles.push_back({0, 8, 1});
  EXPECT_EQ(check_manifold(deg).degenerate_triangles, 1u);
  EXPECT_FALSE(is_closed_manifold(deg));
  EXPECT_EQ(check_manifold(b).summary(), "18 edges, 0 boundary, 0 non-manifold, 0 misoriented, 0 degenerate triangles");
}

// Attribute seams (vertices split at one position) are welded: a box with
// 24 split vertices is still closed.
TEST(MeshMeasure, SeamsAreWelded) {
  Mesh b = box8({0, 0, 0}, {1, 1, 1});
  Mesh split;
  for (const auto& t : b.triangles) {
    uint32_t base = static_cast<uint32_t>(split.positions.size());
    for (uint32_t v : t) split.positions.push_back(b.positions[v]);
    split.triangles.push_back({base, base + 1, base + 2});
  }
  EXPECT_TRUE(is_closed_manifold(split));
  EXPECT_EQ(check_manifold(split).welded_vertices, 8u);
  EXPECT_DOUBLE_EQ(signed_volume(split), 1.0);
  // -0.0 and +0.0 are one position.
  split.positions[0].x = -0.0;
  EXPECT_TRUE(is_closed_manifold(split));
}

// Two boxes sharing nothing: Euler characteristic 4 (two spheres); merged
// parts keep their translations.
TEST(MeshMeasure, MergePartsAndEuler) {
  NamedMesh a{"a", box8({0, 0, 0}, {1, 1, 1}), Json::object(), {}};
  NamedMesh b{"b", box8({0, 0, 0}, {1, 1, 1}), Json::object(), {3, 0, 0}};
  Mesh m = merge_parts({a, b});
  EXPECT_EQ(m.triangles.size(), 24u);
  EXPECT_DOUBLE_EQ(signed_volume(m), 2.0);
  EXPECT_EQ(bounds(m).hi.x, 4.0);
  EXPECT_EQ(euler_characteristic(m), 4);
  EXPECT_EQ(m.materials.size(), 1u);  // identical materials merge
}
