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

// One triangle's use of one undirected edge.
struct Use {
  uint64_t edge;  // lo << 32 | hi
  uint32_t tri;
  bool forward;   // used lo -> hi
  bool operator<(const Use& o) const { return edge != o.edge ? edge < o.edge : tri < o.tri; }
};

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
  std::vector<Use> uses;
  uses.reserve(triangles.size() * 3);
  for (uint32_t t = 0; t < triangles.size(); ++t) {
    const auto& tr = triangles[t];
    uint32_t a[3] = {weld(tr[0]), weld(tr[1]), weld(tr[2])};
    Vec3 n = cross(welded[a[1]] - welded[a[0]], welded[a[2]] - welded[a[0]]);
    if (n.x == 0 && n.y == 0 && n.z == 0) ++r.zero_area;
    for (int k = 0; k < 3; ++k) {
      uint32_t p = a[k], q = a[(k + 1) % 3];
      uses.push_back({(static_cast<uint64_t>(std::min(p, q)) << 32) | std::max(p, q), t, p < q});
    }
  }
  r.vertices = welded.size();
  std::sort(uses.begin(), uses.end());
  // Per edge: its uses. A closed, oriented edge has two, one each way; two
  // triangles that share all three of their edges are the same triangle twice.
  std::vector<uint32_t> partner(triangles.size() * 3, UINT32_MAX);
  std::vector<uint8_t> slot(triangles.size(), 0);
  for (size_t i = 0; i < uses.size();) {
    size_t j = i;
    int fwd = 0;
    while (j < uses.size() && uses[j].edge == uses[i].edge) fwd += uses[j++].forward;
    size_t n = j - i;
    if (n == 1) ++r.boundary_edges;
    if (n > 2) ++r.overused_edges;
    if (fwd > 1 || static_cast<int>(n) - fwd > 1) ++r.misoriented_edges;
    if (n == 2) {
      uint32_t a = uses[i].tri, b = uses[i + 1].tri;
      partner[a * 3 + slot[a]++] = b;
      partner[b * 3 + slot[b]++] = a;
    }
    i = j;
  }
  for (uint32_t t = 0; t < triangles.size(); ++t)
    if (slot[t] == 3 && partner[t * 3] == partner[t * 3 + 1] && partner[t * 3] == partner[t * 3 + 2] && t < partner[t * 3])
      ++r.duplicate_triangles;
  return r;
}

}  // namespace crackkit
