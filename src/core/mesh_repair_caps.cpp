// Repair of zero-area triangles whose three corners are distinct (needles and
// caps: the corners on one line), the last step of repair_mesh
// (crackkit/repair.hpp).
//
// Such a triangle (x, y, m), m on the segment x-y, covers nothing; the
// triangle across its long edge x-y, (y, x, d), covers what the two share.
// Splitting that neighbour at m into (y, m, d) and (m, x, d) and dropping the
// zero-area one is the edge flip of x-y to m-d: the surface is the same set
// of points (m lies on x-y), every edge is still used once each way, the
// volume does not change, and the new triangles have area (d is not on the
// line). This is the standard treatment of caps in mesh repair (Botsch et
// al., "Polygon Mesh Processing", 2010, §8.3: flip the cap's longest edge;
// CGAL's PMP::remove_degenerate_faces flips or collapses likewise). The new
// corner m' takes the neighbour's attributes interpolated along x-y, so the
// neighbour's normals and UVs are what they were. A flip that would make an
// edge m-d that already exists (a third triangle on it) is not made. A
// zero-area triangle whose long edge is on the border (an open surface) is
// dropped: the border then runs x-m-y, the same points.
//
// "Zero area" is what the pieces' closed-by-position check counts (the double
// cross product exactly 0, crackkit/manifold.hpp) and what the
// self-intersection check counts (the corners exactly collinear, decided here
// with exact expansion arithmetic: Shewchuk 1997, "Adaptive precision
// floating-point arithmetic and fast robust geometric predicates").
#include <algorithm>
#include <cmath>
#include <unordered_map>
#include <unordered_set>

#include "crackkit/manifold.hpp"
#include "crackkit/repair.hpp"
#include "repair_detail.hpp"

namespace crackkit::repair_detail {

namespace {

using Tri = std::array<uint32_t, 3>;

// Shewchuk's Two-Sum and (with an FMA) Two-Product: the exact error terms.
inline void two_sum(double a, double b, double& s, double& e) {
  s = a + b;
  const double bv = s - a, av = s - bv;
  e = (a - av) + (b - bv);
}

// Whether a0*b0 + a1*b1 + ... (n products) is exactly zero: each product as
// two doubles (exact), summed into a nonoverlapping expansion (Grow-Expansion),
// zero exactly when every component is.
bool sum_of_products_is_zero(const double* a, const double* b, int n) {
  double h[48];
  int m = 0;
  auto grow = [&](double x) {
    double q = x;
    int k = 0;
    for (int i = 0; i < m; ++i) {
      double s, e;
      two_sum(q, h[i], s, e);
      if (e != 0) h[k++] = e;
      q = s;
    }
    if (q != 0) h[k++] = q;
    m = k;
  };
  for (int i = 0; i < n; ++i) {
    const double p = a[i] * b[i];
    grow(p);
    grow(std::fma(a[i], b[i], -p));
  }
  return m == 0;
}

// The 2D orientation of the points' coordinates (u, v), exactly zero?
// det = (bu-au)(cv-av) - (bv-av)(cu-au), expanded into six products of the
// inputs so that no difference is rounded.
bool orient2_zero(const Vec3& a, const Vec3& b, const Vec3& c, int u, int v) {
  const double x[6] = {b[u], -b[u], -a[u], -b[v], b[v], a[v]};
  const double y[6] = {c[v], a[v], c[v], c[u], a[u], c[u]};
  return sum_of_products_is_zero(x, y, 6);
}

}  // namespace

bool exactly_collinear(const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 n = cross(b - a, c - a);
  // A clearly nonzero double cross product decides: its rounding error is a
  // few ulps of |b - a| |c - a|, far below 1e-12 of it (squared: no roots on
  // the clean mesh's path); near zero the exact test does.
  if (dot(n, n) > 1e-24 * (dot(b - a, b - a) * dot(c - a, c - a))) return false;
  return orient2_zero(a, b, c, 0, 1) && orient2_zero(a, b, c, 1, 2) && orient2_zero(a, b, c, 2, 0);
}

bool zero_area(const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 n = cross(b - a, c - a);
  return (n.x == 0 && n.y == 0 && n.z == 0) || exactly_collinear(a, b, c);
}

size_t repair_zero_area(Mesh& mesh, size_t& left) {
  left = 0;
  size_t fixed = 0;
  for (int round = 0;; ++round) {  // a flip can leave a zero-area neighbour: a few rounds
    std::vector<uint32_t> gid;
    std::vector<Vec3> gpos;
    weld_by_position(mesh.positions, gid, gpos);
    const size_t nt = mesh.triangles.size();
    auto geo = [&](size_t t) { return Tri{gid[mesh.triangles[t][0]], gid[mesh.triangles[t][1]], gid[mesh.triangles[t][2]]}; };
    std::vector<uint32_t> bad;
    for (size_t t = 0; t < nt; ++t) {
      const Tri g = geo(t);
      if (g[0] != g[1] && g[1] != g[2] && g[0] != g[2] && zero_area(gpos[g[0]], gpos[g[1]], gpos[g[2]]))
        bad.push_back(static_cast<uint32_t>(t));
    }
    left = bad.size();
    if (bad.empty() || round == 8) return fixed;
    // Directed edges (welded) -> triangle and slot; undirected edge counts.
    auto key = [](uint32_t a, uint32_t b) { return (static_cast<uint64_t>(a) << 32) | b; };
    std::unordered_map<uint64_t, uint32_t> directed;
    std::unordered_map<uint64_t, int> uses;
    directed.reserve(3 * nt);
    for (size_t t = 0; t < nt; ++t) {
      const Tri g = geo(t);
      for (int k = 0; k < 3; ++k) {
        directed[key(g[k], g[(k + 1) % 3])] = static_cast<uint32_t>(t);
        ++uses[key(std::min(g[k], g[(k + 1) % 3]), std::max(g[k], g[(k + 1) % 3]))];
      }
    }
    std::vector<char> drop(nt, 0), touched(nt, 0);
    std::vector<Tri> added;
    std::vector<int> added_mat;
    size_t progress = 0;
    for (uint32_t t : bad) {
      if (touched[t]) continue;
      const Tri g = geo(t);
      // The long edge x -> y (slot k), the middle corner m.
      int k = 0;
      double best = -1;
      for (int i = 0; i < 3; ++i) {
        const double l = length(gpos[g[(i + 1) % 3]] - gpos[g[i]]);
        if (l > best) best = l, k = i;
      }
      const uint32_t X = g[k], Y = g[(k + 1) % 3], M = g[(k + 2) % 3];
      if (uses[key(std::min(X, Y), std::max(X, Y))] == 1) {  // on the border: the same points without it
        drop[t] = touched[t] = 1;
        ++progress;
        continue;
      }
      auto it = directed.find(key(Y, X));
      if (it == directed.end() || uses[key(std::min(X, Y), std::max(X, Y))] != 2) continue;
      const uint32_t u = it->second;
      if (touched[u] || u == t) continue;
      const Tri h = geo(u);
      int j = 0;
      while (!(h[j] == Y && h[(j + 1) % 3] == X)) ++j;
      const uint32_t D = h[(j + 2) % 3];
      if (D == M || uses.count(key(std::min(M, D), std::max(M, D)))) continue;  // m-d exists: no flip
      // m' on the neighbour's edge y' -> x', its attributes interpolated there.
      const auto& ut = mesh.triangles[u];
      const uint32_t yv = ut[j], xv = ut[(j + 1) % 3], dv = ut[(j + 2) % 3];
      const Vec3 p = gpos[M];
      const double len = length(mesh.positions[xv] - mesh.positions[yv]);
      const double s = len > 0 ? std::clamp(length(p - mesh.positions[yv]) / len, 0.0, 1.0) : 0.5;
      const uint32_t mv = static_cast<uint32_t>(mesh.positions.size());
      mesh.positions.push_back(p);
      if (mesh.has_normals()) mesh.normals.push_back(normalized(mesh.normals[yv] * (1 - s) + mesh.normals[xv] * s));
      if (mesh.has_uvs()) mesh.uvs.push_back(mesh.uvs[yv] * (1 - s) + mesh.uvs[xv] * s);
      const int mat = mesh.tri_material.empty() ? 0 : mesh.tri_material[u];
      added.push_back({yv, mv, dv}), added_mat.push_back(mat);
      added.push_back({mv, xv, dv}), added_mat.push_back(mat);
      drop[t] = drop[u] = touched[t] = touched[u] = 1;
      uses[key(std::min(M, D), std::max(M, D))] = 2;
      ++progress;
    }
    if (progress == 0) return fixed;
    fixed += progress;
    std::vector<Tri> tris;
    std::vector<int> mats;
    for (size_t t = 0; t < nt; ++t) {
      if (drop[t]) continue;
      tris.push_back(mesh.triangles[t]);
      if (!mesh.tri_material.empty()) mats.push_back(mesh.tri_material[t]);
    }
    for (size_t i = 0; i < added.size(); ++i) {
      tris.push_back(added[i]);
      if (!mesh.tri_material.empty()) mats.push_back(added_mat[i]);
    }
    mesh.triangles = std::move(tris);
    mesh.tri_material = std::move(mats);
  }
}

}  // namespace crackkit::repair_detail
