// The (u,v) that picks a library entry is the UV as the texture sees it:
// folded into [0,1] by the hit material's sampler wrap (wrap_uv), so a tiled
// texture (u = 5.25 on a box whose UVs repeat) picks the entry at 0.25.
#include <gtest/gtest.h>

#include "crackkit/fracture.hpp"
#include "crackkit/mesh.hpp"

using namespace crackkit;

TEST(SurfaceUv, WrapFoldsAsTheSamplerDoes) {
  auto near = [](Vec2 a, Vec2 b) { return std::abs(a.x - b.x) < 1e-12 && std::abs(a.y - b.y) < 1e-12; };
  EXPECT_TRUE(near(wrap_uv({5.25, -0.25}, UvWrap::Repeat, UvWrap::Repeat), {0.25, 0.75}));
  EXPECT_TRUE(near(wrap_uv({5.25, 2.25}, UvWrap::MirroredRepeat, UvWrap::MirroredRepeat), {0.75, 0.25}));
  EXPECT_TRUE(near(wrap_uv({-0.25, 0.4}, UvWrap::MirroredRepeat, UvWrap::Repeat), {0.25, 0.4}));
  EXPECT_TRUE(near(wrap_uv({5.25, -3}, UvWrap::ClampToEdge, UvWrap::ClampToEdge), {1, 0}));
  EXPECT_TRUE(near(wrap_uv({0.3, 0.6}, UvWrap::ClampToEdge, UvWrap::MirroredRepeat), {0.3, 0.6}));
}

TEST(SurfaceUv, TiledUvPicksTheEntryTheTextureShows) {
  // A unit square in the xz plane, facing +y, its UVs the tile [5, 6]^2.
  Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {1, 0, 1}, {0, 0, 1}};
  m.uvs = {{5, 5}, {6, 5}, {6, 6}, {5, 6}};
  m.triangles = {{0, 2, 1}, {0, 3, 2}};
  m.tri_material = {0, 0};
  m.materials.push_back({"tiles", {1, 1, 1, 1}, "tiles.png"});
  Library lib;
  lib.path = "library.json";
  for (Vec2 c : {Vec2{0.25, 0.25}, Vec2{0.75, 0.25}, Vec2{0.25, 0.75}, Vec2{0.75, 0.75}})
    lib.entries.push_back({"tiles", "glass", c, "p.json"});
  // u = 5.25, v = 5.25 at (0.25, 0, 0.25).
  SurfaceHit hit = snap_to_surface(m, {0.25, 0.1, 0.25});
  Vec2 repeat = surface_uv(m, hit);
  EXPECT_NEAR(repeat.x, 0.25, 1e-12);
  EXPECT_NEAR(repeat.y, 0.25, 1e-12);
  EXPECT_EQ(choose_library_entry(lib, "", "", repeat), 0u);
  // The same hit through the target's cached queries.
  TargetQueries q(m);
  Vec2 cached = surface_uv(q, hit);
  EXPECT_EQ(cached.x, repeat.x);
  EXPECT_EQ(cached.y, repeat.y);
  // Mirrored in u: 5.25 is 0.75 (odd tiles run backwards); clamped in v: 1.
  m.materials[0].wrap_u = UvWrap::MirroredRepeat;
  m.materials[0].wrap_v = UvWrap::ClampToEdge;
  Vec2 other = surface_uv(m, hit);
  EXPECT_NEAR(other.x, 0.75, 1e-12);
  EXPECT_NEAR(other.y, 1.0, 1e-12);
  EXPECT_EQ(choose_library_entry(lib, "", "", other), 3u);
}
