// crackview's window-free logic: ray picking, the integrator, the camera.
#include <gtest/gtest.h>

#include <cmath>

#include "crackkit/bvh.hpp"
#include "crackkit/view_math.hpp"
#include "crackkit/view_sim.hpp"

using namespace crackkit;
using namespace crackkit::view;

namespace {

// A grid of n x n quads (2 triangles each) in the plane y = 0, [0,1]^2 in xz.
Mesh grid(int n) {
  Mesh m;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) m.positions.push_back({double(i) / n, 0.0, double(j) / n});
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      uint32_t a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
      m.triangles.push_back({a, c, b});
      m.triangles.push_back({b, c, d});
    }
  m.tri_material.assign(m.triangles.size(), 0);
  m.materials.push_back({});
  return m;
}

// Closed axis-aligned box [lo, hi].
Mesh box(Vec3 lo, Vec3 hi) {
  Mesh m;
  for (int k = 0; k < 8; ++k) m.positions.push_back({k & 1 ? hi.x : lo.x, k & 2 ? hi.y : lo.y, k & 4 ? hi.z : lo.z});
  const uint32_t f[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                             {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  for (auto& t : f) m.triangles.push_back({t[0], t[1], t[2]});
  m.tri_material.assign(12, 0);
  m.materials.push_back({});
  return m;
}

}  // namespace

// A vertical ray through the centre of grid cell (i, j) hits exactly the
// triangle covering that point, and the point is on the plane.
TEST(ViewPick, HitsTheRightTriangle) {
  const int n = 64;
  Mesh m = grid(n);
  TriangleBvh bvh(m);
  EXPECT_EQ(bvh.triangle_count(), m.triangles.size());
  EXPECT_LT(bvh.depth(), 40);
  for (int j = 0; j < n; j += 7)
    for (int i = 0; i < n; i += 5) {
      // Point at 1/4, 1/4 of the cell: in the first triangle (a, c, b).
      double x = (i + 0.25) / n, z = (j + 0.25) / n;
      auto hit = bvh.intersect({{x, 2.0, z}, {0, -1, 0}});
      ASSERT_TRUE(hit) << i << "," << j;
      EXPECT_EQ(hit->triangle, 2 * (j * n + i));
      EXPECT_NEAR(hit->t, 2.0, 1e-12);
      EXPECT_NEAR(hit->point.y, 0.0, 1e-12);
      EXPECT_NEAR(hit->normal.y, 1.0, 1e-12);  // faces the ray's origin
      // Point at 3/4, 3/4: the second triangle (b, c, d).
      x = (i + 0.75) / n, z = (j + 0.75) / n;
      hit = bvh.intersect({{x, -3.0, z}, {0, 1, 0}});  // from below: both faces count
      ASSERT_TRUE(hit);
      EXPECT_EQ(hit->triangle, 2 * (j * n + i) + 1);
      EXPECT_NEAR(hit->normal.y, -1.0, 1e-12);
    }
  // Outside the grid, and pointing away: misses.
  EXPECT_FALSE(bvh.intersect({{1.5, 1.0, 0.5}, {0, -1, 0}}));
  EXPECT_FALSE(bvh.intersect({{0.5, 1.0, 0.5}, {0, 1, 0}}));
  // tmax limits the search.
  EXPECT_FALSE(bvh.intersect({{0.3, 1.0, 0.3}, {0, -1, 0}}, 0.5));
}

// The BVH answer equals brute force over every triangle, for oblique rays
// through a closed box (the nearest of the two walls it crosses).
TEST(ViewPick, AgreesWithBruteForce) {
  Mesh m = box({-1, -0.5, -0.25}, {1, 0.5, 0.25});
  TriangleBvh bvh(m);
  for (int k = 0; k < 200; ++k) {
    double a = k * 0.37, b = k * 0.11;
    Ray r{{3 * std::cos(a), 1.5 * std::sin(b), 3 * std::sin(a)}, {}};
    r.dir = normalized(Vec3{0.1 * std::sin(k * 1.3), 0.05 * std::cos(k * 0.7), 0.0} - r.origin);
    int best = -1;
    double bt = 1e300;
    for (size_t t = 0; t < m.triangles.size(); ++t) {
      double tt, u, v;
      auto& tri = m.triangles[t];
      if (ray_triangle(r, m.positions[tri[0]], m.positions[tri[1]], m.positions[tri[2]], tt, u, v) && tt < bt)
        bt = tt, best = static_cast<int>(t);
    }
    auto hit = bvh.intersect(r);
    ASSERT_EQ(best >= 0, bool(hit));
    if (hit) {
      EXPECT_NEAR(hit->t, bt, 1e-12);
    }
  }
}

// The camera ray through the middle of the viewport points at the target,
// and framing a box puts the whole box in view.
TEST(ViewCamera, CentreRayAndFraming) {
  OrbitCamera cam;
  Bounds b;
  b.lo = {-2, -1, -1};
  b.hi = {4, 1, 3};
  cam.frame(b, 16.0 / 9.0);
  EXPECT_NEAR(cam.target.x, 1, 1e-12);
  EXPECT_NEAR(cam.target.z, 1, 1e-12);
  Ray r = cam.ray(640, 360, 1280, 720);
  Vec3 to_target = normalized(cam.target - cam.eye());
  EXPECT_NEAR(dot(r.dir, to_target), 1.0, 1e-9);
  Mat4 vp = cam.projection(16.0 / 9.0) * cam.view();
  for (int k = 0; k < 8; ++k) {
    Vec3 p{k & 1 ? b.hi.x : b.lo.x, k & 2 ? b.hi.y : b.lo.y, k & 4 ? b.hi.z : b.lo.z};
    Vec3 ndc = transform_point(vp, p);
    EXPECT_LT(std::abs(ndc.x), 1.0);
    EXPECT_LT(std::abs(ndc.y), 1.0);
  }
  // Elevation stays clamped whatever the drag.
  cam.rotate(0, 10000);
  EXPECT_LE(cam.elevation_deg, 89.0);
  double d = cam.distance;
  cam.zoom(1);
  EXPECT_NEAR(cam.distance, 0.9 * d, 1e-12);
}

// Report appendix B: from rest, a piece has fallen 1/2 g t^2 at time t, to
// within 1e-6, at every step before it touches the ground, whatever the step
// size (the update is exact for constant acceleration).
TEST(ViewSim, FreeFallIsHalfGTSquared) {
  for (double dt : {1.0 / 240.0, 1.0 / 60.0, 0.013}) {
    SimParams p;
    p.dt = dt;
    p.ground_y = -100;
    Simulation sim(p);
    BodyInit b = body_from_mesh(box({-0.1, 9.9, -0.1}, {0.1, 10.1, 0.1}));
    ASSERT_NEAR(b.centre.y, 10.0, 1e-12);
    sim.add_body(b);
    const double g = 9.81;
    for (int k = 1; k <= 300; ++k) {
      sim.step();
      double t = sim.time();
      if (sim.state(0).grounded) break;  // touched the ground this step
      double fallen = 10.0 - sim.state(0).x.y;
      ASSERT_NEAR(fallen, 0.5 * g * t * t, 1e-6) << "dt " << dt << " step " << k;
    }
    // advance() with a partial last step lands on the same formula.
    sim.reset();
    sim.advance(0.5 + dt / 3);
    double t = 0.5 + dt / 3;
    EXPECT_NEAR(10.0 - sim.state(0).x.y, 0.5 * g * t * t, 1e-6);
  }
}

// With an initial velocity u the same holds: s = ut + 1/2 at^2, and spin
// leaves the centre's path alone.
TEST(ViewSim, ProjectileWithSpin) {
  SimParams p;
  p.ground_y = -1000;
  Simulation sim(p);
  BodyInit b = body_from_mesh(box({-0.1, -0.1, -0.1}, {0.1, 0.1, 0.1}));
  b.velocity = {2, 5, -1};
  b.angular_velocity = {0, 10, 3};
  sim.add_body(b);
  sim.advance(1.25);
  double t = 1.25;
  EXPECT_NEAR(sim.state(0).x.x, 2 * t, 1e-9);
  EXPECT_NEAR(sim.state(0).x.y, 5 * t - 0.5 * 9.81 * t * t, 1e-6);
  EXPECT_NEAR(sim.state(0).x.z, -1 * t, 1e-9);
}

// A piece dropped on the ground stops on it (never sinks through), comes to
// rest, and a second run gives bit-identical states (fixed time step).
TEST(ViewSim, LandsAndRestsDeterministically) {
  auto run = [] {
    Simulation sim;
    BodyInit b = body_from_mesh(box({-0.2, 1.0, -0.1}, {0.2, 1.05, 0.1}));
    b.velocity = {1.0, 0, 0.3};
    b.angular_velocity = {2, 1, 4};
    sim.add_body(b);
    BodyInit c = body_from_mesh(box({0.5, 0.5, -0.1}, {0.7, 0.6, 0.1}));
    c.velocity = {-1, 2, 0};
    sim.add_body(c);
    double lowest = 1e300;
    for (int k = 0; k < 240 * 6; ++k) {
      sim.step();
      for (size_t i = 0; i < sim.size(); ++i)
        for (const Vec3& cp : sim.body(i).contact_points) {
          Vec3 w = sim.state(i).x + rotate(sim.state(i).q, cp);
          lowest = std::min(lowest, w.y);
        }
    }
    return std::make_pair(sim, lowest);
  };
  auto [a, lowest] = run();
  EXPECT_GT(lowest, -0.05);  // at most a step's worth of penetration
  EXPECT_EQ(a.awake_count(), 0u);
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_NEAR(a.state(i).x.y, a.body(i).half_extents.y, 0.06) << "resting on the ground";
  }
  auto [b, lowest2] = run();
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a.state(i).x, b.state(i).x);
    EXPECT_EQ(a.state(i).q.w, b.state(i).q.w);
  }
}

// Two pieces flying at each other bounce apart instead of passing through;
// two that touch at the start (neighbours in the intact object) do not.
TEST(ViewSim, PiecesCollideButNeighboursDoNotExplode) {
  SimParams p;
  p.gravity = {0, 0, 0};
  p.ground_y = -100;
  Simulation sim(p);
  BodyInit a = body_from_mesh(box({-1.1, -0.1, -0.1}, {-0.9, 0.1, 0.1}));
  a.velocity = {1, 0, 0};
  BodyInit b = body_from_mesh(box({0.9, -0.1, -0.1}, {1.1, 0.1, 0.1}));
  b.velocity = {-1, 0, 0};
  sim.add_body(a);
  sim.add_body(b);
  sim.advance(2.0);
  EXPECT_LT(sim.state(0).v.x, 0);
  EXPECT_GT(sim.state(1).v.x, 0);
  EXPECT_LT(sim.state(0).x.x, sim.state(1).x.x);

  Simulation touching(p);
  touching.add_body(body_from_mesh(box({-0.2, -0.1, -0.1}, {0.0, 0.1, 0.1})));
  touching.add_body(body_from_mesh(box({0.0, -0.1, -0.1}, {0.2, 0.1, 0.1})));
  touching.advance(1.0);
  EXPECT_EQ(length(touching.state(0).v), 0.0);
  EXPECT_NEAR(touching.state(0).x.x, -0.1, 1e-12);
}

// The model matrix maps the mesh's own coordinates: identity at the start,
// the centre follows the state afterwards.
TEST(ViewSim, ModelMatrixFollowsTheBody) {
  SimParams p;
  p.ground_y = -100;
  Simulation sim(p);
  BodyInit b = body_from_mesh(box({1, 2, 3}, {1.2, 2.2, 3.2}));
  b.angular_velocity = {0, 0, 3};
  sim.add_body(b);
  Mat4 m0 = sim.model(0);
  for (int i = 0; i < 16; ++i) EXPECT_NEAR(m0.m[i], Mat4::identity().m[i], 1e-15);
  sim.advance(0.3);
  Vec3 c = transform_point(sim.model(0), b.centre);
  EXPECT_NEAR(length(c - sim.state(0).x), 0.0, 1e-12);
}
