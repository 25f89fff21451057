#include "crackkit/manifold.hpp"

#include <algorithm>
#include <cstring>
#include <unordered_map>

namespace crackkit {
namespace {

struct Key {
  uint64_t x, y, z;
  bool operator==(const Key& o) const { return x == o.x && y == o.y && z == o.z; }
};
struct KeyHash {
  size_t operator()(const Key& k) const {
    uint64_t h = k.x * 0x9E3779B97F4A7C15ULL;
    h ^= k.y + 0x7F4A7C159E3779B9ULL + (h << 6) + (h >> 2);
    h ^= k.z * 0xC2B2AE3D27D4EB4FULL + (h << 6) + (h >> 2);
    return static_cast<size_t>(h ^ (h >> 31));
  }
};
uint64_t bits(double d) {
  d = d == 0 ? 0.0 : d;  // -0 and +0 are one position
  uint64_t u;
  std::memcpy(&u, &d, 8);
  return u;
}

}  // namespace

PositionTopology topology_by_position(const std::vector<Vec3>& positions,
                                      const std::vector<std::array<uint32_t, 3>>& triangles, bool as_float,
                                      Vec3 origin) {
  PositionTopology r;
  // Only the positions the triangles use, each welded once.
  std::vector<uint32_t> id(positions.size(), UINT32_MAX);
  std::vector<Vec3> welded;
  std::unordered_map<Key, uint32_t, KeyHash> at;
  at.reserve(positions.size());
  auto weld = [&](uint32_t i) {
    if (id[i] != UINT32_MAX) return id[i];
    Vec3 p = positions[i];
    if (as_float)
      p = {static_cast<float>(p.x - origin.x), static_cast<float>(p.y - origin.y), static_cast<float>(p.z - origin.z)};
    auto [it, fresh] = at.try_emplace(Key{bits(p.x), bits(p.y), bits(p.z)}, static_cast<uint32_t>(welded.size()));
    if (fresh) welded.push_back(p);
    return id[i] = it->second;
  };
  std::vector<uint64_t> directed, tris;
  directed.reserve(triangles.size() * 3);
  std::vector<std::array<uint32_t, 3>> w;
  w.reserve(triangles.size());
  for (const auto& t : triangles) {
    std::array<uint32_t, 3> a{weld(t[0]), weld(t[1]), weld(t[2])};
    Vec3 n = cross(welded[a[1]] - welded[a[0]], welded[a[2]] - welded[a[0]]);
    if (n.x == 0 && n.y == 0 && n.z == 0) ++r.zero_area;
    w.push_back(a);
    for (int k = 0; k < 3; ++k) directed.push_back((static_cast<uint64_t>(a[k]) << 32) | a[(k + 1) % 3]);
  }
  r.vertices = welded.size();
  std::sort(directed.begin(), directed.end());
  for (size_t i = 0; i < directed.size();) {
    size_t j = i;
    while (j < directed.size() && directed[j] == directed[i]) ++j;
    if (j - i > 1) r.misoriented_edges += 1;
    i = j;
  }
  // Undirected use counts.
  for (uint64_t& e : directed) {
    uint64_t a = e >> 32, b = e & 0xffffffffu;
    e = (std::min(a, b) << 32) | std::max(a, b);
  }
  std::sort(directed.begin(), directed.end());
  for (size_t i = 0; i < directed.size();) {
    size_t j = i;
    while (j < directed.size() && directed[j] == directed[i]) ++j;
    if (j - i == 1) ++r.boundary_edges;
    if (j - i > 2) ++r.overused_edges;
    i = j;
  }
  for (auto& a : w) std::sort(a.begin(), a.end());
  std::sort(w.begin(), w.end());
  for (size_t i = 1; i < w.size(); ++i)
    if (w[i] == w[i - 1]) ++r.duplicate_triangles;
  return r;
}

}  // namespace crackkit
