// The split's exact predicates (split.cpp, "Why it is exact and cheap"):
// CGAL's filtered Epick orientation on the input doubles, the same filter
// with fixed points' differences shared where the cut calls it in a loop,
// and the crossing point of an edge with a plane (the one construction,
// rounded).
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include "split_detail.hpp"

namespace crackkit::fracture_detail {

namespace {
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using P3 = K::Point_3;
}  // namespace

int orient(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  return static_cast<int>(
      CGAL::orientation(P3(a.x, a.y, a.z), P3(b.x, b.y, b.z), P3(c.x, c.y, c.z), P3(d.x, d.y, d.z)));
}

int orient_decided(double det, double mx, double my, double mz, const Vec3& p, const Vec3& q, const Vec3& r,
                   const Vec3& s) {
  const double eps = 5.1107127829973299e-15 * mx * my * mz;
  const double lo = std::min({mx, my, mz}), hi = std::max({mx, my, mz});
  if (lo < 1e-97) {
    if (lo == 0) return 0;
  } else if (hi < 1e102) {
    if (det > eps) return 1;
    if (det < -eps) return -1;
  }
  return orient(p, q, r, s);
}

int line_through_triangle(const Vec3& a, const Vec3& b, const Vec3* q) {
  const OrientFrom ab(a, b);
  int s0 = ab(q[0], q[1]), s1 = ab(q[1], q[2]), s2 = ab(q[2], q[0]);
  if (s0 != 0 && s0 == s1 && s1 == s2) return 1;
  bool pos = s0 > 0 || s1 > 0 || s2 > 0, neg = s0 < 0 || s1 < 0 || s2 < 0;
  if (pos && neg) return 0;
  special("an edge of the target passes through an edge of a crack wall (or the reverse)");
}

Vec3 crossing(const Vec3& a, const Vec3& b, const Vec3& o, const Vec3& n, double& lambda) {
  double da = dot(n, a - o), db = dot(n, b - o);
  lambda = da / (da - db);
  lambda = std::min(1.0, std::max(0.0, lambda));
  return a + (b - a) * lambda;
}

}  // namespace crackkit::fracture_detail
