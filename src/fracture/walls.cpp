// The pattern's walls (FracturePattern): every distinct triangle of its
// volumes once with the cells on its two sides, checked to tile a closed
// region, with their planar facets; placed in world space per crack (and as
// separate volumes for the reference split and the naive baseline); the
// small moves off a special position.
#include "fracture_detail.hpp"

#include <algorithm>
#include <unordered_map>

#include "crackkit/error.hpp"

namespace crackkit::fracture_detail {

Walls wall_topology(const Pattern& pattern) {
  Walls w;
  w.cell_count = static_cast<int>(pattern.volumes.size());
  std::unordered_map<Vec3, uint32_t, PosHash> at;
  struct TriHash {
    size_t operator()(const std::array<uint32_t, 3>& k) const {
      uint64_t h = (static_cast<uint64_t>(k[0]) * 0x9E3779B97F4A7C15ULL) ^ (static_cast<uint64_t>(k[1]) << 21) ^
                   (static_cast<uint64_t>(k[2]) * 0xC2B2AE3D27D4EB4FULL);
      return static_cast<size_t>(h ^ (h >> 29));
    }
  };
  std::unordered_map<std::array<uint32_t, 3>, uint32_t, TriHash> seen;
  const std::string not_tiling = "the crack volumes do not tile a closed region (their shared walls differ)";
  for (size_t v = 0; v < pattern.volumes.size(); ++v) {
    const Mesh& m = pattern.volumes[v].mesh;
    std::vector<uint32_t> id(m.positions.size());
    for (size_t i = 0; i < m.positions.size(); ++i) {
      auto [it, fresh] = at.try_emplace(m.positions[i], static_cast<uint32_t>(w.mesh.points.size()));
      if (fresh) w.mesh.points.push_back(m.positions[i]);
      id[i] = it->second;
    }
    for (const auto& t : m.triangles) {
      std::array<uint32_t, 3> tri{id[t[0]], id[t[1]], id[t[2]]};
      if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2])
        fail_input(pattern.path, "crack volume " + std::to_string(pattern.volumes[v].id) + " has a degenerate triangle");
      std::array<uint32_t, 3> key = tri;
      std::sort(key.begin(), key.end());
      auto [it, fresh] = seen.try_emplace(key, static_cast<uint32_t>(w.mesh.tris.size()));
      if (fresh) {
        w.mesh.tris.push_back(tri);
        w.cells.push_back({static_cast<int>(v), -1});
        continue;
      }
      // The other side of a wall: the same corners in the opposite order, another volume.
      auto& c = w.cells[it->second];
      const auto& o = w.mesh.tris[it->second];
      bool opposite = (o[0] == tri[0] && o[1] == tri[2] && o[2] == tri[1]) ||
                      (o[0] == tri[1] && o[1] == tri[0] && o[2] == tri[2]) ||
                      (o[0] == tri[2] && o[1] == tri[1] && o[2] == tri[0]);
      if (c[1] != -1 || c[0] == static_cast<int>(v) || !opposite) fail_input(pattern.path, not_tiling);
      c[1] = static_cast<int>(v);
    }
  }
  GeoMesh hull;  // indices are all topology() reads
  for (size_t t = 0; t < w.mesh.tris.size(); ++t)
    if (w.cells[t][1] < 0) hull.tris.push_back(w.mesh.tris[t]);
  if (topology(hull) != Topo::Closed) fail_input(pattern.path, not_tiling);
  find_facets(w);
  return w;
}

Walls place_walls(const Walls& topology, const Placement& pl, Bounds& box) {
  Walls w;
  w.cell_count = topology.cell_count;
  w.cells = topology.cells;
  w.facets = topology.facets;
  w.mesh.tris = topology.mesh.tris;
  w.mesh.points.reserve(topology.mesh.points.size());
  for (const Vec3& q : topology.mesh.points) {
    Vec3 p = pl.to_world(q);
    w.mesh.points.push_back(p);
    for (int k = 0; k < 3; ++k) box.lo[k] = std::min(box.lo[k], p[k]), box.hi[k] = std::max(box.hi[k], p[k]);
  }
  return w;
}

std::vector<SplitVolume> place_volumes(const Walls& topology, const Placement& pl, Bounds& box) {
  Walls walls = place_walls(topology, pl, box);
  std::vector<SplitVolume> vols(static_cast<size_t>(walls.cell_count) + 1);
  std::vector<std::vector<uint32_t>> local(vols.size(), std::vector<uint32_t>(walls.mesh.points.size(), UINT32_MAX));
  auto add = [&](size_t v, std::array<uint32_t, 3> t) {
    GeoMesh& g = vols[v].mesh;
    for (uint32_t& i : t) {
      if (local[v][i] == UINT32_MAX) {
        local[v][i] = static_cast<uint32_t>(g.points.size());
        g.points.push_back(walls.mesh.points[i]);
      }
      i = local[v][i];
    }
    g.tris.push_back(t);
  };
  // Each volume's triangles in its own order: the walls, then the other side of the shared ones.
  const size_t hull = static_cast<size_t>(walls.cell_count);
  for (size_t w = 0; w < walls.mesh.tris.size(); ++w) {
    const auto& t = walls.mesh.tris[w];
    add(static_cast<size_t>(walls.cells[w][0]), t);
    int front = walls.cells[w][1];
    add(front < 0 ? hull : static_cast<size_t>(front), {t[0], t[2], t[1]});
  }
  vols[hull].keep_inside = false;
  // The hull keeps the walls' outward orientation (the corefine split flips its caps).
  for (auto& t : vols[hull].mesh.tris) std::swap(t[1], t[2]);
  return vols;
}

Placement nudged(const Placement& pl, int k) {
  if (k == 0) return pl;
  static const Vec3 dirs[4] = {{0.5377, 0.8231, 0.1823}, {-0.7071, 0.3162, 0.6325}, {0.2673, -0.5345, 0.8018},
                               {-0.4472, -0.8944, 0.0123}};
  Placement p = pl;
  p.origin = pl.origin + normalized(dirs[(k - 1) % 4]) * (pl.scale_xy * 1e-6 * k);
  return p;
}

}  // namespace crackkit::fracture_detail

namespace crackkit {

using namespace fracture_detail;

FracturePattern::FracturePattern(const Pattern& pattern) {
  if (pattern.volumes.empty()) fail_input(pattern.path, "the pattern has no volumes");
  auto d = std::make_shared<Data>();
  d->pattern = &pattern;
  d->walls = wall_topology(pattern);
  data_ = std::move(d);
}

const Pattern& FracturePattern::pattern() const { return *data_->pattern; }

}  // namespace crackkit
