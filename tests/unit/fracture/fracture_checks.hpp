// Independent checks of fracture's results, shared by the fracture unit tests.
#pragma once
#include <gtest/gtest.h>

#include <cstring>
#include <map>
#include <unordered_map>

#include "crackkit/fracture.hpp"
#include "crackkit/rng.hpp"

namespace checks {
using namespace crackkit;

inline double volume_of(const Mesh& m) {
  double v = 0;
  for (auto& t : m.triangles) v += dot(m.positions[t[0]], cross(m.positions[t[1]], m.positions[t[2]]));
  return v / 6;
}
inline double area_of(const Mesh& m, int only_material = -2, int except_material = -2) {
  double a = 0;
  for (size_t i = 0; i < m.triangles.size(); ++i) {
    int mat = m.tri_material[i];
    if (only_material != -2 && mat != only_material) continue;
    if (except_material != -2 && mat == except_material) continue;
    auto& t = m.triangles[i];
    a += 0.5 * length(cross(m.positions[t[1]] - m.positions[t[0]], m.positions[t[2]] - m.positions[t[0]]));
  }
  return a;
}
inline int material_index(const Mesh& m, const std::string& name) {
  for (size_t i = 0; i < m.materials.size(); ++i)
    if (m.materials[i].name == name) return static_cast<int>(i);
  return -1;
}

// Independent of the library's own check: weld positions, then every directed
// edge must be matched by exactly one opposite edge and used once.
inline bool closed_2manifold(const Mesh& m) {
  struct H {
    size_t operator()(const Vec3& p) const {
      return std::hash<double>()(p.x) ^ (std::hash<double>()(p.y) * 31) ^ (std::hash<double>()(p.z) * 131);
    }
  };
  std::unordered_map<Vec3, uint32_t, H> id;
  std::vector<uint32_t> w(m.positions.size());
  for (size_t i = 0; i < m.positions.size(); ++i) w[i] = id.try_emplace(m.positions[i], id.size()).first->second;
  std::map<std::pair<uint32_t, uint32_t>, int> e;
  for (auto& t : m.triangles) {
    uint32_t a = w[t[0]], b = w[t[1]], c = w[t[2]];
    if (a == b || b == c || a == c) return false;
    if (++e[{a, b}] > 1 || ++e[{b, c}] > 1 || ++e[{c, a}] > 1) return false;
  }
  for (auto& [k, n] : e)
    if (!e.count({k.second, k.first})) return false;
  // Vertex manifoldness: the faces around each vertex form one fan.
  std::map<uint32_t, std::map<uint32_t, uint32_t>> ring;  // v -> (next -> prev) around it
  for (auto& t : m.triangles) {
    uint32_t a = w[t[0]], b = w[t[1]], c = w[t[2]];
    ring[a][b] = c, ring[b][c] = a, ring[c][a] = b;
  }
  for (auto& [v, r] : ring) {
    uint32_t start = r.begin()->first, cur = start;
    size_t steps = 0;
    do {
      cur = r.at(cur);
      ++steps;
    } while (cur != start && steps <= r.size());
    if (steps != r.size()) return false;
  }
  return true;
}

inline bool inside(const Mesh& m, Vec3 p) {
  Vec3 d = normalized(Vec3{0.3141592, 0.2718281, 0.9132});
  int n = 0;
  for (auto& t : m.triangles) {
    Vec3 a = m.positions[t[0]], b = m.positions[t[1]], c = m.positions[t[2]];
    Vec3 e1 = b - a, e2 = c - a, pv = cross(d, e2);
    double det = dot(e1, pv);
    if (std::abs(det) < 1e-300) continue;
    Vec3 tv = p - a;
    double u = dot(tv, pv) / det;
    if (u < 0 || u > 1) continue;
    Vec3 q = cross(tv, e1);
    double v = dot(d, q) / det;
    if (v < 0 || u + v > 1) continue;
    if (dot(e2, q) / det > 0) ++n;
  }
  return n % 2;
}


struct Case {
  std::string name;
  Mesh target;
  Pattern pattern;
  Vec3 impact;
  double spin;
};

inline FractureResult run(const Case& c, FractureOptions opt = {}) {
  opt.spin_deg = c.spin;
  SurfaceHit hit = snap_to_surface(c.target, c.impact);
  Placement pl = place_pattern(c.target, c.pattern, hit, std::nullopt, opt);
  return fracture(c.target, c.pattern, pl, opt);
}

inline void check_closed_invariants(const Case& c, const FractureResult& r) {
  SCOPED_TRACE(c.name);
  ASSERT_TRUE(r.closed_target);
  ASSERT_FALSE(r.pattern_missed);
  EXPECT_GT(r.pieces.size(), 1u) << "the pattern crosses the target";
  double vt = volume_of(c.target), sum = 0;
  for (const Piece& p : r.pieces) {
    EXPECT_TRUE(p.closed) << "piece " << p.id;
    EXPECT_TRUE(closed_2manifold(p.mesh)) << "piece " << p.id;
    EXPECT_GT(p.volume, 0) << "piece " << p.id;
    EXPECT_NEAR(p.volume, volume_of(p.mesh), 1e-9 * vt);
    sum += p.volume;
  }
  EXPECT_NEAR(sum / vt, 1.0, 1e-9) << "volume conserved";
  // Surface (non-cap) area of all pieces = the target's area; caps only where cut.
  double surf = 0;
  for (const Piece& p : r.pieces) {
    int interior = material_index(p.mesh, "interior");
    surf += area_of(p.mesh, -2, interior);
    EXPECT_NEAR(area_of(p.mesh, interior), p.interior_area, 1e-9 * (1 + p.interior_area));
  }
  EXPECT_NEAR(surf / area_of(c.target), 1.0, 1e-9);
  // No overlaps: sampled points lie in at most one piece, and points of the
  // target in exactly one.
  Bounds b;
  for (Vec3 p : c.target.positions)
    for (int k = 0; k < 3; ++k) b.lo[k] = std::min(b.lo[k], p[k]), b.hi[k] = std::max(b.hi[k], p[k]);
  Pcg32 rng(7);
  int in_target = 0;
  for (int s = 0; s < 300; ++s) {
    Vec3 p{rng.uniform(b.lo.x, b.hi.x), rng.uniform(b.lo.y, b.hi.y), rng.uniform(b.lo.z, b.hi.z)};
    int n = 0;
    for (const Piece& q : r.pieces) n += inside(q.mesh, p);
    bool t = inside(c.target, p);
    in_target += t;
    EXPECT_EQ(n, t ? 1 : 0) << "sample " << p.x << "," << p.y << "," << p.z;
  }
  EXPECT_GT(in_target, 10);
}


}  // namespace checks
