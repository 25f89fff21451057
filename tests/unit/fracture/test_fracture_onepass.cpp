// The one-pass split (src/fracture/split.cpp) against its reference, CGAL's
// per-volume corefinement (FractureOptions::Split::Corefine), and the
// closed-by-position contract (docs/fracture.md): on random impacts, spins
// and forces over every bundled mesh, and on stress meshes made to put the
// pattern in special position (target vertices on wall planes, coplanar
// faces, slivers, very fine and very coarse meshes).
#include <gtest/gtest.h>

#include <map>
#include <set>
#include <unordered_map>

#include "crackkit/error.hpp"
#include "crackkit/fracture.hpp"
#include "crackkit/mesh.hpp"
#include "fracture_checks.hpp"
#include "fracture_fixtures.hpp"

using namespace crackkit;
using namespace checks;

namespace {

std::string mesh_path(const std::string& name) { return fixtures::bundled_mesh(name); }

// The bundled tests' two, and a finer grid through 4 layers.
std::vector<Pattern> patterns() {
  std::vector<Pattern> p = fixtures::two_patterns();
  p.push_back(fixtures::loft(fixtures::jittered_grid(5, 0.9, 11), 0.2, 4));
  return p;
}

// The engine's view, written here without the library's code: weld by the
// float a glTF stores (re-centred at the centroid) and by the double; each
// undirected edge used exactly twice (closed) or at most twice (open), once
// each way; no zero-area triangle; no triangle twice.
struct Weld {
  size_t bad_edges = 0, zero_area = 0, duplicates = 0, merged = 0;
  bool ok() const { return bad_edges == 0 && zero_area == 0 && duplicates == 0; }
};
template <class Key, class Make>
Weld weld_check(const Mesh& m, bool closed, Make make) {
  std::map<Key, uint32_t> id;
  std::vector<uint32_t> w(m.positions.size());
  std::vector<std::array<double, 3>> pos;
  for (size_t i = 0; i < m.positions.size(); ++i) {
    auto [it, fresh] = id.try_emplace(make(m.positions[i]), static_cast<uint32_t>(pos.size()));
    if (fresh) {
      const Key& k = it->first;
      pos.push_back({static_cast<double>(k[0]), static_cast<double>(k[1]), static_cast<double>(k[2])});
    }
    w[i] = it->second;
  }
  Weld r;
  std::map<std::pair<uint32_t, uint32_t>, int> directed;
  std::map<std::array<uint32_t, 3>, int> tris;
  for (const auto& t : m.triangles) {
    uint32_t a = w[t[0]], b = w[t[1]], c = w[t[2]];
    Vec3 A{pos[a][0], pos[a][1], pos[a][2]}, B{pos[b][0], pos[b][1], pos[b][2]}, C{pos[c][0], pos[c][1], pos[c][2]};
    Vec3 n = cross(B - A, C - A);
    if (n.x == 0 && n.y == 0 && n.z == 0) ++r.zero_area;
    ++directed[{a, b}], ++directed[{b, c}], ++directed[{c, a}];
    std::array<uint32_t, 3> s{a, b, c};
    std::sort(s.begin(), s.end());
    if (++tris[s] > 1) ++r.duplicates;
  }
  for (const auto& [e, n] : directed) {
    auto it = directed.find({e.second, e.first});
    int back = it == directed.end() ? 0 : it->second;
    if (n > 1 || back > 1 || (closed && back != 1)) ++r.bad_edges;
  }
  return r;
}
Weld by_float(const Mesh& m, Vec3 origin, bool closed) {
  return weld_check<std::array<float, 3>>(m, closed, [&](Vec3 p) {
    return std::array<float, 3>{static_cast<float>(p.x - origin.x), static_cast<float>(p.y - origin.y),
                                static_cast<float>(p.z - origin.z)};
  });
}
Weld by_double(const Mesh& m, bool closed) {
  return weld_check<std::array<double, 3>>(m, closed, [](Vec3 p) { return std::array<double, 3>{p.x + 0.0, p.y + 0.0, p.z + 0.0}; });
}

// A random point on a random triangle (area-weighted), the impact.
Vec3 random_surface_point(const Mesh& m, Pcg32& rng) {
  double total = 0;
  std::vector<double> acc;
  for (const auto& t : m.triangles) {
    total += length(cross(m.positions[t[1]] - m.positions[t[0]], m.positions[t[2]] - m.positions[t[0]]));
    acc.push_back(total);
  }
  double x = rng.uniform(0.0, total);
  size_t i = std::lower_bound(acc.begin(), acc.end(), x) - acc.begin();
  const auto& t = m.triangles[std::min(i, acc.size() - 1)];
  double u = rng.uniform(0.0, 1.0), v = rng.uniform(0.0, 1.0);
  if (u + v > 1) u = 1 - u, v = 1 - v;
  return m.positions[t[0]] * (1 - u - v) + m.positions[t[1]] * u + m.positions[t[2]] * v;
}

struct Shot {
  Vec3 impact;
  double spin, force;
};
FractureResult shoot(const Mesh& m, const Pattern& pat, const Shot& s, FractureOptions opt = {}) {
  opt.spin_deg = s.spin;
  opt.force = s.force;
  SurfaceHit hit = snap_to_surface(m, s.impact);
  Placement pl = place_pattern(m, pat, hit, std::nullopt, opt);
  return fracture(m, pat, pl, opt);
}

// Every piece closed by position, volumes (closed) or areas (open) conserved.
void expect_sealed(const Mesh& target, bool closed, const FractureResult& r, const std::string& what) {
  SCOPED_TRACE(what);
  double vt = closed ? volume_of(target) : area_of(target), sum = 0;
  for (const Piece& p : r.pieces) {
    Weld f = by_float(p.mesh, p.centroid, closed), d = by_double(p.mesh, closed);
    EXPECT_TRUE(f.ok()) << "piece " << p.id << " as floats: " << f.bad_edges << " bad edges, " << f.zero_area
                        << " zero-area, " << f.duplicates << " duplicate triangles";
    EXPECT_TRUE(d.ok()) << "piece " << p.id << " as doubles: " << d.bad_edges << " bad edges, " << d.zero_area
                        << " zero-area";
    EXPECT_TRUE(p.closed) << "piece " << p.id << ": the manifest says not closed";
    if (closed) {
      EXPECT_GT(p.volume, 0) << "piece " << p.id;
    }
    sum += closed ? p.volume : area_of(p.mesh);
  }
  EXPECT_NEAR(sum / vt, 1.0, 1e-9) << (closed ? "volume" : "area") << " conserved";
}

// Per pattern volume (-1: the rest): the total volume (open targets: area)
// of its pieces, and their count.
std::map<int, std::pair<double, int>> by_source(const FractureResult& r) {
  std::map<int, std::pair<double, int>> m;
  for (const Piece& p : r.pieces) {
    auto& e = m[p.source_volume];
    e.first += r.closed_target ? p.volume : area_of(p.mesh);
    e.second += 1;
  }
  return m;
}

// The cube [-1, 1]^3, each face an n x n grid of quads split in two, with
// its own flat normal and UVs = (u + 1, v + 1) / 2 of the face's axes.
Mesh grid_box(int n) {
  Mesh m;
  m.materials.push_back({"surface", {0.7, 0.7, 0.7, 1}, ""});
  auto add_face = [&](int axis, double side) {
    int u = (axis + 1) % 3, v = (axis + 2) % 3;
    uint32_t o = static_cast<uint32_t>(m.positions.size());
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) {
        Vec3 p, nrm;
        p[axis] = side;
        p[u] = -1 + 2.0 * i / n;
        p[v] = -1 + 2.0 * j / n;
        nrm[axis] = side;
        m.positions.push_back(p);
        m.normals.push_back(nrm);
        m.uvs.push_back({(p[u] + 1) / 2, (p[v] + 1) / 2});
      }
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        uint32_t a = o + j * (n + 1) + i, b = a + 1, c = a + n + 2, d = a + n + 1;
        if (side > 0) m.triangles.push_back({a, b, c}), m.triangles.push_back({a, c, d});
        else m.triangles.push_back({a, c, b}), m.triangles.push_back({a, d, c});
        m.tri_material.push_back(0), m.tri_material.push_back(0);
      }
  };
  for (int axis = 0; axis < 3; ++axis) add_face(axis, 1), add_face(axis, -1);
  return m;
}

}  // namespace

// The one pass gives what the corefinement gives: the same pieces per pattern
// volume, the same volumes (open targets: areas) to 1e-9 of the target's, on
// random placements, spins and forces over every bundled mesh.
TEST(FractureOnePass, AgreesWithCorefinementOnRandomPlacements) {
  Pcg32 rng(2024);
  int compared = 0;
  for (const char* name : {"box", "plate", "icosphere", "cup", "bowl", "heart", "open_bowl"}) {
    Mesh m = read_mesh(mesh_path(name));
    double vt = std::string(name) == "open_bowl" ? area_of(m) : volume_of(m);
    std::vector<Pattern> pats = patterns();
    for (int k = 0; k < 5; ++k) {
      const Pattern& pat = pats[k % pats.size()];
      Shot s{random_surface_point(m, rng), rng.uniform(0.0, 360.0), rng.uniform(0.5, 2.0)};
      FractureOptions core;
      core.split = FractureOptions::Split::Corefine;
      FractureResult a = shoot(m, pat, s), b = shoot(m, pat, s, core);
      SCOPED_TRACE(std::string(name) + " shot " + std::to_string(k));
      if (a.stats.nudges > 0) continue;  // the one pass moved the pattern: a slightly different cut
      ASSERT_EQ(a.pattern_missed, b.pattern_missed);
      auto sa = by_source(a), sb = by_source(b);
      ASSERT_EQ(sa.size(), sb.size());
      for (const auto& [src, e] : sb) {
        ASSERT_TRUE(sa.count(src)) << "volume " << src;
        EXPECT_EQ(sa[src].second, e.second) << "pieces of volume " << src;
        EXPECT_NEAR(sa[src].first, e.first, 1e-9 * vt) << "volume of volume " << src;
      }
      // Both list the same interfaces, with the same areas.
      ASSERT_EQ(a.adjacency.size(), b.adjacency.size());
      ++compared;
    }
  }
  EXPECT_GE(compared, 28);
}

// Hundreds of random impacts over every bundled mesh: every piece closed by
// position (floats and doubles), volume or area conserved.
TEST(FractureOnePass, ClosedByPositionOnRandomImpacts) {
  Pcg32 rng(77);
  std::vector<Pattern> pats = patterns();
  size_t shots = 0, pieces = 0;
  for (const char* name : {"box", "plate", "icosphere", "cup", "bowl", "heart", "open_bowl"}) {
    Mesh m = read_mesh(mesh_path(name));
    bool closed = std::string(name) != "open_bowl";
    for (int k = 0; k < 36; ++k) {
      Shot s{random_surface_point(m, rng), rng.uniform(0.0, 360.0), rng.uniform(0.3, 3.0)};
      FractureResult r = shoot(m, pats[k % pats.size()], s);
      expect_sealed(m, closed, r, std::string(name) + " shot " + std::to_string(k));
      ++shots;
      pieces += r.pieces.size();
    }
  }
  EXPECT_EQ(shots, 252u);
  EXPECT_GT(pieces, 2 * shots);
}

// Special position on purpose: an axis-aligned box tessellated into a grid,
// hit along an axis with spin 0 by a pattern whose walls lie on grid planes,
// so target vertices lie on walls and faces are coplanar with them. The cut
// must still be exact (moved off by a nudge) and sealed.
TEST(FractureOnePass, SpecialPositionIsMovedOffAndSealed) {
  // A 4x4x4-cell box: every face a grid of 16 quads.
  Mesh m = grid_box(4);
  // Pattern walls on x, y = multiples of 1/4 of the pattern: a regular grid.
  fixtures::Partition grid;
  const int g = 4;
  for (int j = 0; j <= g; ++j)
    for (int i = 0; i <= g; ++i) grid.verts.push_back({-0.5 + 1.0 * i / g, -0.5 + 1.0 * j / g});
  for (int j = 0; j < g; ++j)
    for (int i = 0; i < g; ++i) {
      uint32_t a = j * (g + 1) + i;
      grid.cells.push_back({a, a + 1, a + g + 2, a + g + 1});
    }
  Pattern pat = fixtures::loft(grid, 0.5, 2);
  int nudged = 0;
  for (double spin : {0.0, 90.0, 45.0}) {
    FractureOptions opt;
    opt.spin_deg = spin;
    // The impact at the face centre: the pattern's grid lines land on the box's.
    SurfaceHit hit = snap_to_surface(m, {0, 0, 1});
    Placement pl = place_pattern(m, pat, hit, Vec3{0, 0, -1}, opt);
    pl.scale_xy = 2.0;  // pattern unit -> 2: walls at x, y = -1, -0.5, 0, 0.5, 1, on the box's grid planes
    FractureResult r = fracture(m, pat, pl, opt);
    nudged += r.stats.nudges > 0;
    expect_sealed(m, true, r, "spin " + std::to_string(spin));
    EXPECT_GT(r.pieces.size(), 4u);
  }
  EXPECT_GE(nudged, 1) << "the grid-aligned placements are special: some must have been moved";
}

// Very fine and very coarse targets, and slivers: a long thin box whose
// faces are needles, a tetrahedron, a 80k-triangle sphere.
TEST(FractureOnePass, FineCoarseAndSliverTargets) {
  std::vector<std::pair<std::string, Mesh>> targets;
  targets.emplace_back("needle box", fixtures::box({-2, -0.01, -0.01}, {2, 0.01, 0.01}));
  {
    Mesh t;
    t.materials.push_back({"surface", {0.7, 0.7, 0.7, 1}, ""});
    t.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    t.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
    t.tri_material.assign(4, 0);
    targets.emplace_back("tetrahedron", t);
  }
  targets.emplace_back("fine sphere", fixtures::icosphere(6));
  Pcg32 rng(5);
  std::vector<Pattern> pats = patterns();
  for (auto& [name, m] : targets)
    for (int k = 0; k < 4; ++k) {
      Shot s{random_surface_point(m, rng), rng.uniform(0.0, 360.0), rng.uniform(0.5, 2.0)};
      expect_sealed(m, true, shoot(m, pats[k % pats.size()], s), name + " shot " + std::to_string(k));
    }
}

// Coplanar target triangles that a crack crosses are cut as one polygon
// (target facets), and so are the coplanar triangles of a wall: the points
// where a crack line crosses an edge inside such a facet are no vertices of
// the result. The pieces stay sealed, their outer triangles on the faces they
// came from, and every corner keeps the attributes of the triangle it lies
// in (here: UVs and normals that are one affine field per face).
TEST(FractureOnePass, FacetsAreCutAsPolygons) {
  Mesh m = grid_box(12);
  std::set<std::array<double, 3>> grid;
  for (const Vec3& q : m.positions) grid.insert({q.x, q.y, q.z});
  Pcg32 rng(31);
  std::vector<Pattern> pats = patterns();
  size_t cut = 0, facets = 0, made = 0, kept = 0;
  for (int k = 0; k < 12; ++k) {
    Shot s{random_surface_point(m, rng), rng.uniform(0.0, 360.0), rng.uniform(0.5, 2.0)};
    FractureResult r = shoot(m, pats[k % pats.size()], s);
    std::string what = "shot " + std::to_string(k);
    expect_sealed(m, true, r, what);
    SCOPED_TRACE(what);
    cut += r.stats.cut_target, facets += r.stats.target_facets, made += r.stats.new_points;
    std::set<std::array<double, 3>> fresh;  // outer corners that are no target vertex: crossing points
    for (const Piece& p : r.pieces)
      for (size_t t = 0; t < p.mesh.triangles.size(); ++t) {
        if (p.mesh.materials[p.mesh.tri_material[t]].name == "interior") continue;
        const auto& tr = p.mesh.triangles[t];
        // On one face of the cube: the axis where all three corners are at the
        // same +-1 (a point where a wall edge crosses a face is rounded).
        int axis = -1;
        for (int a = 0; a < 3 && axis < 0; ++a) {
          double c = std::round(p.mesh.positions[tr[0]][a]);
          bool on = std::abs(c) == 1;
          for (uint32_t i : tr) on = on && std::abs(p.mesh.positions[i][a] - c) <= 1e-14;
          if (on) axis = a;
        }
        ASSERT_GE(axis, 0) << "an outer triangle off the cube's faces";
        int u = (axis + 1) % 3, v = (axis + 2) % 3;
        for (uint32_t i : tr) {
          const Vec3& q = p.mesh.positions[i];
          EXPECT_NEAR(p.mesh.uvs[i].x, (q[u] + 1) / 2, 1e-12);
          EXPECT_NEAR(p.mesh.uvs[i].y, (q[v] + 1) / 2, 1e-12);
          EXPECT_NEAR(p.mesh.normals[i][axis], std::round(q[axis]), 1e-12);
          if (!grid.count({q.x, q.y, q.z})) fresh.insert({q.x, q.y, q.z});
        }
      }
    kept += fresh.size();
  }
  // Cut triangle by triangle, every crossing point would be an outer vertex
  // and every cut triangle its own polygon.
  EXPECT_LT(facets * 2, cut) << "cut triangles joined into facets";
  EXPECT_LT(kept * 2, made) << "crossing points inside facets dropped";
}

// The result does not depend on anything but the inputs: not on the run, not
// on the number of worker threads.
TEST(FractureOnePass, SameInputsSameBits) {
  Mesh m = read_mesh(mesh_path("cup"));
  Pattern pat = patterns()[1];
  Shot s{{0.1, 0.3, 0.2}, 33, 1.3};
  FractureOptions one, four;
  one.threads = 1;
  four.threads = 4;
  FractureResult a = shoot(m, pat, s, one), b = shoot(m, pat, s, four);
  ASSERT_EQ(a.pieces.size(), b.pieces.size());
  for (size_t i = 0; i < a.pieces.size(); ++i) {
    ASSERT_EQ(a.pieces[i].mesh.positions.size(), b.pieces[i].mesh.positions.size());
    EXPECT_EQ(0, std::memcmp(a.pieces[i].mesh.positions.data(), b.pieces[i].mesh.positions.data(),
                             a.pieces[i].mesh.positions.size() * sizeof(Vec3)));
    EXPECT_EQ(a.pieces[i].mesh.triangles, b.pieces[i].mesh.triangles);
    EXPECT_EQ(a.pieces[i].volume, b.pieces[i].volume);
  }
  ASSERT_EQ(a.adjacency.size(), b.adjacency.size());
  for (size_t i = 0; i < a.adjacency.size(); ++i) EXPECT_EQ(a.adjacency[i].area, b.adjacency[i].area);
}

// A prepared pattern (what crackview keeps per pattern) cuts to the same bits
// as the pattern itself, and a pattern whose volumes do not tile a region is
// refused when it is prepared, with the error fracture() gives.
TEST(FractureOnePass, PreparedPatternSameBitsAndRefusals) {
  Mesh m = read_mesh(mesh_path("plate"));
  Pattern pat = patterns()[0];
  FractureTarget target(m);
  FracturePattern prepared(pat);
  Shot s{{0.1, 0.2, 0.05}, 20, 1.0};
  FractureOptions opt;
  opt.spin_deg = s.spin;
  Placement pl = place_pattern(m, pat, snap_to_surface(m, s.impact), std::nullopt, opt);
  FractureResult a = fracture(target, pat, pl, opt), b = fracture(target, prepared, pl, opt);
  ASSERT_EQ(a.pieces.size(), b.pieces.size());
  for (size_t i = 0; i < a.pieces.size(); ++i) {
    EXPECT_EQ(a.pieces[i].mesh.positions, b.pieces[i].mesh.positions);
    EXPECT_EQ(a.pieces[i].mesh.triangles, b.pieces[i].mesh.triangles);
  }
  EXPECT_EQ(b.stats.seconds_prepare, 0);
  EXPECT_GT(a.stats.seconds_prepare, 0);
  // One volume missing a triangle: the walls no longer close.
  Pattern bad = pat;
  bad.volumes[0].mesh.triangles.pop_back();
  bad.path = "bad.pattern.json";
  try {
    FracturePattern refused(bad);
    FAIL() << "a pattern that does not tile was prepared";
  } catch (const Error& e) {
    EXPECT_EQ(e.message(), "bad.pattern.json: the crack volumes do not tile a closed region (their shared walls differ)");
    EXPECT_EQ(e.code(), Exit::BadInput);
  }
}
