// A bounding volume hierarchy over a mesh's triangles (a linear BVH: Morton
// order of the centroids, leaves of at most 8 triangles): the nearest ray hit
// (crackview's picking, the fracture's thickness rays) and the nearest
// triangle to a point (snapping an impact) in microseconds on a
// million-triangle target. Shared by every stage; crackkit::TargetQueries
// (fracture.hpp) keeps one per target between impacts.
//
// Both queries give the result a scan over every triangle gives with the same
// per-triangle test (geometry.hpp's ray_triangle, closest_on_triangle) and the
// same tie rule (the lowest triangle id): node boxes are widened by far more
// than the rounding errors of their coordinates before they are rounded to
// float, so a box never culls a triangle the test would accept.
//
// The tree refers to the positions and triangles it was built on (no copy: a
// million-triangle tree is 20 MB and builds in tens of milliseconds); they
// must outlive it unchanged.
#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "crackkit/geometry.hpp"
#include "crackkit/mesh.hpp"

namespace crackkit {

struct RayHit {
  int triangle = -1;   // index into the mesh's triangles
  double t = 0;        // ray parameter (the distance when the dir is unit)
  double u = 0, v = 0; // barycentrics of vertices 1 and 2
  Vec3 point;
  Vec3 normal;         // unit geometric normal, facing the ray's origin
};

struct ClosestHit {
  int triangle = -1;   // index into the mesh's triangles
  Vec3 point;          // closest_on_triangle(p, ...) of that triangle
  double distance2 = 0;  // squared distance from the query point
};

class TriangleBvh {
 public:
  TriangleBvh() = default;
  explicit TriangleBvh(const Mesh& m) { build(m.positions, m.triangles); }
  explicit TriangleBvh(Mesh&&) = delete;  // it would refer to a temporary
  void build(const std::vector<Vec3>& positions, const std::vector<std::array<uint32_t, 3>>& triangles);
  // Nearest hit with t in (0, tmax]; both faces count (open meshes are
  // single-sided, so a click from behind must still hit). Ties (a shared
  // edge) go to the lower triangle id.
  std::optional<RayHit> intersect(const Ray& ray, double tmax = 1e300) const;
  // Nearest triangle to p with a squared distance below `max_distance2`
  // (branch and bound); ties go to the lower triangle id. nullopt when the
  // tree is empty or nothing is that near.
  std::optional<ClosestHit> closest(Vec3 p, double max_distance2 = 1e300) const;
  size_t node_count() const { return nodes_.size(); }
  size_t triangle_count() const { return order_.size(); }
  size_t memory_bytes() const;
  // Depth of the deepest leaf (a sanity figure for tests and --verbose).
  int depth() const;

 private:
  struct Node {
    std::array<float, 3> lo, hi;
    uint32_t first;  // leaf: first index into order_; inner: the right child (the left one is first - 1)
    uint32_t count;  // triangles in a leaf, 0 for an inner node
  };
  std::vector<Node> nodes_;
  std::vector<uint32_t> order_;  // triangle ids in leaf order
  const std::vector<Vec3>* positions_ = nullptr;
  const std::vector<std::array<uint32_t, 3>>* triangles_ = nullptr;
};

}  // namespace crackkit
