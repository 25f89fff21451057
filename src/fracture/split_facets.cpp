// Facets and cells for the one-pass split: planar facets grown over
// coplanar triangles (the walls' in pattern space, once per pattern; the cut
// target's per crack), and the cells of the parts no wall cuts: vertex-
// connected components, one ray each where no labelled vertex tells.
#include "split_detail.hpp"

#include "crackkit/geometry.hpp"

namespace crackkit::fracture_detail {

namespace {

// A fixed set of directions no mesh is likely to align with.
const Vec3 kRayDirs[4] = {{0.5773502691896258, 0.5773719, 0.5772986},
                          {-0.2672612419124244, 0.8017837257372732, 0.5345224838248488},
                          {0.7071067811865476, -0.0001234, -0.7071067811865475},
                          {-0.4082482904638631, -0.4082482904638630, 0.8164965809277260}};

bool near_border(double u, double v) { return u < 1e-9 || v < 1e-9 || u + v > 1 - 1e-9; }

// Per directed edge (a << 32 | b), sorted, with its triangle edge 3 t + k.
std::vector<std::pair<uint64_t, uint32_t>> half_edges(const GeoMesh& g) {
  std::vector<std::pair<uint64_t, uint32_t>> half;
  half.reserve(3 * g.tris.size());
  for (uint32_t t = 0; t < g.tris.size(); ++t)
    for (int k = 0; k < 3; ++k)
      half.emplace_back((static_cast<uint64_t>(g.tris[t][k]) << 32) | g.tris[t][(k + 1) % 3], 3 * t + k);
  std::sort(half.begin(), half.end());
  return half;
}

// Per triangle edge: the one triangle edge on it the other way when exactly
// two triangles hold it, and `join(t, k, u, j)` says so (the edge is t's
// corner k -> k+1, u's corner j -> j+1); else UINT32_MAX.
template <class Join>
std::vector<uint32_t> twins_where(const GeoMesh& g, Join&& join) {
  auto half = half_edges(g);
  std::vector<uint32_t> twin(half.size(), UINT32_MAX);
  auto count = [&](uint64_t key) {
    auto r = std::equal_range(half.begin(), half.end(), std::make_pair(key, 0u),
                              [](const auto& x, const auto& y) { return x.first < y.first; });
    return std::make_pair(r.first, r.second - r.first);
  };
  for (size_t i = 0; i < half.size(); ++i) {
    uint32_t a = static_cast<uint32_t>(half[i].first >> 32), b = static_cast<uint32_t>(half[i].first);
    auto [same, ns] = count(half[i].first);
    auto [other, no] = count((static_cast<uint64_t>(b) << 32) | a);
    if (ns != 1 || no != 1) continue;
    uint32_t tk = half[i].second, uj = other->second;
    if (join(tk / 3, static_cast<int>(tk % 3), uj / 3, static_cast<int>(uj % 3))) twin[tk] = uj;
  }
  return twin;
}

}  // namespace

void grow_facets(const GeoMesh& g, const std::vector<uint8_t>& member, const std::function<uint32_t(uint32_t)>& twin,
                 Facets& out) {
  out.list.clear();
  out.of.assign(g.tris.size(), UINT32_MAX);
  out.slot.resize(g.tris.size());
  std::vector<uint32_t> stamp(g.points.size(), UINT32_MAX);  // the facet a point is a corner of
  std::vector<uint32_t> queue;
  std::vector<uint32_t> joined;                // triangle edges inside the facet
  std::vector<std::array<uint32_t, 3>> bound;  // (from, to, 3 t + k)
  for (uint32_t t0 = 0; t0 < g.tris.size(); ++t0) {
    if (!member[t0] || out.of[t0] != UINT32_MAX) continue;
    const uint32_t id = static_cast<uint32_t>(out.list.size());
    Facets::Facet f;
    queue.assign(1, t0);
    joined.clear();
    out.of[t0] = id;
    for (uint32_t v : g.tris[t0]) stamp[v] = id;
    for (size_t qi = 0; qi < queue.size(); ++qi) {
      const uint32_t q = queue[qi];
      for (int k = 0; k < 3; ++k) {
        const uint32_t uj = twin(3 * q + static_cast<uint32_t>(k));
        if (uj == UINT32_MAX) continue;
        const uint32_t u = uj / 3, far = g.tris[u][(uj % 3 + 2) % 3];
        if (!member[u] || out.of[u] != UINT32_MAX || stamp[far] == id) continue;
        out.of[u] = id;
        stamp[far] = id;
        joined.push_back(3 * q + static_cast<uint32_t>(k));
        joined.push_back(uj);
        queue.push_back(u);
      }
    }
    std::sort(queue.begin(), queue.end());
    f.tris = queue;
    if (f.tris.size() == 1) {
      out.slot[t0] = {0, 1, 2};
      f.loop = {g.tris[t0][0], g.tris[t0][1], g.tris[t0][2]};
      out.list.push_back(std::move(f));
      continue;
    }
    std::sort(joined.begin(), joined.end());
    bound.clear();
    for (uint32_t t : f.tris) {
      out.slot[t] = {-1, -1, -1};
      for (uint32_t k = 0; k < 3; ++k)
        if (!std::binary_search(joined.begin(), joined.end(), 3 * t + k))
          bound.push_back({g.tris[t][k], g.tris[t][(k + 1) % 3], 3 * t + k});
    }
    std::sort(bound.begin(), bound.end());  // one edge from each corner: a simple loop
    const std::array<uint32_t, 3>* e = &bound[0];
    do {
      out.slot[(*e)[2] / 3][(*e)[2] % 3] = static_cast<int32_t>(f.loop.size());
      f.loop.push_back((*e)[0]);
      e = &*std::lower_bound(bound.begin(), bound.end(), std::array<uint32_t, 3>{(*e)[1], 0, 0});
    } while (e != &bound[0] && f.loop.size() <= bound.size());
    out.list.push_back(std::move(f));
  }
}

UnionFind components(const GeoMesh& g, const std::vector<char>& skip) {
  UnionFind sets(g.tris.size());
  std::vector<uint32_t> at(g.points.size(), kNone);
  for (uint32_t t = 0; t < g.tris.size(); ++t) {
    if (skip[t]) continue;
    for (uint32_t v : g.tris[t]) {
      if (at[v] == kNone) at[v] = t;
      else sets.unite(at[v], t);
    }
  }
  return sets;
}

int cell_at(const Walls& walls, Vec3 p) {
  const GeoMesh& g = walls.mesh;
  for (const Vec3& d : kRayDirs) {
    double best = 1e300;
    int bw = -1;
    bool clear = true;
    for (uint32_t w = 0; w < g.tris.size() && clear; ++w) {
      double t, u, v;
      const auto& tr = g.tris[w];
      if (!ray_triangle(Ray{p, d}, g.points[tr[0]], g.points[tr[1]], g.points[tr[2]], t, u, v)) continue;
      if (near_border(u, v) || std::abs(t - best) <= 1e-9 * std::max(t, best)) clear = false;
      if (t < best) best = t, bw = static_cast<int>(w);
    }
    if (!clear) continue;
    if (bw < 0) return walls.cell_count;
    const auto& tr = g.tris[bw];
    int s = orient(g.points[tr[0]], g.points[tr[1]], g.points[tr[2]], p);
    if (s == 0) special("a target point lies on a crack wall");
    int c = walls.cells[bw][s > 0 ? 1 : 0];
    return c < 0 ? walls.cell_count : c;
  }
  special("no clear ray from an uncut target part to the crack walls");
}

bool inside_target(const GeoMesh& g, Vec3 p) {
  for (const Vec3& d : kRayDirs) {
    int hits = 0;
    bool clear = true;
    for (const auto& tr : g.tris) {
      double t, u, v;
      if (!ray_triangle(Ray{p, d}, g.points[tr[0]], g.points[tr[1]], g.points[tr[2]], t, u, v)) continue;
      if (near_border(u, v)) {
        clear = false;
        break;
      }
      ++hits;
    }
    if (clear) return hits % 2 == 1;
  }
  special("no clear ray from an uncut crack wall to the target");
}

void find_facets(Walls& walls) {
  const GeoMesh& g = walls.mesh;
  const std::vector<Vec3>& pp = g.points;  // in pattern space
  // Joined across an edge held by exactly two triangles, opposite ways, with
  // the same cells, whose four corners are coplanar in pattern space.
  std::vector<uint32_t> twin = twins_where(g, [&](uint32_t t, int k, uint32_t u, int j) {
    if (walls.cells[u] != walls.cells[t]) return false;
    const auto &a = g.tris[t], &b = g.tris[u];
    return orient(pp[a[k]], pp[a[(k + 1) % 3]], pp[a[(k + 2) % 3]], pp[b[(j + 2) % 3]]) == 0;
  });
  auto facets = std::make_shared<Facets>();
  grow_facets(g, std::vector<uint8_t>(g.tris.size(), 1), [&](uint32_t tk) { return twin[tk]; }, *facets);
  walls.facets = std::move(facets);
}

}  // namespace crackkit::fracture_detail
