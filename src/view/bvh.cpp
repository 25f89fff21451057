// Binned-SAH bounding volume hierarchy for ray picking (view_bvh.hpp).
#include <algorithm>
#include <cmath>
#include <limits>

#include "crackkit/view_bvh.hpp"

namespace crackkit::view {

bool ray_triangle(const Ray& r, Vec3 a, Vec3 b, Vec3 c, double& t, double& u, double& v) {
  Vec3 e1 = b - a, e2 = c - a;
  Vec3 p = cross(r.dir, e2);
  double det = dot(e1, p);
  if (std::abs(det) < 1e-300) return false;
  double inv = 1.0 / det;
  Vec3 s = r.origin - a;
  u = dot(s, p) * inv;
  if (u < 0 || u > 1) return false;
  Vec3 q = cross(s, e1);
  v = dot(r.dir, q) * inv;
  if (v < 0 || u + v > 1) return false;
  t = dot(e2, q) * inv;
  return t > 0;
}

namespace {

struct Box {
  Vec3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  void add(Vec3 p) {
    for (int i = 0; i < 3; ++i) {
      lo[i] = std::min(lo[i], p[i]);
      hi[i] = std::max(hi[i], p[i]);
    }
  }
  void add(const Box& b) {
    add(b.lo);
    add(b.hi);
  }
  double area() const {
    if (lo.x > hi.x) return 0;
    Vec3 d = hi - lo;
    return 2 * (d.x * d.y + d.y * d.z + d.z * d.x);
  }
};

// Slab test against a node box; returns entry distance or +inf on a miss.
inline double hit_box(const std::array<float, 3>& lo, const std::array<float, 3>& hi, const Vec3& o,
                      const Vec3& inv_d, double tmax) {
  double t0 = 0, t1 = tmax;
  for (int i = 0; i < 3; ++i) {
    double a = (lo[i] - o[i]) * inv_d[i], b = (hi[i] - o[i]) * inv_d[i];
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
    if (t0 > t1) return std::numeric_limits<double>::infinity();
  }
  return t0;
}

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
  nodes_.reserve(2 * n / 2 + 1);

  // Iterative build: each job is a range of order_ and the node to fill.
  struct Job {
    uint32_t node, begin, end;
  };
  std::vector<Job> jobs;
  nodes_.push_back({});
  jobs.push_back({0, 0, static_cast<uint32_t>(n)});
  constexpr int kBins = 12;
  auto to_f = [](const Vec3& v) {
    return std::array<float, 3>{static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z)};
  };
  while (!jobs.empty()) {
    Job job = jobs.back();
    jobs.pop_back();
    Box box, cbox;
    for (uint32_t i = job.begin; i < job.end; ++i) {
      box.add(boxes[order_[i]]);
      cbox.add(centres[order_[i]]);
    }
    // Round outward so float boxes still contain the double triangles.
    auto lo = to_f(box.lo), hi = to_f(box.hi);
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::nextafter(lo[k], -std::numeric_limits<float>::infinity());
      hi[k] = std::nextafter(hi[k], std::numeric_limits<float>::infinity());
    }
    nodes_[job.node].lo = lo;
    nodes_[job.node].hi = hi;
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
    if (ext[axis] <= 0) {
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
    double best = std::numeric_limits<double>::infinity();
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
    uint32_t left_node = static_cast<uint32_t>(nodes_.size());
    nodes_.push_back({});
    uint32_t right_node = static_cast<uint32_t>(nodes_.size());
    nodes_.push_back({});
    nodes_[job.node].first = right_node;
    nodes_[job.node].count = 0;
    // Children are allocated adjacently: left = right - 1 is implied below.
    (void)left_node;
    jobs.push_back({right_node, mid, job.end});
    jobs.push_back({left_node, job.begin, mid});
  }
}

std::optional<RayHit> TriangleBvh::intersect(const Ray& ray, double tmax) const {
  if (nodes_.empty()) return std::nullopt;
  Vec3 inv_d;
  for (int i = 0; i < 3; ++i) inv_d[i] = ray.dir[i] != 0 ? 1.0 / ray.dir[i] : 1e300;
  RayHit best;
  double best_t = tmax;
  uint32_t stack[128];
  int sp = 0;
  if (hit_box(nodes_[0].lo, nodes_[0].hi, ray.origin, inv_d, best_t) == std::numeric_limits<double>::infinity())
    return std::nullopt;
  stack[sp++] = 0;
  while (sp > 0) {
    const Node& node = nodes_[stack[--sp]];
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
    if (tr != std::numeric_limits<double>::infinity() && sp < 128) stack[sp++] = r;
    if (tl != std::numeric_limits<double>::infinity() && sp < 128) stack[sp++] = l;
  }
  if (best.triangle < 0) return std::nullopt;
  const Tri& tri = tris_[best.triangle];
  best.point = ray.origin + ray.dir * best.t;
  Vec3 n = normalized(cross(tri.b - tri.a, tri.c - tri.a));
  if (dot(n, ray.dir) > 0) n = -n;
  best.normal = n;
  return best;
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

}  // namespace crackkit::view
