// The fracture contract (DESIGN.md §4, issue 5) on meshes and patterns made in
// code: closed pieces, conserved volume, no overlaps, source attributes kept,
// interior material on caps only, open targets split without caps, bytes stable.
#include <gtest/gtest.h>

#include <unordered_map>

#include "crackkit/error.hpp"
#include "crackkit/fracture.hpp"
#include "fracture_fixtures.hpp"

using namespace crackkit;

namespace {

double volume_of(const Mesh& m) {
  double v = 0;
  for (auto& t : m.triangles) v += dot(m.positions[t[0]], cross(m.positions[t[1]], m.positions[t[2]]));
  return v / 6;
}
double area_of(const Mesh& m, int only_material = -2, int except_material = -2) {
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
int material_index(const Mesh& m, const std::string& name) {
  for (size_t i = 0; i < m.materials.size(); ++i)
    if (m.materials[i].name == name) return static_cast<int>(i);
  return -1;
}

// Independent of the library's own check: weld positions, then every directed
// edge must be matched by exactly one opposite edge and used once.
bool closed_2manifold(const Mesh& m) {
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

bool inside(const Mesh& m, Vec3 p) {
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

FractureResult run(const Case& c, FractureOptions opt = {}) {
  opt.spin_deg = c.spin;
  SurfaceHit hit = snap_to_surface(c.target, c.impact);
  Placement pl = place_pattern(c.target, c.pattern, hit, std::nullopt, opt);
  return fracture(c.target, c.pattern, pl, opt);
}

void check_closed_invariants(const Case& c, const FractureResult& r) {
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

fixtures::Partition grid(int n) { return fixtures::jittered_grid(n, 1.0, 11, {0.05, -0.03}); }

std::vector<Case> closed_cases() {
  std::vector<Case> cs;
  cs.push_back({"box_grid3", fixtures::box({-1, -1, -0.2}, {1, 1, 0.2}), fixtures::loft(grid(3), 0.3), {0.1, 0.05, 0.2}, 10});
  cs.push_back({"box_radial", fixtures::box({-1, -1, -0.1}, {1, 1, 0.1}), fixtures::loft(fixtures::radial(3, 7, 0.5), 0.2, 3), {0.0, 0.0, 0.1}, 33});
  cs.push_back({"box_corner", fixtures::box({-1, -0.5, -0.3}, {1, 0.5, 0.3}), fixtures::loft(grid(4), 0.4), {0.95, 0.45, 0.3}, 0});
  cs.push_back({"sphere_grid", fixtures::icosphere(3), fixtures::loft(grid(4), 0.3), {0.2, 0.3, 1.0}, 5});
  cs.push_back({"sphere_radial", fixtures::icosphere(3, 2.0), fixtures::loft(fixtures::radial(2, 9, 0.5), 0.5), {-2, 0.1, 0}, 71});
  cs.push_back({"sphere_side", fixtures::icosphere(2), fixtures::loft(grid(2), 0.5, 1), {0.0, -1.0, 0.1}, 45});
  return cs;
}

}  // namespace

// Every piece closed, volumes sum, no overlaps, several pieces (issue 5 Tests 1).
TEST(FractureInvariants, ClosedTargetsAndPatterns) {
  for (const Case& c : closed_cases()) check_closed_invariants(c, run(c));
}

// Interior material is on caps only and caps lie inside the target; source
// normals and UVs survive on the split surface (sphere: normals point out).
TEST(FractureInvariants, AttributesSurviveAndCapsAreInterior) {
  Case c = closed_cases()[3];
  FractureResult r = run(c);
  Mesh src = c.target;
  size_t caps = 0;
  for (const Piece& p : r.pieces) {
    int interior = material_index(p.mesh, "interior");
    ASSERT_GE(interior, 0);
    ASSERT_EQ(p.mesh.normals.size(), p.mesh.positions.size());
    ASSERT_EQ(p.mesh.uvs.size(), p.mesh.positions.size());
    for (size_t i = 0; i < p.mesh.triangles.size(); ++i) {
      auto& t = p.mesh.triangles[i];
      Vec3 cen = (p.mesh.positions[t[0]] + p.mesh.positions[t[1]] + p.mesh.positions[t[2]]) / 3;
      if (p.mesh.tri_material[i] == interior) {
        ++caps;
        EXPECT_TRUE(inside(src, cen)) << "a cap lies inside the target";
        EXPECT_GT(snap_to_surface(src, cen).distance, 1e-9) << "a cap is not on the target's surface";
      } else {
        EXPECT_EQ(p.mesh.materials[p.mesh.tri_material[i]].name, "surface");
        EXPECT_LT(snap_to_surface(src, cen).distance, 1e-9) << "a surface triangle lies on the target's surface";
        for (int k = 0; k < 3; ++k) {
          Vec3 q = p.mesh.positions[t[k]], n = p.mesh.normals[t[k]];
          EXPECT_GT(dot(n, normalized(q)), 0.995);  // interpolated smooth normal
          Vec2 uv = p.mesh.uvs[t[k]];
          // the fixture's UVs are spherical angles: interpolation stays close
          // except across the atan2 seam (u jumps), so compare v only.
          double v = 0.5 + std::asin(std::clamp(normalized(q).z, -1.0, 1.0)) / M_PI;
          EXPECT_NEAR(uv.y, v, 0.02);
        }
      }
    }
  }
  EXPECT_GT(caps, 0u);
}

// An open target is split along the walls, no caps, surface area conserved.
TEST(FractureInvariants, OpenBowlSplitWithoutCaps) {
  Case c{"open_bowl", fixtures::open_bowl(3), fixtures::loft(grid(4), 0.3), {0.1, 0.0, -1.0}, 20};
  FractureResult r = run(c);
  EXPECT_FALSE(r.closed_target);
  EXPECT_GT(r.pieces.size(), 2u);
  double sum = 0;
  for (const Piece& p : r.pieces) {
    EXPECT_EQ(p.interior_area, 0);
    for (int m : p.mesh.tri_material) EXPECT_NE(p.mesh.materials[m].name, "interior");
    sum += area_of(p.mesh);
  }
  EXPECT_NEAR(sum / area_of(c.target), 1.0, 1e-9);
}

// A pattern placed away from the target: one piece, the target unchanged, a warning.
TEST(FractureInvariants, PatternThatMissesGivesTheTarget) {
  Mesh t = fixtures::box({-1, -1, -1}, {1, 1, 1});
  Pattern pat = fixtures::loft(grid(2), 0.2);
  FractureOptions opt;
  opt.spin_deg = 0;
  SurfaceHit hit = snap_to_surface(t, {0, 0, 1});
  Placement pl = place_pattern(t, pat, hit, std::nullopt, opt);
  pl.origin = {50, 50, 50};  // far away
  FractureResult r = fracture(t, pat, pl, opt);
  EXPECT_TRUE(r.pattern_missed);
  ASSERT_EQ(r.pieces.size(), 1u);
  EXPECT_EQ(r.pieces[0].mesh.positions.size(), t.positions.size());
  EXPECT_EQ(r.pieces[0].mesh.triangles, t.triangles);
  ASSERT_EQ(r.warnings.size(), 1u);
}

// Same inputs, same pieces, bit for bit.
TEST(FractureInvariants, Deterministic) {
  Case c = closed_cases()[1];
  FractureResult a = run(c), b = run(c);
  ASSERT_EQ(a.pieces.size(), b.pieces.size());
  for (size_t i = 0; i < a.pieces.size(); ++i) {
    EXPECT_EQ(a.pieces[i].mesh.triangles, b.pieces[i].mesh.triangles);
    ASSERT_EQ(a.pieces[i].mesh.positions.size(), b.pieces[i].mesh.positions.size());
    EXPECT_EQ(0, std::memcmp(a.pieces[i].mesh.positions.data(), b.pieces[i].mesh.positions.data(),
                             a.pieces[i].mesh.positions.size() * sizeof(Vec3)));
  }
}

// The naive CGAL booleans give the same volumes piece source by source.
TEST(FractureInvariants, AgreesWithNaiveBooleans) {
  Case c = closed_cases()[0];
  FractureOptions opt;
  opt.spin_deg = c.spin;
  SurfaceHit hit = snap_to_surface(c.target, c.impact);
  Placement pl = place_pattern(c.target, c.pattern, hit, std::nullopt, opt);
  FractureResult r = fracture(c.target, c.pattern, pl, opt);
  std::vector<double> naive = fracture_naive_volumes(c.target, c.pattern, pl);
  ASSERT_EQ(naive.size(), c.pattern.volumes.size() + 1);
  std::map<int, double> by_source;
  for (const Piece& p : r.pieces) by_source[p.source_volume] += p.volume;
  for (size_t i = 0; i < c.pattern.volumes.size(); ++i)
    EXPECT_NEAR(by_source[c.pattern.volumes[i].id], naive[i], 1e-9 * volume_of(c.target)) << "volume " << i;
  EXPECT_NEAR(by_source[-1], naive.back(), 1e-9 * volume_of(c.target));
}
