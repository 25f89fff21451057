// Geometry basics (crackkit/geometry.hpp).
#include "crackkit/geometry.hpp"

#include <algorithm>
#include <cmath>

namespace crackkit {

Bounds bounds_of(const std::vector<Vec3>& pts) {
  Bounds b;
  for (const Vec3& p : pts) b.add(p);
  return b;
}

double max_extent(const Bounds& b) { return std::max({b.hi.x - b.lo.x, b.hi.y - b.lo.y, b.hi.z - b.lo.z}); }

Vec3 barycentric(Vec3 p, Vec3 a, Vec3 b, Vec3 c) {
  Vec3 v0 = b - a, v1 = c - a, v2 = p - a;
  double d00 = dot(v0, v0), d01 = dot(v0, v1), d11 = dot(v1, v1), d20 = dot(v2, v0), d21 = dot(v2, v1);
  double den = d00 * d11 - d01 * d01;
  if (!(std::abs(den) > 0)) return {1.0 / 3, 1.0 / 3, 1.0 / 3};
  double v = (d11 * d20 - d01 * d21) / den, w = (d00 * d21 - d01 * d20) / den;
  return {1 - v - w, v, w};
}

Vec3 closest_on_triangle(Vec3 p, Vec3 a, Vec3 b, Vec3 c) {
  Vec3 ab = b - a, ac = c - a, ap = p - a;
  double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return a;
  Vec3 bp = p - b;
  double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return b;
  double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + ab * (d1 / (d1 - d3));
  Vec3 cp = p - c;
  double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return c;
  double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + ac * (d2 / (d2 - d6));
  double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  double den = 1 / (va + vb + vc);
  return a + ab * (vb * den) + ac * (vc * den);
}

double ray_triangle(Vec3 o, Vec3 d, Vec3 a, Vec3 b, Vec3 c, double* u_out, double* v_out) {
  Vec3 e1 = b - a, e2 = c - a, pv = cross(d, e2);
  double det = dot(e1, pv);
  if (std::abs(det) < 1e-300) return -1;
  double inv = 1 / det;
  Vec3 tv = o - a;
  double u = dot(tv, pv) * inv;
  if (u < 0 || u > 1) return -1;
  Vec3 qv = cross(tv, e1);
  double v = dot(d, qv) * inv;
  if (v < 0 || u + v > 1) return -1;
  if (u_out) *u_out = u;
  if (v_out) *v_out = v;
  return dot(e2, qv) * inv;
}

bool ray_triangle(const Ray& r, Vec3 a, Vec3 b, Vec3 c, double& t, double& u, double& v) {
  t = ray_triangle(r.origin, r.dir, a, b, c, &u, &v);
  return t > 0;
}

}  // namespace crackkit
