// The interfaces between pieces: which cap triangle of a piece lies on a cap
// triangle of another (the two sides of one wall), and the area they share:
// the bond graph of FractureResult::adjacency.
#include "fracture_detail.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>
#include <unordered_map>

#include "crackkit/geometry.hpp"

namespace crackkit::fracture_detail {

CapMatch match_caps(const std::vector<Work>& ws) {
  CapMatch cm;
  cm.other.resize(ws.size());
  Bounds all;
  size_t ncap = 0;
  for (const Work& w : ws) {
    for (size_t t = 0; t < w.geo.tris.size(); ++t) {
      if (!w.cap[t]) continue;
      ++ncap;
      for (int k = 0; k < 3; ++k) {
        Vec3 p = w.geo.points[w.geo.tris[t][k]];
        for (int a = 0; a < 3; ++a) all.lo[a] = std::min(all.lo[a], p[a]), all.hi[a] = std::max(all.hi[a], p[a]);
      }
    }
  }
  for (size_t i = 0; i < ws.size(); ++i) cm.other[i].assign(ws[i].geo.tris.size(), -1);
  if (ncap == 0) return cm;
  // First the caps whose twin on the other side is the same triangle (same
  // corner positions, reversed), as the one-pass split makes them: sorted by
  // a hash of the corner positions, checked exactly.
  {
    struct Cap {
      uint64_t hash;
      int piece;
      uint32_t tri;
      bool operator<(const Cap& o) const { return std::tie(hash, piece, tri) < std::tie(o.hash, o.piece, o.tri); }
    };
    auto corners = [&](int i, uint32_t t) {
      const GeoMesh& g = ws[i].geo;
      std::array<Vec3, 3> c{g.points[g.tris[t][0]], g.points[g.tris[t][1]], g.points[g.tris[t][2]]};
      auto lt = [](const Vec3& p, const Vec3& q) { return std::tie(p.x, p.y, p.z) < std::tie(q.x, q.y, q.z); };
      if (lt(c[1], c[0])) std::swap(c[0], c[1]);  // three compare-and-swaps sort three
      if (lt(c[2], c[1])) std::swap(c[1], c[2]);
      if (lt(c[1], c[0])) std::swap(c[0], c[1]);
      return c;
    };
    std::vector<Cap> caps;
    caps.reserve(ncap);
    PosHash ph;
    for (size_t i = 0; i < ws.size(); ++i)
      for (uint32_t t = 0; t < ws[i].geo.tris.size(); ++t) {
        if (!ws[i].cap[t]) continue;
        auto c = corners(static_cast<int>(i), t);
        uint64_t h = ph(c[0]) * 0x9E3779B97F4A7C15ULL ^ ph(c[1]) * 0xC2B2AE3D27D4EB4FULL ^ ph(c[2]);
        caps.push_back({h, static_cast<int>(i), t});
      }
    std::sort(caps.begin(), caps.end());
    size_t unmatched = 0;
    for (size_t a = 0; a < caps.size();) {
      size_t b = a;
      while (b < caps.size() && caps[b].hash == caps[a].hash) ++b;
      for (size_t x = a; x < b; ++x)
        for (size_t y = x + 1; y < b; ++y) {
          const Cap &p = caps[x], &q = caps[y];
          if (p.piece == q.piece || cm.other[p.piece][p.tri] >= 0 || cm.other[q.piece][q.tri] >= 0) continue;
          if (corners(p.piece, p.tri) != corners(q.piece, q.tri)) continue;
          const GeoMesh& g = ws[p.piece].geo;
          double area = 0.5 * length(tri_normal_raw(g.points[g.tris[p.tri][0]], g.points[g.tris[p.tri][1]],
                                                    g.points[g.tris[p.tri][2]]));
          cm.other[p.piece][p.tri] = q.piece;
          cm.other[q.piece][q.tri] = p.piece;
          cm.area[{std::min(p.piece, q.piece), std::max(p.piece, q.piece)}] += area;
        }
      for (size_t x = a; x < b; ++x) unmatched += cm.other[caps[x].piece][caps[x].tri] < 0;
      a = b;
    }
    if (unmatched == 0) return cm;
  }
  double size = std::max(max_extent(all), 1e-300);
  double cell = size / std::max(1.0, std::cbrt(static_cast<double>(ncap)) * 2);
  auto cell_of = [&](double v, int a) { return static_cast<int64_t>(std::floor((v - all.lo[a]) / cell)); };
  auto key = [](int64_t x, int64_t y, int64_t z) {
    return static_cast<uint64_t>((x * 73856093) ^ (y * 19349663) ^ (z * 83492791));
  };
  std::unordered_map<uint64_t, std::vector<std::pair<int, uint32_t>>> grid;
  for (size_t i = 0; i < ws.size(); ++i) {
    const GeoMesh& g = ws[i].geo;
    for (uint32_t t = 0; t < g.tris.size(); ++t) {
      if (!ws[i].cap[t]) continue;
      int64_t lo[3], hi[3];
      for (int a = 0; a < 3; ++a) {
        double mn = 1e300, mx = -1e300;
        for (int k = 0; k < 3; ++k) mn = std::min(mn, g.points[g.tris[t][k]][a]), mx = std::max(mx, g.points[g.tris[t][k]][a]);
        lo[a] = cell_of(mn, a), hi[a] = cell_of(mx, a);
      }
      // Huge triangles: cap the cells visited (they are then found from the
      // other side, whose triangles are smaller, or through a coarser cell).
      int64_t cells = (hi[0] - lo[0] + 1) * (hi[1] - lo[1] + 1) * (hi[2] - lo[2] + 1);
      if (cells > 4096) continue;
      for (int64_t x = lo[0]; x <= hi[0]; ++x)
        for (int64_t y = lo[1]; y <= hi[1]; ++y)
          for (int64_t z = lo[2]; z <= hi[2]; ++z) grid[key(x, y, z)].push_back({static_cast<int>(i), t});
    }
  }
  double tol = 1e-9 * size;
  for (size_t i = 0; i < ws.size(); ++i) {
    const GeoMesh& g = ws[i].geo;
    for (uint32_t t = 0; t < g.tris.size(); ++t) {
      if (!ws[i].cap[t] || cm.other[i][t] >= 0) continue;  // matched above
      Vec3 a = g.points[g.tris[t][0]], b = g.points[g.tris[t][1]], c = g.points[g.tris[t][2]];
      Vec3 cen = (a + b + c) / 3;
      Vec3 n = tri_normal_raw(a, b, c);
      double area = 0.5 * length(n);
      n = normalized(n);
      auto it = grid.find(key(cell_of(cen.x, 0), cell_of(cen.y, 1), cell_of(cen.z, 2)));
      if (it == grid.end()) continue;
      for (auto [j, u] : it->second) {
        if (j == static_cast<int>(i)) continue;
        const GeoMesh& h = ws[j].geo;
        Vec3 p = h.points[h.tris[u][0]], q = h.points[h.tris[u][1]], r = h.points[h.tris[u][2]];
        Vec3 m = normalized(tri_normal_raw(p, q, r));
        if (dot(m, n) > -0.999) continue;             // not opposite sides of one wall
        if (std::abs(dot(cen - p, m)) > tol) continue;  // not coplanar
        Vec3 l = barycentric(cen, p, q, r);
        if (l.x < -1e-9 || l.y < -1e-9 || l.z < -1e-9) continue;
        cm.other[i][t] = j;
        int a = std::min(static_cast<int>(i), j), b = std::max(static_cast<int>(i), j);
        cm.area[{a, b}] += area / 2;  // each side adds half
        break;
      }
    }
  }
  return cm;
}

}  // namespace crackkit::fracture_detail
