// Rigid pieces under gravity with ground and piece contacts (view_sim.hpp).
#include <algorithm>
#include <cmath>

#include "crackkit/view_sim.hpp"

namespace crackkit::view {

int Simulation::add_body(const BodyInit& b) {
  init_.push_back(b);
  BodyState s;
  s.x = b.centre;
  s.v = b.velocity;
  s.w = b.angular_velocity;
  st_.push_back(s);
  Vec3 h = b.half_extents;
  double m = std::max(b.mass, 1e-12);
  // Solid box inertia about its centre: m/3 (b^2 + c^2), ...
  Vec3 inertia{m / 3 * (h.y * h.y + h.z * h.z), m / 3 * (h.x * h.x + h.z * h.z), m / 3 * (h.x * h.x + h.y * h.y)};
  Vec3 inv;
  for (int k = 0; k < 3; ++k) inv[k] = inertia[k] > 0 ? 1.0 / inertia[k] : 0.0;
  inv_inertia_.push_back(inv);
  exempt_ready_ = false;
  return static_cast<int>(init_.size() - 1);
}

void Simulation::clear() {
  init_.clear();
  st_.clear();
  inv_inertia_.clear();
  exempt_.clear();
  exempt_ready_ = false;
  time_ = 0;
}

void Simulation::reset() {
  for (size_t i = 0; i < init_.size(); ++i) {
    BodyState s;
    s.x = init_[i].centre;
    s.v = init_[i].velocity;
    s.w = init_[i].angular_velocity;
    st_[i] = s;
  }
  exempt_.clear();
  exempt_ready_ = false;
  time_ = 0;
}

Mat4 Simulation::model(size_t i) const {
  return translation(st_[i].x) * rotation_matrix(st_[i].q) * translation(-init_[i].centre);
}

size_t Simulation::awake_count() const {
  size_t n = 0;
  for (size_t i = 0; i < st_.size(); ++i) n += (!st_[i].asleep && !init_[i].fixed);
  return n;
}

Vec3 Simulation::inv_inertia_world(size_t i, Vec3 l) const {
  // R I^-1 R^T l, with I diagonal in the body frame.
  const Quat& q = st_[i].q;
  Quat qc{q.w, -q.x, -q.y, -q.z};
  Vec3 b = rotate(qc, l);
  const Vec3& inv = inv_inertia_[i];
  return rotate(q, {b.x * inv.x, b.y * inv.y, b.z * inv.z});
}

void Simulation::apply_impulse(size_t i, Vec3 r, Vec3 j) {
  BodyState& s = st_[i];
  s.v += j / std::max(init_[i].mass, 1e-12);
  s.w += inv_inertia_world(i, cross(r, j));
}

void Simulation::ground_contacts(size_t i) {
  BodyState& s = st_[i];
  const BodyInit& b = init_[i];
  const Vec3 n{0, 1, 0};
  double inv_m = 1.0 / std::max(b.mass, 1e-12);
  // Offsets of the contact points below the plane, deepest first.
  struct Contact {
    double depth;
    Vec3 r;
  };
  Contact contacts[64];
  int nc = 0;
  double deepest = 0;
  for (const Vec3& local : b.contact_points) {
    Vec3 r = rotate(s.q, local);
    double depth = p_.ground_y - (s.x.y + r.y);
    if (depth > 0 && nc < 64) {
      contacts[nc++] = {depth, r};
      deepest = std::max(deepest, depth);
    }
  }
  s.grounded = nc > 0;
  if (nc == 0) return;
  std::sort(contacts, contacts + nc, [](const Contact& a, const Contact& c) { return a.depth > c.depth; });
  double g = length(p_.gravity);
  // Sequential impulses, four passes over the points so that several corners
  // touching at once share the load.
  for (int pass = 0; pass < 4; ++pass) {
    for (int c = 0; c < nc; ++c) {
      Vec3 r = contacts[c].r;
      Vec3 vc = s.v + cross(s.w, r);
      double vn = dot(vc, n);
      if (vn >= 0) continue;
      // Slow contacts do not bounce, so resting pieces settle instead of buzzing.
      double e = (-vn < 2 * g * p_.dt * 4) ? 0.0 : p_.restitution;
      if (pass > 0) e = 0;
      Vec3 rn = cross(r, n);
      double k = inv_m + dot(n, cross(inv_inertia_world(i, rn), r));
      double jn = -(1 + e) * vn / k;
      apply_impulse(i, r, n * jn);
      // Coulomb friction against the sliding velocity at the point.
      vc = s.v + cross(s.w, r);
      Vec3 vt = vc - n * dot(vc, n);
      double speed = length(vt);
      if (speed > 1e-12) {
        Vec3 t = vt / speed;
        double kt = inv_m + dot(t, cross(inv_inertia_world(i, cross(r, t)), r));
        double jt = std::min(speed / kt, p_.friction * jn);
        apply_impulse(i, r, t * -jt);
      }
    }
  }
  s.x.y += deepest;  // out of the ground
  // Rolling resistance: a grounded shard loses spin so it comes to rest.
  s.w = s.w * std::max(0.0, 1.0 - 3.0 * p_.dt);
}

void Simulation::piece_contacts() {
  const size_t n = st_.size();
  if (n < 2) return;
  std::vector<double> radii;
  for (const auto& b : init_) radii.push_back(b.radius);
  std::vector<double> sorted = radii;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  double cutoff = 3.0 * sorted[sorted.size() / 2];
  std::vector<uint32_t> ids;
  for (size_t i = 0; i < n; ++i)
    if (radii[i] <= cutoff) ids.push_back(static_cast<uint32_t>(i));
  // Sort and sweep along x: deterministic and O(n log n).
  std::sort(ids.begin(), ids.end(), [&](uint32_t a, uint32_t b) {
    double ka = st_[a].x.x - radii[a], kb = st_[b].x.x - radii[b];
    return ka != kb ? ka < kb : a < b;
  });
  auto key = [](uint32_t a, uint32_t b) { return (uint64_t(std::min(a, b)) << 32) | std::max(a, b); };
  std::vector<uint64_t> overlapping;
  for (size_t ai = 0; ai < ids.size(); ++ai) {
    uint32_t a = ids[ai];
    for (size_t bi = ai + 1; bi < ids.size(); ++bi) {
      uint32_t b = ids[bi];
      if (st_[b].x.x - radii[b] > st_[a].x.x + radii[a]) break;
      Vec3 d = st_[b].x - st_[a].x;
      double rr = radii[a] + radii[b];
      if (dot(d, d) < rr * rr) overlapping.push_back(key(a, b));
    }
  }
  std::sort(overlapping.begin(), overlapping.end());
  if (!exempt_ready_) {
    exempt_ = overlapping;
    exempt_ready_ = true;
    return;
  }
  // An exempt pair stays exempt only while it still overlaps.
  std::vector<uint64_t> still;
  std::set_intersection(exempt_.begin(), exempt_.end(), overlapping.begin(), overlapping.end(),
                        std::back_inserter(still));
  exempt_.swap(still);
  for (uint64_t k : overlapping) {
    if (std::binary_search(exempt_.begin(), exempt_.end(), k)) continue;
    uint32_t a = static_cast<uint32_t>(k >> 32), b = static_cast<uint32_t>(k & 0xffffffffu);
    BodyState &sa = st_[a], &sb = st_[b];
    double ia = init_[a].fixed ? 0 : 1 / std::max(init_[a].mass, 1e-12);
    double ib = init_[b].fixed ? 0 : 1 / std::max(init_[b].mass, 1e-12);
    if (ia + ib == 0) continue;
    Vec3 d = sb.x - sa.x;
    double dist = length(d);
    Vec3 nrm = dist > 1e-12 ? d / dist : Vec3{0, 1, 0};
    double vrel = dot(sb.v - sa.v, nrm);
    if (vrel < 0) {
      double j = -(1 + p_.restitution) * vrel / (ia + ib);
      sa.v += nrm * (-j * ia);
      sb.v += nrm * (j * ib);
      if (std::abs(j) > 0) sa.asleep = sb.asleep = false, sa.slow_steps = sb.slow_steps = 0;
    }
    double pen = radii[a] + radii[b] - dist;
    // Separate by mass share; only half the overlap per step so stacks do not jitter.
    sa.x += nrm * (-0.5 * pen * ia / (ia + ib));
    sb.x += nrm * (0.5 * pen * ib / (ia + ib));
  }
}

void Simulation::step(double dt) {
  if (!(dt > 0)) return;
  const Vec3 g = p_.gravity;
  for (size_t i = 0; i < st_.size(); ++i) {
    BodyState& s = st_[i];
    if (init_[i].fixed || s.asleep) continue;
    // Exact under constant acceleration (report appendix B): s = ut + 1/2 a t^2.
    s.x += s.v * dt + g * (0.5 * dt * dt);
    s.v += g * dt;
    s.q = integrate_rotation(s.q, s.w, dt);
  }
  if (p_.piece_collisions) piece_contacts();
  for (size_t i = 0; i < st_.size(); ++i) {
    BodyState& s = st_[i];
    if (init_[i].fixed || s.asleep) continue;
    ground_contacts(i);
    double speed = length(s.v) + length(s.w) * init_[i].radius;
    // A resting piece still gains g*dt each step before the contact takes it
    // away, so that much speed counts as rest.
    if (s.grounded && speed < p_.sleep_speed + length(g) * dt) {
      if (++s.slow_steps >= p_.sleep_steps) {
        s.asleep = true;
        s.v = s.w = Vec3{};
      }
    } else {
      s.slow_steps = 0;
    }
  }
  time_ += dt;
}

void Simulation::advance(double seconds) {
  if (!(seconds > 0)) return;
  long whole = static_cast<long>(std::floor(seconds / p_.dt + 1e-9));
  for (long k = 0; k < whole; ++k) step(p_.dt);
  double rest = seconds - whole * p_.dt;
  if (rest > 1e-12) step(rest);
}

namespace {

// Divergence theorem over the triangles (positive for outward orientation).
double mesh_signed_volume(const Mesh& m) {
  double v = 0;
  for (const auto& t : m.triangles)
    v += dot(m.positions[t[0]], cross(m.positions[t[1]], m.positions[t[2]])) / 6.0;
  return v;
}

// 48 roughly uniform directions: cube faces, edges and corners (26) plus 22
// more from a golden-angle spiral, so thin shards get their outline too.
std::vector<Vec3> contact_directions() {
  std::vector<Vec3> d;
  for (int x = -1; x <= 1; ++x)
    for (int y = -1; y <= 1; ++y)
      for (int z = -1; z <= 1; ++z)
        if (x || y || z) d.push_back(normalized(Vec3{double(x), double(y), double(z)}));
  const int extra = 22;
  for (int k = 0; k < extra; ++k) {
    double yk = 1 - 2 * (k + 0.5) / extra, r = std::sqrt(1 - yk * yk), phi = k * 2.399963229728653;
    d.push_back({r * std::cos(phi), yk, r * std::sin(phi)});
  }
  return d;
}

}  // namespace

BodyInit body_from_mesh(const Mesh& m, double density) {
  BodyInit b;
  if (m.positions.empty()) return b;
  // Surface centroid (area-weighted), valid for open and closed meshes alike.
  double area = 0;
  Vec3 c;
  for (const auto& t : m.triangles) {
    Vec3 p0 = m.positions[t[0]], p1 = m.positions[t[1]], p2 = m.positions[t[2]];
    double a = 0.5 * length(cross(p1 - p0, p2 - p0));
    area += a;
    c += (p0 + p1 + p2) * (a / 3.0);
  }
  if (area > 0) {
    c = c / area;
  } else {
    for (const Vec3& p : m.positions) c += p;
    c = c / static_cast<double>(m.positions.size());
  }
  double vol = std::abs(mesh_signed_volume(m));
  b.centre = c;
  b.mass = vol > 1e-15 ? density * vol : std::max(area, 1e-12) * 0.01 * density;
  Vec3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  for (const Vec3& p : m.positions)
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], p[k] - c[k]), hi[k] = std::max(hi[k], p[k] - c[k]);
  Vec3 h;
  for (int k = 0; k < 3; ++k) h[k] = std::max(std::max(-lo[k], hi[k]), 1e-9);
  b.half_extents = h;
  b.radius = (h.x + h.y + h.z) / 3.0;
  static const std::vector<Vec3> dirs = contact_directions();
  std::vector<uint32_t> picked;
  for (const Vec3& d : dirs) {
    uint32_t best = 0;
    double bd = -1e300;
    for (uint32_t i = 0; i < m.positions.size(); ++i) {
      double v = dot(m.positions[i] - c, d);
      if (v > bd) bd = v, best = i;
    }
    picked.push_back(best);
  }
  std::sort(picked.begin(), picked.end());
  picked.erase(std::unique(picked.begin(), picked.end()), picked.end());
  for (uint32_t i : picked) b.contact_points.push_back(m.positions[i] - c);
  return b;
}

}  // namespace crackkit::view
