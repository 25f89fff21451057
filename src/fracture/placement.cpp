// Surface queries and placement (report §4.4): snapping an impact to the
// target, ray hits, the (u,v) that picks a library entry, and where the pattern
// goes (orientation, sizing, the lift of its top band).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "crackkit/error.hpp"
#include "crackkit/fracture.hpp"
#include "crackkit/geometry.hpp"
#include "crackkit/rng.hpp"

namespace crackkit {

namespace {

SurfaceHit make_hit(const Mesh& m, int t, Vec3 p, double dist) {
  SurfaceHit h;
  h.point = p;
  h.triangle = t;
  h.distance = dist;
  const auto& tr = m.triangles[t];
  Vec3 a = m.positions[tr[0]], b = m.positions[tr[1]], c = m.positions[tr[2]];
  h.barycentric = barycentric(p, a, b, c);
  Vec3 n = normalized(cross(b - a, c - a));
  if (m.has_normals()) {
    Vec3 s = m.normals[tr[0]] * h.barycentric.x + m.normals[tr[1]] * h.barycentric.y + m.normals[tr[2]] * h.barycentric.z;
    // Interpolated normals that disagree with the winding (bad files) lose to the face normal.
    if (length(s) > 0 && dot(s, n) > 0) n = normalized(s);
  }
  h.normal = n;
  return h;
}

// The snap's result once the nearest triangle `bt` (closest point bp, squared
// distance d2) is known; bt < 0: none (non-finite coordinates).
SurfaceHit finish_snap(const Mesh& m, Vec3 p, double max_distance, int bt, Vec3 bp, double d2) {
  if (bt < 0) fail_input("", "the impact has no nearest surface point (coordinates not finite)");
  double dist = std::sqrt(d2);
  if (max_distance >= 0 && dist > max_distance) {
    char buf[256];
    std::snprintf(buf, sizeof buf, "impact %g,%g,%g is %g from the surface (more than %g, 10%% of the target's size)",
                  p.x, p.y, p.z, dist, max_distance);
    fail_input("", buf);
  }
  return make_hit(m, bt, bp, dist);
}

Vec2 surface_uv_in(const Mesh& m, const Bounds& b, const SurfaceHit& hit) {
  if (m.has_uvs() && hit.triangle >= 0) {
    const auto& tr = m.triangles[hit.triangle];
    const Vec3& w = hit.barycentric;
    Vec2 uv = m.uvs[tr[0]] * w.x + m.uvs[tr[1]] * w.y + m.uvs[tr[2]] * w.z;
    // As the texture sees it: a tiled UV (u = 6.25) is the texel at 0.25.
    const size_t mi = m.tri_material.empty() ? 0 : static_cast<size_t>(m.tri_material[hit.triangle]);
    if (mi < m.materials.size()) return wrap_uv(uv, m.materials[mi].wrap_u, m.materials[mi].wrap_v);
    return wrap_uv(uv, UvWrap::Repeat, UvWrap::Repeat);
  }
  int ax[3] = {0, 1, 2};
  Vec3 ext = b.hi - b.lo;
  std::stable_sort(ax, ax + 3, [&](int i, int j) { return ext[i] > ext[j]; });
  auto frac = [&](int k) { return ext[k] > 0 ? (hit.point[k] - b.lo[k]) / ext[k] : 0.5; };
  return {frac(ax[0]), frac(ax[1])};
}

}  // namespace

TargetQueries::TargetQueries(const Mesh& mesh) : mesh_(&mesh), bvh_(mesh), bounds_(bounds_of(mesh.positions)) {}

SurfaceHit snap_to_surface(const Mesh& m, Vec3 p, double max_distance) {
  if (m.triangles.empty()) fail_input("", "the target has no triangles");
  double best = 1e300;
  int bt = -1;
  Vec3 bp;
  for (size_t t = 0; t < m.triangles.size(); ++t) {
    const auto& tr = m.triangles[t];
    Vec3 q = closest_on_triangle(p, m.positions[tr[0]], m.positions[tr[1]], m.positions[tr[2]]);
    Vec3 d = q - p;
    double d2 = dot(d, d);
    if (d2 < best) best = d2, bt = static_cast<int>(t), bp = q;
  }
  return finish_snap(m, p, max_distance, bt, bp, best);
}

SurfaceHit snap_to_surface(const TargetQueries& q, Vec3 p, double max_distance) {
  const Mesh& m = q.mesh();
  if (m.triangles.empty()) fail_input("", "the target has no triangles");
  auto c = q.bvh().closest(p);  // the scan's candidates: d2 < 1e300, ties to the lowest id
  if (!c) return finish_snap(m, p, max_distance, -1, {}, 0);
  return finish_snap(m, p, max_distance, c->triangle, c->point, c->distance2);
}

std::optional<SurfaceHit> ray_hit(const Mesh& m, Vec3 origin, Vec3 dir) {
  double best = 1e300;
  int bt = -1;
  for (size_t t = 0; t < m.triangles.size(); ++t) {
    const auto& tr = m.triangles[t];
    double s = ray_triangle(origin, dir, m.positions[tr[0]], m.positions[tr[1]], m.positions[tr[2]]);
    if (s > 0 && s < best) best = s, bt = static_cast<int>(t);
  }
  if (bt < 0) return std::nullopt;
  return make_hit(m, bt, origin + dir * best, best * length(dir));
}

std::optional<SurfaceHit> ray_hit(const TargetQueries& q, Vec3 origin, Vec3 dir) {
  // t <= the double below 1e300: the scan's t < 1e300 (its starting "best").
  auto h = q.bvh().intersect(Ray{origin, dir}, std::nextafter(1e300, 0.0));
  if (!h) return std::nullopt;
  return make_hit(q.mesh(), h->triangle, origin + dir * h->t, h->t * length(dir));
}

Vec2 surface_uv(const Mesh& m, const SurfaceHit& hit) {
  if (m.has_uvs() && hit.triangle >= 0) return surface_uv_in(m, Bounds{}, hit);
  return surface_uv_in(m, bounds_of(m.positions), hit);
}

Vec2 surface_uv(const TargetQueries& q, const SurfaceHit& hit) { return surface_uv_in(q.mesh(), q.bounds(), hit); }

std::string target_texture_in_library(const Mesh& target, const Library& lib) {
  for (const Material& m : target.materials)
    if (!m.base_color_texture.empty())
      for (const LibraryEntry& e : lib.entries)
        if (e.texture == std::filesystem::path(m.base_color_texture).stem().string()) return e.texture;
  return "";
}

size_t choose_library_entry(const Library& lib, const std::string& texture, const std::string& material, Vec2 uv) {
  size_t best = lib.entries.size();
  double bd = 1e300;
  for (size_t i = 0; i < lib.entries.size(); ++i) {
    const LibraryEntry& e = lib.entries[i];
    if (!texture.empty() && e.texture != texture) continue;
    if (!material.empty() && e.material != material) continue;
    double d = dot(e.impact - uv, e.impact - uv);
    if (d < bd) bd = d, best = i;
  }
  if (best == lib.entries.size()) {
    std::string what = "no library entry";
    if (!texture.empty()) what += " for texture \"" + texture + "\"";
    if (!material.empty()) what += std::string(texture.empty() ? " for" : " and") + " material \"" + material + "\"";
    if (lib.entries.empty()) what = "the library has no entries";
    fail_input(lib.path, what);
  }
  return best;
}

Vec3 Placement::to_world(Vec3 p) const {
  double z = p.z;
  if (lift != 0 && z > lift_below && lift_top > lift_below) z += lift * (z - lift_below) / (lift_top - lift_below);
  Vec3 az = -direction;
  return origin + axis_x * (scale_xy * p.x) + axis_y * (scale_xy * p.y) + az * (scale_z * z);
}

Vec3 Placement::to_pattern(Vec3 w) const {
  Vec3 d = w - origin;
  return {dot(d, axis_x) / scale_xy, dot(d, axis_y) / scale_xy, dot(d, -direction) / scale_z};
}

namespace {

// place_pattern on a target given by its bounds (`target_bounds()`, called
// only without reference bounds) and its ray query.
template <class TargetBounds, class RayFn>
Placement place(TargetBounds target_bounds, RayFn ray, const Pattern& pattern, const SurfaceHit& hit,
                std::optional<Vec3> direction, const FractureOptions& opt, const Bounds* reference_bounds) {
  if (!(opt.force > 0) || !std::isfinite(opt.force)) fail_usage("the force must be a positive number");
  Placement pl;
  pl.origin = hit.point;
  Vec3 d = direction ? *direction : -hit.normal;
  if (direction && !(length(d) > 0 && std::isfinite(length(d))))
    fail_usage("the impact direction is a zero vector");
  if (!(length(d) > 0 && std::isfinite(length(d))))
    fail_input("", "the surface normal at the impact is undefined (a degenerate triangle there); give the impact a direction");
  d = normalized(d);
  pl.direction = d;
  // x: the world axis least aligned with the direction, made orthogonal to it.
  Vec3 axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  int k = 0;
  for (int i = 1; i < 3; ++i)
    if (std::abs(d[i]) < std::abs(d[k])) k = i;
  Vec3 az = -d;
  Vec3 x = normalized(axes[k] - az * dot(axes[k], az));
  Vec3 y = cross(az, x);
  double spin = opt.spin_deg ? *opt.spin_deg : Pcg32(opt.seed).uniform(0.0, 360.0);
  pl.spin_deg = spin;
  double r = spin * M_PI / 180.0, cs = std::cos(r), sn = std::sin(r);
  pl.axis_x = x * cs + y * sn;
  pl.axis_y = y * cs - x * sn;
  pl.force = opt.force;

  Bounds b = reference_bounds ? *reference_bounds : target_bounds();
  double D = max_extent(b);
  if (!(D > 0)) fail_input("", "the target is degenerate (zero size)");
  if (!(D < 1e100) || !std::isfinite(length(b.hi - b.lo)))
    fail_input("", "the target's coordinates are too large (extent above 1e100): areas and volumes would overflow");
  pl.scale_xy = pattern_width(b, opt.force);
  // Thickness at the hit along the direction: the next surface the ray meets.
  double thick = 0;
  {
    Vec3 o = hit.point + d * (1e-9 * D);
    auto h = ray(o, d);
    thick = h ? h->distance : D;
  }
  double depth_world = opt.force * std::max(1.2 * thick, 0.25 * pl.scale_xy);
  double pdepth = pattern.depth;
  double zmax = -1e300, zmin = 1e300;
  for (const auto& v : pattern.volumes)
    for (const Vec3& p : v.mesh.positions) zmax = std::max(zmax, p.z), zmin = std::min(zmin, p.z);
  if (!(pdepth > 0)) pdepth = zmax - zmin;
  if (!(pdepth > 0)) fail_input(pattern.path, "the pattern has no depth");
  pl.scale_z = depth_world / pdepth;
  // Lift the top band (above the second level: the pattern's levels_z, else
  // the second-highest vertex z) so the volumes stick out of the surface by a
  // quarter of the pattern width. Rough walls have vertices between levels;
  // every triangle lies between two levels, so the band's map stays affine
  // on each.
  double znext = -1e300;
  double tol = 1e-9 * std::max(1.0, std::abs(zmax - zmin));
  if (pattern.levels_z.size() >= 2 && pattern.levels_z[1] < zmax - tol) {
    znext = pattern.levels_z[1];
  } else {
    for (const auto& v : pattern.volumes)
      for (const Vec3& p : v.mesh.positions)
        if (p.z < zmax - tol) znext = std::max(znext, p.z);
  }
  if (znext > -1e300) {
    pl.lift_top = zmax;
    pl.lift_below = znext;
    pl.lift = 0.25 * pl.scale_xy / pl.scale_z;
  }
  return pl;
}

}  // namespace

double pattern_width(const Bounds& b, double force) { return 0.6 * max_extent(b) * std::sqrt(force); }

Placement place_pattern(const Mesh& target, const Pattern& pattern, const SurfaceHit& hit,
                        std::optional<Vec3> direction, const FractureOptions& opt, const Bounds* reference_bounds) {
  return place([&] { return bounds_of(target.positions); }, [&](Vec3 o, Vec3 d) { return ray_hit(target, o, d); },
               pattern, hit, direction, opt, reference_bounds);
}

Placement place_pattern(const TargetQueries& q, const Pattern& pattern, const SurfaceHit& hit,
                        std::optional<Vec3> direction, const FractureOptions& opt, const Bounds* reference_bounds) {
  return place([&] { return q.bounds(); }, [&](Vec3 o, Vec3 d) { return ray_hit(q, o, d); }, pattern, hit,
               direction, opt, reference_bounds);
}

}  // namespace crackkit
