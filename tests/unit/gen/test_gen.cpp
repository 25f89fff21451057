// crackgen's generators: every mode's volumes closed, outward and positive,
// walls shared exactly by neighbours (cells_check::loft_valid, the check
// crackmesh's patterns pass), tiling the pattern's region (volumes sum to
// it, and random points lie in exactly one volume by winding number),
// deterministic for a seed and different for another.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "../cells/cells_check.hpp"
#include "crackkit/error.hpp"
#include "crackkit/gen.hpp"
#include "crackkit/image.hpp"
#include "crackkit/rng.hpp"

using namespace crackkit;

namespace {

// Winding number of the closed triangle set tris[first, first + count) around p
// (solid angles, Van Oosterom and Strackee 1983): 1 inside, 0 outside.
double winding(const LoftedPattern& lp, const LoftedPattern::Volume& v, Vec3 p) {
  double sum = 0;
  for (size_t t = v.first; t < v.first + v.count; ++t) {
    const Vec3 a = lp.vertices[lp.triangles[t][0]] - p, b = lp.vertices[lp.triangles[t][1]] - p,
               c = lp.vertices[lp.triangles[t][2]] - p;
    const double la = length(a), lb = length(b), lc = length(c);
    const double num = dot(a, cross(b, c));
    const double den = la * lb * lc + dot(a, b) * lc + dot(a, c) * lb + dot(b, c) * la;
    sum += 2 * std::atan2(num, den);
  }
  return sum / (4 * M_PI);
}

// Every volume valid and the volumes tiling the box [lo, hi]: their volumes
// sum to the box's, and each of `samples` random points inside is inside
// exactly one volume.
void check_tiles(const LoftedPattern& lp, Vec3 lo, Vec3 hi, const std::string& what, int samples = 300) {
  cells_check::loft_valid(lp, what);
  const double box = (hi.x - lo.x) * (hi.y - lo.y) * (hi.z - lo.z);
  double total = 0;
  for (const auto& v : lp.volumes) total += v.volume;
  EXPECT_NEAR(total, box, 1e-9 * box) << what;
  Pcg32 rng(7);
  int bad = 0;
  for (int s = 0; s < samples; ++s) {
    const Vec3 p{rng.uniform(lo.x, hi.x), rng.uniform(lo.y, hi.y), rng.uniform(lo.z, hi.z)};
    int inside = 0;
    for (const auto& v : lp.volumes) {
      const double w = winding(lp, v, p);
      EXPECT_TRUE(std::abs(w) < 1e-6 || std::abs(w - 1) < 1e-6) << what << ": winding " << w;
      inside += w > 0.5;
    }
    bad += inside != 1;
  }
  EXPECT_EQ(bad, 0) << what << ": points not in exactly one volume";
}

bool same(const LoftedPattern& a, const LoftedPattern& b) {
  return a.vertices == b.vertices && a.triangles == b.triangles && a.volumes.size() == b.volumes.size();
}

GenOptions planar(const std::string& mode) {
  GenOptions o;
  o.mode = mode;
  o.name = mode;
  o.depth = 0.1;
  o.layers = 3;
  o.cells = 6;
  return o;
}

LoftedPattern loft(const CellsDoc& d) { return loft_cells(d, "test", d.layers.size() < 2); }

}  // namespace

TEST(GenVoronoi, CellsTileTheBox) {
  for (int n : {2, 5, 40}) {
    for (uint64_t seed : {1u, 2u}) {
      const GenBox b = gen_box({0.5, 0.5}, 1.0);
      LoftedPattern lp = voronoi_cells(uniform_seeds(n, b, seed), b, "voronoi");
      const std::string what = "voronoi n=" + std::to_string(n) + " seed=" + std::to_string(seed);
      ASSERT_EQ(lp.volumes.size(), static_cast<size_t>(n)) << what;
      check_tiles(lp, b.lo, b.hi, what);
      // Every seed lies in its own cell.
      const std::vector<Vec3> seeds = uniform_seeds(n, b, seed);
      for (int i = 0; i < n; ++i) EXPECT_NEAR(winding(lp, lp.volumes[i], seeds[i]), 1.0, 1e-6) << what;
    }
  }
}

TEST(GenVoronoi, OffCentreImpactAndFlatBox) {
  const GenBox b = gen_box({0.2, 0.7}, 0.1);
  EXPECT_EQ(b.hi.z, 0);
  EXPECT_EQ(b.lo.x, -0.2);
  EXPECT_NEAR(b.hi.y, 0.7, 1e-15);
  LoftedPattern lp = voronoi_cells(uniform_seeds(25, b, 3), b, "voronoi");
  check_tiles(lp, b.lo, b.hi, "voronoi flat");
}

TEST(GenVoronoi, DegenerateSeedsOnAGrid) {
  // Seeds on a regular grid: many on one sphere (Voronoi vertices of degree
  // above 4), where only exact arithmetic keeps both sides of a wall equal.
  const GenBox b = gen_box({0.5, 0.5}, 1.0);
  std::vector<Vec3> s;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) s.push_back({-0.5 + (i + 0.5) / 3, -0.5 + (j + 0.5) / 3, -1 + (k + 0.5) / 3});
  LoftedPattern lp = voronoi_cells(s, b, "grid");
  ASSERT_EQ(lp.volumes.size(), 27u);
  check_tiles(lp, b.lo, b.hi, "grid seeds");
  for (const auto& v : lp.volumes) EXPECT_NEAR(v.volume, 1.0 / 27, 1e-12);
}

TEST(GenVoronoi, DeterministicPerSeed) {
  const GenBox b = gen_box({0.5, 0.5}, 1.0);
  LoftedPattern a = voronoi_cells(uniform_seeds(30, b, 9), b, "a");
  LoftedPattern c = voronoi_cells(uniform_seeds(30, b, 9), b, "c");
  LoftedPattern d = voronoi_cells(uniform_seeds(30, b, 10), b, "d");
  EXPECT_TRUE(same(a, c));
  EXPECT_FALSE(same(a, d));
}

TEST(GenClustered, SmallCellsNearTheImpact) {
  const GenBox b = gen_box({0.5, 0.5}, 1.0);
  std::vector<Vec3> s = clustered_seeds(60, b, 0.3, 2.0, 0.1, 4);
  LoftedPattern lp = voronoi_cells(s, b, "clustered");
  check_tiles(lp, b.lo, b.hi, "clustered");
  double near = 0, far = 0;
  int nn = 0, nf = 0;
  for (const auto& v : lp.volumes) {
    const double r = length(v.centroid);
    if (r < 0.15) near += v.volume, ++nn;
    if (r > 0.5) far += v.volume, ++nf;
  }
  ASSERT_GT(nn, 0);
  ASSERT_GT(nf, 0);
  EXPECT_LT(near / nn * 20, far / nf) << "cells near the impact should be far smaller";
}

TEST(GenPlanar, RadialTilesTheSlab) {
  std::vector<std::string> warnings;
  for (int rings : {0, 4}) {
    GenOptions o = planar("radial");
    o.rings = rings;
    CellsDoc d = radial_cells(o, warnings);
    cells_check::cells_tile(d, "radial");
    cells_check::rings_simple(d, "radial");
    EXPECT_EQ(d.cells.size(), static_cast<size_t>(o.spokes * (rings + 1)));
    LoftedPattern lp = loft(d);
    const GenBox b = gen_box(o.impact, o.depth);
    check_tiles(lp, b.lo, b.hi, "radial rings=" + std::to_string(rings));
    EXPECT_EQ(lp.level_z.size(), 3u) << "lofted through 3 layers";
  }
  EXPECT_TRUE(warnings.empty());
}

TEST(GenPlanar, SliceParallelCrossedNoisy) {
  std::vector<std::string> warnings;
  struct Case {
    bool crossed;
    double noise;
    size_t cells;
  };
  for (Case c : {Case{false, 0, 6}, Case{true, 0, 6}, Case{false, 0.3, 6}, Case{true, 0.25, 6}}) {
    GenOptions o = planar("slice");
    o.crossed = c.crossed;
    o.noise = c.noise;
    o.layers = c.noise > 0 ? 3 : 1;
    CellsDoc d = slice_cells(o, warnings);
    const std::string what = std::string("slice crossed=") + (c.crossed ? "1" : "0") + " noise=" + std::to_string(c.noise);
    cells_check::cells_tile(d, what);
    EXPECT_EQ(d.cells.size(), c.cells) << what;
    const GenBox b = gen_box(o.impact, o.depth);
    check_tiles(loft(d), b.lo, b.hi, what);
  }
}

TEST(GenPlanar, DeterministicPerSeed) {
  std::vector<std::string> w;
  GenOptions o = planar("radial");
  LoftedPattern a = loft(radial_cells(o, w)), b = loft(radial_cells(o, w));
  o.seed = 2;
  LoftedPattern c = loft(radial_cells(o, w));
  EXPECT_TRUE(same(a, b));
  EXPECT_FALSE(same(a, c));
  GenOptions s = planar("slice");
  s.noise = 0.2;
  LoftedPattern d = loft(slice_cells(s, w)), e = loft(slice_cells(s, w));
  s.seed = 5;
  LoftedPattern f = loft(slice_cells(s, w));
  EXPECT_TRUE(same(d, e));
  EXPECT_FALSE(same(d, f));
}

TEST(GenCutout, BricksFromABitmap) {
  // A 96 x 64 brick wall drawn here: mortar lines 2 px wide, 3 rows of
  // bricks, every other row offset by half a brick.
  const int W = 96, H = 64;
  Canvas cv(W, H, {1, 1, 1});
  for (int y : {0, 21, 42, 63}) cv.line(0, y + 0.5, W, y + 0.5, {0, 0, 0}, 2.0);
  for (int row = 0; row < 3; ++row)
    for (int x = (row % 2) ? 16 : 0; x <= W; x += 32) cv.line(x + 0.5, row * 21, x + 0.5, row * 21 + 21, {0, 0, 0}, 2.0);
  const std::string path = (std::filesystem::temp_directory_path() / "crackgen_bricks_test.png").string();
  cv.save_png(path);
  GenOptions o = planar("cutout");
  o.image = path;
  o.layers = 1;
  std::string sha;
  CellsDoc d = cutout_cells(o, sha);
  EXPECT_EQ(sha.size(), 64u);
  cells_check::cells_tile(d, "cutout");
  cells_check::rings_simple(d, "cutout");
  EXPECT_GE(d.cells.size(), 8u);
  LoftedPattern lp = loft(d);
  // The region is the whole image: W x H pixels, one unit = W pixels.
  const Vec3 lo{-0.5, -0.5 * H / W, -o.depth}, hi{0.5, 0.5 * H / W, 0};
  check_tiles(lp, lo, hi, "cutout");
  // Blank and all-line images are refused.
  Canvas white(32, 32, {1, 1, 1});
  white.save_png(path);
  EXPECT_THROW(cutout_cells(o, sha), Error);
  Canvas black(32, 32, {0, 0, 0});
  black.save_png(path);
  EXPECT_THROW(cutout_cells(o, sha), Error);
  std::filesystem::remove(path);
}

TEST(GenVoronoi, TopBandIsALevel) {
  // fracture lifts the band above the second-highest vertex level by an
  // affine map of that band: valid only when no triangle crosses its lower
  // level and no vertex lies strictly inside it.
  const GenBox b = gen_box({0.5, 0.5}, 1.0);
  for (int mode = 0; mode < 2; ++mode) {
    const std::vector<Vec3> s =
        mode == 0 ? uniform_seeds(40, b, 11) : clustered_seeds(60, b, 0.3, 2.0, 0.1, 11);
    LoftedPattern lp = voronoi_cells(s, b, "band");
    ASSERT_EQ(lp.level_z.size(), 3u);
    const double z1 = lp.level_z[1];
    EXPECT_LT(z1, 0);
    int crossing = 0, inside = 0, on_level = 0;
    for (const Vec3& v : lp.vertices) {
      inside += v.z > z1 && v.z < 0;
      on_level += v.z == z1;
    }
    for (const auto& t : lp.triangles) {
      bool above = false, below = false;
      for (int c = 0; c < 3; ++c) above |= lp.vertices[t[c]].z > z1, below |= lp.vertices[t[c]].z < z1;
      crossing += above && below;
    }
    EXPECT_EQ(crossing, 0) << "mode " << mode;
    EXPECT_EQ(inside, 0) << "mode " << mode;
    EXPECT_GT(on_level, 3) << "mode " << mode << ": the faces crossing the level gained its chord";
    check_tiles(lp, b.lo, b.hi, "band mode " + std::to_string(mode));
  }
}

TEST(GenPlanar, HardCasesTileTheBox) {
  // Strong jitter and noise, impacts near a corner, no rings: the layers keep
  // one graph (spoke ends and cut ends stay put on the border) and the
  // volumes fill the box exactly.
  std::vector<std::string> warnings;
  for (uint64_t seed = 1; seed <= 4; ++seed) {
    std::vector<GenOptions> cases;
    GenOptions r = planar("radial");
    r.seed = seed;
    r.spokes = 12, r.rings = 5, r.jitter = 1;
    cases.push_back(r);
    r.spokes = 5, r.rings = 0, r.impact = {0.1, 0.8};
    cases.push_back(r);
    r.spokes = 7, r.rings = 3, r.impact = {0.9, 0.15};
    cases.push_back(r);
    GenOptions s = planar("slice");
    s.seed = seed;
    s.cells = 20, s.crossed = true, s.noise = 0.4;
    cases.push_back(s);
    s.cells = 12, s.crossed = false, s.noise = 0.45, s.frequency = 8;
    cases.push_back(s);
    for (const GenOptions& o : cases) {
      const std::string what = o.mode + " seed " + std::to_string(seed) + " impact " + std::to_string(o.impact.x);
      CellsDoc d = o.mode == "radial" ? radial_cells(o, warnings) : slice_cells(o, warnings);
      cells_check::cells_tile(d, what);
      const GenBox b = gen_box(o.impact, o.depth);
      check_tiles(loft(d), b.lo, b.hi, what, 100);
    }
  }
}

TEST(GenCutout, HolesPinchesAndStaircases) {
  const std::string path = (std::filesystem::temp_directory_path() / "crackgen_cutout_cases.png").string();
  GenOptions o = planar("cutout");
  o.image = path;
  o.layers = 1;
  std::string sha;
  const int W = 120, H = 120;
  const Vec3 lo{-0.5, -0.5, -o.depth}, hi{0.5, 0.5, 0};
  // A checkerboard: regions that touch only at corners (pinches), dark
  // squares split between their light neighbours, and at the image's corners.
  Canvas checker(W, H, {1, 1, 1});
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x)
      if ((x / 10 + y / 10) % 2) checker.pixel(x, y, {0, 0, 0});
  checker.save_png(path);
  CellsDoc d = cutout_cells(o, sha);
  cells_check::cells_tile(d, "checker");
  cells_check::rings_simple(d, "checker");
  check_tiles(loft(d), lo, hi, "checker", 100);
  // Concentric squares: cells inside cells (holes).
  Canvas squares(W, H, {1, 1, 1});
  for (int k : {10, 30, 50})
    for (int i = k; i < W - k; ++i)
      for (int t = 0; t < 2; ++t)
        for (auto [x, y] : {std::pair{i, k + t}, {i, H - 1 - k - t}, {k + t, i}, {W - 1 - k - t, i}})
          squares.pixel(x, y, {0, 0, 0});
  squares.save_png(path);
  d = cutout_cells(o, sha);
  cells_check::cells_tile(d, "squares");
  EXPECT_EQ(d.cells.size(), 4u);
  int with_holes = 0;
  for (const Cell& c : d.cells) with_holes += !c.holes.empty();
  EXPECT_EQ(with_holes, 3);
  check_tiles(loft(d), lo, hi, "squares", 100);
  // Slanted lines: the borders are pixel staircases, straightened by the
  // simplification (topology kept), far fewer walls than with none.
  Canvas slant(W, H, {1, 1, 1});
  for (int k = -2; k <= 2; ++k) slant.line(0, 60 + 25 * k, W, 20 + 25 * k, {0, 0, 0}, 2.0);
  slant.save_png(path);
  LoftedPattern simplified = loft(cutout_cells(o, sha));
  o.simplify = 0;
  LoftedPattern raw = loft(cutout_cells(o, sha));
  check_tiles(simplified, lo, hi, "slant", 100);
  check_tiles(raw, lo, hi, "slant raw", 100);
  EXPECT_LT(simplified.wall_triangles * 4, raw.wall_triangles);
  std::filesystem::remove(path);
}
