// Geometry basics shared by every stage (docs/architecture.md, "core"):
// bounding boxes, barycentric coordinates, closest point on a triangle and
// ray-triangle intersection, all in plain double arithmetic. The triangle BVH
// built on them (ray and closest-point queries) is crackkit/bvh.hpp.
#pragma once
#include <vector>

#include "crackkit/mesh.hpp"
#include "crackkit/vec.hpp"

namespace crackkit {

// Bounding box of a point set (empty() when `pts` is).
Bounds bounds_of(const std::vector<Vec3>& pts);

// The box's largest side.
double max_extent(const Bounds& b);

// Barycentric weights (of a, b, c) of p projected into the plane of the
// triangle; (1/3, 1/3, 1/3) for a degenerate triangle.
Vec3 barycentric(Vec3 p, Vec3 a, Vec3 b, Vec3 c);

// Closest point to p on the triangle (a, b, c) (Ericson, Real-Time Collision
// Detection §5.1.5).
Vec3 closest_on_triangle(Vec3 p, Vec3 a, Vec3 b, Vec3 c);

// Moeller-Trumbore, both faces: the ray parameter t of the hit of o + t*d with
// the triangle, or -1 when the ray's line misses it (t may be <= 0: behind).
// `u`, `v` (when given) receive the barycentrics of b and c at the hit.
double ray_triangle(Vec3 o, Vec3 d, Vec3 a, Vec3 b, Vec3 c, double* u = nullptr, double* v = nullptr);

struct Ray {
  Vec3 origin, dir;  // the viewer's eye rays have a unit dir; the queries take any
};

// The same test on a Ray: true on a hit in front (t > 0), with t, u, v.
bool ray_triangle(const Ray& r, Vec3 a, Vec3 b, Vec3 c, double& t, double& u, double& v);

}  // namespace crackkit
