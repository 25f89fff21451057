// Attributes on the split surface: each new corner's normal and UV from the
// target triangle it lies in, caps' planar UVs in pattern space, vertices
// shared where material, normal and UV are the same bits; and the test that
// lets coplanar target triangles be cut as one polygon (seamless).
#include "fracture_detail.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "crackkit/geometry.hpp"

namespace crackkit::fracture_detail {

namespace {

// The UV of a target corner: its own, or (no UVs) the planar projection in
// pattern space that caps use too.
Vec2 corner_uv(const Mesh& m, uint32_t t, int k, const Placement& pl) {
  const auto& tr = m.triangles[t];
  if (m.has_uvs()) return m.uvs[tr[k]];
  Vec3 fn = normalized(tri_normal_raw(m.positions[tr[0]], m.positions[tr[1]], m.positions[tr[2]]));
  Vec3 q = (m.positions[tr[k]] - pl.origin) / pl.scale_xy;
  return planar_uv({dot(q, pl.axis_x), dot(q, pl.axis_y), dot(q, -pl.direction)}, fn);
}

struct VKey {
  uint32_t pos;
  int mat;
  uint64_t n[3], uv[2];
  bool operator==(const VKey& o) const {
    return pos == o.pos && mat == o.mat && std::memcmp(n, o.n, sizeof n) == 0 && std::memcmp(uv, o.uv, sizeof uv) == 0;
  }
};

}  // namespace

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

Work attribute(const SplitPart& part, const std::vector<uint32_t>& tris, const Source& src, const Placement& pl,
               const std::vector<Material>& materials, int interior) {
  Work w;
  Mesh& out = w.piece.mesh;
  out.materials = materials;
  // Output vertices at one position, chained from that position: a vertex is
  // shared when material, normal and UV are the same bits.
  std::vector<uint32_t> head(part.mesh.points.size(), UINT32_MAX), next, gindex(part.mesh.points.size(), UINT32_MAX);
  std::vector<VKey> keys;
  // Room for every vertex once and a seam's worth more: no regrowth on the way.
  const size_t room = part.mesh.points.size() + part.mesh.points.size() / 4 + 16;
  out.positions.reserve(room), out.normals.reserve(room), out.uvs.reserve(room), keys.reserve(room), next.reserve(room);
  out.triangles.reserve(tris.size()), out.tri_material.reserve(tris.size()), w.cap.reserve(tris.size());
  w.geo.tris.reserve(tris.size()), w.geo.points.reserve(part.mesh.points.size());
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

}  // namespace crackkit::fracture_detail
