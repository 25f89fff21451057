// The bundled meshes, built procedurally (meshes.hpp).
#include "meshes.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <string>
#include <tuple>

#include "crackkit/icosphere.hpp"
#include "crackkit/vec.hpp"

namespace crackdata::shapes {
namespace {

using crackkit::Vec2;
using crackkit::Vec3;



// Emits vertices once per distinct (position, uv, normal), in order of first
// use: deterministic, and seams split only where attributes really differ.
class Builder {
 public:
  uint32_t vertex(Vec3 p, Vec2 t, Vec3 n) {
    p = {p.x + 0.0, p.y + 0.0, p.z + 0.0};  // -0.0 -> +0.0 so positions weld
    auto key = std::make_tuple(p.x, p.y, p.z, t.x, t.y, n.x, n.y, n.z);
    auto it = index_.find(key);
    if (it != index_.end()) return it->second;
    uint32_t id = static_cast<uint32_t>(m_.positions.size());
    m_.positions.push_back(p);
    m_.uvs.push_back(t);
    m_.normals.push_back(crackkit::normalized(n));
    index_.emplace(key, id);
    return id;
  }
  // Adds a triangle, wound so its geometric normal agrees with the vertex
  // normals (which every shape here defines outward); drops zero-area ones.
  void triangle(uint32_t a, uint32_t b, uint32_t c) {
    if (a == b || b == c || a == c) return;
    const auto& P = m_.positions;
    if (P[a] == P[b] || P[b] == P[c] || P[a] == P[c]) return;
    Vec3 g = crackkit::cross(P[b] - P[a], P[c] - P[a]);
    Vec3 n = m_.normals[a] + m_.normals[b] + m_.normals[c];
    if (crackkit::dot(g, n) < 0) std::swap(b, c);
    m_.triangles.push_back({a, b, c});
  }
  // Triangle as given (winding decided by the caller).
  void raw_triangle(uint32_t a, uint32_t b, uint32_t c) { m_.triangles.push_back({a, b, c}); }
  Mesh& mesh() { return m_; }

 private:
  Mesh m_;
  std::map<std::tuple<double, double, double, double, double, double, double, double>, uint32_t> index_;
};

// Rounds to a 1e-6 grid: short OBJ numbers, and bytes that do not hang on
// the last bit of libm's sin/cos. Equal values stay equal, so welds survive.
double q6(double v) { return std::round(v * 1e6) / 1e6 + 0.0; }

// Moves the bounding box centre to the origin, quantises, and gives every
// triangle one material.
Mesh finish(Mesh m, const crackkit::Material& mat) {
  // Drop vertices no triangle uses (the lathe makes both sides of every
  // profile point; the axis and smooth points need only one), keeping order.
  std::vector<int64_t> remap(m.positions.size(), -1);
  Mesh c;
  for (auto& t : m.triangles)
    for (uint32_t& v : t) {
      if (remap[v] < 0) remap[v] = 0;
    }
  uint32_t next = 0;
  for (size_t i = 0; i < remap.size(); ++i)
    if (remap[i] == 0) {
      remap[i] = next++;
      c.positions.push_back(m.positions[i]);
      c.uvs.push_back(m.uvs[i]);
      c.normals.push_back(m.normals[i]);
    }
  for (const auto& t : m.triangles)
    c.triangles.push_back({static_cast<uint32_t>(remap[t[0]]), static_cast<uint32_t>(remap[t[1]]),
                           static_cast<uint32_t>(remap[t[2]])});
  m = std::move(c);
  crackkit::Bounds b = crackkit::bounds(m);
  Vec3 mid = (b.lo + b.hi) * 0.5;
  for (Vec3& p : m.positions) {
    p = p - mid;
    p = {q6(p.x), q6(p.y), q6(p.z)};
  }
  for (Vec3& n : m.normals) n = {q6(n.x), q6(n.y), q6(n.z)};
  for (Vec2& t : m.uvs) t = {q6(t.x), q6(t.y)};
  m.materials = {mat};
  m.tri_material.assign(m.triangles.size(), 0);
  return m;
}

struct ProfilePoint {
  double r, y;
  bool sharp = false;  // a crease: the bands on either side get their own normals
};

enum class LatheUv { Planar, Cylindrical };

// Revolves `prof` with `segments` columns. Points with r == 0 are on the axis
// (one vertex, triangle fans). `skip(i, j)` drops the quad between profile
// points i, i+1 and columns j, j+1 (for the cup's handle holes). Returns, for
// every profile point and column, the vertex the band *after* the point uses
// (at smooth points the same as the band before).
struct Lathe {
  std::vector<std::vector<uint32_t>> after, before;
};
Lathe lathe(Builder& B, const std::vector<ProfilePoint>& prof, int segments, LatheUv uv_mode,
                   double uv_radius, double y_lo, double y_hi,
                   const std::function<bool(size_t, int)>& skip = {}) {
  const size_t n = prof.size();
  auto seg_normal = [&](size_t i) {  // of segment i -> i+1, in (r, y)
    double dr = prof[i + 1].r - prof[i].r, dy = prof[i + 1].y - prof[i].y;
    double l = std::hypot(dr, dy);
    return std::array<double, 2>{-dy / l, dr / l};
  };
  auto point_normal = [&](size_t i, bool after_side) {
    std::array<double, 2> nb{0, 0}, na{0, 0};
    if (i > 0) nb = seg_normal(i - 1);
    if (i + 1 < n) na = seg_normal(i);
    std::array<double, 2> v;
    if (i == 0) v = na;
    else if (i + 1 == n) v = nb;
    else if (prof[i].sharp) v = after_side ? na : nb;
    else v = {nb[0] + na[0], nb[1] + na[1]};
    if (prof[i].r == 0) v = {0, v[1] >= 0 ? 1.0 : -1.0};  // smooth on the axis
    return v;
  };
  auto uv_of = [&](Vec3 p, int j) -> Vec2 {
    if (uv_mode == LatheUv::Planar) return {0.5 + p.x / (2 * uv_radius), 0.5 + p.z / (2 * uv_radius)};
    return {static_cast<double>(j) / segments, (y_hi - p.y) / (y_hi - y_lo)};
  };
  Lathe L;
  L.after.assign(n, std::vector<uint32_t>(static_cast<size_t>(segments) + 1));
  L.before = L.after;
  for (size_t i = 0; i < n; ++i)
    for (int j = 0; j <= segments; ++j) {
      // Positions from j mod segments, so the seam column welds exactly.
      double th = -M_PI + 2 * M_PI * (j % segments) / segments;
      double c = std::cos(th), s = std::sin(th);
      Vec3 p{prof[i].r * c, prof[i].y, prof[i].r * s};
      if (prof[i].r == 0) p = {0, prof[i].y, 0};
      for (int side = 0; side < 2; ++side) {
        auto v = point_normal(i, side == 1);
        Vec3 nn{v[0] * c, v[1], v[0] * s};
        Vec2 t = uv_of(p, j);
        if (prof[i].r == 0 && uv_mode == LatheUv::Cylindrical) t.x = (j + 0.5) / segments;
        (side ? L.after : L.before)[i][static_cast<size_t>(j)] = B.vertex(p, t, nn);
      }
    }
  for (size_t i = 0; i + 1 < n; ++i)
    for (int j = 0; j < segments; ++j) {
      if (skip && skip(i, j)) continue;
      uint32_t a = L.after[i][static_cast<size_t>(j)], b = L.after[i][static_cast<size_t>(j) + 1];
      uint32_t c = L.before[i + 1][static_cast<size_t>(j) + 1], d = L.before[i + 1][static_cast<size_t>(j)];
      // On the axis the quad is a triangle; use the axis vertex of column j,
      // whose u is the middle of this column.
      if (prof[i].r == 0) b = a;
      if (prof[i + 1].r == 0) c = d;
      B.triangle(a, b, c);
      B.triangle(a, c, d);
    }
  return L;
}

crackkit::Material material(const std::string& name) {
  if (name == "glass") return {name, {0.75, 0.88, 0.92, 0.4}, ""};
  if (name == "wood") return {name, {0.55, 0.37, 0.2, 1.0}, ""};
  if (name == "stone") return {name, {0.52, 0.5, 0.48, 1.0}, ""};
  return {name, {0.92, 0.9, 0.85, 1.0}, ""};  // ceramic
}

// A thin round plate, 1.8 across: flat well, sloping marly, rounded rim and a
// foot ring underneath.
Mesh plate() {
  std::vector<ProfilePoint> p = {
      {0, 0.03},       {0.25, 0.03},   {0.5, 0.03},     {0.6, 0.04},  {0.7, 0.075},  {0.78, 0.11},
      {0.84, 0.14},    {0.875, 0.155}, {0.895, 0.15},   {0.9, 0.138}, {0.89, 0.122}, {0.86, 0.105},
      {0.78, 0.07},    {0.7, 0.035},   {0.6, 0.0},      {0.55, -0.01, true}, {0.545, -0.035, true},
      {0.515, -0.035, true}, {0.505, -0.01, true}, {0.25, -0.01}, {0, -0.01}};
  Builder B;
  lathe(B, p, 64, LatheUv::Planar, 0.9, 0, 0);
  return finish(B.mesh(), material("ceramic"));
}

// Bowl profile: inner surface y = 0.06 + 0.42 s^2 over r = 0.74 s, outer
// y = 0.42 s^2 over r = 0.8 s (wall ~0.05), a rounded rim and a foot ring.
std::vector<ProfilePoint> bowl_inner(int steps) {
  std::vector<ProfilePoint> p;
  for (int k = 0; k <= steps; ++k) {
    double s = static_cast<double>(k) / steps;
    p.push_back({0.74 * s, 0.06 + 0.42 * s * s});
  }
  return p;
}
Mesh bowl() {
  std::vector<ProfilePoint> p = bowl_inner(10);
  p.push_back({0.755, 0.49});
  p.push_back({0.775, 0.493});
  p.push_back({0.792, 0.48});
  const int steps = 10;
  for (int k = steps; k >= 0; --k) {
    double s = 0.35 + 0.65 * static_cast<double>(k) / steps;
    p.push_back({0.8 * s, 0.42 * s * s});
  }
  p.back().sharp = true;
  p.push_back({0.27, -0.03, true});
  p.push_back({0.23, -0.03, true});
  p.push_back({0.22, 0.0, true});
  p.push_back({0.11, 0.0});
  p.push_back({0, 0.0});
  Builder B;
  lathe(B, p, 64, LatheUv::Planar, 0.8, 0, 0);
  return finish(B.mesh(), material("ceramic"));
}

// The bowl's inner surface alone: a single-sided, open surface (a hollow
// object with no thickness). Oriented with normals on the convex side
// (outside/below), as the outer skin of a hollow shell.
Mesh open_bowl() {
  std::vector<ProfilePoint> inner = bowl_inner(16);
  // Travelling outward along y = 0.06 + 0.42 s^2, the left normal points up
  // into the cavity; reverse the profile so it points out of the shell.
  std::reverse(inner.begin(), inner.end());
  Builder B;
  lathe(B, inner, 64, LatheUv::Planar, 0.74, 0, 0);
  return finish(B.mesh(), material("ceramic"));
}

// A unit-scale cup (1.0 tall) with a handle: genus 1, one closed surface.
Mesh cup() {
  const double top = 0.5, bottom = -0.5;
  std::vector<ProfilePoint> p;
  // Inside: bottom centre outward, rounded inner corner, up the inner wall.
  p.push_back({0, -0.44});
  p.push_back({0.17, -0.44});
  p.push_back({0.29, -0.44});
  p.push_back({0.31, -0.435});
  p.push_back({0.322, -0.42});
  for (int k = 1; k <= 12; ++k) {
    double t = k / 12.0;
    p.push_back({0.325 + (0.38 - 0.325) * t, -0.42 + (0.485 + 0.42) * t});
  }
  // Rim.
  p.push_back({0.388, 0.497});
  p.push_back({0.4, top});
  p.push_back({0.412, 0.497});
  // Outer wall: uniform rows, the handle's holes are cut into these.
  const size_t wall0 = p.size();
  const int rows = 24;
  for (int k = 0; k <= rows; ++k) {
    double t = static_cast<double>(k) / rows;
    p.push_back({0.42 + (0.345 - 0.42) * t, 0.485 + (-0.455 - 0.485) * t});
  }
  p.push_back({0.338, -0.485});
  p.push_back({0.32, bottom});
  p.push_back({0.16, bottom});
  p.push_back({0, bottom});

  const int N = 64;
  const int jc = N / 2;  // column at theta = 0 (+x), where the handle goes
  const int w = 2, h = 3;
  const int j0 = jc - w / 2;
  const size_t k_up = 4, k_down = 17;  // first wall row of each hole
  auto in_hole = [&](size_t i, int j) {
    for (size_t k0 : {k_up, k_down})
      if (i >= wall0 + k0 && i < wall0 + k0 + h && j >= j0 && j < j0 + w) return true;
    return false;
  };
  Builder B;
  Lathe L = lathe(B, p, N, LatheUv::Cylindrical, 1, bottom, top, in_hole);
  Mesh& m = B.mesh();

  // Hole boundary loops, walked the same way round in each hole's own frame
  // (rows flipped for the lower hole, whose frame looks back at the wall).
  auto loop = [&](size_t k0, bool flip) {
    std::vector<std::pair<int, int>> walk;  // (row offset, column offset)
    for (int c = 0; c < w; ++c) walk.push_back({0, c});
    for (int r = 0; r < h; ++r) walk.push_back({r, w});
    for (int c = w; c > 0; --c) walk.push_back({h, c});
    for (int r = h; r > 0; --r) walk.push_back({r, 0});
    std::vector<Vec3> pts;
    for (auto [r, c] : walk) {
      int row = flip ? h - r : r;
      pts.push_back(m.positions[L.after[wall0 + k0 + static_cast<size_t>(row)][static_cast<size_t>(j0 + c)]]);
    }
    return pts;
  };
  std::vector<Vec3> up = loop(k_up, false), down = loop(k_down, true);
  auto centre = [](const std::vector<Vec3>& v) {
    Vec3 c;
    for (const Vec3& q : v) c += q;
    return c / static_cast<double>(v.size());
  };
  Vec3 p0 = centre(up), p3 = centre(down);
  const double reach = 0.36;
  Vec3 p1 = p0 + Vec3{reach, 0.04, 0}, p2 = p3 + Vec3{reach, -0.04, 0};
  auto bez = [&](double t) {
    double a = 1 - t;
    return p0 * (a * a * a) + p1 * (3 * a * a * t) + p2 * (3 * a * t * t) + p3 * (t * t * t);
  };
  auto bez_d = [&](double t) {
    double a = 1 - t;
    return (p1 - p0) * (3 * a * a) + (p2 - p1) * (6 * a * t) + (p3 - p2) * (3 * t * t);
  };
  const Vec3 Bz{0, 0, 1};
  // Loop vertices in the start frame (T = +x, N = z x T = +y, B = +z).
  double ha = 0, hb = 0;
  std::vector<std::array<double, 2>> local;
  for (const Vec3& q : up) {
    local.push_back({q.y - p0.y, q.z - p0.z});
    ha = std::max(ha, std::fabs(q.y - p0.y));
    hb = std::max(hb, std::fabs(q.z - p0.z));
  }
  const double ea = 0.85 * ha, eb = 0.85 * hb;  // the tube's elliptic section
  const int S = 28;
  const size_t M = up.size();
  std::vector<std::vector<uint32_t>> ring(S + 1, std::vector<uint32_t>(M));
  for (int s = 0; s <= S; ++s) {
    double t = static_cast<double>(s) / S;
    Vec3 c = bez(t), T = crackkit::normalized(bez_d(t));
    Vec3 Nn = crackkit::cross(Bz, T);
    double wgt = [&] {
      auto sm = [](double x) {
        x = std::clamp(x / 0.22, 0.0, 1.0);
        return x * x * (3 - 2 * x);
      };
      return sm(t) * sm(1 - t);
    }();
    for (size_t k = 0; k < M; ++k) {
      double phi = std::atan2(local[k][1] / hb, local[k][0] / ha);
      double a = local[k][0] + (ea * std::cos(phi) - local[k][0]) * wgt;
      double b = local[k][1] + (eb * std::sin(phi) - local[k][1]) * wgt;
      Vec3 q = c + Nn * a + Bz * b;
      if (s == 0) q = up[k];
      if (s == S) q = down[k];
      Vec3 nrm = crackkit::normalized(Nn * (a / (ea * ea)) + Bz * (b / (eb * eb)));
      double th = std::atan2(q.z, q.x);
      Vec2 uv{(th + M_PI) / (2 * M_PI), (top - q.y) / (top - bottom)};
      ring[static_cast<size_t>(s)][k] = B.vertex(q, uv, nrm);
    }
  }
  // Tube quads; their winding must run against the wall's at the shared hole
  // edges, which fixes it for the whole tube: try one way, else the other.
  size_t wall_tris = m.triangles.size();
  for (int flip = 0; flip < 2; ++flip) {
    m.triangles.resize(wall_tris);
    for (int s = 0; s < S; ++s)
      for (size_t k = 0; k < M; ++k) {
        uint32_t a = ring[static_cast<size_t>(s)][k], b = ring[static_cast<size_t>(s)][(k + 1) % M];
        uint32_t c = ring[static_cast<size_t>(s) + 1][(k + 1) % M], d = ring[static_cast<size_t>(s) + 1][k];
        if (flip) {
          B.raw_triangle(a, c, b);
          B.raw_triangle(a, d, c);
        } else {
          B.raw_triangle(a, b, c);
          B.raw_triangle(a, c, d);
        }
      }
    if (crackkit::is_closed_manifold(m)) break;
  }
  return finish(m, material("ceramic"));
}

// Icosahedron subdivided `levels` times onto a sphere of `radius`; smooth
// normals, longitude/latitude UVs with the seam split at u = 0/1.
Mesh icosphere(double radius, int levels) {
  crackkit::UnitIcosphere sphere = crackkit::unit_icosphere(levels);
  const std::vector<Vec3>& v = sphere.positions;
  const std::vector<std::array<uint32_t, 3>>& f = sphere.triangles;
  Builder B;
  for (const auto& tr : f) {
    std::array<Vec2, 3> uv;
    std::array<bool, 3> pole{};
    for (int k = 0; k < 3; ++k) {
      const Vec3& d = v[tr[k]];
      pole[k] = std::hypot(d.x, d.z) < 1e-12;
      uv[k] = {(std::atan2(d.z, d.x) + M_PI) / (2 * M_PI), std::acos(std::clamp(d.y, -1.0, 1.0)) / M_PI};
    }
    // Across the seam: lift the small u's by one (u then runs to about 1.17
    // on those triangles: textures wrap, as glTF's default sampler does).
    double umax = 0;
    for (int k = 0; k < 3; ++k)
      if (!pole[k]) umax = std::max(umax, uv[k].x);
    for (int k = 0; k < 3; ++k)
      if (!pole[k] && umax - uv[k].x > 0.5) uv[k].x += 1;
    for (int k = 0; k < 3; ++k)
      if (pole[k]) {  // a pole takes the mean u of the other two corners
        double s = 0;
        int c = 0;
        for (int o = 0; o < 3; ++o)
          if (!pole[o]) s += uv[o].x, ++c;
        uv[k].x = c ? s / c : 0.5;
      }
    uint32_t id[3];
    for (int k = 0; k < 3; ++k) id[k] = B.vertex(v[tr[k]] * radius, uv[k], v[tr[k]]);
    B.triangle(id[0], id[1], id[2]);
  }
  return finish(B.mesh(), material("glass"));
}

// A box 1.2 x 0.8 x 1.0: four vertices per face with the face's normal, each
// face mapping the whole texture.
Mesh box() {
  const Vec3 h{0.6, 0.4, 0.5};
  Builder B;
  for (int axis = 0; axis < 3; ++axis)
    for (int sign : {-1, 1}) {
      Vec3 n;
      n[axis] = sign;
      int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
      uint32_t id[4];
      const double c[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
      for (int k = 0; k < 4; ++k) {
        Vec3 p;
        p[axis] = sign * h[axis];
        p[a1] = c[k][0] * h[a1];
        p[a2] = c[k][1] * h[a2];
        id[k] = B.vertex(p, {(c[k][0] + 1) / 2, (1 - c[k][1]) / 2}, n);
      }
      B.triangle(id[0], id[1], id[2]);
      B.triangle(id[0], id[2], id[3]);
    }
  return finish(B.mesh(), material("wood"));
}

// Taubin's heart, (x^2 + 9/4 y^2 + z^2 - 1)^3 - x^2 z^3 - 9/80 y^2 z^3 = 0
// (z up in its own frame; +Y up here), star-shaped about its centre: a
// 30 x 32 latitude/longitude sphere (1856 triangles) with each vertex moved
// along its ray onto the surface (bisection). Smooth area-weighted normals.
Mesh heart() {
  auto F = [](Vec3 p) {  // p in our frame: Taubin (x, y, z) = (p.x, p.z, p.y)
    double x = p.x, y = p.z, z = p.y;
    double a = x * x + 2.25 * y * y + z * z - 1;
    return a * a * a - x * x * z * z * z - 0.1125 * y * y * z * z * z;
  };
  auto surface = [&](Vec3 d) {
    double lo = 0, hi = 0;
    for (double r = 0.02; r < 3; r += 0.02)
      if (F(d * r) > 0) {
        hi = r;
        break;
      }
    lo = hi - 0.02;
    for (int it = 0; it < 60; ++it) {
      double mid = 0.5 * (lo + hi);
      (F(d * mid) > 0 ? hi : lo) = mid;
    }
    return d * (0.5 * (lo + hi));
  };
  const int nlat = 30, nlon = 32;
  const double scale = 0.7;
  auto point = [&](int i, int j) {
    double th = M_PI * i / nlat, ph = 2 * M_PI * (j % nlon) / nlon;
    if (i == 0 || i == nlat) return surface({0, i == 0 ? 1.0 : -1.0, 0}) * scale;
    return surface({std::sin(th) * std::cos(ph), std::cos(th), std::sin(th) * std::sin(ph)}) * scale;
  };
  // Positions first (welded), then area-weighted normals per position.
  std::vector<std::vector<Vec3>> P(nlat + 1, std::vector<Vec3>(nlon + 1));
  for (int i = 0; i <= nlat; ++i)
    for (int j = 0; j <= nlon; ++j) P[i][j] = point(i, j);
  struct Tri {
    int i[3], j[3];
  };
  std::vector<Tri> tris;
  for (int i = 0; i < nlat; ++i)
    for (int j = 0; j < nlon; ++j) {
      if (i > 0) tris.push_back({{i, i + 1, i}, {j, j, j + 1}});
      if (i + 1 < nlat) tris.push_back({{i, i + 1, i + 1}, {j + 1, j, j + 1}});
    }
  std::map<std::array<double, 3>, Vec3> nsum;
  auto key = [](Vec3 p) { return std::array<double, 3>{p.x + 0.0, p.y + 0.0, p.z + 0.0}; };
  for (const Tri& t : tris) {
    Vec3 a = P[t.i[0]][t.j[0]], b = P[t.i[1]][t.j[1]], c = P[t.i[2]][t.j[2]];
    Vec3 g = crackkit::cross(b - a, c - a);
    if (crackkit::dot(g, a + b + c) < 0) g = -g;  // outward (star-shaped about the centre)
    for (Vec3 q : {a, b, c}) nsum[key(q)] += g;
  }
  Builder B;
  for (const Tri& t : tris) {
    uint32_t id[3];
    for (int k = 0; k < 3; ++k) {
      int i = t.i[k], j = t.j[k];
      Vec2 uv{static_cast<double>(j) / nlon, static_cast<double>(i) / nlat};
      if (i == 0 || i == nlat) {  // pole: the u of the triangle's middle
        uv.x = (std::min({t.j[0], t.j[1], t.j[2]}) + 0.5) / nlon;
      }
      id[k] = B.vertex(P[i][j], uv, nsum[key(P[i][j])]);
    }
    B.triangle(id[0], id[1], id[2]);
  }
  return finish(B.mesh(), material("stone"));
}

}  // namespace

const std::vector<MeshSpec>& meshes() {
  static const std::vector<MeshSpec> all = {
      {"plate.obj", "thin round plate with rim and foot ring, closed, planar top-view UVs", plate},
      {"bowl.obj", "shallow bowl with wall thickness and foot ring, closed, planar UVs", bowl},
      {"cup.obj", "cup with a handle, one closed genus-1 surface, cylindrical UVs", cup},
      {"icosphere.obj", "icosphere r=0.8 (3 subdivisions, 1280 triangles), closed, lat/long UVs", [] { return icosphere(0.8, 3); }},
      {"box.obj", "box 1.2 x 0.8 x 1.0, closed, one UV square per face", box},
      {"heart.obj", "Taubin heart surface (1856 triangles), closed, smooth, lat/long UVs", heart},
      {"open_bowl.obj", "single-sided open bowl surface (hollow object, not closed), planar UVs", open_bowl},
  };
  return all;
}

}  // namespace crackdata::shapes
