// Binned-SAH bounding volume hierarchy: ray and closest-point queries (bvh.hpp).
#include "crackkit/bvh.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <limits>
#include <utility>

namespace crackkit {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Box {
  Vec3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  void add(Vec3 p) {
    for (int i = 0; i < 3; ++i) {
      lo[i] = std::min(lo[i], p[i]);
      hi[i] = std::max(hi[i], p[i]);
    }
  }
  void add(const Box& b) {
    if (b.lo.x > b.hi.x) return;  // empty: its sentinel corners are no points
    add(b.lo);
    add(b.hi);
  }
  double area() const {
    if (lo.x > hi.x) return 0;
    Vec3 d = hi - lo;
    return 2 * (d.x * d.y + d.y * d.z + d.z * d.x);
  }
};

// The largest float <= x (-inf below the float range) and the smallest >= x.
float float_down(double x) {
  if (x > FLT_MAX) return FLT_MAX;
  if (x < -FLT_MAX) return -std::numeric_limits<float>::infinity();
  float f = static_cast<float>(x);
  return f > x ? std::nextafter(f, -std::numeric_limits<float>::infinity()) : f;
}
float float_up(double x) {
  if (x < -FLT_MAX) return -FLT_MAX;
  if (x > FLT_MAX) return std::numeric_limits<float>::infinity();
  float f = static_cast<float>(x);
  return f < x ? std::nextafter(f, std::numeric_limits<float>::infinity()) : f;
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

void TriangleBvh::build(const std::vector<Vec3>& positions, const std::vector<std::array<uint32_t, 3>>& triangles) {
  nodes_.clear();
  order_.clear();
  tris_.clear();
  const size_t n = triangles.size();
  if (n == 0) return;
  tris_.reserve(n);
  std::vector<Box> boxes(n);
  std::vector<Vec3> centres(n);
  for (size_t i = 0; i < n; ++i) {
    const auto& t = triangles[i];
    Tri tri{positions[t[0]], positions[t[1]], positions[t[2]]};
    tris_.push_back(tri);
    boxes[i].add(tri.a);
    boxes[i].add(tri.b);
    boxes[i].add(tri.c);
    centres[i] = (tri.a + tri.b + tri.c) / 3.0;
  }
  order_.resize(n);
  for (size_t i = 0; i < n; ++i) order_[i] = static_cast<uint32_t>(i);
  nodes_.reserve(n + 1);

  // Iterative build: each job is a range of order_ and the node to fill.
  struct Job {
    uint32_t node, begin, end;
  };
  std::vector<Job> jobs;
  nodes_.push_back({});
  jobs.push_back({0, 0, static_cast<uint32_t>(n)});
  constexpr int kBins = 12;
  while (!jobs.empty()) {
    Job job = jobs.back();
    jobs.pop_back();
    Box box, cbox;
    for (uint32_t i = job.begin; i < job.end; ++i) {
      box.add(boxes[order_[i]]);
      cbox.add(centres[order_[i]]);
    }
    // Widen by far more than the rounding error of a point computed on one of
    // the box's triangles (closest_on_triangle, a ray hit), then round outward
    // to float, so the box holds every such point.
    double mag = 0;
    for (int k = 0; k < 3; ++k) mag = std::max({mag, std::abs(box.lo[k]), std::abs(box.hi[k])});
    double margin = 1e-12 * mag;
    for (int k = 0; k < 3; ++k) {
      nodes_[job.node].lo[k] = float_down(box.lo[k] - margin);
      nodes_[job.node].hi[k] = float_up(box.hi[k] + margin);
    }
    uint32_t count = job.end - job.begin;
    auto make_leaf = [&] {
      nodes_[job.node].first = job.begin;
      nodes_[job.node].count = count;
    };
    if (count <= 4) {
      make_leaf();
      continue;
    }
    // Binned SAH over the widest centroid axis.
    int axis = 0;
    Vec3 ext = cbox.hi - cbox.lo;
    if (ext.y > ext[axis]) axis = 1;
    if (ext.z > ext[axis]) axis = 2;
    if (!(ext[axis] > 0)) {
      make_leaf();  // all centroids coincide: nothing to split on
      continue;
    }
    Box bin_box[kBins];
    uint32_t bin_n[kBins] = {};
    double scale = kBins / ext[axis];
    auto bin_of = [&](uint32_t id) {
      int b = static_cast<int>((centres[id][axis] - cbox.lo[axis]) * scale);
      return std::clamp(b, 0, kBins - 1);
    };
    for (uint32_t i = job.begin; i < job.end; ++i) {
      int b = bin_of(order_[i]);
      bin_box[b].add(boxes[order_[i]]);
      ++bin_n[b];
    }
    double right_area[kBins];
    uint32_t right_n[kBins];
    Box acc;
    uint32_t accn = 0;
    for (int b = kBins - 1; b > 0; --b) {
      acc.add(bin_box[b]);
      accn += bin_n[b];
      right_area[b] = acc.area();
      right_n[b] = accn;
    }
    double best = kInf;
    int best_split = -1;
    Box left;
    uint32_t leftn = 0;
    for (int b = 1; b < kBins; ++b) {
      left.add(bin_box[b - 1]);
      leftn += bin_n[b - 1];
      if (leftn == 0 || right_n[b] == 0) continue;
      double cost = left.area() * leftn + right_area[b] * right_n[b];
      if (cost < best) best = cost, best_split = b;
    }
    uint32_t mid;
    if (best_split < 0) {
      mid = job.begin + count / 2;  // degenerate binning: median split
      std::nth_element(order_.begin() + job.begin, order_.begin() + mid, order_.begin() + job.end,
                       [&](uint32_t a, uint32_t b) { return centres[a][axis] < centres[b][axis]; });
    } else {
      auto it = std::partition(order_.begin() + job.begin, order_.begin() + job.end,
                               [&](uint32_t id) { return bin_of(id) < best_split; });
      mid = static_cast<uint32_t>(it - order_.begin());
    }
    // Children are allocated adjacently: left = right - 1.
    uint32_t left_node = static_cast<uint32_t>(nodes_.size());
    nodes_.push_back({});
    uint32_t right_node = static_cast<uint32_t>(nodes_.size());
    nodes_.push_back({});
    nodes_[job.node].first = right_node;
    nodes_[job.node].count = 0;
    jobs.push_back({right_node, mid, job.end});
    jobs.push_back({left_node, job.begin, mid});
  }
}

std::optional<RayHit> TriangleBvh::intersect(const Ray& ray, double tmax) const {
  if (nodes_.empty()) return std::nullopt;
  Vec3 inv_d;
  for (int i = 0; i < 3; ++i) inv_d[i] = ray.dir[i] != 0 ? 1.0 / ray.dir[i] : kInf;
  RayHit best;
  double best_t = tmax;
  if (hit_box(nodes_[0].lo, nodes_[0].hi, ray.origin, inv_d, best_t) == kInf) return std::nullopt;
  NodeStack<uint32_t> stack;
  stack.push(0);
  while (!stack.empty()) {
    const Node& node = nodes_[stack.pop()];
    if (node.count > 0) {
      for (uint32_t i = node.first; i < node.first + node.count; ++i) {
        const Tri& tri = tris_[order_[i]];
        double t, u, v;
        if (ray_triangle(ray, tri.a, tri.b, tri.c, t, u, v) && t <= best_t) {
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
  const Tri& tri = tris_[best.triangle];
  best.point = ray.origin + ray.dir * best.t;
  Vec3 n = normalized(cross(tri.b - tri.a, tri.c - tri.a));
  if (dot(n, ray.dir) > 0) n = -n;
  best.normal = n;
  return best;
}

std::optional<ClosestHit> TriangleBvh::closest(Vec3 p, double max_distance2) const {
  if (nodes_.empty()) return std::nullopt;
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
        const Tri& tri = tris_[id];
        Vec3 q = closest_on_triangle(p, tri.a, tri.b, tri.c);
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
  return nodes_.capacity() * sizeof(Node) + order_.capacity() * sizeof(uint32_t) + tris_.capacity() * sizeof(Tri);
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
