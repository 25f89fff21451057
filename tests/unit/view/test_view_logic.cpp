// crackview's window-free logic: ray picking, the rigid bodies, the camera.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "crackkit/bvh.hpp"
#include "crackkit/json.hpp"
#include "crackkit/view_math.hpp"
#include "crackkit/view_sim.hpp"
#include "crackkit/view_sim_thread.hpp"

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

// Bullet's semi-implicit Euler at a fixed step: from rest, a body has fallen
// 1/2 g t (t + dt) after the steps that make t, dt/2 of a step ahead of the
// exact 1/2 g t^2 (report appendix B), to float precision.
TEST(ViewSim, FreeFallIsSemiImplicitEuler) {
  for (double dt : {1.0 / 240.0, 1.0 / 60.0}) {
    SimParams p;
    p.dt = dt;
    p.ground_y = -1000;
    Simulation sim(p);
    BodyInit b = body_from_mesh(box({-0.1, 9.9, -0.1}, {0.1, 10.1, 0.1}));
    ASSERT_NEAR(b.centre.y, 10.0, 1e-12);
    sim.add_body(b);
    const double g = 9.81;
    for (int k = 1; k <= 240; ++k) {
      sim.step();
      const double t = sim.time(), fallen = 10.0 - sim.state(0).x.y;
      ASSERT_NEAR(fallen, 0.5 * g * t * (t + dt), 2e-5 * (1 + fallen)) << "dt " << dt << " step " << k;
      ASSERT_LE(std::abs(fallen - 0.5 * g * t * t), 0.5 * g * t * dt + 1e-4);
    }
    // advance() takes whole steps: the same T, the same state.
    sim.reset();
    sim.advance(0.5);
    EXPECT_NEAR(sim.time(), std::round(0.5 / dt) * dt, 1e-12);
  }
}

// With an initial velocity the centre follows the same update, and spin
// leaves it alone (no linear damping).
TEST(ViewSim, ProjectileWithSpin) {
  SimParams p;
  p.ground_y = -1000;
  Simulation sim(p);
  BodyInit b = body_from_mesh(box({-0.1, -0.1, -0.1}, {0.1, 0.1, 0.1}));
  b.velocity = {2, 5, -1};
  b.angular_velocity = {0, 10, 3};
  sim.add_body(b);
  sim.advance(1.25);
  const double t = sim.time();
  EXPECT_NEAR(t, 1.25, 1e-12);
  EXPECT_NEAR(sim.state(0).x.x, 2 * t, 1e-4);
  EXPECT_NEAR(sim.state(0).x.y, 5 * t - 0.5 * 9.81 * t * (t + p.dt), 1e-3);
  EXPECT_NEAR(sim.state(0).x.z, -1 * t, 1e-4);
  EXPECT_GT(length(sim.state(0).w), 5.0);  // still spinning (a little angular damping)
}

// Lowest point of body i's mesh in the world.
double lowest_point(const Simulation& sim, size_t i, const Mesh& m) {
  double y = 1e300;
  for (const Vec3& v : m.positions) y = std::min(y, transform_point(sim.model(i), v).y);
  return y;
}

// Two thrown boxes, the first spinning.
static void add_thrown_boxes(Simulation& sim, const Mesh& ma, const Mesh& mb) {
  BodyInit a = body_from_mesh(ma);
  a.velocity = {1.0, 0, 0.3};
  a.angular_velocity = {2, 1, 4};
  sim.add_body(a);
  BodyInit c = body_from_mesh(mb);
  c.velocity = {-1, 2, 0};
  sim.add_body(c);
}

// Pieces dropped on the ground stop on it (never sink through), come to
// rest and sleep; a second run, and a reset() run, give identical states.
TEST(ViewSim, LandsAndRestsDeterministically) {
  const Mesh ma = box({-0.2, 1.0, -0.1}, {0.2, 1.05, 0.1}), mb = box({0.5, 0.5, -0.1}, {0.7, 0.6, 0.1});
  auto run = [&](Simulation& sim) {
    double lowest = 1e300;
    for (int k = 0; k < 240 * 6; ++k) {
      sim.step();
      lowest = std::min({lowest, lowest_point(sim, 0, ma), lowest_point(sim, 1, mb)});
    }
    return lowest;
  };
  auto make = [&] {
    Simulation sim;
    add_thrown_boxes(sim, ma, mb);
    return sim;
  };
  Simulation a = make();
  const double lowest = run(a);
  EXPECT_GT(lowest, -0.02);  // landing at 4 m/s: under 5 mm per step, undone by the next steps
  EXPECT_EQ(a.awake_count(), 0u);
  EXPECT_NEAR(lowest_point(a, 0, ma), 0.0, 0.003) << "resting on the ground";
  EXPECT_NEAR(lowest_point(a, 1, mb), 0.0, 0.003);
  Simulation b = make();
  run(b);
  a.reset();
  run(a);
  Simulation c = make();
  run(c);
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a.state(i).x, b.state(i).x);
    EXPECT_EQ(a.state(i).q.w, b.state(i).q.w);
    EXPECT_EQ(c.state(i).x, b.state(i).x);
  }
}

// Stepped on its own thread, the simulation makes the same run bit for bit;
// each frame shows the poses the previous frame's steps reached (the first,
// t = 0), and sim() hands it back only once the steps in flight are done.
TEST(ViewSim, ThreadSteppingIsTheSameRunOneFrameLate) {
  const Mesh ma = box({-0.2, 1.0, -0.1}, {0.2, 1.05, 0.1}), mb = box({0.1, 1.2, -0.1}, {0.3, 1.3, 0.1});
  Simulation direct;
  add_thrown_boxes(direct, ma, mb);
  SimulationThread thread;
  add_thrown_boxes(thread.sim(), ma, mb);
  thread.sim().prepare();
  std::vector<Mat4> last = {direct.model(0), direct.model(1)};
  double target = 0;
  for (int frame = 0; frame < 150; ++frame) {
    target += 1.0 / 60.0;
    const SimFrame& shown = thread.step_to(target);  // the poses before this frame's steps
    ASSERT_EQ(shown.models.size(), 2u);
    for (size_t i = 0; i < 2; ++i)
      for (int k = 0; k < 16; ++k) ASSERT_EQ(shown.models[i].m[k], last[i].m[k]) << "frame " << frame;
    direct.advance(1.0 / 60.0);
    last = {direct.model(0), direct.model(1)};
  }
  const Simulation& s = thread.sim();
  EXPECT_EQ(s.time(), direct.time());
  for (size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(s.state(i).x, direct.state(i).x);
    EXPECT_EQ(s.state(i).q.w, direct.state(i).q.w);
  }
  EXPECT_EQ(thread.frame().time, direct.time());  // sim() handed out: the frame is taken again
  EXPECT_EQ(thread.step_ms().size(), 150u);
}

// Two pieces flying at each other bounce apart instead of passing through;
// two that touch at the start (neighbours in the intact object) do not push
// each other away.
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
  sim.advance(1.2);  // they meet at 0.9 s (and, slow apart in no gravity, sleep 0.5 s later)
  EXPECT_LT(sim.state(0).v.x, 0);
  EXPECT_GT(sim.state(1).v.x, 0);
  EXPECT_LT(sim.state(0).x.x, sim.state(1).x.x);

  Simulation touching(p);
  touching.add_body(body_from_mesh(box({-0.2, -0.1, -0.1}, {0.0, 0.1, 0.1})));
  touching.add_body(body_from_mesh(box({0.0, -0.1, -0.1}, {0.2, 0.1, 0.1})));
  touching.advance(1.0);
  EXPECT_LT(length(touching.state(0).v), 1e-6);
  EXPECT_NEAR(touching.state(0).x.x, -0.1, 1e-4);  // their contact at distance 0 (float) moves them by microns
}

// The mass properties of a box, moved and turned: its volume, centre and
// inertia tensor, exactly (m/12 (b^2 + c^2), ...).
TEST(ViewSim, MassPropertiesOfABox) {
  Mesh m = box({1, 2, 3}, {1.4, 2.2, 3.1});  // 0.4 x 0.2 x 0.1
  MassProperties mp = mass_properties(m);
  EXPECT_NEAR(mp.volume, 0.008, 1e-15);
  EXPECT_NEAR(length(mp.centre - Vec3{1.2, 2.1, 3.05}), 0.0, 1e-12);
  const double v = 0.008;
  EXPECT_NEAR(mp.inertia[0][0], v / 12 * (0.04 + 0.01), 1e-15);
  EXPECT_NEAR(mp.inertia[1][1], v / 12 * (0.16 + 0.01), 1e-15);
  EXPECT_NEAR(mp.inertia[2][2], v / 12 * (0.16 + 0.04), 1e-15);
  EXPECT_NEAR(mp.inertia[0][1], 0.0, 1e-15);
  // Turned 90 degrees about z: x and y swap their moments; the body's
  // principal moments are the same three.
  Mesh t = m;
  for (Vec3& p : t.positions) p = Vec3{-p.y, p.x, p.z};
  MassProperties tp = mass_properties(t);
  EXPECT_NEAR(tp.inertia[0][0], mp.inertia[1][1], 1e-15);
  EXPECT_NEAR(tp.inertia[1][1], mp.inertia[0][0], 1e-15);
  BodyInit b = body_from_mesh(t, 1000);
  EXPECT_NEAR(b.mass, 8.0, 1e-12);
  std::vector<double> moments = {b.inertia.x, b.inertia.y, b.inertia.z};
  std::sort(moments.begin(), moments.end());
  EXPECT_NEAR(moments[0], 1000 * mp.inertia[0][0], 1e-5);
  EXPECT_NEAR(moments[2], 1000 * mp.inertia[2][2], 1e-5);
  EXPECT_EQ(b.shape, BodyShape::Hull);
}

// A ring collides as convex parts (its hull would fill the hole), a flat
// sheet as a box, saying why; a box as its hull of 8 points.
TEST(ViewSim, ShapeByHowGoodTheHullIs) {
  // A square frame: an outer box minus an inner one, as 4 closed bars.
  Mesh ring;
  auto add = [&](const Mesh& m) {
    const uint32_t o = static_cast<uint32_t>(ring.positions.size());
    ring.positions.insert(ring.positions.end(), m.positions.begin(), m.positions.end());
    for (auto t : m.triangles) ring.triangles.push_back({t[0] + o, t[1] + o, t[2] + o});
  };
  add(box({-1, 0, -1}, {1, 0.1, -0.8}));
  add(box({-1, 0, 0.8}, {1, 0.1, 1}));
  add(box({-1, 0, -0.8}, {-0.8, 0.1, 0.8}));
  add(box({0.8, 0, -0.8}, {1, 0.1, 0.8}));
  ring.tri_material.assign(ring.triangles.size(), 0);
  ring.materials.push_back({});
  const BodyInit r = body_from_mesh(ring);
  EXPECT_EQ(r.shape, BodyShape::Compound);
  EXPECT_GT(r.parts.size(), 2u);
  EXPECT_LE(r.hull_volume, 1.2 * r.volume);  // the hole stays open (the plain hull is 2.8x the ring)
  EXPECT_GE(r.hull_volume, 0.85 * r.volume);  // and the parts, shrunk by the margin, nearly cover the ring
  BodyInit cube = body_from_mesh(box({0, 0, 0}, {1, 1, 1}));
  EXPECT_EQ(cube.shape, BodyShape::Hull);
  ASSERT_EQ(cube.parts.size(), 1u);
  EXPECT_EQ(cube.parts[0].size(), 8u);
  // Shrunk by the margin, which Bullet adds back: the corner sits inside.
  for (const Vec3& p : cube.parts[0]) EXPECT_NEAR(std::abs(p.x), 0.5 - cube.margin, 1e-4);  // Bullet shrinks in its integer grid
  BodyInit sheet = body_from_mesh(grid(3));
  EXPECT_EQ(sheet.shape, BodyShape::Box);
  EXPECT_FALSE(sheet.why_box.empty());
}

// The bundled physical materials are data/materials/physics.json's.
TEST(ViewSim, PhysicalMaterialsAreTheBundledFile) {
  std::ifstream f(std::string(CRACKKIT_SOURCE_DIR) + "/data/materials/physics.json");
  std::stringstream ss;
  ss << f.rdbuf();
  const Json j = Json::parse(ss.str());
  ASSERT_EQ(j["format"], "crackkit.physics");
  ASSERT_EQ(j["materials"].size(), physical_materials().size());
  for (size_t i = 0; i < physical_materials().size(); ++i) {
    const PhysicalMaterial& m = physical_materials()[i];
    EXPECT_EQ(j["materials"][i]["name"], m.name);
    EXPECT_EQ(j["materials"][i]["density"].get<double>(), m.density);
    EXPECT_EQ(j["materials"][i]["friction"].get<double>(), m.friction);
    EXPECT_EQ(j["materials"][i]["restitution"].get<double>(), m.restitution);
    EXPECT_EQ(j["materials"][i]["rolling_friction"].get<double>(), m.rolling_friction);
    EXPECT_EQ(j["materials"][i]["break_force"].get<double>(), m.break_force);
  }
  EXPECT_EQ(physical_material("glass").density, 2500);
  EXPECT_EQ(physical_material("unobtainium").name, "default");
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
  for (int i = 0; i < 16; ++i) EXPECT_NEAR(m0.m[i], Mat4::identity().m[i], 1e-6);
  sim.advance(0.3);
  Vec3 c = transform_point(sim.model(0), b.centre);
  EXPECT_NEAR(length(c - sim.state(0).x), 0.0, 1e-9);
}
