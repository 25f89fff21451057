// bench/bench_meshes.hpp: target meshes made in code for the fracture benchmarks.
#pragma once
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "crackkit/mesh.hpp"
#include "crackkit/vec.hpp"

namespace bench_meshes {
using namespace crackkit;

// Class I geodesic sphere of radius 1: every icosahedron face cut into f^2
// triangles, 20 f^2 in all (f = 7: 980, 22: 9,680, 32: 20,480, 61: 74,420,
// 71: 100,820, 224: 1,003,520), smooth normals, spherical UVs, one material.
inline Mesh geodesic_sphere(int f) {
  const double t = (1 + std::sqrt(5.0)) / 2;
  std::vector<Vec3> v = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                         {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  std::vector<std::array<int, 3>> faces = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                           {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                           {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                           {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  Mesh m;
  m.materials.push_back({"surface", {0.7, 0.7, 0.7, 1}, ""});
  for (Vec3& p : v) p = normalized(p);
  // Grid points of neighbouring faces meet on their shared edges; they are
  // welded by position quantised far below the spacing.
  struct KeyHash {
    size_t operator()(const std::array<int64_t, 3>& k) const {
      uint64_t h = static_cast<uint64_t>(k[0]) * 0x9E3779B97F4A7C15ULL;
      h ^= static_cast<uint64_t>(k[1]) * 0xC2B2AE3D27D4EB4FULL + (h << 6) + (h >> 2);
      h ^= static_cast<uint64_t>(k[2]) * 0x165667B19E3779F9ULL + (h << 6) + (h >> 2);
      return static_cast<size_t>(h);
    }
  };
  std::unordered_map<std::array<int64_t, 3>, uint32_t, KeyHash> index;
  auto vertex = [&](Vec3 q) {
    std::array<int64_t, 3> key{std::llround(q.x * 1e9), std::llround(q.y * 1e9), std::llround(q.z * 1e9)};
    auto it = index.find(key);
    if (it != index.end()) return it->second;
    Vec3 p = normalized(q);
    uint32_t id = static_cast<uint32_t>(m.positions.size());
    m.positions.push_back(p);
    m.normals.push_back(p);
    m.uvs.push_back({0.5 + std::atan2(p.y, p.x) / (2 * M_PI), 0.5 - std::asin(std::clamp(p.z, -1.0, 1.0)) / M_PI});
    index.emplace(key, id);
    return id;
  };
  for (const auto& c : faces) {
    Vec3 A = v[c[0]], B = v[c[1]], C = v[c[2]];
    auto P = [&](int i, int j) { return vertex(A + (B - A) * (double(i) / f) + (C - A) * (double(j) / f)); };
    for (int j = 0; j < f; ++j)
      for (int i = 0; i + j < f; ++i) {
        m.triangles.push_back({P(i, j), P(i + 1, j), P(i, j + 1)});
        if (i + j + 1 < f) m.triangles.push_back({P(i + 1, j), P(i + 1, j + 1), P(i, j + 1)});
      }
  }
  // Orient outwards (the construction's winding depends on the corner order).
  for (auto& tr : m.triangles) {
    Vec3 a = m.positions[tr[0]], b = m.positions[tr[1]], c = m.positions[tr[2]];
    if (dot(cross(b - a, c - a), a + b + c) < 0) std::swap(tr[1], tr[2]);
  }
  m.tri_material.assign(m.triangles.size(), 0);
  return m;
}

}  // namespace bench_meshes
