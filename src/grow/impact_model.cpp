// The impact model: how the force of a hit and the crack material set the
// pattern crackgrow grows (docs/crackgrow.md, "Force and the impact model").
//
// Radial count. Vandenberghe, Vermorel and Villermaux (Phys. Rev. Lett. 110,
// 174302, 2013) shot steel pellets through glass and PMMA plates and found the
// number of radial cracks N doubling for every fourfold increase of the
// *impact speed* V (N ~ V^1/2 at a given plate thickness and material), and
// growing with the material's brittleness (their Griffith balance of plate
// bending energy against fracture energy). crackkit's --force is a
// dimensionless impact intensity standing for that speed (1 = the reference
// hit), so N = kRadialsAtUnitForce * brittleness * sqrt(force). (Read as a
// Hertzian peak contact force, F ~ V^6/5, the same law is N ~ F^5/12.)
//
// Reach: every root sets out with the force itself, so cracks run on about in
// proportion to it. Branching: the material's branch rates are scaled by
// force^branch_force (faster cracks branch more). Concentric cracks (glass,
// ceramic): rings at radii ring_first * ring_ratio^k out to ring_reach *
// sqrt(force), so their spacing tightens towards the impact and a harder hit
// rings farther out.
#include <algorithm>
#include <cmath>

#include "crackkit/grow.hpp"
#include "crackkit/rng.hpp"

namespace crackkit {

namespace {

// Nodes a crushed disc of radius R (grid units) needs around its centre to
// keep the disc 3 nodes inside the grid (the rule crackgrow's --impact-radius has).
bool disc_fits(GridPt c0, double R, int w, int h) {
  return c0.i - R - 3 >= 0 && c0.j - R - 3 >= 0 && c0.i + R + 3 <= w - 1 && c0.j + R + 3 <= h - 1;
}

}  // namespace

std::string rim_starts(GridPt c0, double R, int n, double rotation, std::vector<GridPt>& starts) {
  starts.clear();
  int most = std::max(1, static_cast<int>(std::floor(2 * M_PI * (R + 1) / 2.5)));
  if (n > most) return "the rim of this crushed disc holds at most " + std::to_string(most) + " roots";
  for (int k = 0; k < n; ++k) {
    double a = rotation + 2 * M_PI * k / n;
    double ix = c0.i + (R + 1) * std::cos(a), iy = c0.j + (R + 1) * std::sin(a);
    // The rim node: nearest to the ideal point among nodes R+0.5..R+1.5 out.
    GridPt best{-1, -1};
    double bd = 1e300;
    for (int dj = -1; dj <= 1; ++dj)
      for (int di = -1; di <= 1; ++di) {
        int i = static_cast<int>(std::lround(ix)) + di, j = static_cast<int>(std::lround(iy)) + dj;
        double rad = std::hypot(i - c0.i, j - c0.j);
        if (rad < R + 0.5 || rad > R + 1.5) continue;
        double dd = std::hypot(i - ix, j - iy);
        if (dd < bd) {
          bd = dd;
          best = {i, j};
        }
      }
    for (const GridPt& s : starts)
      if (best.i < 0 || (std::abs(s.i - best.i) <= 1 && std::abs(s.j - best.j) <= 1))
        return "the rim of this crushed disc holds at most " + std::to_string(std::max(1, k)) + " roots";
    if (best.i < 0) return "the rim of this crushed disc holds at most " + std::to_string(std::max(1, k)) + " roots";
    starts.push_back(best);
  }
  return "";
}

ImpactPlan plan_impact(const CrackMaterial& m, const GrowSetup& s, int w, int h) {
  ImpactPlan p;
  const double F = s.force;
  p.branch_scale = std::pow(F, m.branch_force);
  p.crush_radius = s.radius;
  if (m.ring_first > 0 && m.ring_reach > 0) {
    const double outer = m.ring_reach * std::sqrt(F);
    for (double r = m.ring_first; r <= outer && p.rings.size() < 32; r *= m.ring_ratio) p.rings.push_back(r);
  }
  if (s.roots > 0) {
    p.from_force = false;
    p.radials = s.roots;
    p.radials_wanted = s.roots;
    return p;
  }
  // Stochastic rounding on the plan's own stream (the growth's stream is left
  // as it was): the mean count over seeds follows the law, not a staircase.
  Pcg32 rng(s.seed, 0x637261636b706c6eULL);  // "crackpln"
  p.radials_wanted = kRadialsAtUnitForce * m.brittleness * std::sqrt(F);
  double fl = std::floor(p.radials_wanted);
  int n = static_cast<int>(fl) + (rng.uniform() < p.radials_wanted - fl ? 1 : 0);
  n = std::clamp(n, 1, 64);
  if (s.radius <= 0 && n > kMaxPointRoots) {
    // More roots than one node has neighbours: the hit crushes a small disc
    // (the pulverised zone under the impactor) whose rim seats them, 2.5
    // nodes apart. Where the disc does not fit inside the grid (an impact near
    // the border) the count is capped instead, and the plan says so.
    double R = std::max(1.0, std::ceil(n * 2.5 / (2 * M_PI) * 1.1 - 1));
    GridPt c0 = s.impact;
    while (n > kMaxPointRoots && !disc_fits(c0, R, w, h)) {
      --n;
      R = std::max(1.0, std::ceil(n * 2.5 / (2 * M_PI) * 1.1 - 1));
    }
    if (n > kMaxPointRoots) {
      p.crush_auto = true;
      p.crush_radius = R;
    } else {
      p.limit = "the crushed disc more radial cracks need does not fit inside the grid here";
    }
  } else if (s.radius > 0) {
    int most = std::max(1, static_cast<int>(std::floor(2 * M_PI * (s.radius + 1) / 2.5)));
    if (n > most) {
      n = most;
      p.limit = "the rim of the crushed disc holds at most " + std::to_string(most) + " roots";
    }
  }
  p.radials = n;
  return p;
}

}  // namespace crackkit
