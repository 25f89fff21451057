// Private to the one-pass split (split.cpp and its parts): the exact
// orientation predicates and the crossing points (split_predicates.cpp), the
// maps of the crossing points, the segments' ends, the facets and the cells
// of uncut parts (split_facets.cpp). The re-triangulation is
// split_retriangulate.hpp's.
#pragma once
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "crackkit/fracture_split.hpp"
#include "fracture_detail.hpp"

namespace crackkit::fracture_detail {

constexpr uint32_t kNone = UINT32_MAX;

[[noreturn]] inline void special(const char* what) { throw NotGeneralPosition{what}; }

// split_predicates.cpp
// Sign of ((b - a) x (c - a)) . (d - a), exactly.
int orient(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);
// The hot orientations of the cut, orient(p, q, r, s) with p, q (and r) fixed
// over several calls: CGAL's Epick filter for it (Static_filters/
// Orientation_3.h) with the fixed points' differences and minor computed
// once, the same operations in the same order, so the same decisions; where
// that filter cannot decide, CGAL's whole predicate (the filter again, then
// intervals, then exact arithmetic).
int orient_decided(double det, double mx, double my, double mz, const Vec3& p, const Vec3& q, const Vec3& r,
                   const Vec3& s);
struct OrientFrom {  // p, q fixed
  const Vec3 &p, &q;
  double pqx, pqy, pqz, ax, ay, az;
  OrientFrom(const Vec3& p_, const Vec3& q_) : p(p_), q(q_) {
    pqx = q.x - p.x, pqy = q.y - p.y, pqz = q.z - p.z;
    ax = std::abs(pqx), ay = std::abs(pqy), az = std::abs(pqz);
  }
  int operator()(const Vec3& r, const Vec3& s) const {
    const double prx = r.x - p.x, pry = r.y - p.y, prz = r.z - p.z;
    const double psx = s.x - p.x, psy = s.y - p.y, psz = s.z - p.z;
    const double mx = std::max({ax, std::abs(prx), std::abs(psx)});
    const double my = std::max({ay, std::abs(pry), std::abs(psy)});
    const double mz = std::max({az, std::abs(prz), std::abs(psz)});
    const double m01 = pqx * pry - prx * pqy, m02 = pqx * psy - psx * pqy, m12 = prx * psy - psx * pry;
    return orient_decided(m01 * psz - m02 * prz + m12 * pqz, mx, my, mz, p, q, r, s);
  }
};
struct PlaneSide {  // orient(p, q, r, s): p, q, r fixed
  const Vec3 &p, &q, &r;
  double pqx, pqy, pqz, prx, pry, prz, m01, ax, ay, az;
  PlaneSide(const Vec3& p_, const Vec3& q_, const Vec3& r_) : p(p_), q(q_), r(r_) {
    pqx = q.x - p.x, pqy = q.y - p.y, pqz = q.z - p.z;
    prx = r.x - p.x, pry = r.y - p.y, prz = r.z - p.z;
    m01 = pqx * pry - prx * pqy;
    ax = std::max(std::abs(pqx), std::abs(prx)), ay = std::max(std::abs(pqy), std::abs(pry));
    az = std::max(std::abs(pqz), std::abs(prz));
  }
  int operator()(const Vec3& s) const {
    const double psx = s.x - p.x, psy = s.y - p.y, psz = s.z - p.z;
    const double m02 = pqx * psy - psx * pqy, m12 = prx * psy - psx * pry;
    return orient_decided(m01 * psz - m02 * prz + m12 * pqz, std::max(ax, std::abs(psx)), std::max(ay, std::abs(psy)),
                          std::max(az, std::abs(psz)), p, q, r, s);
  }
};
// Whether the line through a, b meets the triangle q inside (+1), outside (0),
// or on its border (special position), from the three edge orientations.
int line_through_triangle(const Vec3& a, const Vec3& b, const Vec3* q);
// A point on the segment a -> b where the plane (o, n) crosses it.
Vec3 crossing(const Vec3& a, const Vec3& b, const Vec3& o, const Vec3& n, double& lambda);

struct EdgeKey {
  uint64_t edge;  // lo << 32 | hi
  uint32_t tri;
  bool operator==(const EdgeKey& o) const { return edge == o.edge && tri == o.tri; }
};
struct EdgeKeyHash {
  // splitmix64's finaliser over both words: the low bits (the table's index)
  // depend on every bit of the key.
  static uint64_t mix(uint64_t x) {
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
    return x ^ (x >> 31);
  }
  size_t operator()(const EdgeKey& k) const { return static_cast<size_t>(mix(k.edge ^ mix(k.tri + 0x9E3779B97F4A7C15ULL))); }
};
// Open addressing from an EdgeKey to a point id (std::unordered_map
// allocates a node per entry; this is the hot map of the cut).
class EdgeMap {
 public:
  explicit EdgeMap(size_t n) {
    size_t cap = 64;
    while (cap < 2 * n) cap <<= 1;
    keys_.resize(cap);
    vals_.assign(cap, kEmpty);
  }
  // The value at `k`, and whether it was just inserted (as kNone).
  std::pair<uint32_t*, bool> try_emplace(const EdgeKey& k) {
    size_t mask = keys_.size() - 1;
    for (size_t i = EdgeKeyHash()(k) & mask;; i = (i + 1) & mask) {
      if (vals_[i] == kEmpty) {
        if (++size_ * 2 > keys_.size()) {
          grow();
          return try_emplace(k);
        }
        keys_[i] = k;
        vals_[i] = kNone;
        return {&vals_[i], true};
      }
      if (keys_[i] == k) return {&vals_[i], false};
    }
  }

 private:
  static constexpr uint32_t kEmpty = UINT32_MAX - 1;
  void grow() {
    std::vector<EdgeKey> keys = std::move(keys_);
    std::vector<uint32_t> vals = std::move(vals_);
    keys_.assign(keys.size() * 2, EdgeKey{});
    vals_.assign(keys.size() * 2, kEmpty);
    size_ = 0;
    for (size_t i = 0; i < keys.size(); ++i)
      if (vals[i] != kEmpty) *try_emplace(keys[i]).first = vals[i];
  }
  std::vector<EdgeKey> keys_;
  std::vector<uint32_t> vals_;
  size_t size_ = 0;
};

// Open addressing over the crossing points' positions (std::unordered_set
// allocates a node per point): whether a position was met already.
class FreshSet {
 public:
  explicit FreshSet(const std::vector<Vec3>& points, size_t n) : points_(points) {
    size_t cap = 64;
    while (cap < 2 * n) cap <<= 1;
    slots_.assign(cap, kNone);
  }
  // Adds points_[id] unless a point at its position is there; false then.
  bool insert(uint32_t id) {
    if (2 * ++size_ > slots_.size()) grow();
    return place(id);
  }

 private:
  bool place(uint32_t id) {
    const Vec3& p = points_[id];
    const size_t mask = slots_.size() - 1;
    for (size_t i = PosHash()(p) & mask;; i = (i + 1) & mask) {
      if (slots_[i] == kNone) {
        slots_[i] = id;
        return true;
      }
      if (points_[slots_[i]] == p) return false;
    }
  }
  void grow() {
    std::vector<uint32_t> old = std::move(slots_);
    slots_.assign(old.size() * 2, kNone);
    for (uint32_t id : old)
      if (id != kNone) place(id);
  }
  const std::vector<Vec3>& points_;
  std::vector<uint32_t> slots_;
  size_t size_ = 0;
};

// One end of a segment t ∩ w.
struct End {
  uint32_t pid = kNone;
  int8_t tedge = -1;  // on edge k (corner k -> k+1) of the target triangle, or -1 (a Y point)
  int8_t wedge = -1;  // on edge k of the wall triangle, or -1 (an X point)
};
struct Segment {
  uint32_t t, w;
  End start, end;  // along n_t x n_w
};

// Points: target vertices, then wall vertices, then the new crossing points.
struct Points {
  const GeoMesh* target;
  const GeoMesh* walls;
  std::vector<Vec3> fresh;
  std::vector<double> param;  // of a fresh point along its edge (lo -> hi)
  uint32_t nt, nw;
  const Vec3& operator[](uint32_t pid) const {
    if (pid < nt) return target->points[pid];
    if (pid < nt + nw) return walls->points[pid - nt];
    return fresh[pid - nt - nw];
  }
  uint32_t size() const { return nt + nw + static_cast<uint32_t>(fresh.size()); }
};

// split_facets.cpp

void grow_facets(const GeoMesh& g, const std::vector<uint8_t>& member, const std::function<uint32_t(uint32_t)>& twin,
                 Facets& out);
// Vertex-connected components of the triangles not in `skip` (a set per triangle).
UnionFind components(const GeoMesh& g, const std::vector<char>& skip);
// The cell containing p (cell_count: none), by the nearest wall a ray meets.
int cell_at(const Walls& walls, Vec3 p);
// Whether p is inside the closed target, by ray parity.
bool inside_target(const GeoMesh& g, Vec3 p);

}  // namespace crackkit::fracture_detail
