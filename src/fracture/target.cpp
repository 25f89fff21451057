// A target prepared for fracture (FractureTarget): welded by position, its
// topology checked (components that are not oriented 2-manifolds set aside
// when asked), its corner normals and bounds, and its self-intersection
// check started on a thread of its own.
#include "fracture_detail.hpp"

#include <algorithm>
#include <numeric>

#include "crackkit/error.hpp"
#include "crackkit/geometry.hpp"
#include "crackkit/manifold.hpp"

namespace crackkit::fracture_detail {

namespace {

// Corner normals of a target: its own, or smooth (area-weighted on the welded
// mesh) when it has none; the face normal where either is zero.
std::vector<std::array<Vec3, 3>> corner_normals(const Mesh& m, const GeoMesh& geo) {
  size_t nt = m.triangles.size();
  std::vector<std::array<Vec3, 3>> out(nt);
  std::vector<Vec3> vn;
  if (!m.has_normals()) {
    vn.assign(geo.points.size(), Vec3{});
    for (const auto& t : geo.tris) {
      Vec3 n = tri_normal_raw(geo.points[t[0]], geo.points[t[1]], geo.points[t[2]]);
      for (int k = 0; k < 3; ++k) vn[t[k]] += n;
    }
  }
  for (size_t t = 0; t < nt; ++t) {
    const auto& tr = m.triangles[t];
    Vec3 fn = normalized(tri_normal_raw(m.positions[tr[0]], m.positions[tr[1]], m.positions[tr[2]]));
    for (int k = 0; k < 3; ++k) {
      out[t][k] = m.has_normals() ? m.normals[tr[k]] : normalized(vn[geo.tris[t][k]]);
      if (!(length(out[t][k]) > 0)) out[t][k] = fn;
    }
  }
  return out;
}

// The triangles `keep` marks, with only the vertices they use.
Mesh subset(const Mesh& m, const std::vector<char>& keep) {
  Mesh out;
  out.materials = m.materials;
  std::vector<uint32_t> id(m.positions.size(), UINT32_MAX);
  for (size_t t = 0; t < m.triangles.size(); ++t) {
    if (!keep[t]) continue;
    std::array<uint32_t, 3> tri{};
    for (int k = 0; k < 3; ++k) {
      uint32_t v = m.triangles[t][k];
      if (id[v] == UINT32_MAX) {
        id[v] = static_cast<uint32_t>(out.positions.size());
        out.positions.push_back(m.positions[v]);
        if (m.has_normals()) out.normals.push_back(m.normals[v]);
        if (m.has_uvs()) out.uvs.push_back(m.uvs[v]);
      }
      tri[k] = id[v];
    }
    out.triangles.push_back(tri);
    if (!m.tri_material.empty()) out.tri_material.push_back(m.tri_material[t]);
  }
  return out;
}

}  // namespace

// Welds a mesh's positions (exact equality); triangle order and count kept.
GeoMesh weld(const Mesh& m) {
  GeoMesh g;
  std::vector<uint32_t> remap;
  weld_by_position(m.positions, remap, g.points);
  g.tris.reserve(m.triangles.size());
  for (const auto& t : m.triangles) g.tris.push_back({remap[t[0]], remap[t[1]], remap[t[2]]});
  return g;
}

Topo topology(const GeoMesh& g, size_t* bad_edges) {
  size_t n = 0;
  for (const auto& t : g.tris) n = std::max({n, size_t{t[0]} + 1, size_t{t[1]} + 1, size_t{t[2]} + 1});
  EdgeUse e = edge_use(n, g.tris, false);  // repeated triangles show as doubly used edges
  size_t bad = e.extra_directed + e.collapsed;
  if (bad_edges) *bad_edges = bad;
  if (bad) return Topo::NonManifold;
  return e.boundary_edges ? Topo::Open : Topo::Closed;
}

double geo_volume(const GeoMesh& g) {
  if (g.points.empty()) return 0;
  Vec3 o = g.points[0];
  double v = 0;
  for (const auto& t : g.tris) v += dot(g.points[t[0]] - o, cross(g.points[t[1]] - o, g.points[t[2]] - o));
  return v / 6;
}

// FractureTarget's data (the constructor's work; also for a resolved solid).
std::shared_ptr<const FractureTarget::Data> prepare_target(const Mesh& mesh, bool keep_broken_components) {
  if (mesh.triangles.empty()) fail_input("", "the target has no triangles");
  auto d = std::make_shared<FractureTarget::Data>();
  d->mesh = &mesh;
  d->geo = weld(mesh);
  size_t bad = 0;
  Topo topo = topology(d->geo, &bad);
  const std::string not_manifold = " non-manifold, doubly used or degenerate edges/triangles); repair it (e.g. meshfix, "
                                   "CGAL PMP::repair_polygon_soup) first";
  if (topo == Topo::NonManifold && keep_broken_components) {
    // Per edge-connected component (through any shared edge): the valid ones
    // are the target, the others are kept whole.
    const size_t nt = d->geo.tris.size();
    std::vector<std::pair<uint64_t, uint32_t>> edges;
    for (uint32_t t = 0; t < nt; ++t)
      for (int k = 0; k < 3; ++k) {
        uint32_t a = d->geo.tris[t][k], b = d->geo.tris[t][(k + 1) % 3];
        edges.emplace_back((static_cast<uint64_t>(std::min(a, b)) << 32) | std::max(a, b), t);
      }
    std::sort(edges.begin(), edges.end());
    UnionFind sets(nt);
    for (size_t i = 1; i < edges.size(); ++i)
      if (edges[i].first == edges[i - 1].first) sets.unite(edges[i].second, edges[i - 1].second);
    std::vector<std::vector<uint32_t>> comps(nt);
    for (uint32_t t = 0; t < nt; ++t) comps[sets.find(t)].push_back(t);
    std::vector<char> valid(nt, 0);
    for (const auto& c : comps) {
      if (c.empty()) continue;
      GeoMesh g;
      g.points = d->geo.points;
      for (uint32_t t : c) g.tris.push_back(d->geo.tris[t]);
      size_t b = 0;
      if (topology(g, &b) != Topo::NonManifold) {
        for (uint32_t t : c) valid[t] = 1;
      } else {
        ++d->whole_components;
        d->whole_bad_edges += b;
      }
    }
    if (std::count(valid.begin(), valid.end(), 1) > 0) {
      d->valid = subset(mesh, valid);
      for (char& v : valid) v = !v;
      d->whole = subset(mesh, valid);
      d->mesh = &d->valid;
      d->geo = weld(d->valid);
      topo = topology(d->geo, &bad);
    }
  }
  if (topo == Topo::NonManifold) fail_input("", "the target is not an oriented 2-manifold (" + std::to_string(bad) + not_manifold);
  d->closed = topo == Topo::Closed;
  if (d->closed && geo_volume(d->geo) < 0)
    fail_input("", "the target is closed but inside out (negative volume): flip its triangles first");
  d->corner_normal = corner_normals(*d->mesh, d->geo);
  d->bounds = bounds_of(d->geo.points);
  if (d->closed) {
    const GeoMesh* geo = &d->geo;  // in *d, which outlives the check: the last future waits for it
    d->self_intersection_check = std::async(std::launch::async, [geo] { return self_intersects(*geo, 1); }).share();
  }
  return d;
}

}  // namespace crackkit::fracture_detail

namespace crackkit {

using namespace fracture_detail;

FractureTarget::FractureTarget(const Mesh& mesh, bool keep_broken_components)
    : data_(prepare_target(mesh, keep_broken_components)) {}

const Mesh& FractureTarget::mesh() const { return *data_->mesh; }
bool FractureTarget::closed() const { return data_->closed; }

}  // namespace crackkit
