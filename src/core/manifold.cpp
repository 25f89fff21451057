#include "crackkit/manifold.hpp"

#include <algorithm>
#include <cstring>

namespace crackkit {
namespace {

uint64_t bits(double d) {
  d = d == 0 ? 0.0 : d;  // -0 and +0 are one position
  uint64_t u;
  std::memcpy(&u, &d, 8);
  return u;
}

// Open addressing over the position bits: a million vertices weld in
// milliseconds (std::unordered_map allocates a node per entry).
class PositionIndex {
 public:
  explicit PositionIndex(size_t n) {
    size_t cap = 16;
    while (cap < 2 * n) cap <<= 1;
    slots_.assign(cap, UINT32_MAX);
  }
  // The id of `p` among the positions seen so far, or a new one.
  uint32_t id(const Vec3& p, std::vector<Vec3>& seen) {
    uint64_t x = bits(p.x), y = bits(p.y), z = bits(p.z);
    uint64_t h = x * 0x9E3779B97F4A7C15ULL;
    h ^= y + 0x7F4A7C159E3779B9ULL + (h << 6) + (h >> 2);
    h ^= z * 0xC2B2AE3D27D4EB4FULL + (h << 6) + (h >> 2);
    h ^= h >> 31;
    size_t mask = slots_.size() - 1;
    for (size_t i = h & mask;; i = (i + 1) & mask) {
      uint32_t s = slots_[i];
      if (s == UINT32_MAX) {
        slots_[i] = static_cast<uint32_t>(seen.size());
        seen.push_back(p);
        return slots_[i];
      }
      const Vec3& q = seen[s];
      if (bits(q.x) == x && bits(q.y) == y && bits(q.z) == z) return s;
    }
  }

 private:
  std::vector<uint32_t> slots_;
};

// Buckets are a vertex's few edges: insertion sort beats std::sort's set-up.
template <class It>
void sort_small(It lo, It hi) {
  if (hi - lo > 32) return std::sort(lo, hi);
  for (It i = lo + 1; i < hi; ++i)
    for (It j = i; j > lo && *j < *(j - 1); --j) std::iter_swap(j, j - 1);
}

}  // namespace

void weld_by_position(const std::vector<Vec3>& positions, std::vector<uint32_t>& remap, std::vector<Vec3>& unique) {
  PositionIndex index(positions.size());
  unique.clear();
  remap.resize(positions.size());
  for (size_t i = 0; i < positions.size(); ++i) remap[i] = index.id(positions[i], unique);
}

EdgeUse edge_use(size_t vertex_count, const std::vector<std::array<uint32_t, 3>>& triangles, bool duplicates) {
  EdgeUse r;
  // Directed edges a -> b bucketed by a (counting sort), with their triangle.
  std::vector<uint32_t> start(vertex_count + 1, 0);
  for (const auto& t : triangles) {
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) ++r.collapsed;
    for (uint32_t v : t) ++start[v + 1];
  }
  for (size_t v = 0; v < vertex_count; ++v) start[v + 1] += start[v];
  std::vector<uint32_t> fill(start.begin(), start.end() - 1), head(triangles.size() * 3);
  for (const auto& t : triangles)
    for (int k = 0; k < 3; ++k) head[fill[t[k]]++] = t[(k + 1) % 3];
  // Each bucket sorted: the uses of a -> b are a run; those of b -> a a binary search away.
  for (size_t v = 0; v < vertex_count; ++v) sort_small(head.begin() + start[v], head.begin() + start[v + 1]);
  auto uses = [&](uint32_t a, uint32_t b) {
    auto lo = head.begin() + start[a], hi = head.begin() + start[a + 1];
    auto range = std::equal_range(lo, hi, b);
    return static_cast<uint32_t>(range.second - range.first);
  };
  for (uint32_t a = 0; a < vertex_count; ++a)
    for (uint32_t i = start[a]; i < start[a + 1];) {
      uint32_t b = head[i], j = i;
      while (j < start[a + 1] && head[j] == b) ++j;
      uint32_t f = j - i, back = uses(b, a);
      i = j;
      r.extra_directed += f - 1;
      if (a > b && back > 0) continue;  // counted from b
      uint32_t n = f + back;
      if (n == 1) ++r.boundary_edges;
      if (n > 2) ++r.overused_edges;
      if (f > 1 || back > 1) ++r.misoriented_edges;
    }
  if (!duplicates) return r;
  // The same corner set twice: sorted corner triples, bucketed by the smallest.
  std::vector<uint32_t> tstart(vertex_count + 1, 0);
  std::vector<std::array<uint32_t, 3>> sorted(triangles.size());
  for (size_t t = 0; t < triangles.size(); ++t) {
    sorted[t] = triangles[t];
    sort_small(sorted[t].begin(), sorted[t].end());
    ++tstart[sorted[t][0] + 1];
  }
  for (size_t v = 0; v < vertex_count; ++v) tstart[v + 1] += tstart[v];
  std::vector<uint32_t> tfill(tstart.begin(), tstart.end() - 1);
  std::vector<uint64_t> rest(triangles.size());  // the two larger corners
  for (const auto& s : sorted) rest[tfill[s[0]]++] = (static_cast<uint64_t>(s[1]) << 32) | s[2];
  for (size_t v = 0; v < vertex_count; ++v) {
    sort_small(rest.begin() + tstart[v], rest.begin() + tstart[v + 1]);
    for (uint32_t i = tstart[v] + 1; i < tstart[v + 1]; ++i) r.duplicate_triangles += rest[i] == rest[i - 1];
  }
  return r;
}

PositionTopology topology_by_position(const std::vector<Vec3>& positions,
                                      const std::vector<std::array<uint32_t, 3>>& triangles, bool as_float,
                                      Vec3 origin) {
  PositionTopology r;
  // Only the positions the triangles use, each welded once.
  std::vector<uint32_t> id(positions.size(), UINT32_MAX);
  std::vector<Vec3> welded;
  welded.reserve(positions.size());
  PositionIndex index(positions.size());
  std::vector<std::array<uint32_t, 3>> w(triangles.size());
  for (size_t t = 0; t < triangles.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      uint32_t i = triangles[t][k];
      if (id[i] == UINT32_MAX) {
        Vec3 p = positions[i];
        if (as_float)
          p = {static_cast<float>(p.x - origin.x), static_cast<float>(p.y - origin.y), static_cast<float>(p.z - origin.z)};
        id[i] = index.id(p, welded);
      }
      w[t][k] = id[i];
    }
  for (const auto& a : w) {
    Vec3 n = cross(welded[a[1]] - welded[a[0]], welded[a[2]] - welded[a[0]]);
    if (n.x == 0 && n.y == 0 && n.z == 0) ++r.zero_area;
  }
  r.vertices = welded.size();
  EdgeUse e = edge_use(welded.size(), w);
  r.boundary_edges = e.boundary_edges;
  r.overused_edges = e.overused_edges;
  r.misoriented_edges = e.misoriented_edges;
  r.duplicate_triangles = e.duplicate_triangles;
  return r;
}

}  // namespace crackkit
