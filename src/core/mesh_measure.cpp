// Geometry measures: volume, area, bounds, closed-manifold check.
#include <algorithm>
#include <map>
#include <unordered_map>

#include "crackkit/mesh.hpp"

namespace crackkit {

namespace {

// Ids of positions after welding exactly equal coordinates (attribute seams
// split vertices; they are still one point of the surface).
std::vector<uint32_t> weld(const Mesh& m, size_t& count) {
  std::map<std::array<double, 3>, uint32_t> ids;
  std::vector<uint32_t> out(m.positions.size());
  for (size_t i = 0; i < m.positions.size(); ++i) {
    const Vec3& p = m.positions[i];
    // +0.0 for -0.0, so the two zeros weld.
    std::array<double, 3> key{p.x + 0.0, p.y + 0.0, p.z + 0.0};
    auto it = ids.emplace(key, static_cast<uint32_t>(ids.size())).first;
    out[i] = it->second;
  }
  count = ids.size();
  return out;
}

}  // namespace

double signed_volume(const Mesh& m) {
  // Divergence theorem over the triangles, relative to the bounding box
  // centre so large offsets do not cancel catastrophically.
  Bounds b = bounds(m);
  if (b.empty()) return 0;
  Vec3 c = (b.lo + b.hi) * 0.5;
  double v = 0;
  for (const auto& t : m.triangles) {
    Vec3 a = m.positions[t[0]] - c, p = m.positions[t[1]] - c, q = m.positions[t[2]] - c;
    v += dot(a, cross(p, q));
  }
  return v / 6.0;
}

double surface_area(const Mesh& m) {
  double s = 0;
  for (const auto& t : m.triangles) {
    const Vec3 &a = m.positions[t[0]], &b = m.positions[t[1]], &c = m.positions[t[2]];
    s += 0.5 * length(cross(b - a, c - a));
  }
  return s;
}

Bounds bounds(const Mesh& m) {
  Bounds b;
  for (const Vec3& p : m.positions)
    for (int k = 0; k < 3; ++k) {
      b.lo[k] = std::min(b.lo[k], p[k]);
      b.hi[k] = std::max(b.hi[k], p[k]);
    }
  return b;
}

ManifoldReport check_manifold(const Mesh& m) {
  ManifoldReport r;
  std::vector<uint32_t> id = weld(m, r.welded_vertices);
  // Directed edge (a,b) -> number of triangles using it in that direction.
  std::unordered_map<uint64_t, uint32_t> directed;
  directed.reserve(m.triangles.size() * 3);
  auto key = [](uint32_t a, uint32_t b) { return (static_cast<uint64_t>(a) << 32) | b; };
  for (const auto& t : m.triangles) {
    uint32_t v[3] = {id[t[0]], id[t[1]], id[t[2]]};
    if (v[0] == v[1] || v[1] == v[2] || v[0] == v[2]) {
      ++r.degenerate_triangles;
      continue;
    }
    for (int k = 0; k < 3; ++k) ++directed[key(v[k], v[(k + 1) % 3])];
  }
  for (const auto& [k, n] : directed) {
    uint32_t a = static_cast<uint32_t>(k >> 32), b = static_cast<uint32_t>(k);
    auto rev = directed.find(key(b, a));
    uint32_t back = rev == directed.end() ? 0 : rev->second;
    // Count each undirected edge once, from its smaller end (or from the only
    // direction present).
    if (back > 0 && a > b) continue;
    ++r.edges;
    uint32_t uses = n + back;
    if (uses == 1) ++r.boundary_edges;
    else if (uses > 2) ++r.nonmanifold_edges;
    else if (n != 1 || back != 1) ++r.misoriented_edges;
  }
  return r;
}

std::string ManifoldReport::summary() const {
  return std::to_string(edges) + " edges, " + std::to_string(boundary_edges) + " boundary, " +
         std::to_string(nonmanifold_edges) + " non-manifold, " + std::to_string(misoriented_edges) +
         " misoriented, " + std::to_string(degenerate_triangles) + " degenerate triangles";
}

bool is_closed_manifold(const Mesh& m) { return check_manifold(m).closed_manifold(); }

long euler_characteristic(const Mesh& m) {
  ManifoldReport r = check_manifold(m);
  long faces = static_cast<long>(m.triangles.size() - r.degenerate_triangles);
  // Only vertices that some triangle uses count.
  size_t welded = 0;
  std::vector<uint32_t> id = weld(m, welded);
  std::vector<char> used(welded, 0);
  for (const auto& t : m.triangles)
    for (uint32_t v : t) used[id[v]] = 1;
  long v = static_cast<long>(std::count(used.begin(), used.end(), 1));
  return v - static_cast<long>(r.edges) + faces;
}

}  // namespace crackkit
