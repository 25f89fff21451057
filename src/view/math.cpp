// Matrices, quaternions and the orbit camera of crackview (view_math.hpp).
#include <algorithm>
#include <cmath>

#include "crackkit/view_math.hpp"

namespace crackkit::view {

Mat4 Mat4::identity() {
  Mat4 r;
  for (int i = 0; i < 4; ++i) r.at(i, i) = 1;
  return r;
}

std::array<float, 16> Mat4::to_float() const {
  std::array<float, 16> f{};
  for (int i = 0; i < 16; ++i) f[i] = static_cast<float>(m[i]);
  return f;
}

Mat4 operator*(const Mat4& a, const Mat4& b) {
  Mat4 r;
  for (int c = 0; c < 4; ++c)
    for (int row = 0; row < 4; ++row) {
      double s = 0;
      for (int k = 0; k < 4; ++k) s += a.at(row, k) * b.at(k, c);
      r.at(row, c) = s;
    }
  return r;
}

Vec3 transform_point(const Mat4& a, Vec3 p) {
  double v[4];
  for (int r = 0; r < 4; ++r) v[r] = a.at(r, 0) * p.x + a.at(r, 1) * p.y + a.at(r, 2) * p.z + a.at(r, 3);
  double w = v[3] != 0 ? v[3] : 1;
  return {v[0] / w, v[1] / w, v[2] / w};
}

Vec3 transform_dir(const Mat4& a, Vec3 d) {
  return {a.at(0, 0) * d.x + a.at(0, 1) * d.y + a.at(0, 2) * d.z,
          a.at(1, 0) * d.x + a.at(1, 1) * d.y + a.at(1, 2) * d.z,
          a.at(2, 0) * d.x + a.at(2, 1) * d.y + a.at(2, 2) * d.z};
}

Mat4 translation(Vec3 t) {
  Mat4 r = Mat4::identity();
  r.at(0, 3) = t.x;
  r.at(1, 3) = t.y;
  r.at(2, 3) = t.z;
  return r;
}

Mat4 scaling(double s) {
  Mat4 r = Mat4::identity();
  r.at(0, 0) = r.at(1, 1) = r.at(2, 2) = s;
  return r;
}

Mat4 perspective(double fovy, double aspect, double n, double f) {
  Mat4 r;
  double t = 1.0 / std::tan(fovy / 2);
  r.at(0, 0) = t / aspect;
  r.at(1, 1) = t;
  r.at(2, 2) = (f + n) / (n - f);
  r.at(2, 3) = 2 * f * n / (n - f);
  r.at(3, 2) = -1;
  return r;
}

Mat4 look_at(Vec3 eye, Vec3 target, Vec3 up) {
  Vec3 f = normalized(target - eye);
  Vec3 s = normalized(cross(f, up));
  Vec3 u = cross(s, f);
  Mat4 r = Mat4::identity();
  r.at(0, 0) = s.x, r.at(0, 1) = s.y, r.at(0, 2) = s.z;
  r.at(1, 0) = u.x, r.at(1, 1) = u.y, r.at(1, 2) = u.z;
  r.at(2, 0) = -f.x, r.at(2, 1) = -f.y, r.at(2, 2) = -f.z;
  r.at(0, 3) = -dot(s, eye);
  r.at(1, 3) = -dot(u, eye);
  r.at(2, 3) = dot(f, eye);
  return r;
}

Mat4 inverse(const Mat4& a) {
  const auto& m = a.m;
  std::array<double, 16> inv;
  inv[0] = m[5] * m[10] * m[15] - m[5] * m[11] * m[14] - m[9] * m[6] * m[15] + m[9] * m[7] * m[14] + m[13] * m[6] * m[11] - m[13] * m[7] * m[10];
  inv[4] = -m[4] * m[10] * m[15] + m[4] * m[11] * m[14] + m[8] * m[6] * m[15] - m[8] * m[7] * m[14] - m[12] * m[6] * m[11] + m[12] * m[7] * m[10];
  inv[8] = m[4] * m[9] * m[15] - m[4] * m[11] * m[13] - m[8] * m[5] * m[15] + m[8] * m[7] * m[13] + m[12] * m[5] * m[11] - m[12] * m[7] * m[9];
  inv[12] = -m[4] * m[9] * m[14] + m[4] * m[10] * m[13] + m[8] * m[5] * m[14] - m[8] * m[6] * m[13] - m[12] * m[5] * m[10] + m[12] * m[6] * m[9];
  inv[1] = -m[1] * m[10] * m[15] + m[1] * m[11] * m[14] + m[9] * m[2] * m[15] - m[9] * m[3] * m[14] - m[13] * m[2] * m[11] + m[13] * m[3] * m[10];
  inv[5] = m[0] * m[10] * m[15] - m[0] * m[11] * m[14] - m[8] * m[2] * m[15] + m[8] * m[3] * m[14] + m[12] * m[2] * m[11] - m[12] * m[3] * m[10];
  inv[9] = -m[0] * m[9] * m[15] + m[0] * m[11] * m[13] + m[8] * m[1] * m[15] - m[8] * m[3] * m[13] - m[12] * m[1] * m[11] + m[12] * m[3] * m[9];
  inv[13] = m[0] * m[9] * m[14] - m[0] * m[10] * m[13] - m[8] * m[1] * m[14] + m[8] * m[2] * m[13] + m[12] * m[1] * m[10] - m[12] * m[2] * m[9];
  inv[2] = m[1] * m[6] * m[15] - m[1] * m[7] * m[14] - m[5] * m[2] * m[15] + m[5] * m[3] * m[14] + m[13] * m[2] * m[7] - m[13] * m[3] * m[6];
  inv[6] = -m[0] * m[6] * m[15] + m[0] * m[7] * m[14] + m[4] * m[2] * m[15] - m[4] * m[3] * m[14] - m[12] * m[2] * m[7] + m[12] * m[3] * m[6];
  inv[10] = m[0] * m[5] * m[15] - m[0] * m[7] * m[13] - m[4] * m[1] * m[15] + m[4] * m[3] * m[13] + m[12] * m[1] * m[7] - m[12] * m[3] * m[5];
  inv[14] = -m[0] * m[5] * m[14] + m[0] * m[6] * m[13] + m[4] * m[1] * m[14] - m[4] * m[2] * m[13] - m[12] * m[1] * m[6] + m[12] * m[2] * m[5];
  inv[3] = -m[1] * m[6] * m[11] + m[1] * m[7] * m[10] + m[5] * m[2] * m[11] - m[5] * m[3] * m[10] - m[9] * m[2] * m[7] + m[9] * m[3] * m[6];
  inv[7] = m[0] * m[6] * m[11] - m[0] * m[7] * m[10] - m[4] * m[2] * m[11] + m[4] * m[3] * m[10] + m[8] * m[2] * m[7] - m[8] * m[3] * m[6];
  inv[11] = -m[0] * m[5] * m[11] + m[0] * m[7] * m[9] + m[4] * m[1] * m[11] - m[4] * m[3] * m[9] - m[8] * m[1] * m[7] + m[8] * m[3] * m[5];
  inv[15] = m[0] * m[5] * m[10] - m[0] * m[6] * m[9] - m[4] * m[1] * m[10] + m[4] * m[2] * m[9] + m[8] * m[1] * m[6] - m[8] * m[2] * m[5];
  double det = m[0] * inv[0] + m[1] * inv[4] + m[2] * inv[8] + m[3] * inv[12];
  if (det == 0 || !std::isfinite(det)) return Mat4::identity();
  Mat4 r;
  for (int i = 0; i < 16; ++i) r.m[i] = inv[i] / det;
  return r;
}

Quat operator*(const Quat& a, const Quat& b) {
  return {a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z, a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
          a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x, a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}

Quat conjugate(const Quat& q) { return {q.w, -q.x, -q.y, -q.z}; }

Quat normalized(const Quat& q) {
  double l = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
  if (l == 0) return {};
  return {q.w / l, q.x / l, q.y / l, q.z / l};
}

Quat axis_angle(Vec3 axis, double angle) {
  Vec3 a = normalized(axis);
  double s = std::sin(angle / 2);
  return {std::cos(angle / 2), a.x * s, a.y * s, a.z * s};
}

Vec3 rotate(const Quat& q, Vec3 v) {
  // v' = v + 2w (u x v) + 2 u x (u x v), u = vector part.
  Vec3 u{q.x, q.y, q.z};
  Vec3 t = cross(u, v) * 2.0;
  return v + t * q.w + cross(u, t);
}

Quat integrate_rotation(const Quat& q, Vec3 w, double dt) {
  double angle = length(w) * dt;
  if (angle == 0) return q;
  return normalized(axis_angle(w, angle) * q);
}

Mat4 rotation_matrix(const Quat& q) {
  Mat4 r = Mat4::identity();
  Vec3 ex = rotate(q, {1, 0, 0}), ey = rotate(q, {0, 1, 0}), ez = rotate(q, {0, 0, 1});
  for (int i = 0; i < 3; ++i) {
    r.at(i, 0) = ex[i];
    r.at(i, 1) = ey[i];
    r.at(i, 2) = ez[i];
  }
  return r;
}

namespace {
constexpr double kDeg = M_PI / 180.0;
}

Vec3 OrbitCamera::eye() const {
  double az = azimuth_deg * kDeg, el = elevation_deg * kDeg;
  return target + Vec3{std::cos(el) * std::sin(az), std::sin(el), std::cos(el) * std::cos(az)} * distance;
}

Mat4 OrbitCamera::view() const { return look_at(eye(), target, {0, 1, 0}); }

Mat4 OrbitCamera::projection(double aspect) const {
  // Near/far scale with the distance so depth precision follows the zoom.
  return perspective(fovy_deg * kDeg, aspect, distance * 0.01, distance * 100.0);
}

void OrbitCamera::rotate(double dx, double dy) {
  azimuth_deg = std::fmod(azimuth_deg - dx * 0.3, 360.0);
  elevation_deg = std::clamp(elevation_deg + dy * 0.3, -89.0, 89.0);
}

void OrbitCamera::pan(double dx, double dy, int viewport_height) {
  // World units per pixel at the target's depth, so the target follows the cursor.
  double per_px = 2 * distance * std::tan(fovy_deg * kDeg / 2) / std::max(1, viewport_height);
  Vec3 f = normalized(target - eye());
  Vec3 s = normalized(cross(f, {0, 1, 0}));
  Vec3 u = cross(s, f);
  target = target + s * (-dx * per_px) + u * (dy * per_px);
}

void OrbitCamera::zoom(double notches) { distance = std::clamp(distance * std::pow(0.9, notches), 1e-6, 1e9); }

void OrbitCamera::frame(const Bounds& b, double aspect) {
  if (b.empty()) return;
  target = (b.lo + b.hi) * 0.5;
  double r = std::max(length(b.hi - b.lo) * 0.5, 1e-9);
  // The narrower of the two fields of view must hold the sphere.
  double half = fovy_deg * kDeg / 2;
  if (aspect < 1) half = std::atan(std::tan(half) * aspect);
  distance = r / std::sin(half) * 1.1;
}

Ray OrbitCamera::ray(double px, double py, int width, int height) const {
  double aspect = static_cast<double>(width) / std::max(1, height);
  double ndc_x = 2.0 * px / width - 1.0, ndc_y = 1.0 - 2.0 * py / height;
  Mat4 inv = inverse(projection(aspect) * view());
  Vec3 a = transform_point(inv, {ndc_x, ndc_y, -1}), b = transform_point(inv, {ndc_x, ndc_y, 1});
  return {a, normalized(b - a)};
}

}  // namespace crackkit::view
