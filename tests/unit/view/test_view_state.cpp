// crackview's state driven as a user drives the window: click, Crack, Pause,
// speed, Reset (crackkit/view_state.hpp).
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

#include "crackkit/error.hpp"
#include "crackkit/view_state.hpp"

using namespace crackkit;
using namespace crackkit::view;

namespace {

// An n x n grid of box volumes over the pattern's unit square, 1 deep (as
// tests/cli/crackview_lib.sh makes for the viewer's CLI tests), and a
// library of that one entry. Returns library.json's path.
std::string write_grid_library(const std::string& dir, int n) {
  std::filesystem::create_directories(dir);
  std::ofstream obj(dir + "/pattern.obj"), js(dir + "/pattern.json");
  js << R"({"format": "crackkit.pattern", "version": 1, "generator": "test_view_state", "texture": "grid",)"
     << R"( "material": "glass", "impact_uv": [0.5, 0.5], "depth": 1.0, "layer_depths": [0.0, 1.0],)"
     << R"( "obj": "pattern.obj", "grid": [)" << n + 1 << ", " << n + 1 << R"(], "mode": "rect", "volumes": [)";
  int nv = 0;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int id = j * n + i;
      const double x0 = double(i) / n - 0.5, y0 = double(j) / n - 0.5, s = 1.0 / n;
      const double cx[4] = {x0, x0 + s, x0 + s, x0}, cy[4] = {y0, y0, y0 + s, y0 + s};
      for (int k = 0; k < 4; ++k) obj << "v " << cx[k] << " " << cy[k] << " 0\n";
      for (int k = 0; k < 4; ++k) obj << "v " << cx[k] << " " << cy[k] << " -1\n";
      const int b = nv + 1;
      nv += 8;
      obj << "f " << b << " " << b + 1 << " " << b + 2 << "\nf " << b << " " << b + 2 << " " << b + 3 << "\n";
      obj << "f " << b + 4 << " " << b + 6 << " " << b + 5 << "\nf " << b + 4 << " " << b + 7 << " " << b + 6 << "\n";
      // Grid node ids: the diagonal of a wall starts at the lower-numbered
      // node's top, so both volumes beside it triangulate it alike.
      const int g[4] = {j * (n + 1) + i, j * (n + 1) + i + 1, (j + 1) * (n + 1) + i + 1, (j + 1) * (n + 1) + i};
      for (int k = 0; k < 4; ++k) {
        const int k2 = (k + 1) % 4;
        if (g[k] < g[k2])
          obj << "f " << b + k << " " << b + 4 + k << " " << b + 4 + k2 << "\nf " << b + k << " " << b + 4 + k2 << " "
              << b + k2 << "\n";
        else
          obj << "f " << b + k << " " << b + 4 + k << " " << b + k2 << "\nf " << b + 4 + k << " " << b + 4 + k2 << " "
              << b + k2 << "\n";
      }
      js << (id ? ", " : "") << R"({"id": )" << id << R"(, "triangles": [)" << id * 12 << ", 12], \"volume\": " << s * s
         << R"(, "centroid": [)" << x0 + s / 2 << ", " << y0 + s / 2 << R"(, -0.5], "neighbours": []})";
    }
  js << "]}\n";
  std::ofstream lib(dir + "/library.json");
  lib << R"({"format": "crackkit.library", "version": 1, "generator": "test_view_state", "entries": [)"
      << R"({"texture": "grid", "material": "glass", "impact": [0.5, 0.5], "pattern": "pattern.json"}]})" << "\n";
  return dir + "/library.json";
}

struct Plate {
  std::string dir = (std::filesystem::temp_directory_path() / ("view_state_" + std::to_string(::getpid()))).string();
  Library lib = read_library(write_grid_library(dir, 4));
  SceneObject target = load_scene_object(std::string(CRACKKIT_SOURCE_DIR) + "/data/meshes/plate.obj");
  ~Plate() { std::filesystem::remove_all(dir); }
  SurfaceHit hit(ViewState& st) const {
    const Bounds b = target.bounds();
    return st.session()->snap({0.5 * (b.lo.x + b.hi.x) + 0.02, b.hi.y + 0.01, 0.5 * (b.lo.z + b.hi.z)});
  }
};

std::vector<Vec3> centres(ViewState& st) {
  const Simulation& sim = st.physics().sim();
  std::vector<Vec3> c;
  for (size_t i = 0; i < sim.size(); ++i) c.push_back(sim.state(i).x);
  return c;
}

}  // namespace

TEST(ViewState, ClickCrackPauseSpeedReset) {
  Plate p;
  ViewState st({0.25, false}, &p.lib);
  st.show(&p.target);
  EXPECT_FALSE(st.animating());
  EXPECT_FALSE(st.can_crack());
  ASSERT_NE(st.session(), nullptr);
  const CrackSession::Preview& pv = st.place_impact(p.hit(st), FractureOptions{});
  ASSERT_NE(pv.pattern, nullptr);
  ASSERT_NE(pv.result, nullptr);  // the fracture is made with the preview
  EXPECT_FALSE(pv.cut.triangles.empty());
  ASSERT_TRUE(st.can_crack());

  const ViewState::Cracked c = st.crack(FractureOptions{});
  EXPECT_GT(c.pieces, 3u);
  EXPECT_EQ(c.fracture_ms, 0.0);  // the preview's
  ASSERT_NE(st.pieces(), nullptr);
  EXPECT_EQ(st.pieces()->parts.size(), c.pieces);
  EXPECT_TRUE(st.animating());
  EXPECT_FALSE(st.can_crack());
  const std::vector<Vec3> at_crack = centres(st);

  // Each frame shows where the last frame's steps got to: the first, t = 0.
  const double dt = st.physics().sim().params().dt;
  st.advance(1.0 / 60.0);
  EXPECT_EQ(st.frame().time, 0.0);
  st.advance(1.0 / 60.0);
  EXPECT_NEAR(st.frame().time, 1.0 / 60.0, 1e-12);
  EXPECT_NEAR(st.physics().sim().time(), 2.0 / 60.0, 1e-12);

  // Pause: frames come, the clock stays.
  st.set_paused(true);
  for (int k = 0; k < 5; ++k) st.advance(1.0 / 60.0);
  EXPECT_NEAR(st.frame().time, 2.0 / 60.0, 1e-12);
  EXPECT_NEAR(st.physics().sim().time(), 2.0 / 60.0, 1e-12);

  // Speed: half the wall clock is simulated; a stall counts as 0.1 s at most.
  st.set_paused(false);
  st.set_speed(0.5);
  st.advance(0.1);
  EXPECT_NEAR(st.physics().sim().time(), 2.0 / 60.0 + 0.05, dt);
  st.set_speed(1);
  st.advance(5.0);
  EXPECT_NEAR(st.physics().sim().time(), 2.0 / 60.0 + 0.15, dt);
  bool moved = false;
  const std::vector<Vec3> now = centres(st);
  for (size_t i = 0; i < now.size(); ++i) moved |= now[i].y < at_crack[i].y - 1e-3;
  EXPECT_TRUE(moved) << "the pieces fall";

  // Reset: the whole object back, the impact kept; Crack again is the same crack.
  st.reset();
  EXPECT_EQ(st.pieces(), nullptr);
  EXPECT_FALSE(st.animating());
  EXPECT_EQ(st.physics().sim().size(), 0u);
  ASSERT_TRUE(st.can_crack());
  EXPECT_EQ(st.crack(FractureOptions{}).pieces, c.pieces);
  EXPECT_EQ(centres(st), at_crack);
  st.advance(1.0 / 60.0);
  EXPECT_EQ(st.frame().time, 0.0);
}

TEST(ViewState, PiecesFileMovesAndResetsToTheStart) {
  Plate p;
  ViewState st({0.25, false}, &p.lib);
  st.show(&p.target);
  const CrackSession::Preview& pv = st.place_impact(p.hit(st), FractureOptions{});
  ASSERT_NE(pv.result, nullptr);
  const SceneObject pieces = pieces_object(*pv.result, "plate pieces");
  st.show(&pieces);  // as a pieces file opens
  EXPECT_FALSE(st.preview().has_value());
  EXPECT_TRUE(st.animating());
  const std::vector<Vec3> start = centres(st);
  ASSERT_EQ(start.size(), pieces.parts.size());
  for (int k = 0; k < 30; ++k) st.advance(1.0 / 60.0);
  EXPECT_NE(centres(st), start);
  st.reset();
  EXPECT_TRUE(st.animating());
  EXPECT_EQ(st.physics().sim().time(), 0.0);
  EXPECT_EQ(centres(st), start);
}

TEST(ViewState, NoLibraryNoCrack) {
  Plate p;
  ViewState st({0.25, false}, nullptr);
  st.show(&p.target);
  const CrackSession::Preview& pv = st.place_impact(p.hit(st), FractureOptions{});
  EXPECT_EQ(pv.pattern, nullptr);
  EXPECT_FALSE(st.can_crack());
  try {
    st.crack(FractureOptions{});
    FAIL() << "cracked with no library";
  } catch (const Error& e) {
    EXPECT_NE(e.message().find("place the impact on a target first"), std::string::npos) << e.message();
  }
  st.show(nullptr);
  EXPECT_EQ(st.session(), nullptr);
}

// With a grower instead of a library, each impact's pattern is grown for it:
// a harder hit grows more volumes, and Crack breaks the plate with it.
TEST(ViewState, GrownPatternsFollowTheForce) {
  Plate p;
  const PatternGrower grower(std::string(CRACKKIT_SOURCE_DIR) + "/data/textures/plate.png");
  ViewState st({0.25, false}, nullptr, &grower);
  st.show(&p.target);
  FractureOptions soft, hard;
  soft.force = 0.5;
  hard.force = 4;
  const size_t soft_volumes = st.place_impact(p.hit(st), soft).pattern->volumes.size();
  const CrackSession::Preview& pv = st.place_impact(p.hit(st), hard);
  ASSERT_NE(pv.pattern, nullptr);
  EXPECT_EQ(pv.source, "grown on plate/glass");
  EXPECT_EQ(pv.material, "glass");
  EXPECT_GT(pv.pattern->volumes.size(), soft_volumes);
  ASSERT_TRUE(st.can_crack());
  const ViewState::Cracked c = st.crack(hard);
  EXPECT_GT(c.pieces, 3u);
  for (const ScenePart& part : st.pieces()->parts) EXPECT_FALSE(part.mesh.triangles.empty());
}

// Cracks that hold: a Crack under the material's breaking force (glass 0.2)
// leaves the pieces bonded, at rest, in the object's place, with the cracks
// drawn; the object can be hit again: a weak hit keeps it held, a hard one
// fractures the held pieces again and breaks every bond, and they fall.
TEST(ViewState, WeakHitHoldsHarderHitBreaks) {
  Plate p;
  ViewState st({0.25, false}, &p.lib);
  st.show(&p.target);
  FractureOptions tap, blow;
  tap.force = 0.1;
  blow.force = 2;
  st.place_impact(p.hit(st), tap);
  const ViewState::Cracked c = st.crack(tap);
  EXPECT_TRUE(c.held);
  EXPECT_TRUE(st.held());
  EXPECT_FALSE(st.animating());
  EXPECT_FALSE(st.held_cracks().empty());
  ASSERT_NE(st.pieces(), nullptr);
  EXPECT_GT(c.pieces, 1u);
  for (const ScenePart& part : st.pieces()->parts) EXPECT_EQ(part.velocity, (Vec3{0, 0, 0}));
  EXPECT_TRUE(st.can_crack());  // the same impact again: still under the force
  const size_t held_lines = st.held_cracks().size();

  st.place_impact(p.hit(st), tap);  // weak again: more cracks, still held
  EXPECT_TRUE(st.crack(tap).held);
  EXPECT_GT(st.held_cracks().size(), held_lines);
  const size_t held_pieces = st.pieces()->parts.size();

  st.place_impact(p.hit(st), blow);  // hard: every bond breaks
  const ViewState::Cracked broke = st.crack(blow);
  EXPECT_FALSE(broke.held);
  EXPECT_FALSE(st.held());
  EXPECT_TRUE(st.held_cracks().empty());
  EXPECT_TRUE(st.animating());
  EXPECT_GE(broke.pieces, held_pieces);  // the held cracks stay, the hit adds its own
  size_t moving = 0;
  for (const ScenePart& part : st.pieces()->parts) moving += !(part.velocity == Vec3{0, 0, 0});
  EXPECT_GT(moving, broke.pieces / 2);
  EXPECT_FALSE(st.can_crack());

  st.reset();
  EXPECT_FALSE(st.held());
  EXPECT_EQ(st.pieces(), nullptr);
}

// An area impact: with a grower, the impact radius grows a crushed zone
// (the roots start on its rim); no impact radius, a point.
TEST(ViewState, AreaImpactGrowsACrushedZone) {
  Plate p;
  const PatternGrower grower(std::string(CRACKKIT_SOURCE_DIR) + "/data/textures/plate.png");
  ViewState st({0.25, false}, nullptr, &grower);
  st.show(&p.target);
  const size_t point = st.place_impact(p.hit(st), FractureOptions{}).pattern->volumes.size();
  st.set_impact_radius(0.1 * max_extent(p.target.bounds()));
  const CrackSession::Preview& pv = st.place_impact(p.hit(st), FractureOptions{});
  ASSERT_NE(pv.pattern, nullptr);
  EXPECT_NE(pv.pattern->volumes.size(), point);
  // The crushed disc is one volume around the impact: the pattern's origin.
  bool crushed = false;
  for (const PatternVolume& v : pv.pattern->volumes) {
    const Bounds b = bounds(v.mesh);
    crushed |= b.lo.x < 0 && b.hi.x > 0 && b.lo.y < 0 && b.hi.y > 0 && v.volume > 0;
  }
  EXPECT_TRUE(crushed);
  ASSERT_TRUE(st.can_crack());
  EXPECT_GT(st.crack(FractureOptions{}).pieces, 3u);
}
