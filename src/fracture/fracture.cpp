// Fracture without CGAL: the pattern's hull, attributes on the split
// surface, islands, interfaces between pieces, merging of small pieces, mass
// and velocity. The geometry itself is split in split_cgal.cpp.
#include "crackkit/fracture.hpp"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <cmath>
#include <cstring>
#include <map>
#include <future>
#include <mutex>
#include <optional>
#include <numeric>
#include <unordered_map>

#include "crackkit/error.hpp"
#include "crackkit/fracture_split.hpp"
#include "crackkit/geometry.hpp"
#include "crackkit/manifold.hpp"
#include "crackkit/parallel.hpp"
#include "crackkit/repair.hpp"
#include "crackkit/rng.hpp"

namespace crackkit {
using namespace fracture_detail;

namespace {

using Clock = std::chrono::steady_clock;

uint64_t bits(double d) {
  d = d == 0 ? 0.0 : d;
  uint64_t u;
  std::memcpy(&u, &d, 8);
  return u;
}
struct PosHash {
  size_t operator()(const Vec3& p) const {
    uint64_t x = bits(p.x) * 0x9E3779B97F4A7C15ULL;
    x ^= bits(p.y) + 0x7F4A7C159E3779B9ULL + (x << 6) + (x >> 2);
    x ^= bits(p.z) * 0xC2B2AE3D27D4EB4FULL + (x << 6) + (x >> 2);
    return static_cast<size_t>(x ^ (x >> 31));
  }
};

Vec3 tri_normal_raw(Vec3 a, Vec3 b, Vec3 c) { return cross(b - a, c - a); }

// Welds a mesh's positions (exact equality); triangle order and count kept.
GeoMesh weld(const Mesh& m) {
  GeoMesh g;
  std::vector<uint32_t> remap;
  weld_by_position(m.positions, remap, g.points);
  g.tris.reserve(m.triangles.size());
  for (const auto& t : m.triangles) g.tris.push_back({remap[t[0]], remap[t[1]], remap[t[2]]});
  return g;
}

// Edge use on a welded mesh: closed (every edge used once each way),
// open-but-oriented, or broken (an edge used twice the same way or by > 2 faces).
enum class Topo { Closed, Open, NonManifold };
Topo topology(const GeoMesh& g, size_t* bad_edges = nullptr) {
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

bool overlap(const Bounds& a, const Bounds& b) {
  for (int k = 0; k < 3; ++k)
    if (a.hi[k] < b.lo[k] || b.hi[k] < a.lo[k]) return false;
  return true;
}

// Pattern-space (world-scaled) planar projection for caps and UV-less targets.
Vec2 planar_uv(Vec3 q, Vec3 n) {
  double ax = std::abs(n.x), ay = std::abs(n.y), az = std::abs(n.z);
  if (az >= ax && az >= ay) return {q.x, q.y};
  if (ax >= ay) return {q.y, q.z};
  return {q.x, q.z};
}

}  // namespace

// ---------------------------------------------------------------------------
// Fracture.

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

// The UV of a target corner: its own, or (no UVs) the planar projection in
// pattern space that caps use too.
Vec2 corner_uv(const Mesh& m, uint32_t t, int k, const Placement& pl) {
  const auto& tr = m.triangles[t];
  if (m.has_uvs()) return m.uvs[tr[k]];
  Vec3 fn = normalized(tri_normal_raw(m.positions[tr[0]], m.positions[tr[1]], m.positions[tr[2]]));
  Vec3 q = (m.positions[tr[k]] - pl.origin) / pl.scale_xy;
  return planar_uv({dot(q, pl.axis_x), dot(q, pl.axis_y), dot(q, -pl.direction)}, fn);
}

}  // namespace

// What fracture() needs of a target whatever the pattern and placement.
struct FractureTarget::Data {
  const Mesh* mesh = nullptr;                   // the target, or `valid` when parts were set aside
  GeoMesh geo;                                  // welded by position
  std::vector<std::array<Vec3, 3>> corner_normal;
  bool closed = false;
  Bounds bounds;
  Mesh valid;             // the components that are oriented 2-manifolds (only when some are not)
  Mesh whole;             // the others, kept whole (uncut)
  size_t whole_components = 0, whole_bad_edges = 0;
  // Whether it is closed and intersects itself. Every closed target is
  // checked (a self-intersection away from the cracks still gives pieces
  // whose volumes do not add up to the solid's), on a thread of its own from
  // the moment it is prepared: the cut goes on meanwhile in the core time it
  // leaves idle, and fracture() waits for the answer before it returns. A
  // self-intersecting target is cut as the solid it bounds, resolved by the
  // first fracture that asks (opt.resolve_self_intersections) and kept for
  // the next ones; `resolved` is null when CGAL cannot resolve it.
  std::shared_future<bool> self_intersection_check;
  bool self_intersecting() const { return closed && self_intersection_check.get(); }
  mutable std::once_flag resolving;
  mutable Mesh solid;
  mutable std::shared_ptr<const Data> resolved;
};

namespace {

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

namespace {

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
    std::vector<uint32_t> parent(nt);
    std::iota(parent.begin(), parent.end(), 0);
    auto find = [&](uint32_t x) {
      while (parent[x] != x) x = parent[x] = parent[parent[x]];
      return x;
    };
    for (size_t i = 1; i < edges.size(); ++i)
      if (edges[i].first == edges[i - 1].first) {
        uint32_t x = find(edges[i].second), y = find(edges[i - 1].second);
        if (x != y) parent[std::max(x, y)] = std::min(x, y);
      }
    std::vector<std::vector<uint32_t>> comps(nt);
    for (uint32_t t = 0; t < nt; ++t) comps[find(t)].push_back(t);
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

}  // namespace

FractureTarget::FractureTarget(const Mesh& mesh, bool keep_broken_components)
    : data_(prepare_target(mesh, keep_broken_components)) {}

const Mesh& FractureTarget::mesh() const { return *data_->mesh; }
bool FractureTarget::closed() const { return data_->closed; }

namespace {

using Source = FractureTarget::Data;

// split_by_walls' JoinTest: whether target triangles t and u (t's corner k ->
// k + 1 is u's j + 1 -> j, coplanar) carry one attribute field: the same
// material, the same normal and UV bits at the edge's two corners, and at
// u's far corner the normal and UV that t's corners extrapolate to (a
// UV-less target: the same planar projection). Cut as one polygon, each new
// corner still takes its attributes from the triangle it lies in; across a
// new triangle the interpolation then differs from the old piecewise one by
// no more than these tolerances: 1e-6 for the unit normal, 1e-5 of the UVs'
// size (the precision OBJ files print them with).
bool seamless(const Source& src, uint32_t t, int k, uint32_t u, int j) {
  const Mesh& m = *src.mesh;
  const auto& cn = src.corner_normal;
  auto material = [&](uint32_t x) { return m.tri_material.empty() ? 0 : m.tri_material[x]; };
  auto same = [](auto a, auto b) { return std::memcmp(&a, &b, sizeof a) == 0; };
  auto axis = [&](uint32_t x) {  // planar_uv's choice
    const auto& tr = m.triangles[x];
    Vec3 n = tri_normal_raw(m.positions[tr[0]], m.positions[tr[1]], m.positions[tr[2]]);
    double ax = std::abs(n.x), ay = std::abs(n.y), az = std::abs(n.z);
    return az >= ax && az >= ay ? 2 : ax >= ay ? 0 : 1;
  };
  const int k1 = (k + 1) % 3, j1 = (j + 1) % 3, j2 = (j + 2) % 3;
  const auto &tt = m.triangles[t], &ut = m.triangles[u];
  if (material(t) != material(u) || !same(cn[t][k], cn[u][j1]) || !same(cn[t][k1], cn[u][j])) return false;
  Vec3 l = barycentric(m.positions[ut[j2]], m.positions[tt[0]], m.positions[tt[1]], m.positions[tt[2]]);
  Vec3 n = normalized(cn[t][0] * l.x + cn[t][1] * l.y + cn[t][2] * l.z);
  if (!(length(n - normalized(cn[u][j2])) <= 1e-6)) return false;
  if (!m.has_uvs()) return axis(t) == axis(u);
  Vec2 far = m.uvs[ut[j2]], e = m.uvs[tt[0]] * l.x + m.uvs[tt[1]] * l.y + m.uvs[tt[2]] * l.z;
  double scale = 1 + std::max({std::abs(far.x), std::abs(far.y), std::abs(e.x), std::abs(e.y)});
  return same(m.uvs[tt[k]], m.uvs[ut[j1]]) && same(m.uvs[tt[k1]], m.uvs[ut[j]]) &&
         std::abs(e.x - far.x) <= 1e-5 * scale && std::abs(e.y - far.y) <= 1e-5 * scale;
}

struct VKey {
  uint32_t pos;
  int mat;
  uint64_t n[3], uv[2];
  bool operator==(const VKey& o) const {
    return pos == o.pos && mat == o.mat && std::memcmp(n, o.n, sizeof n) == 0 && std::memcmp(uv, o.uv, sizeof uv) == 0;
  }
};

// A piece under construction: welded geometry kept beside the attributed mesh
// (the mesh splits vertices at attribute seams; the geometry does not).
struct Work {
  Piece piece;
  GeoMesh geo;           // welded positions, same triangles as piece.mesh
  std::vector<char> cap;  // per triangle
};

// Attributed mesh of a set of triangles of a split part.
Work attribute(const SplitPart& part, const std::vector<uint32_t>& tris, const Source& src, const Placement& pl,
               const std::vector<Material>& materials, int interior) {
  Work w;
  Mesh& out = w.piece.mesh;
  out.materials = materials;
  // Output vertices at one position, chained from that position: a vertex is
  // shared when material, normal and UV are the same bits.
  std::vector<uint32_t> head(part.mesh.points.size(), UINT32_MAX), next, gindex(part.mesh.points.size(), UINT32_MAX);
  std::vector<VKey> keys;
  auto vertex = [&](uint32_t gpos, int mat, Vec3 n, Vec2 uv) {
    VKey k{gpos, mat, {bits(n.x), bits(n.y), bits(n.z)}, {bits(uv.x), bits(uv.y)}};
    for (uint32_t v = head[gpos]; v != UINT32_MAX; v = next[v])
      if (keys[v] == k) return v;
    auto v = static_cast<uint32_t>(out.positions.size());
    out.positions.push_back(part.mesh.points[gpos]);
    out.normals.push_back(n);
    out.uvs.push_back(uv);
    keys.push_back(k);
    next.push_back(head[gpos]);
    head[gpos] = v;
    return v;
  };
  auto gvertex = [&](uint32_t gpos) {
    if (gindex[gpos] == UINT32_MAX) {
      gindex[gpos] = static_cast<uint32_t>(w.geo.points.size());
      w.geo.points.push_back(part.mesh.points[gpos]);
    }
    return gindex[gpos];
  };
  for (uint32_t t : tris) {
    const auto& tr = part.mesh.tris[t];
    int s = part.src[t];
    std::array<uint32_t, 3> o{};
    if (s >= 0) {
      int mat = src.mesh->tri_material.empty() ? 0 : src.mesh->tri_material[s];
      for (int k = 0; k < 3; ++k) {
        const int cs = part.corner_src.empty() ? s : part.corner_src[t][k];  // the triangle the corner lies in
        const auto& st = src.mesh->triangles[cs];
        Vec3 a = src.mesh->positions[st[0]], b = src.mesh->positions[st[1]], c = src.mesh->positions[st[2]];
        Vec3 p = part.mesh.points[tr[k]];
        // A corner of the source triangle (most vertices: the uncut surface)
        // has the barycentrics the general formula would give it exactly.
        Vec3 l = p == a ? Vec3{1, 0, 0} : p == b ? Vec3{0, 1, 0} : p == c ? Vec3{0, 0, 1} : barycentric(p, a, b, c);
        Vec3 n = normalized(src.corner_normal[cs][0] * l.x + src.corner_normal[cs][1] * l.y + src.corner_normal[cs][2] * l.z);
        Vec2 uv = corner_uv(*src.mesh, cs, 0, pl) * l.x + corner_uv(*src.mesh, cs, 1, pl) * l.y +
                  corner_uv(*src.mesh, cs, 2, pl) * l.z;
        o[k] = vertex(tr[k], mat, n, uv);
      }
      out.tri_material.push_back(mat);
      w.cap.push_back(0);
    } else {
      Vec3 a = part.mesh.points[tr[0]], b = part.mesh.points[tr[1]], c = part.mesh.points[tr[2]];
      Vec3 n = normalized(tri_normal_raw(a, b, c));
      Vec3 pn{dot(n, pl.axis_x), dot(n, pl.axis_y), dot(n, -pl.direction)};
      for (int k = 0; k < 3; ++k) {
        Vec3 q = (part.mesh.points[tr[k]] - pl.origin) / pl.scale_xy;
        Vec2 uv = planar_uv({dot(q, pl.axis_x), dot(q, pl.axis_y), dot(q, -pl.direction)}, pn);
        o[k] = vertex(tr[k], interior, n, uv);
      }
      out.tri_material.push_back(interior);
      w.cap.push_back(1);
    }
    out.triangles.push_back(o);
    w.geo.tris.push_back({gvertex(tr[0]), gvertex(tr[1]), gvertex(tr[2])});
  }
  return w;
}

// Connected components of a welded mesh, in order of first triangle. Joined
// through shared vertices: pieces of a closed target are closed 2-manifolds,
// where that is the same as through shared edges, and it needs no edge sort.
std::vector<std::vector<uint32_t>> islands(const GeoMesh& g) {
  std::vector<uint32_t> parent(g.points.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (const auto& t : g.tris)
    for (int k = 1; k < 3; ++k) {
      uint32_t x = find(t[0]), y = find(t[k]);
      if (x != y) parent[std::max(x, y)] = std::min(x, y);
    }
  std::vector<std::vector<uint32_t>> out;
  std::vector<uint32_t> which(g.points.size(), UINT32_MAX);
  for (uint32_t t = 0; t < g.tris.size(); ++t) {
    uint32_t r = find(g.tris[t][0]);
    if (which[r] == UINT32_MAX) {
      which[r] = static_cast<uint32_t>(out.size());
      out.emplace_back();
    }
    out[which[r]].push_back(t);
  }
  return out;
}

// Point in closed triangle set by ray parity (a fixed, irrational direction).
bool inside_by_parity(const GeoMesh& g, const std::vector<uint32_t>& tris, Vec3 p) {
  Vec3 d = normalized(Vec3{0.5773502691896258, 0.5773502691896257 * 1.0000123, 0.57735026918962 * 0.99991});
  int n = 0;
  for (uint32_t t : tris) {
    const auto& tr = g.tris[t];
    if (ray_triangle(p, d, g.points[tr[0]], g.points[tr[1]], g.points[tr[2]]) > 0) ++n;
  }
  return n % 2 == 1;
}

void measure(Work& w, bool closed_target, double density) {
  Piece& pc = w.piece;
  const GeoMesh& g = w.geo;
  pc.area = pc.interior_area = pc.volume = 0;
  Vec3 ref = g.points.empty() ? Vec3{} : g.points[0];
  Vec3 acc{}, aacc{};
  double vol6 = 0;
  for (size_t t = 0; t < g.tris.size(); ++t) {
    Vec3 a = g.points[g.tris[t][0]] - ref, b = g.points[g.tris[t][1]] - ref, c = g.points[g.tris[t][2]] - ref;
    double area = 0.5 * length(cross(b - a, c - a));
    pc.area += area;
    if (w.cap[t]) pc.interior_area += area;
    double v = dot(a, cross(b, c));
    vol6 += v;
    acc += (a + b + c) * v;
    aacc += (a + b + c) * (area / 3);
  }
  if (closed_target) {
    pc.volume = vol6 / 6;
    pc.centroid = vol6 != 0 ? ref + acc / (4 * vol6) : ref;
    pc.mass = density * pc.volume;
  } else {
    pc.volume = 0;
    pc.centroid = pc.area > 0 ? ref + aacc / pc.area : ref;
    pc.mass = density * pc.area;
  }
  // Closed as an engine sees it: welded by position as the floats a glTF
  // stores (re-centred at the centroid, as the writer does). `g` is welded by
  // its doubles already, so when the floats merge no vertex the two welds
  // agree and only the zero-area test differs.
  PositionTopology f = topology_by_position(g.points, g.tris, true, pc.centroid);
  std::vector<char> used(g.points.size(), 0);
  size_t distinct = 0, flat = 0;
  for (const auto& t : g.tris) {
    for (uint32_t v : t) distinct += used[v] ? 0 : (used[v] = 1);
    Vec3 n = cross(g.points[t[1]] - g.points[t[0]], g.points[t[2]] - g.points[t[0]]);
    flat += n.x == 0 && n.y == 0 && n.z == 0;
  }
  pc.closed = (closed_target ? f.closed() : f.open_clean()) && f.vertices == distinct && flat == 0;
}

Work concat(const Work& a, const Work& b) {
  Work w = a;
  auto offset = static_cast<uint32_t>(w.piece.mesh.positions.size());
  const Mesh& bm = b.piece.mesh;
  w.piece.mesh.positions.insert(w.piece.mesh.positions.end(), bm.positions.begin(), bm.positions.end());
  w.piece.mesh.normals.insert(w.piece.mesh.normals.end(), bm.normals.begin(), bm.normals.end());
  w.piece.mesh.uvs.insert(w.piece.mesh.uvs.end(), bm.uvs.begin(), bm.uvs.end());
  for (auto t : bm.triangles) w.piece.mesh.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  w.piece.mesh.tri_material.insert(w.piece.mesh.tri_material.end(), bm.tri_material.begin(), bm.tri_material.end());
  w.cap.insert(w.cap.end(), b.cap.begin(), b.cap.end());
  std::unordered_map<Vec3, uint32_t, PosHash> idx;
  for (size_t i = 0; i < w.geo.points.size(); ++i) idx.emplace(w.geo.points[i], static_cast<uint32_t>(i));
  std::vector<uint32_t> remap(b.geo.points.size());
  for (size_t i = 0; i < b.geo.points.size(); ++i) {
    auto [it, fresh] = idx.try_emplace(b.geo.points[i], static_cast<uint32_t>(w.geo.points.size()));
    if (fresh) w.geo.points.push_back(b.geo.points[i]);
    remap[i] = it->second;
  }
  for (auto t : b.geo.tris) w.geo.tris.push_back({remap[t[0]], remap[t[1]], remap[t[2]]});
  return w;
}

Work subset(const Work& w, const std::vector<char>& drop) {
  Work o;
  o.piece = w.piece;
  o.piece.mesh.triangles.clear();
  o.piece.mesh.tri_material.clear();
  o.piece.mesh.positions.clear();
  o.piece.mesh.normals.clear();
  o.piece.mesh.uvs.clear();
  const Mesh& m = w.piece.mesh;
  std::vector<uint32_t> vmap(m.positions.size(), UINT32_MAX), gmap(w.geo.points.size(), UINT32_MAX);
  for (size_t t = 0; t < w.geo.tris.size(); ++t) {
    if (drop[t]) continue;
    std::array<uint32_t, 3> mt, gt;
    for (int k = 0; k < 3; ++k) {
      uint32_t v = m.triangles[t][k], g = w.geo.tris[t][k];
      if (vmap[v] == UINT32_MAX) {
        vmap[v] = static_cast<uint32_t>(o.piece.mesh.positions.size());
        o.piece.mesh.positions.push_back(m.positions[v]);
        if (m.has_normals()) o.piece.mesh.normals.push_back(m.normals[v]);
        if (m.has_uvs()) o.piece.mesh.uvs.push_back(m.uvs[v]);
      }
      if (gmap[g] == UINT32_MAX) {
        gmap[g] = static_cast<uint32_t>(o.geo.points.size());
        o.geo.points.push_back(w.geo.points[g]);
      }
      mt[k] = vmap[v], gt[k] = gmap[g];
    }
    o.piece.mesh.triangles.push_back(mt);
    o.piece.mesh.tri_material.push_back(m.tri_material[t]);
    o.geo.tris.push_back(gt);
    o.cap.push_back(w.cap[t]);
  }
  return o;
}

// Which cap triangle of which piece lies on a cap triangle of another piece
// (the two sides of one wall: coplanar, opposite normals, overlapping). Spatial
// hash of cap triangles by their bounding boxes; centroids are tested.
struct CapMatch {
  std::vector<std::vector<int>> other;  // per piece, per triangle: matched piece or -1
  std::map<std::pair<int, int>, double> area;
};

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
      std::sort(c.begin(), c.end(), [](Vec3 p, Vec3 q) { return std::tie(p.x, p.y, p.z) < std::tie(q.x, q.y, q.z); });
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

}  // namespace

Vec3 piece_velocity(const Piece& p, const Placement& pl) {
  if (p.source_volume < 0) return {};
  Vec3 d = p.centroid - pl.origin;
  double r = length(d);
  Vec3 dir = r > 0 ? d / r : pl.direction;
  return dir * (pl.force * pl.scale_xy * std::exp(-r / pl.scale_xy));
}

namespace {

// Builds pieces from the split parts, merges small ones, fills the result.
FractureResult assemble(const std::vector<SplitPart>& parts, const Source& src, const Placement& pl,
                        const FractureOptions& opt, const std::vector<int>& volume_ids, bool closed,
                        int impact_index) {
  FractureResult r;
  r.closed_target = closed;
  std::vector<Material> materials = src.mesh->materials;
  if (materials.empty()) materials.push_back(Material{});
  int interior = -1;
  for (size_t i = 0; i < materials.size(); ++i)
    if (materials[i].name == opt.interior_material) interior = static_cast<int>(i);
  if (interior < 0) {
    Material m;
    m.name = opt.interior_material;
    m.base_color = {0.85, 0.55, 0.35, 1.0};
    materials.push_back(m);
    interior = static_cast<int>(materials.size()) - 1;
  }
  // Each part into its pieces: independent, spread over the workers, kept in part order.
  std::vector<std::vector<Work>> per_part(parts.size());
  std::vector<size_t> cost(parts.size());
  for (size_t i = 0; i < parts.size(); ++i) cost[i] = parts[i].mesh.tris.size();
  parallel_for_costliest_first(cost, opt.threads, [&](size_t pi, unsigned) {
    const SplitPart& part = parts[pi];
    std::vector<uint32_t> all(part.mesh.tris.size());
    std::iota(all.begin(), all.end(), 0);
    Work whole = attribute(part, all, src, pl, materials, interior);
    std::vector<std::vector<uint32_t>> isl = islands(whole.geo);
    // Cavities (inward islands) belong to the island that contains them.
    std::vector<double> vols(isl.size(), 0);
    if (closed && isl.size() > 1) {
      const GeoMesh& g = whole.geo;
      for (size_t i = 0; i < isl.size(); ++i) {
        Vec3 o = g.points[g.tris[isl[i][0]][0]];
        for (uint32_t t : isl[i])
          vols[i] += dot(g.points[g.tris[t][0]] - o, cross(g.points[g.tris[t][1]] - o, g.points[g.tris[t][2]] - o)) / 6;
      }
      for (size_t i = 0; i < isl.size(); ++i) {
        if (vols[i] >= 0 || isl[i].empty()) continue;
        Vec3 p = whole.geo.points[whole.geo.tris[isl[i][0]][0]];
        int host = -1;
        for (size_t j = 0; j < isl.size(); ++j)
          if (vols[j] > 0 && !isl[j].empty() && inside_by_parity(whole.geo, isl[j], p + Vec3{1e-12, 0, 0}) &&
              (host < 0 || vols[j] < vols[host]))
            host = static_cast<int>(j);
        if (host >= 0) {
          isl[host].insert(isl[host].end(), isl[i].begin(), isl[i].end());
          isl[i].clear();
        }
      }
    }
    size_t nonempty = 0;
    for (const auto& one : isl) nonempty += !one.empty();
    for (auto& one : isl) {
      if (one.empty()) continue;
      Work w;
      if (nonempty == 1) {
        w = std::move(whole);
      } else {
        std::sort(one.begin(), one.end());
        std::vector<char> drop(whole.geo.tris.size(), 1);
        for (uint32_t t : one) drop[t] = 0;
        w = subset(whole, drop);
      }
      w.piece.source_volume = volume_ids[part.volume];
      w.piece.impact = impact_index;
      measure(w, closed, opt.density);
      per_part[pi].push_back(std::move(w));
    }
  });
  std::vector<Work> ws;
  for (auto& pp : per_part)
    for (Work& w : pp) ws.push_back(std::move(w));

  CapMatch cm = match_caps(ws);
  // Small pieces merge into the neighbour with the largest shared interface.
  if (opt.min_piece_volume > 0 && closed) {
    for (;;) {
      int small = -1;
      for (size_t i = 0; i < ws.size(); ++i)
        if (ws[i].piece.volume < opt.min_piece_volume && (small < 0 || ws[i].piece.volume < ws[small].piece.volume)) {
          bool has = false;
          for (int o : cm.other[i]) has = has || o >= 0;
          if (has) small = static_cast<int>(i);
        }
      if (small < 0) break;
      int best = -1;
      double ba = 0;
      for (const auto& [pr, a] : cm.area) {
        int o = pr.first == small ? pr.second : (pr.second == small ? pr.first : -1);
        if (o >= 0 && a > ba) ba = a, best = o;
      }
      if (best < 0) break;
      std::vector<char> da(ws[small].geo.tris.size(), 0), db(ws[best].geo.tris.size(), 0);
      for (size_t t = 0; t < da.size(); ++t) da[t] = cm.other[small][t] == best;
      for (size_t t = 0; t < db.size(); ++t) db[t] = cm.other[best][t] == small;
      Work merged = concat(subset(ws[best], db), subset(ws[small], da));
      measure(merged, closed, opt.density);
      if (!merged.piece.closed) {
        r.warnings.push_back("could not merge a small piece (volume " + std::to_string(ws[small].piece.volume) +
                             "): its interface does not match its neighbour's; kept apart");
        // Never try this pair again: forget their interface.
        for (size_t t = 0; t < da.size(); ++t)
          if (da[t]) cm.other[small][t] = -1;
        for (size_t t = 0; t < db.size(); ++t)
          if (db[t]) cm.other[best][t] = -1;
        cm.area.erase({std::min(small, best), std::max(small, best)});
        continue;
      }
      // The merged solid's interior interface is gone: those caps no longer count.
      ws[best] = std::move(merged);
      ws.erase(ws.begin() + small);
      cm = match_caps(ws);
    }
  }

  for (size_t i = 0; i < ws.size(); ++i) {
    Piece& p = ws[i].piece;
    p.id = static_cast<int>(i);
    p.velocity = piece_velocity(p, pl);
    r.stats.output_triangles += p.mesh.triangles.size();
    r.pieces.push_back(std::move(p));
  }
  for (const auto& [pr, a] : cm.area) r.adjacency.push_back({pr.first, pr.second, a});
  return r;
}

}  // namespace

namespace {

double secs_since(Clock::time_point a) { return std::chrono::duration<double>(Clock::now() - a).count(); }

// The pattern's walls in pattern space: every distinct triangle of its
// volumes once (welded by position), with the cells on each side, checked to
// tile a closed region, and their planar facets. Per pattern, not per
// placement (FracturePattern keeps it).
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

// The walls placed in world space; `box` grows by every placed point.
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

// Pattern volumes in world space, and their hull (the faces no two volumes
// share) as a last volume kept outside: what the corefine split and the naive
// baseline take. `box` grows by every placed point.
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

// The k-th move of a placement off a special position (split_by_walls): a
// translation by k millionths of the pattern's width along a fixed direction
// no mesh is likely to align with. k = 0: the placement itself.
Placement nudged(const Placement& pl, int k) {
  if (k == 0) return pl;
  static const Vec3 dirs[4] = {{0.5377, 0.8231, 0.1823}, {-0.7071, 0.3162, 0.6325}, {0.2673, -0.5345, 0.8018},
                               {-0.4472, -0.8944, 0.0123}};
  Placement p = pl;
  p.origin = pl.origin + normalized(dirs[(k - 1) % 4]) * (pl.scale_xy * 1e-6 * k);
  return p;
}

constexpr int kMaxNudges = 8;

}  // namespace

FractureResult fracture(const Mesh& target, const Pattern& pattern, const Placement& pl, const FractureOptions& opt) {
  auto t0 = Clock::now();
  FractureTarget prepared(target, opt.keep_broken_components);
  double prepare = secs_since(t0);
  FractureResult r = fracture(prepared, pattern, pl, opt);
  r.stats.seconds_prepare = prepare;
  r.stats.seconds_total += prepare;
  return r;
}

struct FracturePattern::Data {
  const Pattern* pattern = nullptr;
  Walls walls;  // in pattern space
};

FracturePattern::FracturePattern(const Pattern& pattern) {
  if (pattern.volumes.empty()) fail_input(pattern.path, "the pattern has no volumes");
  auto d = std::make_shared<Data>();
  d->pattern = &pattern;
  d->walls = wall_topology(pattern);
  data_ = std::move(d);
}

const Pattern& FracturePattern::pattern() const { return *data_->pattern; }

FractureResult fracture(const FractureTarget& prepared, const Pattern& pattern, const Placement& pl,
                        const FractureOptions& opt) {
  if (!(opt.density > 0)) fail_usage("the density must be positive");
  auto t0 = Clock::now();
  FracturePattern pp(pattern);
  double prepare = secs_since(t0);
  FractureResult r = fracture(prepared, pp, pl, opt);
  r.stats.seconds_prepare += prepare;
  r.stats.seconds_total += prepare;
  return r;
}

namespace {

// Thrown by fracture_once when the cut fails and the target self-intersects.
struct SelfIntersecting {};

// The solid a closed, self-intersecting target bounds (resolve_self_intersections),
// each triangle's corners with the attributes of the target triangle it lies
// in (its own vertices, so no seam is lost). False when it cannot be resolved.
bool resolved_solid(const Source& src, SolidRule rule, Mesh& out) {
  GeoMesh g;
  std::vector<int> from;
  if (!src.closed || !resolve_self_intersections(src.geo, g, from, rule)) return false;
  const Mesh& m = *src.mesh;
  out = Mesh{};
  out.materials = m.materials;
  for (size_t t = 0; t < g.tris.size(); ++t) {
    const int s = from[t];
    if (s < 0 || static_cast<size_t>(s) >= m.triangles.size()) return false;
    const auto& st = m.triangles[s];
    std::array<uint32_t, 3> tri{};
    for (int k = 0; k < 3; ++k) {
      Vec3 p = g.points[g.tris[t][k]];
      Vec3 l = barycentric(p, m.positions[st[0]], m.positions[st[1]], m.positions[st[2]]);
      tri[k] = static_cast<uint32_t>(out.positions.size());
      out.positions.push_back(p);
      out.normals.push_back(
          normalized(src.corner_normal[s][0] * l.x + src.corner_normal[s][1] * l.y + src.corner_normal[s][2] * l.z));
      if (m.has_uvs()) out.uvs.push_back(m.uvs[st[0]] * l.x + m.uvs[st[1]] * l.y + m.uvs[st[2]] * l.z);
    }
    out.triangles.push_back(tri);
    out.tri_material.push_back(m.tri_material.empty() ? 0 : m.tri_material[s]);
  }
  return true;
}

FractureResult fracture_once(const Source& src, const Pattern& pattern, const Walls& topology, const Placement& pl,
                             const FractureOptions& opt);

}  // namespace

namespace {

// The target's components that are not oriented 2-manifolds, as one uncut,
// motionless piece after the others (normals and UVs as Piece promises).
void add_whole(const Source& src, const FractureOptions& opt, FractureResult& r) {
  if (src.whole.triangles.empty()) return;
  Piece p;
  p.id = static_cast<int>(r.pieces.size());
  p.mesh = src.whole;
  if (!p.mesh.has_normals() || !p.mesh.has_uvs()) {  // per corner: flat normals, zero UVs where missing
    Mesh m;
    m.materials = p.mesh.materials;
    m.tri_material = p.mesh.tri_material;
    for (const auto& t : p.mesh.triangles) {
      Vec3 n = normalized(tri_normal_raw(p.mesh.positions[t[0]], p.mesh.positions[t[1]], p.mesh.positions[t[2]]));
      std::array<uint32_t, 3> o{};
      for (int k = 0; k < 3; ++k) {
        o[k] = static_cast<uint32_t>(m.positions.size());
        m.positions.push_back(p.mesh.positions[t[k]]);
        m.normals.push_back(p.mesh.has_normals() ? p.mesh.normals[t[k]] : n);
        m.uvs.push_back(p.mesh.has_uvs() ? p.mesh.uvs[t[k]] : Vec2{0, 0});
      }
      m.triangles.push_back(o);
    }
    p.mesh = std::move(m);
  }
  if (p.mesh.materials.empty()) p.mesh.materials.push_back(Material{});
  p.area = surface_area(p.mesh);
  Bounds b = bounds(p.mesh);
  p.centroid = (b.lo + b.hi) * 0.5;
  p.mass = opt.density * p.area;
  p.closed = false;
  r.pieces.push_back(std::move(p));
  r.stats.output_triangles += src.whole.triangles.size();
  r.warnings.push_back(std::to_string(src.whole_components) + " component" + (src.whole_components == 1 ? "" : "s") +
                       " of the target " + (src.whole_components == 1 ? "is" : "are") +
                       " not an oriented 2-manifold (" + std::to_string(src.whole_bad_edges) +
                       " non-manifold, doubly used or degenerate edges/triangles): kept whole, uncut, as piece " +
                       std::to_string(r.pieces.size() - 1));
}

// fracture_once on the target, or (opt permitting) on the solid a
// self-intersecting target bounds.
FractureResult fracture_resolving(const Source& src, const Pattern& pattern, const Walls& walls, const Placement& pl,
                                  const FractureOptions& opt) {
  const std::string refused = "the target intersects itself";
  if (!src.closed || src.self_intersection_check.wait_for(std::chrono::seconds(0)) != std::future_status::ready ||
      !src.self_intersection_check.get()) {
    // Cut as it is while the check runs; the check's answer decides.
    std::optional<FractureResult> r;
    try {
      r = fracture_once(src, pattern, walls, pl, opt);
    } catch (const SelfIntersecting&) {  // the cut failed there; an open target cannot be resolved
      if (!src.closed) fail_input("", refused + " where the cracks cut it (repair it first, e.g. with PMP::autorefine)");
    } catch (const Error&) {
      if (!src.self_intersecting()) throw;
    }
    if (!src.self_intersecting()) return std::move(*r);
  }
  if (!opt.resolve_self_intersections) fail_input("", refused + " (repair it first, e.g. with PMP::autorefine)");
  double prepare = 0;
  std::call_once(src.resolving, [&] {
    auto t0 = Clock::now();
    if (resolved_solid(src, opt.solid_rule, src.solid)) {
      // Welded by position, and cleared of what the snapping of close
      // points (resolve_self_intersections) can leave: a triangle twice, or a
      // pair facing opposite ways.
      RepairReport fixes;
      repair_mesh(src.solid, RepairOptions{0.0}, fixes);
      src.resolved = prepare_target(src.solid, false);
    }
    prepare = secs_since(t0);
  });
  if (!src.resolved || src.resolved->self_intersecting())
    fail_input("", refused + ", and " +
                       (opt.solid_rule == SolidRule::Winding     ? std::string("the winding-number rule")
                        : opt.solid_rule == SolidRule::OuterHull ? std::string("the outer hull")
                        : opt.solid_rule == SolidRule::ComponentUnion ? std::string("the union of its parts")
                                                                      : std::string("CGAL's autorefinement")) +
                       " cannot resolve it");
  try {
    FractureResult r = fracture_once(*src.resolved, pattern, walls, pl, opt);
    r.stats.seconds_prepare += prepare;
    r.stats.seconds_total += prepare;
    r.warnings.push_back(refused + ": fractured as the solid it bounds (its self-intersections resolved by CGAL's "
                                   "autorefinement, overlapping parts joined)");
    r.resolved_self_intersections = true;
    return r;
  } catch (const SelfIntersecting&) {
    fail_input("", refused + ", and is still cut inconsistently once resolved");
  }
}

}  // namespace

FractureResult fracture(const FractureTarget& prepared, const FracturePattern& prepared_pattern, const Placement& pl,
                        const FractureOptions& opt) {
  const Source& src = *prepared.data_;
  FractureResult r = fracture_resolving(src, *prepared_pattern.data_->pattern, prepared_pattern.data_->walls, pl, opt);
  add_whole(src, opt, r);
  return r;
}

namespace {

FractureResult fracture_once(const Source& src, const Pattern& pattern, const Walls& topology, const Placement& pl,
                             const FractureOptions& opt) {
  auto t0 = Clock::now();
  if (!(opt.density > 0)) fail_usage("the density must be positive");
  const Mesh& target = *src.mesh;
  const bool closed = src.closed;
  const Bounds& tb = src.bounds;
  std::vector<int> ids;  // part.volume -> pattern volume id; the rest (last) -1
  for (const PatternVolume& pv : pattern.volumes) ids.push_back(pv.id);
  ids.push_back(-1);

  FractureResult r;
  for (int attempt = 0;; ++attempt) {
    const Placement p = nudged(pl, attempt);
    FractureStats st;
    st.nudges = attempt;
    Bounds pb;
    std::vector<SplitPart> parts;
    auto tp = Clock::now();
    if (opt.split == FractureOptions::Split::Corefine) {
      std::vector<SplitVolume> vols = place_volumes(topology, p, pb);
      st.seconds_place = secs_since(tp);
      auto ts = Clock::now();
      SplitTimings tm;
      if (overlap(tb, pb)) parts = split_by_volumes(src.geo, closed, opt.caps, vols, &tm);
      st.seconds_split = secs_since(ts);
      st.seconds_select = tm.select, st.seconds_build = tm.build, st.seconds_corefine = tm.corefine;
      st.seconds_classify = tm.classify, st.seconds_assemble = tm.assemble;
    } else {
      Walls walls = place_walls(topology, p, pb);
      st.wall_triangles = walls.mesh.tris.size();
      st.seconds_place = secs_since(tp);
      auto ts = Clock::now();
      OnePassTimings tm;
      SplitCounts ct;
      if (overlap(tb, pb)) {
        try {
          parts = split_by_walls(src.geo, closed, opt.caps, walls,
                                 [&](uint32_t t, int k, uint32_t u, int j) { return seamless(src, t, k, u, j); },
                                 opt.threads, &tm, &ct);
        } catch (const NotGeneralPosition& e) {
          if (attempt < kMaxNudges) continue;
          if (src.closed ? src.self_intersecting() : self_intersects(src.geo, opt.threads)) throw SelfIntersecting{};
          fail_input("", "cannot cut the target: the pattern is still in special position after " +
                             std::to_string(kMaxNudges) + " moves (" + e.what + ")");
        }
      }
      st.seconds_split = secs_since(ts);
      st.seconds_select = tm.select, st.seconds_intersect = tm.intersect, st.seconds_triangulate = tm.triangulate;
      st.seconds_label = tm.label, st.seconds_assemble = tm.assemble;
      st.pairs = ct.pairs, st.segments = ct.segments, st.new_points = ct.new_points;
      st.cut_target = ct.cut_target, st.target_facets = ct.target_facets, st.cut_walls = ct.cut_walls;
    }
    auto tpc = Clock::now();
    size_t hit = 0;
    for (const SplitPart& part : parts) hit += ids[part.volume] >= 0 ? 1 : 0;
    if (hit == 0) {
      r = FractureResult{};
      r.closed_target = closed;
      r.pattern_missed = true;
      Work w;
      w.piece.mesh = target;
      w.piece.source_volume = -1;
      w.geo = src.geo;
      w.cap.assign(src.geo.tris.size(), 0);
      measure(w, closed, opt.density);
      r.pieces.push_back(w.piece);
      r.warnings.push_back("the pattern misses the target: one piece, the target unchanged");
    } else {
      r = assemble(parts, src, p, opt, ids, closed, 0);
    }
    st.seconds_pieces = secs_since(tpc);
    st.output_triangles = r.stats.output_triangles;
    st.volumes_hit = hit;
    st.target_triangles = target.triangles.size();
    r.stats = st;
    size_t open = 0;
    for (const Piece& pc : r.pieces) open += pc.closed ? 0 : 1;
    // A piece that rounding left open (two new points on one float, say): move and cut again.
    if (open == 0 || r.pattern_missed || attempt == kMaxNudges || opt.split == FractureOptions::Split::Corefine) {
      if (open > 0 && !r.pattern_missed)
        r.warnings.push_back(std::to_string(open) + " piece(s) are not closed 2-manifolds after welding by position");
      break;
    }
  }
  r.stats.seconds_total = secs_since(t0);
  return r;
}

}  // namespace

FractureResult fracture_again(const FractureResult& previous, const Pattern& pattern, const Placement& pl,
                              const FractureOptions& opt, int impact_index) {
  Bounds pb;
  for (const PatternVolume& pv : pattern.volumes)
    for (const Vec3& p : pv.mesh.positions) {
      Vec3 w = pl.to_world(p);
      for (int k = 0; k < 3; ++k) pb.lo[k] = std::min(pb.lo[k], w[k]), pb.hi[k] = std::max(pb.hi[k], w[k]);
    }
  FractureResult r;
  r.closed_target = previous.closed_target;
  std::vector<Work> ws;
  bool any = false;
  for (const Piece& p : previous.pieces) {
    FractureResult sub;
    bool cut = false;
    // A part kept whole (not an oriented 2-manifold) stays whole.
    if (p.closed && overlap(bounds_of(p.mesh.positions), pb)) {
      sub = fracture(p.mesh, pattern, pl, opt);
      cut = !sub.pattern_missed;
    }
    if (!cut) {
      Work w;
      w.piece = p;
      w.geo = weld(p.mesh);
      for (int m : p.mesh.tri_material)
        w.cap.push_back(m >= 0 && static_cast<size_t>(m) < p.mesh.materials.size() &&
                        p.mesh.materials[m].name == opt.interior_material);
      ws.push_back(std::move(w));
      continue;
    }
    any = true;
    for (Piece& q : sub.pieces) {
      q.impact = impact_index;
      q.velocity = q.velocity + p.velocity;
      Work w;
      w.piece = std::move(q);
      w.geo = weld(w.piece.mesh);
      for (int m : w.piece.mesh.tri_material)
        w.cap.push_back(m >= 0 && static_cast<size_t>(m) < w.piece.mesh.materials.size() &&
                        w.piece.mesh.materials[m].name == opt.interior_material);
      ws.push_back(std::move(w));
    }
    for (const std::string& s : sub.warnings) r.warnings.push_back(s);
    r.stats.volumes_hit += sub.stats.volumes_hit;
  }
  if (!any) {
    r = previous;
    r.warnings.push_back("impact " + std::to_string(impact_index + 1) + ": the pattern misses every piece");
    return r;
  }
  CapMatch cm = match_caps(ws);
  for (size_t i = 0; i < ws.size(); ++i) {
    ws[i].piece.id = static_cast<int>(i);
    r.stats.output_triangles += ws[i].piece.mesh.triangles.size();
    r.pieces.push_back(std::move(ws[i].piece));
  }
  for (const auto& [pr, a] : cm.area) r.adjacency.push_back({pr.first, pr.second, a});
  return r;
}

std::vector<double> fracture_naive_volumes(const Mesh& target, const Pattern& pattern, const Placement& pl) {
  Bounds box;
  return naive_boolean_volumes(weld(target), place_volumes(wall_topology(pattern), pl, box));
}

}  // namespace crackkit
