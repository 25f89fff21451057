// crackgrow: validity, determinism and the physics of the pattern (issue 3).
#include <algorithm>
#include <fstream>
#include <set>

#include "crackkit/files.hpp"
#include "grow_test_util.hpp"

using namespace growtest;

namespace {

StrengthGrid bundled(const std::string& name, int n) {
  return sample_grid(read_strength_texture(data("textures/" + name + ".png")).image, n, n);
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

GrowOptions options(const std::string& texture, const fs::path& out) {
  GrowOptions o;
  o.texture = texture;
  o.output = out.string();
  return o;
}

const char* kTextures[] = {"fig35", "radial", "flat2", "plate", "glassy", "bowl", "fbm", "wood", "fbm16"};

}  // namespace

// Every bundled texture x material x a few seeds: paths 8-connected, no node
// twice, no shared edge or crossing diagonal, every crack an end reason,
// junctions on real nodes of real cracks, branches on their parents.
TEST(Grow, ValidOnEveryBundledTextureAndMaterial) {
  int runs = 0;
  for (const char* t : kTextures) {
    if (!have(std::string("textures/") + t + ".png")) continue;
    StrengthGrid g = bundled(t, 129);
    for (const std::string& m : builtin_material_names())
      for (uint64_t seed : {1u, 2u, 7u}) {
        GrowResult r = grow_on(g, m, seed);
        expect_valid(r.cracks, r.w, r.h, std::string(t) + "/" + m + "/" + std::to_string(seed));
        EXPECT_GE(r.cracks.size(), 4u);
        ++runs;
      }
  }
  EXPECT_GT(runs, 0);
}

// Larger grids, more roots and an area impact keep the same guarantees.
TEST(Grow, ValidWithAreaImpactAndManyRoots) {
  StrengthGrid g = grid_of(201, 161, [](int i, int j) { return 0.5f + 0.4f * std::sin(i * 0.13f) * std::cos(j * 0.11f); });
  for (uint64_t seed = 1; seed <= 4; ++seed) {
    GrowResult r = grow_on(g, "glass", seed, 1.5, 12, 10.0);
    expect_valid(r.cracks, r.w, r.h, "area impact seed " + std::to_string(seed));
    ASSERT_TRUE(r.crush.on);
    EXPECT_DOUBLE_EQ(r.crush.radius, 10.0);
    // No crack node inside the crushed band, so no edge enters the disc.
    for (const Crack& c : r.cracks)
      for (GridPt p : c.path) EXPECT_GE(std::hypot(p.i - r.crush.ci, p.j - r.crush.cj), 10.5);
    // Roots start on the rim, 0.5..1.5 outside the radius, at distinct nodes.
    std::set<std::pair<int, int>> starts;
    for (const Crack& c : r.cracks)
      if (!c.branch) {
        double d = std::hypot(c.path[0].i - r.crush.ci, c.path[0].j - r.crush.cj);
        EXPECT_GE(d, 10.5);
        EXPECT_LE(d, 11.5);
        starts.insert({c.path[0].i, c.path[0].j});
      }
    EXPECT_EQ(starts.size(), 12u);
  }
}

// The same inputs and seed give the same bytes; another seed other paths.
TEST(Grow, DeterministicBytesAndSeedMatters) {
  std::string tex = data("textures/fig35.png");
  if (!have("textures/fig35.png")) GTEST_SKIP() << "fig35.png not bundled yet";
  GrowOptions a = options(tex, scratch("a.json")), b = options(tex, scratch("b.json")), c = options(tex, scratch("c.json"));
  c.seed = 2;
  run_crackgrow(a);
  run_crackgrow(b);
  run_crackgrow(c);
  std::string ba = slurp(a.output), bb = slurp(b.output), bc = slurp(c.output);
  EXPECT_FALSE(ba.empty());
  EXPECT_EQ(ba, bb);
  Json ja = parse_json(ba, "a"), jc = parse_json(bc, "c");
  EXPECT_NE(ja["cracks"], jc["cracks"]);
  EXPECT_EQ(ja["texture"]["sha256"], sha256_hex(read_file(tex)));
}

// Fig 3.5's texture: crack nodes fall in the weak (white) strip and region at
// least twice as often as their share of the area, and almost never in the
// dark corner (report fig 3.5).
TEST(GrowPhysics, Fig35CracksPreferWeakAndAvoidDark) {
  if (!have("textures/fig35.png")) GTEST_SKIP() << "fig35.png not bundled yet";
  StrengthGrid g = bundled("fig35", 257);
  long weak_area = 0, dark_area = 0;
  for (float s : g.s) {
    weak_area += s >= 0.7f;
    dark_area += s <= 0.2f;
  }
  double weak_frac = static_cast<double>(weak_area) / g.s.size(), dark_frac = static_cast<double>(dark_area) / g.s.size();
  ASSERT_GT(weak_frac, 0.02);
  ASSERT_GT(dark_frac, 0.05);
  for (const std::string& m : builtin_material_names()) {
    long nodes = 0, weak = 0, dark = 0;
    for (uint64_t seed = 1; seed <= 6; ++seed) {
      GrowResult r = grow_on(g, m, seed);
      for (const Crack& c : r.cracks)
        for (GridPt p : c.path) {
          float s = g.at(p.i, p.j);
          ++nodes;
          weak += s >= 0.7f;
          dark += s <= 0.2f;
        }
    }
    double wf = static_cast<double>(weak) / nodes, df = static_cast<double>(dark) / nodes;
    EXPECT_GE(wf, 2 * weak_frac) << m << ": weak share " << wf << " vs area " << weak_frac;
    EXPECT_LE(df, 0.2 * dark_frac) << m << ": dark share " << df << " vs area " << dark_frac;
  }
}

// More force, longer cracks: total length grows over five forces (from tiny
// to about the force that takes a glass root to the border of a 257 grid;
// beyond it the grid, not the force, bounds the length), on the bundled
// textures and a generated one, for a brittle and a tough material. And more
// force never means fewer branches.
TEST(GrowPhysics, MoreForceLongerCracks) {
  std::vector<StrengthGrid> grids = {
      grid_of(257, 257, [](int i, int j) { return 0.5f + 0.3f * std::sin(i * 0.05f + j * 0.03f); })};
  for (const char* t : {"fig35", "fbm", "radial"})
    if (have(std::string("textures/") + t + ".png")) grids.push_back(bundled(t, 257));
  for (size_t k = 0; k < grids.size(); ++k)
    for (const std::string& m : {std::string("glass"), std::string("stone")}) {
      double prev = -1;
      for (double f : {0.05, 0.1, 0.2, 0.4, 0.8}) {
        double len = 0;
        for (uint64_t seed = 1; seed <= 3; ++seed) len += total_length(grow_on(grids[k], m, seed, f).cracks);
        EXPECT_GT(len, prev) << "texture " << k << ", " << m << ", force " << f;
        prev = len;
      }
      int prev_branches = -1;
      for (double f : {0.1, 0.4, 1.6}) {
        int b = 0;
        for (uint64_t seed = 1; seed <= 3; ++seed) b += branches(grow_on(grids[k], m, seed, f).cracks);
        EXPECT_GE(b, prev_branches) << "texture " << k << ", " << m << ", force " << f;
        prev_branches = b;
      }
    }
}

// Glass branches most and runs longest; stone least (same texture, seeds).
TEST(GrowPhysics, GlassBranchesAndRunsMoreThanStone) {
  for (const char* t : {"fig35", "fbm", "plate"}) {
    if (!have(std::string("textures/") + t + ".png")) continue;
    StrengthGrid g = bundled(t, 257);
    int bg = 0, bc = 0, bs = 0;
    double lg = 0, lc = 0, ls = 0;
    for (uint64_t seed = 1; seed <= 6; ++seed) {
      auto a = grow_on(g, "glass", seed).cracks, b = grow_on(g, "ceramic", seed).cracks, c = grow_on(g, "stone", seed).cracks;
      bg += branches(a);
      bc += branches(b);
      bs += branches(c);
      lg += total_length(a);
      lc += total_length(b);
      ls += total_length(c);
    }
    EXPECT_GT(bg, bc) << t;
    EXPECT_GT(bc, bs) << t;
    EXPECT_GT(lg, lc) << t;
    EXPECT_GT(lc, ls) << t;
  }
}

// Wood prefers its grain: on a uniform texture its steps run along the grain
// (rows) far more often than an isotropic material's.
TEST(GrowPhysics, WoodFollowsItsGrain) {
  StrengthGrid g = grid_of(257, 257, [](int, int) { return 0.5f; });
  auto along = [&](const std::string& m) {
    long a = 0, n = 0;
    for (uint64_t seed = 1; seed <= 4; ++seed)
      for (const Crack& c : grow_on(g, m, seed).cracks)
        for (size_t k = 1; k < c.path.size(); ++k) {
          ++n;
          a += c.path[k].j == c.path[k - 1].j;  // a step along +-i: along the grain
        }
    return static_cast<double>(a) / n;
  };
  double wood = along("wood"), glass = along("glass");
  EXPECT_GT(wood, 0.6) << "glass " << glass;
  EXPECT_GT(wood, glass + 0.3) << "wood " << wood << " glass " << glass;
  // Turning the grain turns the cracks.
  CrackMaterial turned = load_material("wood");
  turned.grain_angle = 90;
  GrowSetup s;
  s.impact = {128, 128};
  long vert = 0, n = 0;
  Grower gr;
  for (const Crack& c : gr.grow(g, turned, s).cracks)
    for (size_t k = 1; k < c.path.size(); ++k) {
      ++n;
      vert += c.path[k].i == c.path[k - 1].i;
    }
  EXPECT_GT(static_cast<double>(vert) / n, 0.6);
}

// On a uniform texture the roots spread evenly around the impact.
TEST(GrowPhysics, RootsSpreadEvenlyOnUniformTexture) {
  StrengthGrid g = grid_of(257, 257, [](int, int) { return 0.6f; });
  for (int roots : {3, 4, 6}) {
    for (uint64_t seed = 1; seed <= 3; ++seed) {
      GrowResult r = grow_on(g, "ceramic", seed, 1.0, roots);
      std::vector<double> ang;
      for (const Crack& c : r.cracks)
        if (!c.branch) ang.push_back(std::atan2(c.path.back().j - r.impact.j, c.path.back().i - r.impact.i));
      ASSERT_EQ(static_cast<int>(ang.size()), roots);
      std::sort(ang.begin(), ang.end());
      double even = 2 * M_PI / roots;
      for (int k = 0; k < roots; ++k) {
        double gap = k + 1 < roots ? ang[k + 1] - ang[k] : ang[0] + 2 * M_PI - ang[k];
        EXPECT_NEAR(gap, even, even * 0.35) << roots << " roots, seed " << seed;
      }
    }
  }
}

// Cracks follow a weak line: a white diagonal stripe on grey draws a root
// launched along it (the look-ahead and the choice of the weakest node).
TEST(GrowPhysics, CrackFollowsAWeakStripe) {
  StrengthGrid g = grid_of(257, 257, [](int i, int j) { return std::abs((i - 128) - (j - 128) / 2) <= 3 ? 1.0f : 0.3f; });
  long on = 0, n = 0;
  for (uint64_t seed = 1; seed <= 4; ++seed)
    for (const Crack& c : grow_on(g, "glass", seed, 1.0, 2).cracks)
      if (!c.branch)
        for (GridPt p : c.path) {
          ++n;
          on += g.at(p.i, p.j) > 0.9f;
        }
  EXPECT_GT(static_cast<double>(on) / n, 0.5);
}

// A weak area spawns more branches than a strong one.
TEST(GrowPhysics, WeakAreasBranchMore) {
  StrengthGrid weak = grid_of(257, 257, [](int, int) { return 0.9f; });
  StrengthGrid strong = grid_of(257, 257, [](int, int) { return 0.3f; });
  int bw = 0, bs = 0;
  for (uint64_t seed = 1; seed <= 4; ++seed) {
    bw += branches(grow_on(weak, "glass", seed, 0.5).cracks);
    bs += branches(grow_on(strong, "glass", seed, 0.5).cracks);
  }
  EXPECT_GT(bw, bs);
}

// Exhausted tips are where the force ran out: a tiny force gives short roots
// that all end exhausted; a huge one sends every root to the edge or a junction.
TEST(GrowPhysics, EndReasonsFollowForce) {
  StrengthGrid g = grid_of(129, 129, [](int, int) { return 0.5f; });
  for (const Crack& c : grow_on(g, "stone", 1, 0.02).cracks) EXPECT_EQ(c.end, End::Exhausted);
  for (const Crack& c : grow_on(g, "glass", 1, 100.0).cracks)
    if (!c.branch) EXPECT_NE(c.end, End::Exhausted);
}

// The grower reuses its arrays: a second grow on the same object gives the
// same result as a fresh one.
TEST(Grow, GrowerReuseIsClean) {
  StrengthGrid g = grid_of(99, 77, [](int i, int j) { return 0.5f + 0.5f * ((i / 9 + j / 7) % 2); });
  CrackMaterial m = load_material("glass");
  GrowSetup s;
  s.impact = {40, 30};
  Grower reused;
  reused.grow(g, m, s);
  GrowResult a = reused.grow(g, m, s);
  Grower fresh;
  GrowResult b = fresh.grow(g, m, s);
  EXPECT_EQ(cracks_to_json(a.cracks), cracks_to_json(b.cracks));
}

// Grid node [0,0] samples the top-left pixel and [W-1,H-1] the bottom-right.
TEST(Grow, GridSamplesCornersExactly) {
  Grey img;
  img.width = 5;
  img.height = 4;
  img.v.assign(20, 0.5f);
  img.v[0] = 0.0f;
  img.v[19] = 1.0f;
  img.v[4] = 0.25f;
  StrengthGrid g = sample_grid(img, 9, 7);
  EXPECT_FLOAT_EQ(g.at(0, 0), 0.0f);
  EXPECT_FLOAT_EQ(g.at(8, 6), 1.0f);
  EXPECT_FLOAT_EQ(g.at(8, 0), 0.25f);
  EXPECT_FLOAT_EQ(g.at(4, 3), 0.5f);
}

// --grid limits: the message names the limit.
TEST(Grow, GridLimits) {
  int w = 0, h = 0;
  parse_grid("257x129", w, h);
  EXPECT_EQ(w, 257);
  EXPECT_EQ(h, 129);
  auto e = error_of([&] { parse_grid("2x2", w, h); });
  EXPECT_EQ(e.second, 2);
  EXPECT_EQ(e.first, "--grid: 2x2 is smaller than the smallest grid, 3x3");
  e = error_of([&] { parse_grid("5000x5000", w, h); });
  EXPECT_EQ(e.second, 2);
  EXPECT_EQ(e.first, "--grid: 5000x5000 would exceed the memory limit: at most 4097x4097 nodes");
  EXPECT_EQ(error_of([&] { parse_grid("abc", w, h); }).first, "--grid: 'abc' is not WxH (e.g. 257x257)");
}

// GROW.json reads back to the same cracks, and a reader refuses tampered files.
TEST(Grow, JsonRoundTripAndRefusals) {
  if (!have("textures/radial.png")) GTEST_SKIP();
  GrowOptions o = options(data("textures/radial.png"), scratch("rt.json"));
  o.grid_w = 101;
  o.grid_h = 81;
  run_crackgrow(o);
  GrowDoc d = read_grow(o.output);
  EXPECT_EQ(d.w, 101);
  EXPECT_EQ(d.h, 81);
  Json j = parse_json(slurp(o.output), "rt");
  EXPECT_EQ(cracks_to_json(d.cracks), j["cracks"]);
  EXPECT_EQ(d.material.name, "glass");
  auto write_variant = [&](const std::function<void(Json&)>& edit) {
    Json v = j;
    edit(v);
    fs::path p = scratch("variant.json");
    write_file_atomic(p.string(), dump_canonical(v));
    return error_of([&] { read_grow(p.string()); });
  };
  auto e = write_variant([](Json& v) { v["format"] = "crackkit.layers"; });
  EXPECT_EQ(e.second, 1);
  EXPECT_NE(e.first.find("crackkit.grow"), std::string::npos) << e.first;
  e = write_variant([](Json& v) { v["version"] = 99; });
  EXPECT_EQ(e.second, 1);
  EXPECT_NE(e.first.find("99"), std::string::npos) << e.first;
  e = write_variant([](Json& v) { v["cracks"][0]["path"][1] = Json::array({100, 80}); });
  EXPECT_EQ(e.second, 1);
  EXPECT_NE(e.first.find("not 8-neighbours"), std::string::npos) << e.first;
  e = write_variant([](Json& v) { v["cracks"][0]["end"] = "broken"; });
  EXPECT_NE(e.first.find("cracks[0].end"), std::string::npos) << e.first;
  e = write_variant([](Json& v) { v["cracks"][0]["path"].push_back(v["cracks"][0]["path"][0]); });
  EXPECT_EQ(e.second, 1);
}

// Option errors: impact outside [0,1]^2, zero/negative force, unknown material,
// malformed material file, missing or non-image texture; no output left.
TEST(Grow, BadInputsLeaveNoOutput) {
  if (!have("textures/fig35.png")) GTEST_SKIP();
  fs::path out = scratch("bad.json");
  fs::remove(out);
  auto run = [&](const std::function<void(GrowOptions&)>& edit) {
    GrowOptions o = options(data("textures/fig35.png"), out);
    edit(o);
    auto e = error_of([&] { run_crackgrow(o); });
    EXPECT_FALSE(fs::exists(out)) << e.first;
    return e;
  };
  auto e = run([](GrowOptions& o) { o.impact_u = 1.5; });
  EXPECT_EQ(e, std::make_pair(std::string("--impact: 1.5,0.5 is outside [0,1]x[0,1]"), 2));
  e = run([](GrowOptions& o) { o.force = 0; });
  EXPECT_EQ(e, std::make_pair(std::string("--force: 0.0 must be greater than 0"), 2));
  e = run([](GrowOptions& o) { o.force = -2; });
  EXPECT_EQ(e, std::make_pair(std::string("--force: -2.0 must be greater than 0"), 2));
  e = run([](GrowOptions& o) { o.material = "rubber"; });
  EXPECT_EQ(e.second, 2);
  EXPECT_EQ(e.first, "--material: unknown material 'rubber' (built in: glass, ceramic, stone, wood; or give a .json file)");
  fs::path bad = scratch("bad_material.json");
  write_file_atomic(bad.string(), "{\"format\": \"crackkit.material\", \"version\": 1,");
  e = run([&](GrowOptions& o) { o.material = bad.string(); });
  EXPECT_EQ(e.second, 1);
  EXPECT_EQ(e.first.rfind(bad.string() + ": not valid JSON", 0), 0u) << e.first;
  e = run([](GrowOptions& o) { o.texture = "/nonexistent/tex.png"; });
  EXPECT_EQ(e.second, 1);
  fs::path txt = scratch("not_an_image.png");
  write_file_atomic(txt.string(), "hello");
  e = run([&](GrowOptions& o) { o.texture = txt.string(); });
  EXPECT_EQ(e.second, 1);
  EXPECT_NE(e.first.find("not an image"), std::string::npos) << e.first;
  e = run([](GrowOptions& o) {
    o.impact_given_px = true;
    o.impact_px = 300;
  });
  EXPECT_EQ(e.second, 2);
  EXPECT_EQ(e.first, "--impact-px: 300.0,0.0 is outside the 256x256 image (pixels 0..255, 0..255)");
}

// A point impact has at most 8 roots (one per first direction); an area
// impact as many as its rim holds.
TEST(Grow, RootLimits) {
  StrengthGrid g = grid_of(101, 101, [](int, int) { return 0.5f; });
  auto e = error_of([&] { grow_on(g, "glass", 1, 1.0, 9); });
  EXPECT_EQ(e.second, 2);
  EXPECT_EQ(e.first, "--roots 9: a point impact has at most 8 roots (give --impact-radius for more)");
  e = error_of([&] { grow_on(g, "glass", 1, 1.0, 30, 3.0); });
  EXPECT_EQ(e.second, 2);
  EXPECT_EQ(e.first, "--roots 30: the rim of this crushed disc holds at most 10 roots");
  for (int n = 1; n <= 8; ++n) expect_valid(grow_on(g, "glass", 3, 1.0, n).cracks, 101, 101, std::to_string(n) + " roots");
}

// check_cracks catches every way two cracks can cross or a path can go wrong.
TEST(Grow, CheckCracksFindsCrossings) {
  auto crack = [](int id, std::vector<GridPt> p) {
    Crack c;
    c.id = id;
    c.path = std::move(p);
    return c;
  };
  // Two diagonals of one square cross without sharing a node.
  EXPECT_EQ(check_cracks({crack(0, {{1, 1}, {2, 2}}), crack(1, {{2, 1}, {1, 2}})}, 5, 5),
            "crack 1: step [2,1]-[1,2] crosses another diagonal step");
  // Both pass through the same node in their middles.
  EXPECT_EQ(check_cracks({crack(0, {{0, 2}, {2, 2}, {4, 2}}), crack(1, {{2, 0}, {2, 2}, {2, 4}})}, 5, 5),
            "crack 0: nodes [0,2] and [2,2] are not 8-neighbours");
  EXPECT_EQ(check_cracks({crack(0, {{1, 2}, {2, 2}, {3, 2}}), crack(1, {{2, 1}, {2, 2}, {2, 3}})}, 5, 5),
            "crack 1: crosses crack 0 at node [2,2]");
  // The same edge twice.
  EXPECT_EQ(check_cracks({crack(0, {{1, 1}, {2, 1}, {3, 1}}), crack(1, {{1, 1}, {2, 1}})}, 5, 5),
            "crack 1: edge [1,1]-[2,1] is used twice");
  // A path that revisits a node, one off the grid, one too short.
  EXPECT_EQ(check_cracks({crack(0, {{1, 1}, {2, 1}, {2, 2}, {1, 1}})}, 5, 5), "crack 0: revisits node [1,1]");
  EXPECT_EQ(check_cracks({crack(0, {{4, 1}, {5, 1}})}, 5, 5), "crack 0: node [5,1] is outside the grid");
  EXPECT_EQ(check_cracks({crack(0, {{1, 1}})}, 5, 5), "crack 0: path has fewer than 2 nodes");
  // Meeting at an end is how junctions and branches look: fine.
  EXPECT_EQ(check_cracks({crack(0, {{1, 2}, {2, 2}, {3, 2}}), crack(1, {{2, 0}, {2, 1}, {2, 2}}),
                          crack(2, {{2, 2}, {2, 3}, {2, 4}})},
                         5, 5),
            "");
}
