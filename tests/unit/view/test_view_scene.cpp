// crackview's scene loading by file kind, the simulation set-up and the
// Crack session's picking, without a window.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "../fracture/fracture_fixtures.hpp"
#include "crackkit/error.hpp"
#include "crackkit/view_scene.hpp"

using namespace crackkit;
using namespace crackkit::view;
namespace fs = std::filesystem;

namespace {
fs::path scratch(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("crackkit_view_" + std::to_string(::getpid())) / name;
  fs::create_directories(d);
  return d;
}
void put(const fs::path& p, const std::string& s) { std::ofstream(p, std::ios::binary) << s; }
std::string error_of(const std::string& path) {
  try {
    load_scene_object(path);
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), Exit::BadInput);
    return e.message();
  }
  return "(no error)";
}
}  // namespace

// The generated slab is a closed, outward box resting on y = 0 with the
// advertised triangle count (4 n^2 + 8 n).
TEST(ViewScene, GeneratedSlabIsClosed) {
  SceneObject o = demo_slab(8);
  ASSERT_EQ(o.parts.size(), 1u);
  EXPECT_EQ(o.triangle_count(), 4u * 64 + 8 * 8);
  EXPECT_TRUE(is_closed_manifold(o.parts[0].mesh));
  EXPECT_GT(signed_volume(o.parts[0].mesh), 0.0);
  EXPECT_NEAR(signed_volume(o.parts[0].mesh), 1.0 * 0.05 * 0.7, 1e-12);
  EXPECT_EQ(o.bounds().lo.y, 0.0);
}

// A click on the slab's top from above picks the top face, at its height,
// with the outward normal; a ray past the slab picks nothing.
TEST(ViewScene, CrackSessionPicksTheSurface) {
  SceneObject o = demo_slab(8);
  CrackSession s(o);
  auto hit = s.pick({{0.1, 1.0, 0.05}, {0, -1, 0}});
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->point.y, 0.05, 1e-12);
  EXPECT_NEAR(hit->normal.y, 1.0, 1e-12);
  const auto& t = s.mesh().triangles[hit->triangle];
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(s.mesh().positions[t[k]].y, 0.05, 1e-12);
  EXPECT_NEAR(hit->barycentric.x + hit->barycentric.y + hit->barycentric.z, 1.0, 1e-12);
  // From below, the bottom face with its outward normal (down).
  hit = s.pick({{0.1, -1.0, 0.05}, {0, 1, 0}});
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->normal.y, -1.0, 1e-12);
  EXPECT_FALSE(s.pick({{2.0, 1.0, 0.0}, {0, -1, 0}}));
}

// Kinds by extension and "format": a pattern opens as coloured volumes; a
// grow-like document as flat lines; anything else is refused naming the file.
TEST(ViewScene, LoadsByKindAndRefusesTheRest) {
  fs::path d = scratch("kinds");
  std::string obj = "o volume_0\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 -1\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 1 4 3\n";
  put(d / "p.obj", obj);
  put(d / "pattern.json", R"({"format": "crackkit.pattern", "version": 1, "generator": "hand 1",
    "texture": "t", "material": "glass", "impact_uv": [0.5, 0.5], "depth": 1.0, "layer_depths": [0.0, 1.0],
    "obj": "p.obj", "grid": [2, 2], "mode": "rect",
    "volumes": [{"id": 0, "triangles": [0, 4], "volume": 0.1667, "centroid": [0.25, 0.25, -0.25], "neighbours": []}]})");
  SceneObject p = load_scene_object((d / "pattern.json").string());
  EXPECT_EQ(p.kind, SceneKind::Pattern);
  ASSERT_EQ(p.parts.size(), 1u);
  EXPECT_EQ(p.parts[0].colour_index, 0);
  EXPECT_EQ(p.parts[0].mesh.triangles.size(), 4u);

  put(d / "grow.json", R"({"format": "crackkit.grow", "version": 1, "generator": "hand 1",
    "cracks": [{"id": 0, "path": [[0, 0], [1, 1], [2, 1]]}, {"id": 1, "path": [[5, 5], [5, 6]]}]})");
  SceneObject g = load_scene_object((d / "grow.json").string());
  EXPECT_EQ(g.kind, SceneKind::Flat);
  ASSERT_EQ(g.lines.size(), 3u);
  EXPECT_EQ(g.lines[0].b.y, -1.0);  // rows grow downward in grid space, up on screen
  put(d / "grow2.json", R"({"format": "crackkit.grow", "version": 1, "generator": "hand 1", "grid": [9, 5],
    "cracks": [{"id": 0, "path": [[0, 0], [1, 1]]}]})");
  SceneObject g2 = load_scene_object((d / "grow2.json").string());
  ASSERT_EQ(g2.lines.size(), 1u + 4u);  // the path and the grid's outline
  EXPECT_EQ(g2.bounds().hi.x, 8.0);
  EXPECT_EQ(g2.bounds().lo.y, -4.0);

  put(d / "odd.json", R"({"format": "crackkit.material", "version": 1})");
  EXPECT_EQ(error_of((d / "odd.json").string()),
            (d / "odd.json").string() + ": format \"crackkit.material\" is not one crackview can show");
  put(d / "x.txt", "hi");
  EXPECT_NE(error_of((d / "x.txt").string()).find("not a file crackview can show"), std::string::npos);
  put(d / "pieces.json", R"({"format": "crackkit.pieces", "version": 1})");
  EXPECT_NE(error_of((d / "pieces.json").string()).find("the pieces file this manifest describes was not found"),
            std::string::npos);
}

// Pieces go into the simulation one body each, the ground where asked; a
// piece with a velocity spins as the impulse m v struck at its point nearest
// the impact would spin it (I^-1 (r x m v)); without an impact it does not
// spin; an anchored rest is fixed.
TEST(ViewScene, FillSimulationAndSpin) {
  SceneObject o = demo_slab(4);
  o.parts[0].dynamic = true;
  o.parts[0].velocity = {1, 0, 0};
  Simulation sim;
  SimSetup setup;
  setup.ground_y = -0.25;
  auto ids = fill_simulation(sim, o, setup);
  ASSERT_EQ(ids.size(), 1u);
  EXPECT_EQ(sim.params().ground_y, -0.25);
  EXPECT_EQ(sim.state(0).v.x, 1.0);
  EXPECT_EQ(length(sim.state(0).w), 0.0);
  // Struck at the top (+y): pushed along +x from above its centre, it turns
  // about -z.
  setup.impact = Vec3{0, 10, 0};
  setup.material = physical_material("glass");
  fill_simulation(sim, o, setup);
  const BodyInit& b = sim.body(0);
  EXPECT_EQ(b.mass, 2500 * b.volume);
  EXPECT_EQ(b.friction, 0.5);
  const Vec3 w = sim.state(0).w;
  EXPECT_LT(w.z, 0);
  EXPECT_NEAR(w.x, 0, 1e-9 * std::abs(w.z));
  // The angular momentum is r x m v, r from the centre to the slab's top face.
  const Quat pc{b.principal.w, -b.principal.x, -b.principal.y, -b.principal.z};
  const Vec3 wb = rotate(pc, w);
  const Vec3 l = rotate(b.principal, {wb.x * b.inertia.x, wb.y * b.inertia.y, wb.z * b.inertia.z});
  const Bounds bb = o.bounds();
  EXPECT_NEAR(l.z, -(bb.hi.y - b.centre.y) * b.mass * 1.0, 1e-9 * b.mass);
  o.parts[0].rest = true;
  setup.anchor_rest = true;
  fill_simulation(sim, o, setup);
  EXPECT_TRUE(sim.body(0).fixed);
  sim.advance(1.0);
  EXPECT_LT(length(sim.state(0).x - sim.body(0).centre), 1e-6);  // Bullet keeps it in float
  EXPECT_NEAR(ground_height(o.bounds(), 0.25), -0.25, 1e-12);  // 0.25 x the 1.0 width below y = 0
}

namespace {

// Whether p is inside the closed mesh m (world coordinates): the parity of
// a fixed, generic ray's crossings.
bool inside(const Mesh& m, Vec3 p) {
  const Vec3 d = normalized(Vec3{0.5773, 0.5574, 0.5966});
  int crossings = 0;
  for (const auto& t : m.triangles) {
    const Vec3 a = m.positions[t[0]], e1 = m.positions[t[1]] - a, e2 = m.positions[t[2]] - a;
    const Vec3 h = cross(d, e2);
    const double det = dot(e1, h);
    if (std::abs(det) < 1e-18) continue;
    const Vec3 s = p - a;
    const double u = dot(s, h) / det;
    if (u < 0 || u > 1) continue;
    const Vec3 q = cross(s, e1);
    const double v = dot(d, q) / det;
    if (v < 0 || u + v > 1) continue;
    crossings += dot(e2, q) / det > 0;
  }
  return crossings % 2 == 1;
}

double point_triangle_distance(Vec3 p, Vec3 a, Vec3 b, Vec3 c) {
  // Closest point by the regions of the triangle (Ericson, Real-Time Collision Detection 5.1.5).
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return length(p - a);
  const Vec3 bp = p - b;
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return length(p - b);
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return length(p - (a + ab * (d1 / (d1 - d3))));
  const Vec3 cp = p - c;
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return length(p - c);
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return length(p - (a + ac * (d2 / (d2 - d6))));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return length(p - (b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)))));
  const double den = 1 / (va + vb + vc);
  return length(p - (a + ab * (vb * den) + ac * (vc * den)));
}

}  // namespace

// The report's scene, as a user sees it after the crack: the bundled meshes
// fractured from above, held a quarter of their size over the ground
// (crackview's default --drop), simulated for 12 s. Every body is then at
// rest; none is below the ground; none hangs unsupported (each touches the
// ground or another body), the uncracked rest included; and the bodies
// overlap by under 2% of their volume (sampled on a grid inside each).
TEST(ViewScene, FracturedBundledMeshesFallAndRest) {
  for (const char* name : {"plate", "bowl", "icosphere"}) {
    SCOPED_TRACE(name);
    const Mesh target = read_mesh(fixtures::bundled_mesh(name));
    const Pattern pat = fixtures::two_patterns()[0];
    const Bounds tb = bounds(target);
    const double diag = length(tb.hi - tb.lo);
    const Vec3 c = (tb.lo + tb.hi) * 0.5;
    const SurfaceHit hit = snap_to_surface(target, {c.x + 0.07 * (tb.hi.x - tb.lo.x), tb.hi.y + 0.01, c.z});
    FractureOptions opt;
    const FractureResult r = fracture(target, pat, place_pattern(target, pat, hit, std::nullopt, opt), opt);
    ASSERT_GT(r.pieces.size(), 3u);
    SceneObject pieces = pieces_object(r, name);
    SimSetup setup;
    setup.ground_y = ground_height(tb, 0.25);
    setup.impact = hit.point;
    setup.material = physical_material("ceramic");
    Simulation sim;
    fill_simulation(sim, pieces, setup);
    // (The sphere's round rest rolls for a while against the rolling friction.)
    sim.advance(12.0);
    EXPECT_EQ(sim.awake_count(), 0u);
    const double tol = 2e-3 * diag + 4e-3;  // Bullet's collision margins, and its resting contact slop
    std::vector<Mesh> world(sim.size());
    std::vector<Bounds> boxes(sim.size());
    for (size_t i = 0; i < sim.size(); ++i) {
      world[i] = pieces.parts[i].mesh;
      for (Vec3& v : world[i].positions) v = transform_point(sim.model(i), v);
      boxes[i] = bounds(world[i]);
      EXPECT_GE(boxes[i].lo.y, setup.ground_y - tol) << "body " << i << " below the ground";
    }
    for (size_t i = 0; i < sim.size(); ++i) {
      bool supported = boxes[i].lo.y < setup.ground_y + tol;
      for (size_t j = 0; j < sim.size() && !supported; ++j) {
        if (j == i || boxes[j].lo.x > boxes[i].hi.x + tol || boxes[j].hi.x < boxes[i].lo.x - tol ||
            boxes[j].lo.y > boxes[i].hi.y + tol || boxes[j].hi.y < boxes[i].lo.y - tol ||
            boxes[j].lo.z > boxes[i].hi.z + tol || boxes[j].hi.z < boxes[i].lo.z - tol)
          continue;
        for (const Vec3& p : world[i].positions) {
          for (const auto& t : world[j].triangles)
            if (point_triangle_distance(p, world[j].positions[t[0]], world[j].positions[t[1]], world[j].positions[t[2]]) < tol) {
              supported = true;
              break;
            }
          if (supported) break;
        }
      }
      EXPECT_TRUE(supported) << "body " << i << (pieces.parts[i].rest ? " (the rest)" : "") << " hangs at y "
                             << boxes[i].lo.y << " over the ground at " << setup.ground_y;
    }
    // Overlap: grid samples inside body i that are inside some other body.
    for (size_t i = 0; i < sim.size(); ++i) {
      const Bounds& b = boxes[i];
      const double step = std::cbrt(std::abs(r.pieces[i].volume) / 1500.0);
      size_t in = 0, shared = 0;
      for (double x = b.lo.x + step / 2; x < b.hi.x; x += step)
        for (double y = b.lo.y + step / 2; y < b.hi.y; y += step)
          for (double z = b.lo.z + step / 2; z < b.hi.z; z += step) {
            const Vec3 p{x, y, z};
            if (!inside(world[i], p)) continue;
            ++in;
            for (size_t j = 0; j < sim.size(); ++j)
              if (j != i && p.x >= boxes[j].lo.x && p.x <= boxes[j].hi.x && p.y >= boxes[j].lo.y &&
                  p.y <= boxes[j].hi.y && p.z >= boxes[j].lo.z && p.z <= boxes[j].hi.z && inside(world[j], p)) {
                ++shared;
                break;
              }
          }
      ASSERT_GT(in, 100u) << "body " << i;
      EXPECT_LT(double(shared) / double(in), 0.02) << "body " << i << ": " << shared << " of " << in << " samples";
    }
  }
}

// The session's queries are built once on its own mesh and are the tree it
// picks with; snapping through them equals the scan of every triangle, bit
// for bit, and so does the placement's thickness ray.
TEST(ViewScene, CrackSessionQueriesEqualTheScans) {
  SceneObject o = demo_slab(12);
  CrackSession s(o);
  EXPECT_EQ(&s.queries().mesh(), &s.mesh());
  EXPECT_EQ(&s.queries().bvh(), &s.bvh());
  EXPECT_EQ(s.bvh().triangle_count(), s.mesh().triangles.size());
  Pattern pat;
  pat.depth = 1;
  PatternVolume v;
  v.mesh.positions = {{-0.5, -0.5, 0}, {0.5, -0.5, 0}, {0, 0.5, 0}, {0, 0, -1}};
  v.mesh.triangles = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {2, 0, 3}};
  pat.volumes.push_back(v);
  auto bits = [](double d) {
    uint64_t u;
    std::memcpy(&u, &d, 8);
    return u;
  };
  for (Vec3 p : {Vec3{0.1, 0.07, 0.05}, Vec3{0.0, 0.05, 0.0}, Vec3{0.37, -0.01, 0.21}, Vec3{-0.49, 0.03, 0.3}}) {
    SurfaceHit a = s.snap(p);
    Bounds b = bounds(s.mesh());
    SurfaceHit c = snap_to_surface(s.mesh(), p, 0.1 * length(b.hi - b.lo));
    EXPECT_EQ(a.triangle, c.triangle);
    EXPECT_EQ(bits(a.point.x), bits(c.point.x));
    EXPECT_EQ(bits(a.point.y), bits(c.point.y));
    EXPECT_EQ(bits(a.point.z), bits(c.point.z));
    EXPECT_EQ(bits(a.distance), bits(c.distance));
    FractureOptions opt;
    Placement pq = place_pattern(s.queries(), pat, a, std::nullopt, opt);
    Placement pm = place_pattern(s.mesh(), pat, c, std::nullopt, opt);
    EXPECT_EQ(bits(pq.scale_z), bits(pm.scale_z));
    EXPECT_EQ(bits(pq.scale_xy), bits(pm.scale_xy));
  }
}
