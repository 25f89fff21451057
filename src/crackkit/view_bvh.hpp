// Ray picking for crackview: a bounding volume hierarchy over a mesh's
// triangles (binned surface-area heuristic, 12 bins, leaves of at most 4
// triangles), so a click on a million-triangle target costs microseconds.
#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "crackkit/mesh.hpp"
#include "crackkit/view_math.hpp"

namespace crackkit::view {

struct RayHit {
  int triangle = -1;   // index into the mesh's triangles
  double t = 0;        // distance along the (unit) ray
  double u = 0, v = 0; // barycentrics of vertices 1 and 2
  Vec3 point;
  Vec3 normal;         // unit geometric normal, facing the ray's origin
};

class TriangleBvh {
 public:
  TriangleBvh() = default;
  explicit TriangleBvh(const Mesh& m) { build(m.positions, m.triangles); }
  void build(const std::vector<Vec3>& positions, const std::vector<std::array<uint32_t, 3>>& triangles);
  // Nearest hit with t in (0, tmax]; both faces count (open meshes are
  // single-sided, so a click from behind must still hit).
  std::optional<RayHit> intersect(const Ray& ray, double tmax = 1e300) const;
  size_t node_count() const { return nodes_.size(); }
  size_t triangle_count() const { return tris_.size(); }
  // Depth of the deepest leaf (a sanity figure for tests and --verbose).
  int depth() const;

 private:
  struct Node {
    std::array<float, 3> lo, hi;
    uint32_t first;  // leaf: first index into order_; inner: right child (left is this+1)
    uint32_t count;  // triangles in a leaf, 0 for an inner node
  };
  struct Tri {
    Vec3 a, b, c;
  };
  std::vector<Node> nodes_;
  std::vector<uint32_t> order_;  // triangle ids in leaf order
  std::vector<Tri> tris_;        // by triangle id
};

// Ray against one triangle (Moller-Trumbore, both faces); t, u, v on a hit.
bool ray_triangle(const Ray& r, Vec3 a, Vec3 b, Vec3 c, double& t, double& u, double& v);

}  // namespace crackkit::view
