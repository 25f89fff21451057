// Self-intersecting targets made in code, as artists ship them, for the tests
// and the measurement of the self-intersection rules (bench_repair):
//  - two overlapping cubes;
//  - a blocky character: six boxes pushed into one another;
//  - a character of limbs: a capsule torso, a sphere head with a sphere nose,
//    capsule arms and legs, sphere hands, each its own closed surface pushed
//    into the next (unioned in the artist's eye, never merged);
//  - intersecting blobs: three bumpy spheres overlapping one another;
//  - two boxes flush on two planes (coplanar overlapping faces);
//  - a hollow ball (an inward shell inside it) that another ball overlaps.
// Every part alone is a clean closed surface; only the parts intersect.
#pragma once
#include <cmath>
#include <vector>

#include "crackkit/mesh.hpp"
#include "crackkit/repair.hpp"
#include "fracture_fixtures.hpp"

namespace fixtures {

// An icosphere stretched into a capsule from a to b (radius r): the points
// of the unit sphere's upper half (z >= 0) move to b's end, the others to
// a's, so the triangles across the equator make the cylinder.
inline Mesh capsule(Vec3 a, Vec3 b, double r, int level) {
  Mesh m = icosphere(level);
  const Vec3 c = (a + b) * 0.5, axis = b - a;
  const double half = crackkit::length(axis) / 2;
  const Vec3 e = half > 0 ? axis / (2 * half) : Vec3{0, 0, 1};
  const Vec3 t = std::abs(e.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
  const Vec3 u = crackkit::normalized(crackkit::cross(e, t)), v = crackkit::cross(e, u);
  for (size_t i = 0; i < m.positions.size(); ++i) {
    const Vec3 p = m.positions[i];
    m.positions[i] = c + u * (r * p.x) + v * (r * p.y) + e * (r * p.z + (p.z >= 0 ? half : -half));
    m.normals[i] = u * p.x + v * p.y + e * p.z;
  }
  return m;
}

// An icosphere of radius r about c whose radius varies by up to `bump`
// (a smooth function of the direction, so it stays star-shaped: no part
// intersects itself).
inline Mesh blob(Vec3 c, double r, double bump, double phase, int level) {
  Mesh m = icosphere(level);
  for (size_t i = 0; i < m.positions.size(); ++i) {
    const Vec3 p = m.positions[i];
    const double f = 1 + bump * std::sin(3 * p.x + phase) * std::sin(2 * p.y + 1) * std::cos(4 * p.z - phase);
    m.positions[i] = c + p * (r * f);
  }
  m.normals.clear();
  return m;
}

inline Mesh merged(const std::vector<Mesh>& parts) {
  std::vector<crackkit::NamedMesh> named;
  for (const Mesh& p : parts) named.push_back({"part", p, crackkit::Json::object(), {}});
  return crackkit::merge_parts(named);
}

// Two unit cubes, the second moved by (0.5, 0.3, 0.2): union 2 - 0.5 * 0.7 * 0.8 = 1.72.
inline Mesh overlapping_cubes() { return merged({box({0, 0, 0}, {1, 1, 1}), box({0.5, 0.3, 0.2}, {1.5, 1.3, 1.2})}); }

// The blocky character of tests/cli/fracture_character: six boxes, 4 x 4
// quads a face, pushed into one another (welded and repaired, as fracture
// sees it).
inline Mesh blocky_character() {
  const std::array<std::array<Vec3, 2>, 6> boxes{{{{{-0.5, 0.0, -0.25}, {0.5, 1.5, 0.25}}},
                                                   {{{-0.3, 1.4, -0.3}, {0.3, 2.0, 0.3}}},
                                                   {{{0.42, 1.0, -0.15}, {1.4, 1.3, 0.15}}},
                                                   {{{-1.4, 1.05, -0.12}, {-0.42, 1.35, 0.18}}},
                                                   {{{0.07, -1.2, -0.2}, {0.43, 0.1, 0.2}}},
                                                   {{{-0.43, -1.2, -0.22}, {-0.07, 0.1, 0.18}}}}};
  std::vector<Mesh> parts;
  for (const auto& b : boxes) {
    Mesh m;
    const int n = 4;
    for (int axis = 0; axis < 3; ++axis)
      for (int side : {0, 1}) {
        const int u = (axis + 1) % 3, v = (axis + 2) % 3;
        const uint32_t o = static_cast<uint32_t>(m.positions.size());
        for (int j = 0; j <= n; ++j)
          for (int i = 0; i <= n; ++i) {
            Vec3 p;
            p[axis] = b[side][axis];
            p[u] = i == n ? b[1][u] : b[0][u] + (b[1][u] - b[0][u]) * i / n;
            p[v] = j == n ? b[1][v] : b[0][v] + (b[1][v] - b[0][v]) * j / n;
            m.positions.push_back(p);
          }
        for (int j = 0; j < n; ++j)
          for (int i = 0; i < n; ++i) {
            const uint32_t a = o + j * (n + 1) + i, bb = a + 1, c = a + n + 2, d = a + n + 1;
            if (side) m.triangles.push_back({a, bb, c}), m.triangles.push_back({a, c, d});
            else m.triangles.push_back({a, c, bb}), m.triangles.push_back({a, d, c});
          }
      }
    m.tri_material.assign(m.triangles.size(), 0);
    m.materials.push_back(crackkit::Material{});
    parts.push_back(m);
  }
  Mesh all = merged(parts);
  crackkit::RepairReport r;
  crackkit::repair_mesh(all, crackkit::RepairOptions{}, r);
  return all;
}

// The limbs of a character, each a closed surface (icosphere `level`).
inline std::vector<Mesh> limb_parts(int level) {
  return {capsule({0, 0.2, 0}, {0, 1.0, 0.01}, 0.35, level),                  // torso
          icosphere(level, 0.3, {0.01, 1.56, 0.02}),                          // head
          icosphere(std::max(level - 1, 1), 0.07, {0.013, 1.57, 0.31}),       // nose
          capsule({0.22, 1.12, 0.01}, {1.04, 0.74, 0.05}, 0.11, level),        // arms
          capsule({-0.23, 1.13, -0.01}, {-1.01, 0.79, -0.05}, 0.11, level),
          icosphere(level, 0.13, {1.09, 0.71, 0.06}),                         // hands
          icosphere(level, 0.13, {-1.05, 0.77, -0.06}),
          capsule({0.17, 0.31, 0.003}, {0.2, -0.8, 0.03}, 0.14, level),        // legs
          capsule({-0.16, 0.29, -0.004}, {-0.21, -0.81, -0.02}, 0.14, level)};
}
inline Mesh limb_character(int level) { return merged(limb_parts(level)); }

inline std::vector<Mesh> blob_parts(int level) {
  return {blob({0, 0, 0}, 0.7, 0.15, 0.3, level), blob({0.83, 0.21, 0.09}, 0.65, 0.18, 1.1, level),
          blob({0.38, 0.79, -0.31}, 0.6, 0.12, 2.3, level)};
}
inline Mesh blobs(int level) { return merged(blob_parts(level)); }

// Two boxes flush on two planes (z = 0 and z = 1): the second's bottom and
// top overlap the first's, coplanar: union 1 + 0.5 * 0.6 = 1.3.
inline Mesh flush_boxes() { return merged({box({0, 0, 0}, {1, 1, 1}), box({0.5, 0.2, 0}, {1.5, 0.8, 1})}); }

// A ball of radius 1 with a cavity of radius 0.4 (an inward shell about its
// centre), overlapped by a ball of radius 0.5 at x = 1.2.
inline Mesh hollow_ball_overlapped(int level) {
  Mesh cavity = icosphere(level, 0.4, {0.02, -0.01, 0.03});
  for (auto& t : cavity.triangles) std::swap(t[1], t[2]);
  for (Vec3& n : cavity.normals) n = -n;
  return merged({icosphere(level, 1.0), cavity, icosphere(level, 0.5, {1.2, 0.05, -0.03})});
}

}  // namespace fixtures
