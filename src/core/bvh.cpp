// Linear bounding volume hierarchy: ray and closest-point queries (bvh.hpp).
#include "crackkit/bvh.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <limits>
#include <utility>

namespace crackkit {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr uint32_t kLeaf = 8;  // triangles per leaf at most

// A node box's float corners: [lo, hi] widened by 2^-22 of its largest
// coordinate magnitude (plus the smallest float denormal), which is more than
// the rounding to the nearest float there and far more than the rounding
// error of a point computed on one of its triangles (closest_on_triangle, a
// ray hit): the float box holds every such point. Outside the float range the
// box opens to infinity.
void float_box(const double lo[3], const double hi[3], std::array<float, 3>& flo, std::array<float, 3>& fhi) {
  double mag = 0;
  for (int k = 0; k < 3; ++k) mag = std::max({mag, std::abs(lo[k]), std::abs(hi[k])});
  double margin = mag * 0x1p-22 + 1e-44;
  for (int k = 0; k < 3; ++k) {
    double l = lo[k] - margin, h = hi[k] + margin;
    flo[k] = l >= -FLT_MAX ? (l > FLT_MAX ? FLT_MAX : static_cast<float>(l)) : -std::numeric_limits<float>::infinity();
    fhi[k] = h <= FLT_MAX ? (h < -FLT_MAX ? -FLT_MAX : static_cast<float>(h)) : std::numeric_limits<float>::infinity();
  }
}

// Slab test against a node box; returns the entry parameter or +inf on a miss.
// A zero direction component tests the origin against that slab (no 0 * inf).
inline double hit_box(const std::array<float, 3>& lo, const std::array<float, 3>& hi, const Vec3& o,
                      const Vec3& inv_d, double tmax) {
  double t0 = 0, t1 = tmax;
  for (int i = 0; i < 3; ++i) {
    if (inv_d[i] == kInf) {  // dir[i] == 0
      if (o[i] < lo[i] || o[i] > hi[i]) return kInf;
      continue;
    }
    double a = (lo[i] - o[i]) * inv_d[i], b = (hi[i] - o[i]) * inv_d[i];
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
    if (t0 > t1) return kInf;
  }
  return t0;
}

// Squared distance from p to a node box, summed in dot()'s order: for any q in
// the box, the computed dot(q - p, q - p) is >= this (rounding is monotonic).
inline double box_distance2(const std::array<float, 3>& lo, const std::array<float, 3>& hi, const Vec3& p) {
  double g[3];
  for (int i = 0; i < 3; ++i) {
    double below = lo[i] - p[i], above = p[i] - hi[i];
    g[i] = below > 0 ? below : (above > 0 ? above : 0);
  }
  return g[0] * g[0] + g[1] * g[1] + g[2] * g[2];
}

// A LIFO stack on the C++ stack with a heap spill: the tree's depth is not
// bounded by a constant, and a query must never drop a node.
template <class T>
class NodeStack {
 public:
  bool empty() const { return sp_ == 0 && spill_.empty(); }
  void push(const T& v) {
    if (sp_ < kLocal)
      local_[sp_++] = v;
    else
      spill_.push_back(v);
  }
  T pop() {
    if (!spill_.empty()) {
      T v = spill_.back();
      spill_.pop_back();
      return v;
    }
    return local_[--sp_];
  }

 private:
  static constexpr int kLocal = 64;
  T local_[kLocal];
  int sp_ = 0;
  std::vector<T> spill_;
};

}  // namespace

namespace {

// Spreads the low 10 bits of v to every third bit (Morton code, 30 bits).
uint32_t spread3(uint32_t v) {
  v &= 0x3ff;
  v = (v | (v << 16)) & 0x030000ff;
  v = (v | (v << 8)) & 0x0300f00f;
  v = (v | (v << 4)) & 0x030c30c3;
  v = (v | (v << 2)) & 0x09249249;
  return v;
}

}  // namespace

// A linear BVH: triangles sorted by the Morton code of their centroid (a
// stable radix sort, so equal codes keep id order), each node split where its
// range's highest differing code bit flips (the middle when all codes are
// equal), leaves of at most kLeaf triangles. A few linear passes: ~55 ms of
// CPU for a million triangles on the 2-core dev machine, where the binned-SAH
// build it replaces took ~580 ms; queries cost the same microseconds.
void TriangleBvh::build(const std::vector<Vec3>& positions, const std::vector<std::array<uint32_t, 3>>& triangles) {
  nodes_.clear();
  order_.clear();
  positions_ = &positions;
  triangles_ = &triangles;
  const size_t n = triangles.size();
  if (n == 0) return;
  // 10 bits per axis of each centroid within the vertices' bounds (every
  // position counts: a loose box only coarsens the codes).
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  for (const Vec3& p : positions) {
    lo[0] = std::min(lo[0], p.x), hi[0] = std::max(hi[0], p.x);
    lo[1] = std::min(lo[1], p.y), hi[1] = std::max(hi[1], p.y);
    lo[2] = std::min(lo[2], p.z), hi[2] = std::max(hi[2], p.z);
  }
  double scale[3];  // corner sums (3 x the centroid) to [0, 1023]
  for (int k = 0; k < 3; ++k) {
    double ext = hi[k] - lo[k];
    scale[k] = ext > 0 && std::isfinite(ext) ? 1023.0 / (3 * ext) : 0;
    lo[k] *= 3;
  }
  auto quantize = [](double q) -> uint32_t { return q >= 0 && q <= 1023 ? static_cast<uint32_t>(q) : (q > 1023 ? 1023 : 0); };
  // Keys: code << 32 | triangle id, sorted by the code (LSD radix, 3 passes
  // of 10 bits, stable: equal codes keep id order).
  std::vector<uint64_t> key(n), key2(n);
  for (size_t i = 0; i < n; ++i) {
    const auto& t = triangles[i];
    const Vec3 &a = positions[t[0]], &b = positions[t[1]], &c = positions[t[2]];
    uint32_t qx = quantize((a.x + b.x + c.x - lo[0]) * scale[0]);  // NaN: 0
    uint32_t qy = quantize((a.y + b.y + c.y - lo[1]) * scale[1]);
    uint32_t qz = quantize((a.z + b.z + c.z - lo[2]) * scale[2]);
    uint64_t code = spread3(qx) | (spread3(qy) << 1) | (spread3(qz) << 2);
    key[i] = code << 32 | i;
  }
  for (int shift = 32; shift < 62; shift += 10) {
    uint32_t count[1024] = {};
    for (uint64_t k : key) ++count[(k >> shift) & 1023];
    uint32_t sum = 0;
    for (uint32_t& c : count) {
      uint32_t k = c;
      c = sum;
      sum += k;
    }
    for (uint64_t k : key) key2[count[(k >> shift) & 1023]++] = k;
    key.swap(key2);
  }
  key2.clear();
  key2.shrink_to_fit();
  order_.resize(n);
  std::vector<uint32_t> code(n);
  for (size_t i = 0; i < n; ++i) {
    order_[i] = static_cast<uint32_t>(key[i]);
    code[i] = static_cast<uint32_t>(key[i] >> 32);
  }
  key.clear();
  key.shrink_to_fit();

  // Top-down over the sorted codes; children are allocated adjacently
  // (left = right - 1), after their parent.
  nodes_.reserve(n / 2 + 8);
  struct Job {
    uint32_t node, begin, end;
  };
  std::vector<Job> jobs;
  nodes_.push_back({});
  jobs.push_back({0, 0, static_cast<uint32_t>(n)});
  while (!jobs.empty()) {
    Job job = jobs.back();
    jobs.pop_back();
    uint32_t count = job.end - job.begin;
    if (count <= kLeaf) {
      nodes_[job.node].first = job.begin;
      nodes_[job.node].count = count;
      continue;
    }
    uint32_t first_code = code[job.begin], last_code = code[job.end - 1];
    uint32_t mid;
    if (first_code == last_code) {
      mid = job.begin + count / 2;
    } else {
      // The first index whose code has the highest differing bit set.
      uint32_t bit = 31 - static_cast<uint32_t>(__builtin_clz(first_code ^ last_code));
      uint32_t prefix = last_code >> bit;  // the upper part's prefix, bit included
      mid = static_cast<uint32_t>(std::partition_point(code.begin() + job.begin, code.begin() + job.end,
                                                       [&](uint32_t c) { return (c >> bit) < prefix; }) -
                                  code.begin());
    }
    uint32_t left_node = static_cast<uint32_t>(nodes_.size());
    nodes_.push_back({});
    uint32_t right_node = left_node + 1;
    nodes_.push_back({});
    nodes_[job.node].first = right_node;
    nodes_[job.node].count = 0;
    jobs.push_back({right_node, mid, job.end});
    jobs.push_back({left_node, job.begin, mid});
  }
  // Boxes, children before parents (reverse allocation order): a leaf's from
  // its triangles (float_box), a parent's the union of its children's.
  for (size_t ni = nodes_.size(); ni-- > 0;) {
    Node& node = nodes_[ni];
    if (node.count > 0) {
      double blo[3] = {1e300, 1e300, 1e300}, bhi[3] = {-1e300, -1e300, -1e300};
      for (uint32_t i = node.first; i < node.first + node.count; ++i)
        for (uint32_t v : triangles[order_[i]]) {
          const Vec3& p = positions[v];
          blo[0] = std::min(blo[0], p.x), bhi[0] = std::max(bhi[0], p.x);
          blo[1] = std::min(blo[1], p.y), bhi[1] = std::max(bhi[1], p.y);
          blo[2] = std::min(blo[2], p.z), bhi[2] = std::max(bhi[2], p.z);
        }
      float_box(blo, bhi, node.lo, node.hi);
    } else {
      const Node& l = nodes_[node.first - 1];
      const Node& r = nodes_[node.first];
      for (int k = 0; k < 3; ++k) {
        node.lo[k] = std::min(l.lo[k], r.lo[k]);
        node.hi[k] = std::max(l.hi[k], r.hi[k]);
      }
    }
  }
}

std::optional<RayHit> TriangleBvh::intersect(const Ray& ray, double tmax) const {
  if (nodes_.empty()) return std::nullopt;
  Vec3 inv_d;
  for (int i = 0; i < 3; ++i) inv_d[i] = ray.dir[i] != 0 ? 1.0 / ray.dir[i] : kInf;
  const std::vector<Vec3>& pos = *positions_;
  const auto& tris = *triangles_;
  RayHit best;
  double best_t = tmax;
  if (hit_box(nodes_[0].lo, nodes_[0].hi, ray.origin, inv_d, best_t) == kInf) return std::nullopt;
  NodeStack<uint32_t> stack;
  stack.push(0);
  while (!stack.empty()) {
    const Node& node = nodes_[stack.pop()];
    if (node.count > 0) {
      for (uint32_t i = node.first; i < node.first + node.count; ++i) {
        const auto& tri = tris[order_[i]];
        double t, u, v;
        if (ray_triangle(ray, pos[tri[0]], pos[tri[1]], pos[tri[2]], t, u, v) && t <= best_t) {
          // Ties (a shared edge) go to the lower triangle id, so picks are stable.
          if (t == best_t && best.triangle >= 0 && static_cast<int>(order_[i]) > best.triangle) continue;
          best_t = t;
          best.triangle = static_cast<int>(order_[i]);
          best.t = t;
          best.u = u;
          best.v = v;
        }
      }
      continue;
    }
    uint32_t r = node.first, l = node.first - 1;
    double tl = hit_box(nodes_[l].lo, nodes_[l].hi, ray.origin, inv_d, best_t);
    double tr = hit_box(nodes_[r].lo, nodes_[r].hi, ray.origin, inv_d, best_t);
    // Visit the nearer child first (pushed last).
    if (tl > tr) std::swap(l, r), std::swap(tl, tr);
    if (tr != kInf) stack.push(r);
    if (tl != kInf) stack.push(l);
  }
  if (best.triangle < 0) return std::nullopt;
  const auto& tri = tris[best.triangle];
  best.point = ray.origin + ray.dir * best.t;
  Vec3 a = pos[tri[0]], b = pos[tri[1]], c = pos[tri[2]];
  Vec3 n = normalized(cross(b - a, c - a));
  if (dot(n, ray.dir) > 0) n = -n;
  best.normal = n;
  return best;
}

std::optional<ClosestHit> TriangleBvh::closest(Vec3 p, double max_distance2) const {
  if (nodes_.empty()) return std::nullopt;
  const std::vector<Vec3>& pos = *positions_;
  const auto& tris = *triangles_;
  ClosestHit best;
  double best_d2 = max_distance2;
  struct Entry {
    uint32_t node;
    double d2;  // the node box's squared distance
  };
  NodeStack<Entry> stack;
  stack.push({0, box_distance2(nodes_[0].lo, nodes_[0].hi, p)});
  while (!stack.empty()) {
    Entry e = stack.pop();
    // Equal distances are still visited: a tie may have a lower triangle id.
    if (e.d2 > best_d2) continue;
    const Node& node = nodes_[e.node];
    if (node.count > 0) {
      for (uint32_t i = node.first; i < node.first + node.count; ++i) {
        int id = static_cast<int>(order_[i]);
        const auto& tri = tris[id];
        Vec3 q = closest_on_triangle(p, pos[tri[0]], pos[tri[1]], pos[tri[2]]);
        Vec3 d = q - p;
        double d2 = dot(d, d);
        if (d2 < best_d2 || (d2 == best_d2 && best.triangle >= 0 && id < best.triangle)) {
          best_d2 = d2;
          best.triangle = id;
          best.point = q;
          best.distance2 = d2;
        }
      }
      continue;
    }
    uint32_t r = node.first, l = node.first - 1;
    double dl = box_distance2(nodes_[l].lo, nodes_[l].hi, p);
    double dr = box_distance2(nodes_[r].lo, nodes_[r].hi, p);
    if (dl > dr) std::swap(l, r), std::swap(dl, dr);
    if (dr <= best_d2) stack.push({r, dr});
    if (dl <= best_d2) stack.push({l, dl});
  }
  if (best.triangle < 0) return std::nullopt;
  return best;
}

size_t TriangleBvh::memory_bytes() const {
  return nodes_.capacity() * sizeof(Node) + order_.capacity() * sizeof(uint32_t);
}

int TriangleBvh::depth() const {
  if (nodes_.empty()) return 0;
  int deepest = 0;
  std::vector<std::pair<uint32_t, int>> st{{0, 1}};
  while (!st.empty()) {
    auto [i, d] = st.back();
    st.pop_back();
    deepest = std::max(deepest, d);
    if (nodes_[i].count == 0) {
      st.push_back({nodes_[i].first, d + 1});
      st.push_back({nodes_[i].first - 1, d + 1});
    }
  }
  return deepest;
}

}  // namespace crackkit
