// The impact model (src/grow/impact_model.cpp, docs/crackgrow.md "Force and
// the impact model"): radial count ~ sqrt(force) x brittleness
// (Vandenberghe, Vermorel, Villermaux, PRL 110, 174302, 2013), reach and
// branching rising with force, and concentric rings for glass and ceramic
// whose spacing tightens towards the impact.
#include <algorithm>
#include <cmath>

#include "grow_test_util.hpp"

using namespace growtest;

namespace {

const double kForces[] = {0.5, 1, 2, 4, 8};

// Cracks crossing the circle of 0.1 grid widths around the impact (each once):
// how the issue counts radial cracks.
int crossing(const GrowResult& r) {
  const double rad = 0.1 * (r.w - 1);
  int n = 0;
  for (const Crack& c : r.cracks)
    for (size_t q = 1; q < c.path.size(); ++q) {
      double a = std::hypot(c.path[q - 1].i - r.impact.i, c.path[q - 1].j - r.impact.j);
      double b = std::hypot(c.path[q].i - r.impact.i, c.path[q].j - r.impact.j);
      if ((a < rad) != (b < rad)) {
        ++n;
        break;
      }
    }
  return n;
}

double fit_exponent(const std::vector<double>& counts) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0, n = static_cast<double>(counts.size());
  for (size_t k = 0; k < counts.size(); ++k) {
    double x = std::log(kForces[k]), y = std::log(counts[k]);
    sx += x, sy += y, sxx += x * x, sxy += x * y;
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

int count_rings(const GrowResult& r) {
  int n = 0;
  for (const Crack& c : r.cracks) n += c.ring;
  return n;
}

}  // namespace

// The model's radial count: mean over seeds follows 6 x brittleness x sqrt(F)
// (stochastic rounding), rises with force, and falls with brittleness.
TEST(ImpactModel, RadialCountIsSqrtForceTimesBrittleness) {
  for (const std::string mat : {"glass", "ceramic", "stone", "wood"}) {
    CrackMaterial m = load_material(mat);
    double prev = 0;
    for (double f : kForces) {
      double sum = 0;
      const int seeds = 400;
      for (int s = 1; s <= seeds; ++s) {
        GrowSetup su;
        su.impact = {128, 128};
        su.force = f;
        su.seed = s;
        sum += plan_impact(m, su, 257, 257).radials;
      }
      double mean = sum / seeds, law = kRadialsAtUnitForce * m.brittleness * std::sqrt(f);
      EXPECT_NEAR(mean, law, 0.08 * law + 0.1) << mat << " force " << f;
      EXPECT_GT(mean, prev) << mat << " force " << f;
      prev = mean;
    }
  }
  GrowSetup su;
  su.impact = {128, 128};
  su.force = 2;
  EXPECT_GT(plan_impact(load_material("glass"), su, 257, 257).radials_wanted,
            plan_impact(load_material("ceramic"), su, 257, 257).radials_wanted);
  EXPECT_GT(plan_impact(load_material("ceramic"), su, 257, 257).radials_wanted,
            plan_impact(load_material("stone"), su, 257, 257).radials_wanted);
  EXPECT_GT(plan_impact(load_material("stone"), su, 257, 257).radials_wanted,
            plan_impact(load_material("wood"), su, 257, 257).radials_wanted);
}

// What the grown pattern shows: cracks crossing r = 0.1 (the measure)
// rise with force with an exponent near 1/2, on a uniform and a noisy texture.
TEST(ImpactModel, GrownRadialExponentNearOneHalf) {
  StrengthGrid flat = grid_of(129, 129, [](int, int) { return 0.5f; });
  StrengthGrid noisy = grid_of(129, 129, [](int i, int j) {
    return static_cast<float>(0.5 + 0.3 * std::sin(i * 0.37) * std::cos(j * 0.23) + 0.15 * std::sin((i + 2 * j) * 0.11));
  });
  for (const StrengthGrid* g : {&flat, &noisy}) {
    std::vector<double> counts;
    for (double f : kForces) {
      double sum = 0;
      const int seeds = 24;
      for (int s = 1; s <= seeds; ++s) {
        GrowResult r = grow_on(*g, "glass", s, f, 0);
        expect_valid(r.cracks, g->w, g->h, "force " + std::to_string(f));
        sum += crossing(r);
      }
      counts.push_back(sum / seeds);
    }
    for (size_t k = 1; k < counts.size(); ++k) EXPECT_GT(counts[k], counts[k - 1]) << "force " << kForces[k];
    double e = fit_exponent(counts);
    EXPECT_GE(e, 0.35) << (g == &flat ? "flat" : "noisy");
    EXPECT_LE(e, 0.65) << (g == &flat ? "flat" : "noisy");
  }
}

// --roots stays an explicit override: the count is what was asked at any force.
TEST(ImpactModel, RootsOverride) {
  StrengthGrid g = grid_of(101, 101, [](int, int) { return 0.5f; });
  for (double f : {0.5, 8.0}) {
    GrowResult r = grow_on(g, "glass", 2, f, 5);
    int roots = 0;
    for (const Crack& c : r.cracks) roots += !c.branch;
    EXPECT_EQ(roots, 5);
    EXPECT_FALSE(r.plan.from_force);
    EXPECT_FALSE(r.crush.on);
  }
}

// More radials than a node's 8 neighbours: a small crushed disc seats them,
// inside the grid; near the border the count is capped and says why.
TEST(ImpactModel, ManyRadialsCrushASmallDisc) {
  StrengthGrid g = grid_of(257, 257, [](int, int) { return 0.5f; });
  GrowResult r = grow_on(g, "glass", 1, 8.0, 0);
  int roots = 0;
  for (const Crack& c : r.cracks) roots += !c.branch;
  EXPECT_GT(roots, 8);
  EXPECT_EQ(roots, r.plan.radials);
  EXPECT_TRUE(r.plan.crush_auto);
  ASSERT_TRUE(r.crush.on);
  EXPECT_LT(r.crush.radius, 0.05 * 256) << "the crushed zone stays small";
  expect_valid(r.cracks, 257, 257, "force 8");
  GrowSetup su;
  su.impact = {3, 128};
  su.force = 8;
  su.seed = 1;
  Grower gr;
  GrowResult b = gr.grow(g, load_material("glass"), su);
  EXPECT_LE(b.plan.radials, kMaxPointRoots);
  EXPECT_FALSE(b.crush.on);
  EXPECT_EQ(b.plan.limit, "the crushed disc more radial cracks need does not fit inside the grid here");
  expect_valid(b.cracks, 257, 257, "force 8 at the border");
}

// Glass and ceramic get concentric rings between the radials: more (and
// reaching farther) at higher force, spacing growing outwards, mostly ending
// on a radial; stone and wood none.
TEST(ImpactModel, ConcentricRingsForGlassAndCeramic) {
  StrengthGrid g = grid_of(257, 257, [](int, int) { return 0.5f; });
  for (const std::string mat : {"glass", "ceramic"}) {
    GrowSetup su;
    su.impact = {128, 128};
    su.force = 1;
    ImpactPlan p1 = plan_impact(load_material(mat), su, 257, 257);
    su.force = 4;
    ImpactPlan p4 = plan_impact(load_material(mat), su, 257, 257);
    ASSERT_GE(p1.rings.size(), 2u) << mat;
    EXPECT_GT(p4.rings.size(), p1.rings.size()) << mat;
    for (size_t k = 2; k < p4.rings.size(); ++k)
      EXPECT_GT(p4.rings[k] - p4.rings[k - 1], p4.rings[k - 1] - p4.rings[k - 2]) << mat << ": spacing tightens inwards";
    int rings = 0, on_crack = 0;
    for (int s = 1; s <= 6; ++s) {
      GrowResult r = grow_on(g, mat, s, 1.0, 0);
      expect_valid(r.cracks, 257, 257, mat);
      for (const Crack& c : r.cracks)
        if (c.ring) {
          ++rings;
          on_crack += c.end == End::Collision;
          EXPECT_TRUE(c.branch);
          EXPECT_FALSE(r.cracks[c.parent].branch) << "a ring leaves a radial";
        }
    }
    EXPECT_GT(rings, 6 * 2) << mat;
    EXPECT_GE(on_crack, rings * 3 / 4) << mat << ": rings end on the radials they span";
  }
  for (const std::string mat : {"stone", "wood"}) {
    GrowResult r = grow_on(g, mat, 1, 4.0, 0);
    EXPECT_EQ(count_rings(r), 0) << mat;
  }
}

// Reach and branching rise with force at a fixed radial count (forces low
// enough that the cracks stop inside the grid).
TEST(ImpactModel, ReachAndBranchingRiseWithForce) {
  StrengthGrid g = grid_of(257, 257, [](int i, int j) {
    return static_cast<float>(0.45 + 0.4 * std::sin(i * 0.21) * std::sin(j * 0.17));
  });
  double len_lo = 0, len_hi = 0;
  int br_lo = 0, br_hi = 0;
  for (int s = 1; s <= 8; ++s) {
    GrowResult lo = grow_on(g, "stone", s, 0.15, 4), hi = grow_on(g, "stone", s, 0.6, 4);
    len_lo += total_length(lo.cracks);
    len_hi += total_length(hi.cracks);
    br_lo += branches(lo.cracks);
    br_hi += branches(hi.cracks);
  }
  EXPECT_GT(len_hi, 2 * len_lo);
  EXPECT_GT(br_hi, br_lo);
}

// A material file without the model's fields still loads, with the defaults.
TEST(ImpactModel, ModelFieldsOptionalInMaterialFiles) {
  Json j = material_to_json(load_material("glass"));
  for (const char* k : {"brittleness", "branch_force", "ring_first", "ring_ratio", "ring_reach", "ring_steer"}) j.erase(k);
  CrackMaterial m = material_from_json(j, "old.json");
  EXPECT_EQ(m.brittleness, 0.5);
  EXPECT_EQ(m.ring_first, 0.0);
  Json bad = material_to_json(load_material("glass"));
  bad["ring_ratio"] = 1.0;
  auto e = error_of([&] { material_from_json(bad, "m.json"); });
  EXPECT_NE(e.first.find("ring_ratio: 1.0 is outside (1.0, 10.0]"), std::string::npos) << e.first;
  EXPECT_EQ(e.second, 1);
}
