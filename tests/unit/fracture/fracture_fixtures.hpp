// Meshes and crack patterns made in code for the fracture tests and benchmark:
// boxes, icospheres (with normals and UVs), an open hemisphere bowl, and
// patterns lofted from planar polygon partitions (jittered grids, radial
// rings x sectors), whose neighbouring volumes share their wall triangles
// exactly as crackmesh's do (docs/formats.md).
#pragma once
#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "crackkit/fracture_split.hpp"
#include "crackkit/icosphere.hpp"
#include "crackkit/manifold.hpp"
#include "crackkit/pattern.hpp"
#include "crackkit/rng.hpp"

namespace fixtures {
using crackkit::Mesh;
using crackkit::Vec2;
using crackkit::Vec3;

// Axis-aligned box, one quad per face, per-face normals and UVs (24 vertices).
inline Mesh box(Vec3 lo, Vec3 hi) {
  Mesh m;
  m.materials.push_back({"surface", {0.7, 0.7, 0.75, 1}, ""});
  auto quad = [&](Vec3 a, Vec3 b, Vec3 c, Vec3 d, Vec3 n) {
    uint32_t o = static_cast<uint32_t>(m.positions.size());
    for (Vec3 p : {a, b, c, d}) m.positions.push_back(p), m.normals.push_back(n);
    m.uvs.push_back({0, 0}), m.uvs.push_back({1, 0}), m.uvs.push_back({1, 1}), m.uvs.push_back({0, 1});
    m.triangles.push_back({o, o + 1, o + 2}), m.triangles.push_back({o, o + 2, o + 3});
    m.tri_material.push_back(0), m.tri_material.push_back(0);
  };
  Vec3 l = lo, h = hi;
  quad({l.x, l.y, h.z}, {h.x, l.y, h.z}, {h.x, h.y, h.z}, {l.x, h.y, h.z}, {0, 0, 1});
  quad({l.x, h.y, l.z}, {h.x, h.y, l.z}, {h.x, l.y, l.z}, {l.x, l.y, l.z}, {0, 0, -1});
  quad({l.x, l.y, l.z}, {h.x, l.y, l.z}, {h.x, l.y, h.z}, {l.x, l.y, h.z}, {0, -1, 0});
  quad({h.x, h.y, l.z}, {l.x, h.y, l.z}, {l.x, h.y, h.z}, {h.x, h.y, h.z}, {0, 1, 0});
  quad({l.x, h.y, l.z}, {l.x, l.y, l.z}, {l.x, l.y, h.z}, {l.x, h.y, h.z}, {-1, 0, 0});
  quad({h.x, l.y, l.z}, {h.x, h.y, l.z}, {h.x, h.y, h.z}, {h.x, l.y, h.z}, {1, 0, 0});
  return m;
}

// The mesh welded by exact position, as the fracture's own GeoMesh is
// (crackkit's weld_by_position), for the tests of the split's internals.
inline crackkit::fracture_detail::GeoMesh welded(const Mesh& m) {
  crackkit::fracture_detail::GeoMesh g;
  std::vector<uint32_t> remap;
  crackkit::weld_by_position(m.positions, remap, g.points);
  for (const auto& t : m.triangles) g.tris.push_back({remap[t[0]], remap[t[1]], remap[t[2]]});
  return g;
}

// Icosphere of radius r: 20 * 4^level triangles, smooth normals, spherical UVs
// (UVs shared per vertex; the seam is not split, which is fine for tests).
inline Mesh icosphere(int level, double r = 1.0, Vec3 c = {}) {
  crackkit::UnitIcosphere sphere = crackkit::unit_icosphere(level);
  const std::vector<Vec3>& v = sphere.positions;
  const std::vector<std::array<uint32_t, 3>>& f = sphere.triangles;
  Mesh out;
  out.materials.push_back({"surface", {0.6, 0.7, 0.9, 1}, ""});
  for (Vec3 p : v) {
    out.positions.push_back(c + p * r);
    out.normals.push_back(p);
    out.uvs.push_back({0.5 + std::atan2(p.y, p.x) / (2 * M_PI), 0.5 + std::asin(std::clamp(p.z, -1.0, 1.0)) / M_PI});
  }
  out.triangles = f;
  out.tri_material.assign(f.size(), 0);
  return out;
}

// Open target: the lower half (z <= 0) of an icosphere, single-sided.
inline Mesh open_bowl(int level, double r = 1.0) {
  Mesh s = icosphere(level, r);
  Mesh out = s;
  out.triangles.clear();
  out.tri_material.clear();
  for (auto& t : s.triangles) {
    double z = (s.positions[t[0]].z + s.positions[t[1]].z + s.positions[t[2]].z) / 3;
    if (z < 0) out.triangles.push_back(t), out.tri_material.push_back(0);
  }
  return out;
}

// A planar partition: shared vertices and convex cells (CCW vertex loops).
struct Partition {
  std::vector<Vec2> verts;
  std::vector<std::vector<uint32_t>> cells;
};

// n x n jittered grid over [-w/2, w/2]^2 (offset by `centre`).
inline Partition jittered_grid(int n, double w, uint64_t seed, Vec2 centre = {}) {
  Partition p;
  crackkit::Pcg32 rng(seed);
  double s = w / n;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      double jx = (i > 0 && i < n) ? rng.uniform(-0.25, 0.25) * s : 0;
      double jy = (j > 0 && j < n) ? rng.uniform(-0.25, 0.25) * s : 0;
      p.verts.push_back({centre.x - w / 2 + i * s + jx, centre.y - w / 2 + j * s + jy});
    }
  auto id = [&](int i, int j) { return static_cast<uint32_t>(j * (n + 1) + i); };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) p.cells.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
  return p;
}

// rings x sectors around the origin (centre cells are triangles), radius R.
inline Partition radial(int rings, int sectors, double R) {
  Partition p;
  p.verts.push_back({0, 0});
  for (int i = 1; i <= rings; ++i)
    for (int j = 0; j < sectors; ++j) {
      double a = 2 * M_PI * (j + 0.37 * (i % 2)) / sectors, r = R * i / rings;
      p.verts.push_back({r * std::cos(a), r * std::sin(a)});
    }
  auto id = [&](int i, int j) { return i == 0 ? 0u : static_cast<uint32_t>(1 + (i - 1) * sectors + (j % sectors)); };
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < sectors; ++j) {
      if (i == 0) p.cells.push_back({0, id(1, j), id(1, j + 1)});
      else p.cells.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return p;
}

// Lofts every cell through `layers` + 1 depth levels from z = 0 to z = -depth:
// walls between consecutive levels share triangles exactly between neighbours.
inline crackkit::Pattern loft(const Partition& part, double depth, int layers = 2) {
  crackkit::Pattern pat;
  pat.path = "generated";
  pat.texture = "generated";
  pat.material = "test";
  pat.depth = depth;
  for (int l = 0; l <= layers; ++l) pat.layer_depths.push_back(-depth * l / layers);
  auto P = [&](uint32_t v, int l) { return Vec3{part.verts[v].x, part.verts[v].y, -depth * l / layers}; };
  for (size_t c = 0; c < part.cells.size(); ++c) {
    crackkit::PatternVolume vol;
    vol.id = static_cast<int>(c);
    Mesh& m = vol.mesh;
    auto tri = [&](Vec3 a, Vec3 b, Vec3 d) {
      uint32_t o = static_cast<uint32_t>(m.positions.size());
      m.positions.push_back(a), m.positions.push_back(b), m.positions.push_back(d);
      m.triangles.push_back({o, o + 1, o + 2});
      m.tri_material.push_back(0);
    };
    const auto& loop = part.cells[c];
    size_t n = loop.size();
    for (size_t k = 1; k + 1 < n; ++k) {
      tri(P(loop[0], 0), P(loop[k], 0), P(loop[k + 1], 0));                  // top, facing +z
      tri(P(loop[0], layers), P(loop[k + 1], layers), P(loop[k], layers));  // bottom, facing -z
    }
    for (size_t k = 0; k < n; ++k) {
      uint32_t a = loop[k], b = loop[(k + 1) % n];
      for (int l = 0; l < layers; ++l) {
        // Quad a_l, b_l, b_{l+1}, a_{l+1} facing outwards; the diagonal is chosen
        // by vertex index so the neighbour (edge b->a) gets the same triangles.
        Vec3 a0 = P(a, l), b0 = P(b, l), a1 = P(a, l + 1), b1 = P(b, l + 1);
        if (a < b) tri(a0, a1, b1), tri(a0, b1, b0);
        else tri(b0, a0, a1), tri(b0, a1, b1);
      }
    }
    m.materials.push_back({});
    pat.volumes.push_back(std::move(vol));
  }
  pat.extent = crackkit::Bounds{};
  for (auto& v : pat.volumes)
    for (Vec3 p : v.mesh.positions)
      for (int k = 0; k < 3; ++k) pat.extent.lo[k] = std::min(pat.extent.lo[k], p[k]), pat.extent.hi[k] = std::max(pat.extent.hi[k], p[k]);
  return pat;
}

// A bundled mesh (data/meshes, made by crackdata).
inline std::string bundled_mesh(const std::string& name) {
  return std::string(CRACKKIT_SOURCE_DIR) + "/data/meshes/" + name + ".obj";
}

// The two patterns the bundled-mesh tests cut with: a jittered 3 x 3 grid and
// 2 rings x 7 sectors, lofted through 2 and 3 layers.
inline std::vector<crackkit::Pattern> two_patterns() {
  return {loft(jittered_grid(3, 1.0, 3, {0.04, -0.02}), 0.3), loft(radial(2, 7, 0.45), 0.25, 3)};
}

}  // namespace fixtures
