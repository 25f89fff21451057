// Small linear algebra for the viewer (crackview): 4x4 matrices for OpenGL
// (column-major, as glUniformMatrix4fv wants with transpose = GL_FALSE),
// unit quaternions for piece orientation, and the orbit camera. Double
// precision here; the renderer converts to float at upload.
#pragma once
#include <array>

#include "crackkit/geometry.hpp"  // Ray
#include "crackkit/mesh.hpp"
#include "crackkit/vec.hpp"

namespace crackkit::view {

struct Mat4 {
  std::array<double, 16> m{};  // column-major: m[col * 4 + row]
  double& at(int row, int col) { return m[col * 4 + row]; }
  double at(int row, int col) const { return m[col * 4 + row]; }
  static Mat4 identity();
  std::array<float, 16> to_float() const;
};
Mat4 operator*(const Mat4& a, const Mat4& b);
Vec3 transform_point(const Mat4& a, Vec3 p);  // with perspective divide
Vec3 transform_dir(const Mat4& a, Vec3 d);    // upper 3x3 only
Mat4 translation(Vec3 t);
Mat4 scaling(double s);
Mat4 perspective(double fovy_rad, double aspect, double znear, double zfar);
Mat4 look_at(Vec3 eye, Vec3 target, Vec3 up);
// General inverse (cofactors); returns identity for a singular matrix.
Mat4 inverse(const Mat4& a);

struct Quat {
  double w = 1, x = 0, y = 0, z = 0;
};
Quat operator*(const Quat& a, const Quat& b);
Quat normalized(const Quat& q);
Quat conjugate(const Quat& q);  // the inverse rotation of a unit quaternion
Quat axis_angle(Vec3 axis, double angle_rad);
Vec3 rotate(const Quat& q, Vec3 v);
// Rotation by angular velocity w (rad/s, world frame) over dt, applied before q.
Quat integrate_rotation(const Quat& q, Vec3 w, double dt);
Mat4 rotation_matrix(const Quat& q);

// Orbit camera around `target`, y up (the glTF convention the meshes use).
// Azimuth turns about +y (0 looks from +z), elevation lifts the eye above the
// xz plane; clamped to +-89 degrees so the view never flips.
struct OrbitCamera {
  Vec3 target;
  double azimuth_deg = 30, elevation_deg = 25, distance = 3, fovy_deg = 40;

  Vec3 eye() const;
  Mat4 view() const;
  Mat4 projection(double aspect) const;  // near/far follow the distance
  // Mouse gestures, in pixels: left-drag rotates (0.3 deg per pixel), right or
  // middle drag pans so the point under the cursor follows it, the wheel zooms
  // by 10% per notch toward the target.
  void rotate(double dx_px, double dy_px);
  void pan(double dx_px, double dy_px, int viewport_height);
  void zoom(double notches);
  // Frames a bounding box: target at its centre, the whole sphere around it in
  // view with a 10% margin (F key).
  void frame(const Bounds& b, double aspect = 1.0);
  // The eye ray (unit dir) through pixel (px, py), measured from the top-left corner.
  Ray ray(double px, double py, int width, int height) const;
};

}  // namespace crackkit::view
