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
#include <numeric>
#include <unordered_map>

#include "crackkit/error.hpp"
#include "crackkit/fracture_split.hpp"
#include "crackkit/geometry.hpp"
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
using EdgeKey = uint64_t;
EdgeKey edge_key(uint32_t a, uint32_t b) { return (static_cast<uint64_t>(a) << 32) | b; }

Vec3 tri_normal_raw(Vec3 a, Vec3 b, Vec3 c) { return cross(b - a, c - a); }

// Welds a mesh's positions (exact equality); triangle order and count kept.
GeoMesh weld(const Mesh& m) {
  GeoMesh g;
  std::unordered_map<Vec3, uint32_t, PosHash> idx;
  std::vector<uint32_t> remap(m.positions.size());
  for (size_t i = 0; i < m.positions.size(); ++i) {
    auto [it, fresh] = idx.try_emplace(m.positions[i], static_cast<uint32_t>(g.points.size()));
    if (fresh) g.points.push_back(m.positions[i]);
    remap[i] = it->second;
  }
  g.tris.reserve(m.triangles.size());
  for (const auto& t : m.triangles) g.tris.push_back({remap[t[0]], remap[t[1]], remap[t[2]]});
  return g;
}

// Edge use on a welded mesh: closed (every edge used once each way),
// open-but-oriented, or broken (an edge used twice the same way or by > 2 faces).
enum class Topo { Closed, Open, NonManifold };
Topo topology(const GeoMesh& g, size_t* bad_edges = nullptr) {
  std::unordered_map<EdgeKey, int> directed;
  directed.reserve(g.tris.size() * 3);
  size_t bad = 0, degenerate = 0;
  for (const auto& t : g.tris) {
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) ++degenerate;
    for (int k = 0; k < 3; ++k)
      if (++directed[edge_key(t[k], t[(k + 1) % 3])] > 1) ++bad;
  }
  bool open = false;
  for (const auto& [e, n] : directed) {
    auto it = directed.find(edge_key(static_cast<uint32_t>(e & 0xffffffffu), static_cast<uint32_t>(e >> 32)));
    if (it == directed.end()) open = true;
  }
  if (bad_edges) *bad_edges = bad + degenerate;
  if (bad || degenerate) return Topo::NonManifold;
  return open ? Topo::Open : Topo::Closed;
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

// The target with corner attributes ready for interpolation.
struct Source {
  const Mesh* mesh;
  GeoMesh geo;
  std::vector<std::array<Vec3, 3>> corner_normal;
  std::vector<std::array<Vec2, 3>> corner_uv;
};

Source prepare_source(const Mesh& m, const Placement& pl) {
  Source s;
  s.mesh = &m;
  s.geo = weld(m);
  size_t nt = m.triangles.size();
  s.corner_normal.resize(nt);
  s.corner_uv.resize(nt);
  std::vector<Vec3> vn;
  if (!m.has_normals()) {  // smooth normals on the welded mesh (area weighted)
    vn.assign(s.geo.points.size(), Vec3{});
    for (const auto& t : s.geo.tris) {
      Vec3 n = tri_normal_raw(s.geo.points[t[0]], s.geo.points[t[1]], s.geo.points[t[2]]);
      for (int k = 0; k < 3; ++k) vn[t[k]] += n;
    }
  }
  for (size_t t = 0; t < nt; ++t) {
    const auto& tr = m.triangles[t];
    Vec3 fn = normalized(tri_normal_raw(m.positions[tr[0]], m.positions[tr[1]], m.positions[tr[2]]));
    for (int k = 0; k < 3; ++k) {
      s.corner_normal[t][k] = m.has_normals() ? m.normals[tr[k]] : normalized(vn[s.geo.tris[t][k]]);
      if (!(length(s.corner_normal[t][k]) > 0)) s.corner_normal[t][k] = fn;
      if (m.has_uvs()) {
        s.corner_uv[t][k] = m.uvs[tr[k]];
      } else {
        Vec3 q = (m.positions[tr[k]] - pl.origin) / pl.scale_xy;
        s.corner_uv[t][k] = planar_uv({dot(q, pl.axis_x), dot(q, pl.axis_y), dot(q, -pl.direction)}, fn);
      }
    }
  }
  return s;
}

struct VKey {
  uint32_t pos;
  int mat;
  uint64_t n[3], uv[2];
  bool operator==(const VKey& o) const {
    return pos == o.pos && mat == o.mat && std::memcmp(n, o.n, sizeof n) == 0 && std::memcmp(uv, o.uv, sizeof uv) == 0;
  }
};
struct VKeyHash {
  size_t operator()(const VKey& k) const {
    uint64_t h = k.pos * 0x9E3779B97F4A7C15ULL ^ static_cast<uint64_t>(k.mat);
    for (uint64_t v : k.n) h = (h ^ v) * 0x100000001B3ULL;
    for (uint64_t v : k.uv) h = (h ^ v) * 0x100000001B3ULL;
    return static_cast<size_t>(h ^ (h >> 29));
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
  std::unordered_map<VKey, uint32_t, VKeyHash> vindex;
  std::unordered_map<uint32_t, uint32_t> gindex;
  auto vertex = [&](uint32_t gpos, int mat, Vec3 n, Vec2 uv) {
    VKey k{gpos, mat, {bits(n.x), bits(n.y), bits(n.z)}, {bits(uv.x), bits(uv.y)}};
    auto [it, fresh] = vindex.try_emplace(k, static_cast<uint32_t>(out.positions.size()));
    if (fresh) {
      out.positions.push_back(part.mesh.points[gpos]);
      out.normals.push_back(n);
      out.uvs.push_back(uv);
    }
    return it->second;
  };
  auto gvertex = [&](uint32_t gpos) {
    auto [it, fresh] = gindex.try_emplace(gpos, static_cast<uint32_t>(w.geo.points.size()));
    if (fresh) w.geo.points.push_back(part.mesh.points[gpos]);
    return it->second;
  };
  for (uint32_t t : tris) {
    const auto& tr = part.mesh.tris[t];
    int s = part.src[t];
    std::array<uint32_t, 3> o{};
    if (s >= 0) {
      const auto& st = src.mesh->triangles[s];
      Vec3 a = src.mesh->positions[st[0]], b = src.mesh->positions[st[1]], c = src.mesh->positions[st[2]];
      int mat = src.mesh->tri_material.empty() ? 0 : src.mesh->tri_material[s];
      for (int k = 0; k < 3; ++k) {
        Vec3 p = part.mesh.points[tr[k]];
        Vec3 l = barycentric(p, a, b, c);
        Vec3 n = normalized(src.corner_normal[s][0] * l.x + src.corner_normal[s][1] * l.y + src.corner_normal[s][2] * l.z);
        Vec2 uv = src.corner_uv[s][0] * l.x + src.corner_uv[s][1] * l.y + src.corner_uv[s][2] * l.z;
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

// Edge-connected components of a welded mesh, in order of first triangle.
std::vector<std::vector<uint32_t>> islands(const GeoMesh& g) {
  std::vector<uint32_t> parent(g.tris.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  std::unordered_map<EdgeKey, uint32_t> first;
  first.reserve(g.tris.size() * 3);
  for (uint32_t t = 0; t < g.tris.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      uint32_t a = g.tris[t][k], b = g.tris[t][(k + 1) % 3];
      auto [it, fresh] = first.try_emplace(edge_key(std::min(a, b), std::max(a, b)), t);
      if (!fresh) {
        uint32_t x = find(it->second), y = find(t);
        if (x != y) parent[std::max(x, y)] = std::min(x, y);
      }
    }
  std::vector<std::vector<uint32_t>> out;
  std::unordered_map<uint32_t, size_t> which;
  for (uint32_t t = 0; t < g.tris.size(); ++t) {
    uint32_t r = find(t);
    auto [it, fresh] = which.try_emplace(r, out.size());
    if (fresh) out.emplace_back();
    out[it->second].push_back(t);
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
  pc.closed = topology(g) == Topo::Closed;
  if (closed_target) {
    pc.volume = vol6 / 6;
    pc.centroid = vol6 != 0 ? ref + acc / (4 * vol6) : ref;
    pc.mass = density * pc.volume;
  } else {
    pc.volume = 0;
    pc.centroid = pc.area > 0 ? ref + aacc / pc.area : ref;
    pc.mass = density * pc.area;
  }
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
  for (size_t t = 0; t < w.geo.tris.size(); ++t) {
    if (drop[t]) continue;
    o.piece.mesh.triangles.push_back(w.piece.mesh.triangles[t]);
    o.piece.mesh.tri_material.push_back(w.piece.mesh.tri_material[t]);
    o.geo.tris.push_back(w.geo.tris[t]);
    o.cap.push_back(w.cap[t]);
  }
  o.geo.points = w.geo.points;  // unused points are harmless for the measures; compacted on output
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
      if (!ws[i].cap[t]) continue;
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

Vec3 velocity_of(const Piece& p, const Placement& pl) {
  if (p.source_volume < 0) return {};
  Vec3 d = p.centroid - pl.origin;
  double r = length(d);
  Vec3 dir = r > 0 ? d / r : pl.direction;
  return dir * (pl.force * pl.scale_xy * std::exp(-r / pl.scale_xy));
}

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
  std::vector<Work> ws;
  for (const SplitPart& part : parts) {
    std::vector<uint32_t> all(part.mesh.tris.size());
    std::iota(all.begin(), all.end(), 0);
    Work whole = attribute(part, all, src, pl, materials, interior);
    std::vector<std::vector<uint32_t>> isl = islands(whole.geo);
    // Cavities (inward islands) belong to the island that contains them.
    std::vector<double> vols(isl.size(), 0);
    if (closed) {
      for (size_t i = 0; i < isl.size(); ++i) {
        GeoMesh g;
        g.points = whole.geo.points;
        for (uint32_t t : isl[i]) g.tris.push_back(whole.geo.tris[t]);
        vols[i] = geo_volume(g);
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
    for (auto& one : isl) {
      if (one.empty()) continue;
      std::sort(one.begin(), one.end());
      std::vector<char> drop(whole.geo.tris.size(), 1);
      for (uint32_t t : one) drop[t] = 0;
      Work w = isl.size() == 1 ? whole : subset(whole, drop);
      w.piece.source_volume = volume_ids[part.volume];
      w.piece.impact = impact_index;
      measure(w, closed, opt.density);
      ws.push_back(std::move(w));
    }
  }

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
    p.velocity = velocity_of(p, pl);
    r.stats.output_triangles += p.mesh.triangles.size();
    r.pieces.push_back(std::move(p));
  }
  for (const auto& [pr, a] : cm.area) r.adjacency.push_back({pr.first, pr.second, a});
  return r;
}

}  // namespace

FractureResult fracture(const Mesh& target, const Pattern& pattern, const Placement& pl, const FractureOptions& opt) {
  auto t0 = Clock::now();
  if (target.triangles.empty()) fail_input("", "the target has no triangles");
  if (!(opt.density > 0)) fail_usage("--density: must be positive");
  Source src = prepare_source(target, pl);
  size_t bad = 0;
  Topo topo = topology(src.geo, &bad);
  if (topo == Topo::NonManifold)
    fail_input("", "the target is not an oriented 2-manifold (" + std::to_string(bad) +
                       " non-manifold, doubly used or degenerate edges/triangles); repair it (e.g. meshfix, "
                       "CGAL PMP::repair_polygon_soup) first");
  bool closed = topo == Topo::Closed;
  std::vector<std::string> warnings;
  if (closed && geo_volume(src.geo) < 0) {
    fail_input("", "the target is closed but inside out (negative volume): flip its triangles first");
  }

  // Pattern volumes in world space, and their hull (faces no two volumes share).
  std::vector<SplitVolume> vols;
  std::vector<int> ids;
  std::unordered_map<std::string, int> face_count;
  auto face_key = [](Vec3 a, Vec3 b, Vec3 c) {
    std::array<Vec3, 3> v{a, b, c};
    std::sort(v.begin(), v.end(), [](Vec3 p, Vec3 q) {
      return std::tie(p.x, p.y, p.z) < std::tie(q.x, q.y, q.z);
    });
    std::string k(72, '\0');
    std::memcpy(k.data(), v.data(), 72);
    return k;
  };
  Bounds pb;
  for (const PatternVolume& pv : pattern.volumes) {
    SplitVolume sv;
    sv.mesh = weld(pv.mesh);
    for (Vec3& p : sv.mesh.points) p = pl.to_world(p);
    for (const auto& t : sv.mesh.tris) face_count[face_key(sv.mesh.points[t[0]], sv.mesh.points[t[1]], sv.mesh.points[t[2]])]++;
    Bounds b = bounds_of(sv.mesh.points);
    for (int k = 0; k < 3; ++k) pb.lo[k] = std::min(pb.lo[k], b.lo[k]), pb.hi[k] = std::max(pb.hi[k], b.hi[k]);
    vols.push_back(std::move(sv));
    ids.push_back(pv.id);
  }
  if (vols.empty()) fail_input(pattern.path, "the pattern has no volumes");
  SplitVolume hull;
  hull.keep_inside = false;
  {
    std::unordered_map<Vec3, uint32_t, PosHash> idx;
    for (const SplitVolume& v : vols)
      for (const auto& t : v.mesh.tris) {
        const Vec3 a = v.mesh.points[t[0]], b = v.mesh.points[t[1]], c = v.mesh.points[t[2]];
        if (face_count[face_key(a, b, c)] != 1) continue;
        std::array<uint32_t, 3> o{};
        for (int k = 0; k < 3; ++k) {
          Vec3 p = v.mesh.points[t[k]];
          auto [it, fresh] = idx.try_emplace(p, static_cast<uint32_t>(hull.mesh.points.size()));
          if (fresh) hull.mesh.points.push_back(p);
          o[k] = it->second;
        }
        hull.mesh.tris.push_back(o);
      }
    if (topology(hull.mesh) != Topo::Closed)
      fail_input(pattern.path, "the crack volumes do not tile a closed region (their shared walls differ)");
  }
  vols.push_back(std::move(hull));
  ids.push_back(-1);

  Bounds tb = bounds_of(src.geo.points);
  FractureResult r;
  SplitTimings timings;
  auto ts = Clock::now();
  std::vector<SplitPart> parts;
  if (overlap(tb, pb)) parts = split_by_volumes(src.geo, closed, opt.caps, vols, &timings);
  double split_s = std::chrono::duration<double>(Clock::now() - ts).count();
  size_t hit = 0;
  for (const SplitPart& p : parts) hit += vols[p.volume].keep_inside ? 1 : 0;
  if (hit == 0) {
    r.closed_target = closed;
    r.pattern_missed = true;
    Piece p;
    p.mesh = target;
    p.source_volume = -1;
    Work w;
    w.piece = p;
    w.geo = src.geo;
    w.cap.assign(src.geo.tris.size(), 0);
    measure(w, closed, opt.density);
    r.pieces.push_back(w.piece);
    r.warnings.push_back("the pattern misses the target: one piece, the target unchanged");
  } else {
    r = assemble(parts, src, pl, opt, ids, closed, 0);
  }
  for (const std::string& w : warnings) r.warnings.push_back(w);
  r.stats.target_triangles = target.triangles.size();
  r.stats.volumes_hit = hit;
  r.stats.seconds_split = split_s;
  r.stats.seconds_select = timings.select;
  r.stats.seconds_build = timings.build;
  r.stats.seconds_corefine = timings.corefine;
  r.stats.seconds_classify = timings.classify;
  r.stats.seconds_assemble = timings.assemble;
  r.stats.seconds_total = std::chrono::duration<double>(Clock::now() - t0).count();
  return r;
}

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
    if (overlap(bounds_of(p.mesh.positions), pb)) {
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
  GeoMesh t = weld(target);
  std::vector<SplitVolume> vols;
  for (const PatternVolume& pv : pattern.volumes) {
    SplitVolume sv;
    sv.mesh = weld(pv.mesh);
    for (Vec3& p : sv.mesh.points) p = pl.to_world(p);
    vols.push_back(std::move(sv));
  }
  // The union of all volumes, for the rest: the hull as fracture() builds it.
  std::map<std::string, int> count;
  auto key = [](Vec3 a, Vec3 b, Vec3 c) {
    std::array<Vec3, 3> v{a, b, c};
    std::sort(v.begin(), v.end(), [](Vec3 p, Vec3 q) { return std::tie(p.x, p.y, p.z) < std::tie(q.x, q.y, q.z); });
    std::string k(72, '\0');
    std::memcpy(k.data(), v.data(), 72);
    return k;
  };
  for (const auto& v : vols)
    for (const auto& tr : v.mesh.tris) count[key(v.mesh.points[tr[0]], v.mesh.points[tr[1]], v.mesh.points[tr[2]])]++;
  SplitVolume hull;
  hull.keep_inside = false;
  std::unordered_map<Vec3, uint32_t, PosHash> idx;
  for (const auto& v : vols)
    for (const auto& tr : v.mesh.tris) {
      if (count[key(v.mesh.points[tr[0]], v.mesh.points[tr[1]], v.mesh.points[tr[2]])] != 1) continue;
      std::array<uint32_t, 3> o{};
      for (int k = 0; k < 3; ++k) {
        auto [it, fresh] = idx.try_emplace(v.mesh.points[tr[k]], static_cast<uint32_t>(hull.mesh.points.size()));
        if (fresh) hull.mesh.points.push_back(v.mesh.points[tr[k]]);
        o[k] = it->second;
      }
      hull.mesh.tris.push_back(o);
    }
  vols.push_back(std::move(hull));
  return naive_boolean_volumes(t, vols);
}

}  // namespace crackkit
