// Repair on read (crackkit/repair.hpp) on the broken meshes exporters and
// artists ship, made here: a cube whose faces are separate grids (unwelded,
// seams jittered), turned inside out, with triangles flipped and repeated, a
// shell nested inside it, two boxes sharing a face. Each is repaired with the
// fixes it needs and no others, and then breaks into pieces closed by
// position whose volumes sum to the solid's. A clean mesh is left as it is.
#include <gtest/gtest.h>

#include <algorithm>

#include "crackkit/fracture.hpp"
#include "crackkit/mesh.hpp"
#include "crackkit/repair.hpp"
#include "crackkit/rng.hpp"
#include "fracture_checks.hpp"
#include "fracture_fixtures.hpp"

using namespace crackkit;

namespace {

// The box [lo, hi], each face its own n x n grid of quads (no vertex shared
// between faces), corners moved by up to `jitter` per coordinate.
Mesh faces_box(Vec3 lo, Vec3 hi, int n, double jitter = 0, uint64_t seed = 1) {
  Mesh m;
  m.materials.push_back({"surface", {0.7, 0.7, 0.7, 1}, ""});
  Pcg32 rng(seed);
  for (int axis = 0; axis < 3; ++axis)
    for (int side : {1, -1}) {
      int u = (axis + 1) % 3, v = (axis + 2) % 3;
      uint32_t o = static_cast<uint32_t>(m.positions.size());
      for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) {
          Vec3 p;
          p[axis] = side > 0 ? hi[axis] : lo[axis];
          p[u] = lo[u] + (hi[u] - lo[u]) * i / n;
          p[v] = lo[v] + (hi[v] - lo[v]) * j / n;
          if (jitter > 0)
            for (int k = 0; k < 3; ++k) p[k] += rng.uniform(-jitter, jitter);
          m.positions.push_back(p);
        }
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
          uint32_t a = o + j * (n + 1) + i, b = a + 1, c = a + n + 2, d = a + n + 1;
          if (side > 0) m.triangles.push_back({a, b, c}), m.triangles.push_back({a, c, d});
          else m.triangles.push_back({a, c, b}), m.triangles.push_back({a, d, c});
        }
    }
  m.tri_material.assign(m.triangles.size(), 0);
  return m;
}

Mesh append(Mesh a, const Mesh& b) {
  uint32_t o = static_cast<uint32_t>(a.positions.size());
  a.positions.insert(a.positions.end(), b.positions.begin(), b.positions.end());
  for (auto t : b.triangles) a.triangles.push_back({t[0] + o, t[1] + o, t[2] + o});
  a.tri_material.resize(a.triangles.size(), 0);
  return a;
}

// repair_mesh on a copy.
Mesh repaired(Mesh m, const RepairOptions& options, RepairReport& report) {
  repair_mesh(m, options, report);
  return m;
}

void flip(Mesh& m, size_t t) { std::swap(m.triangles[t][1], m.triangles[t][2]); }

std::vector<std::string> kinds(const RepairReport& r) {
  std::vector<std::string> k;
  for (const RepairFix& f : r.fixes) k.push_back(f.kind);
  return k;
}

// Repairs m, checks the fixes, fractures it (two impacts, two patterns) and
// checks every piece closed by position and the volume conserved.
void repaired_and_broken(const std::string& what, const Mesh& m, const std::vector<std::string>& expected_fixes,
                         double solid_volume) {
  SCOPED_TRACE(what);
  RepairReport report;
  Mesh r = repaired(m, RepairOptions{}, report);
  EXPECT_EQ(kinds(report), expected_fixes);
  const double vr = checks::volume_of(r);  // the solid as repaired (a jittered box is not quite 8)
  EXPECT_NEAR(vr, solid_volume, 1e-6 * solid_volume);
  std::vector<Pattern> pats = fixtures::two_patterns();
  for (int k = 0; k < 2; ++k) {
    FractureOptions opt;
    opt.spin_deg = 20.0 + 50 * k;
    SurfaceHit hit = snap_to_surface(r, k == 0 ? Vec3{0.1, 0.2, 3} : Vec3{0.3, 3, -0.2});
    Placement pl = place_pattern(r, pats[k], hit, std::nullopt, opt);
    FractureResult res = fracture(r, pats[k], pl, opt);
    ASSERT_TRUE(res.closed_target);
    EXPECT_GT(res.pieces.size(), 2u);
    double sum = 0;
    for (const Piece& p : res.pieces) {
      EXPECT_TRUE(p.closed) << "piece " << p.id;
      EXPECT_TRUE(checks::closed_2manifold(p.mesh)) << "piece " << p.id << " (welded by position)";
      sum += p.volume;
    }
    EXPECT_NEAR(sum, vr, 1e-9 * vr) << "impact " << k;
  }
}

}  // namespace

TEST(Repair, CleanMeshIsLeftAsItIs) {
  for (const char* name : {"box", "plate", "cup", "open_bowl"}) {
    Mesh m = read_mesh(fixtures::bundled_mesh(name));
    RepairReport report;
    Mesh r = repaired(m, RepairOptions{}, report);
    EXPECT_FALSE(report.changed()) << name << ": " << (report.changed() ? report.fixes[0].what : "");
    EXPECT_EQ(r.positions, m.positions) << name;
    EXPECT_EQ(r.triangles, m.triangles) << name;
    EXPECT_EQ(r.tri_material, m.tri_material) << name;
  }
}

TEST(Repair, UnweldedJitteredSeamsAreWelded) {
  // Corners 1e-7 apart across faces (2e-6 of a 2 x 2 x 2 box's diagonal is 7e-6).
  Mesh m = faces_box({-1, -1, -1}, {1, 1, 1}, 4, 1e-7);
  RepairReport report;
  repaired(m, RepairOptions{}, report);
  ASSERT_EQ(kinds(report), std::vector<std::string>{"weld_near"});
  EXPECT_EQ(report.fixes[0].count, 8u * 2 + 12u * 3) << "each corner: two of three; each edge: 3 points of 2";
  repaired_and_broken("seams", m, {"weld_near"}, 8);
  // Without the tolerance weld the seams stay open: nothing is closed.
  RepairReport exact;
  Mesh e = repaired(m, RepairOptions{0.0}, exact);
  EXPECT_FALSE(checks::closed_2manifold(e));
}

TEST(Repair, InsideOutFlippedAndRepeatedTriangles) {
  Mesh cube = faces_box({-1, -1, -1}, {1, 1, 1}, 3);
  RepairReport welded;
  Mesh base = repaired(cube, RepairOptions{}, welded);  // the faces meet exactly: nothing to fix
  EXPECT_FALSE(welded.changed());
  // Inside out: every triangle flipped.
  Mesh inside_out = base;
  for (size_t t = 0; t < inside_out.triangles.size(); ++t) flip(inside_out, t);
  repaired_and_broken("inside out", inside_out, {"outward"}, 8);
  // A few triangles flipped, two repeated, one collapsed (a corner twice).
  Mesh mixed = base;
  flip(mixed, 3), flip(mixed, 20), flip(mixed, 41);
  mixed.triangles.push_back(mixed.triangles[7]);
  mixed.triangles.push_back(mixed.triangles[30]);
  mixed.triangles.push_back({mixed.triangles[9][0], mixed.triangles[9][0], mixed.triangles[9][1]});
  mixed.tri_material.resize(mixed.triangles.size(), 0);
  repaired_and_broken("mixed", mixed, {"collapsed", "duplicate", "orient"}, 8);
}

TEST(Repair, NestedShellBecomesACavity) {
  Mesh outer = faces_box({-1, -1, -1}, {1, 1, 1}, 3), inner = faces_box({-0.5, -0.5, -0.5}, {0.5, 0.5, 0.5}, 2);
  RepairReport w1, w2;
  Mesh m = append(repaired(outer, RepairOptions{}, w1), repaired(inner, RepairOptions{}, w2));
  repaired_and_broken("nested", m, {"cavity"}, 8 - 1);
}

TEST(Repair, IntersectingShellsAreNoCavities) {
  // An arm pushed into a bigger box from the side, its end face (where its
  // first triangle lies) inside it, and a box whose corner pokes into the big
  // one: both stay outward, neither is a cavity; turned inside out first,
  // each is turned back outward.
  Mesh big = faces_box({-1, -1, -1}, {1, 1, 1}, 2);
  Mesh arm = faces_box({-2, -0.3, -0.3}, {-0.7, 0.3, 0.3}, 2), corner = faces_box({0.6, 0.6, 0.6}, {1.6, 1.6, 1.6}, 2);
  for (const Mesh* part : {&arm, &corner}) {
    Mesh m = append(big, *part);
    RepairReport report;
    repaired(m, RepairOptions{}, report);
    EXPECT_TRUE(kinds(report).empty()) << "left as it is";
    Mesh flipped = *part;
    for (size_t t = 0; t < flipped.triangles.size(); ++t) flip(flipped, t);
    Mesh f = append(big, flipped);
    RepairReport r2;
    Mesh fixed = repaired(f, RepairOptions{}, r2);
    EXPECT_EQ(kinds(r2), std::vector<std::string>{"outward"});
    EXPECT_GT(signed_volume(fixed), 8.0) << "both outward: more than the big box alone";
  }
}

TEST(Repair, AssemblySharingAFaceBecomesOneSolid) {
  // Two unit boxes side by side, each closed, the face between them twice
  // (opposite ways): dropped, the two become one 2 x 1 x 1 solid.
  Mesh a = faces_box({-1, -0.5, -0.5}, {0, 0.5, 0.5}, 2), b = faces_box({0, -0.5, -0.5}, {1, 0.5, 0.5}, 2);
  Mesh m = append(a, b);
  RepairReport report;
  repaired(m, RepairOptions{}, report);
  std::vector<std::string> k = kinds(report);
  EXPECT_TRUE(std::find(k.begin(), k.end(), "double_sided") != k.end());
  repaired_and_broken("assembly", m, kinds(report), 2);
}

TEST(Repair, CapsAndNeedlesAreFlippedAway) {
  // A closed box with a zero-area triangle on its first face: the diagonal
  // a-c of a quad split at m by one of its two triangles, and the triangle
  // (a, c, m) with three distinct corners on one line closing the gap. m at
  // the middle (a cap) or 1/64 from c (a needle); both exactly on the line.
  for (double at : {0.5, 63.0 / 64}) {
    SCOPED_TRACE(at);
    Mesh m = faces_box({-1, -1, -1}, {1, 1, 1}, 2);
    const uint32_t a = m.triangles[1][0], c = m.triangles[1][1], d = m.triangles[1][2];
    const uint32_t mid = static_cast<uint32_t>(m.positions.size());
    m.positions.push_back(m.positions[a] + (m.positions[c] - m.positions[a]) * at);
    m.triangles[1] = {a, mid, d};
    m.triangles.push_back({mid, c, d});
    m.triangles.push_back({a, c, mid});
    m.tri_material.resize(m.triangles.size(), 0);
    PositionTopology before = topology_by_position(m.positions, m.triangles);
    ASSERT_EQ(before.zero_area, 1u);
    ASSERT_EQ(before.boundary_edges + before.overused_edges + before.misoriented_edges, 0u);
    RepairReport report;
    Mesh r = repaired(m, RepairOptions{}, report);
    ASSERT_EQ(kinds(report), std::vector<std::string>{"zero_area"});
    EXPECT_EQ(report.fixes[0].count, 1u);
    PositionTopology after = topology_by_position(r.positions, r.triangles);
    EXPECT_EQ(after.zero_area, 0u);
    EXPECT_EQ(after.boundary_edges + after.overused_edges + after.misoriented_edges + after.duplicate_triangles, 0u);
    EXPECT_EQ(checks::volume_of(r), 8.0) << "the same surface";
    repaired_and_broken("zero-area", m, {"zero_area"}, 8);
    // Repaired once, nothing is left to repair.
    RepairReport again;
    repaired(r, RepairOptions{}, again);
    EXPECT_FALSE(again.changed());
  }
}
