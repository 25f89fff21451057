// Repair and self-intersections (issue 13): what a real-world target costs
// before it is cut, in one run, on the machine's load of the moment.
//  - repair_mesh on clean icospheres (the check that finds nothing to do) and
//    on the same spheres with unwelded, jittered seams;
//  - the self-intersection check every closed target gets: crackkit's grid
//    (1 and 2 threads) against CGAL's PMP::does_self_intersect, the oracle;
//  - the resolution of a self-intersecting target (CGAL's autorefinement,
//    then the snap, repair and check), on overlapping spheres and on a
//    blocky six-part character, the way fracture does it.
// Figures only, no targets: the CLI's 75k-triangle target, which includes the
// check, is judged in bench_fracture_library.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "../tests/unit/fracture/fracture_fixtures.hpp"
#include "../tests/unit/fracture/selfx_fixtures.hpp"
#include "bench_meshes.hpp"
#include "crackkit/fracture.hpp"
#include "crackkit/fracture_split.hpp"
#include "crackkit/error.hpp"
#include "crackkit/mesh.hpp"
#include "crackkit/repair.hpp"

using namespace crackkit;
using namespace crackkit::fracture_detail;
using Clock = std::chrono::steady_clock;

namespace {

double ms_since(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

// Median of `reps` runs of f, in ms.
template <class F>
double median_ms(int reps, F&& f) {
  std::vector<double> t;
  for (int k = 0; k < reps; ++k) {
    auto t0 = Clock::now();
    f();
    t.push_back(ms_since(t0));
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

// Median of `reps` runs of f, in ms of this process's CPU time (all its
// threads): on a loaded machine the wall time measures the neighbours.
template <class F>
double median_cpu_ms(int reps, F&& f) {
  std::vector<double> t;
  for (int k = 0; k < reps; ++k) {
    const std::clock_t c0 = std::clock();
    f();
    t.push_back(1000.0 * static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC);
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

using fixtures::welded;

Mesh moved(Mesh m, Vec3 by) {
  for (Vec3& p : m.positions) p = p + by;
  return m;
}

using fixtures::blocky_character;

// Rule names for the table.
const char* rule_name(SolidRule r) {
  switch (r) {
    case SolidRule::Autorefine: return "autorefine (CGAL)";
    case SolidRule::Winding: return "winding number";
    case SolidRule::OuterHull: return "outer hull";
    case SolidRule::ComponentUnion: return "union of parts";
  }
  return "?";
}

double geo_volume6(const GeoMesh& g) {
  double v = 0;
  for (const auto& t : g.tris) v += dot(g.points[t[0]], cross(g.points[t[1]], g.points[t[2]]));
  return v / 6;
}

// The measurement behind FractureOptions::solid_rule (docs/fracture.md,
// "Self-intersections"): per case and rule, the time to prepare and resolve
// the target (a fracture whose pattern misses, as resolve_row), then a
// fracture through the middle from above: pieces closed by position (the
// manifest's `closed`, crackkit's topology_by_position) and the pieces'
// volumes against the solid's (`reference`).
void rule_table() {
  struct Case {
    const char* name;
    Mesh mesh;
    double reference;
  };
  auto union_volume = [](const Mesh& m) {
    GeoMesh out;
    std::vector<int> src;
    return resolve_self_intersections(welded(m), out, src, SolidRule::ComponentUnion) ? geo_volume6(out) : -1;
  };
  std::vector<Case> cases;
  cases.push_back({"two overlapping cubes", fixtures::overlapping_cubes(), 2 - 0.5 * 0.7 * 0.8});
  cases.push_back({"two boxes flush (coplanar faces)", fixtures::flush_boxes(), 1 + 0.5 * 0.6});
  cases.push_back({"blocky character (6 boxes)", blocky_character(), 0});
  cases.push_back({"limb character (9 parts, level 3)", fixtures::limb_character(3), 0});
  cases.push_back({"three blobs (level 4)", fixtures::blobs(4), 0});
  cases.push_back({"hollow ball, overlapped (level 3)", fixtures::hollow_ball_overlapped(3), 0});
  for (size_t k = 2; k <= 4; ++k) cases[k].reference = union_volume(cases[k].mesh);
  {
    // The two balls' union less the cavity (which neither touches).
    Mesh outer = fixtures::merged({fixtures::icosphere(3, 1.0), fixtures::icosphere(3, 0.5, {1.2, 0.05, -0.03})});
    cases[5].reference = union_volume(outer) - signed_volume(fixtures::icosphere(3, 0.4, {0.02, -0.01, 0.03}));
  }
  std::printf("\nself-intersection rules (FractureOptions::solid_rule): resolve = prepare + check + resolve, CPU ms "
              "(median of 3); then one fracture through the middle (3 x 3 grid from above)\n");
  std::printf("%-34s %7s %-18s %9s %7s %8s %13s %12s\n", "case", "tris", "rule", "resolve", "pieces", "closed",
              "volume", "rel_error");
  for (Case& c : cases) {
    RepairReport rr;
    repair_mesh(c.mesh, RepairOptions{}, rr);
    const Bounds b = bounds(c.mesh);
    const Vec3 ext = b.hi - b.lo;
    Pattern far = fixtures::loft(fixtures::jittered_grid(2, 0.5, 1), 0.1);
    Pattern grid = fixtures::loft(fixtures::jittered_grid(3, 0.8, 3), 0.5);
    Placement miss;
    miss.origin = {100, 100, 100};
    Placement pl;
    pl.origin = {(b.lo.x + b.hi.x) / 2 + 0.013 * ext.x, (b.lo.y + b.hi.y) / 2 - 0.021 * ext.y, b.hi.z + 0.01 * ext.z};
    pl.direction = {0, 0, -1};
    pl.axis_x = {1, 0, 0};
    pl.axis_y = {0, 1, 0};
    pl.scale_xy = std::max(ext.x, ext.y);
    pl.scale_z = 2.2 * ext.z + 0.01;  // the pattern is 0.5 deep: through the target
    for (SolidRule rule : {SolidRule::Autorefine, SolidRule::Winding, SolidRule::OuterHull, SolidRule::ComponentUnion}) {
      FractureOptions opt;
      opt.solid_rule = rule;
      std::string failed;
      const double t = median_cpu_ms(3, [&] {
        try {
          fracture(c.mesh, far, miss, opt);
        } catch (const Error& e) {
          failed = e.what();
        }
      });
      if (!failed.empty()) {
        std::printf("%-34s %7zu %-18s %9.1f  fails: %s\n", c.name, c.mesh.triangles.size(), rule_name(rule), t,
                    failed.c_str());
        continue;
      }
      FractureResult r;
      try {
        r = fracture(c.mesh, grid, pl, opt);
      } catch (const Error& e) {
        std::printf("%-34s %7zu %-18s %9.1f  the cut fails: %s\n", c.name, c.mesh.triangles.size(), rule_name(rule), t,
                    e.what());
        continue;
      }
      size_t closed = 0;
      double volume = 0;
      for (const Piece& p : r.pieces) closed += p.closed, volume += p.volume;
      std::printf("%-34s %7zu %-18s %9.1f %7zu %8zu %13.9f %12.2e\n", c.name, c.mesh.triangles.size(), rule_name(rule),
                  t, r.pieces.size(), closed, volume, std::abs(volume - c.reference) / c.reference);
    }
    std::printf("%-34s %7s %-18s %9s %7s %8s %13.9f\n", "", "", "(reference)", "", "", "", c.reference);
  }
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  const int reps = 5;
  std::printf("repair_mesh (in place, on a copy each run; median of %d)\n", reps);
  std::printf("%-34s %10s %10s\n", "mesh", "triangles", "ms");
  for (int f : {32, 61}) {
    Mesh clean = bench_meshes::geodesic_sphere(f);
    double t = median_ms(reps, [&] {
      Mesh m = clean;
      RepairReport r;
      repair_mesh(m, RepairOptions{}, r);
    });
    std::printf("%-34s %10zu %10.2f\n", "icosphere, clean (nothing to do)", clean.triangles.size(), t);
  }

  std::printf("\nself-intersection check (median of %d): crackkit's grid, 1 and 2 threads, and CGAL's "
              "PMP::does_self_intersect\n",
              reps);
  std::printf("%-34s %10s %8s %10s %10s %10s %8s\n", "mesh", "triangles", "answer", "grid_1t", "grid_2t", "cgal",
              "cgal/1t");
  auto check_row = [&](const char* what, const GeoMesh& g) {
    bool a = false, b = false;
    const double t1 = median_ms(reps, [&] { a = self_intersects(g, 1); });
    const double t2 = median_ms(reps, [&] { self_intersects(g, 2); });
    const double tc = median_ms(reps, [&] { b = self_intersects_cgal(g); });
    std::printf("%-34s %10zu %8s %10.2f %10.2f %10.2f %7.1fx%s\n", what, g.tris.size(), a ? "yes" : "no", t1, t2, tc,
                tc / t1, a == b ? "" : "  DISAGREES WITH CGAL");
  };
  for (int f : {32, 61}) check_row("icosphere", welded(bench_meshes::geodesic_sphere(f)));
  for (int f : {16, 32}) {
    Mesh s = bench_meshes::geodesic_sphere(f);
    check_row("two overlapping icospheres",
              welded(merge_parts({{"a", s, Json::object(), {}}, {"b", moved(s, {0.9, 0.2, 0.1}), Json::object(), {}}})));
  }
  check_row("six-part character", welded(blocky_character()));

  std::printf("\nresolution of a self-intersecting target, as fracture does it (CGAL's autorefinement, the snap, "
              "repair and check; one run each)\n");
  std::printf("%-34s %10s %10s %12s %12s\n", "mesh", "triangles", "ms", "resolved_tris", "volume");
  auto resolve_row = [&](const char* what, const Mesh& target) {
    // A fracture with a pattern far away: the cut misses, so the time is the
    // preparation, the check and the resolution.
    Pattern far = fixtures::loft(fixtures::jittered_grid(2, 0.5, 1), 0.1);
    Placement pl;
    pl.origin = {100, 100, 100};
    auto t0 = Clock::now();
    FractureResult r = fracture(target, far, pl, FractureOptions{});
    const double t = ms_since(t0);
    double volume = 0;
    size_t tris = 0;
    for (const Piece& p : r.pieces) volume += p.volume, tris += p.mesh.triangles.size();
    std::printf("%-34s %10zu %10.1f %12zu %12.6f%s\n", what, target.triangles.size(), t, tris, volume,
                r.resolved_self_intersections ? "" : "  (not resolved)");
  };
  for (int f : {16, 32}) {
    Mesh s = bench_meshes::geodesic_sphere(f);
    resolve_row("two overlapping icospheres",
                merge_parts({{"a", s, Json::object(), {}}, {"b", moved(s, {0.9, 0.2, 0.1}), Json::object(), {}}}));
  }
  resolve_row("six-part character", blocky_character());
  rule_table();
  benchmark::Shutdown();
  return 0;
}
