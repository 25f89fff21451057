// crackview's scene loading by file kind, the simulation set-up and the
// Crack session's picking, without a window.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>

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

// Pieces go into the simulation one body each, ground where asked, spun by
// a seeded axis (the same seed, the same spin) at |v| / radius / 2.
TEST(ViewScene, FillSimulationAndSpin) {
  SceneObject o = demo_slab(4);
  o.parts[0].dynamic = true;
  o.parts[0].velocity = {1, 0, 0};
  Simulation sim;
  auto ids = fill_simulation(sim, o, 7, -0.25);
  ASSERT_EQ(ids.size(), 1u);
  EXPECT_EQ(sim.params().ground_y, -0.25);
  EXPECT_EQ(sim.state(0).v.x, 1.0);
  Vec3 w = sim.state(0).w;
  Vec3 again = piece_spin({1, 0, 0}, sim.body(0).radius, 7, 0);
  EXPECT_EQ(w, again);
  EXPECT_NEAR(length(w), 1.0 / sim.body(0).radius * 0.5, 1e-12);
  EXPECT_FALSE(piece_spin({1, 0, 0}, 1.0, 7, 1) == piece_spin({1, 0, 0}, 1.0, 7, 0));
  EXPECT_NEAR(ground_height(o.bounds(), 0.25), -0.25, 1e-12);  // 0.25 x the 1.0 width below y = 0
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
