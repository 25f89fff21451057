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
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "../tests/unit/fracture/fracture_fixtures.hpp"
#include "bench_meshes.hpp"
#include "crackkit/fracture.hpp"
#include "crackkit/fracture_split.hpp"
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

using fixtures::welded;

Mesh moved(Mesh m, Vec3 by) {
  for (Vec3& p : m.positions) p = p + by;
  return m;
}

// The blocky character of tests/cli/fracture_character: six boxes, 4 x 4
// quads a face, pushed into one another.
Mesh character() {
  const std::array<std::array<Vec3, 2>, 6> boxes{{{{{-0.5, 0.0, -0.25}, {0.5, 1.5, 0.25}}},
                                                   {{{-0.3, 1.4, -0.3}, {0.3, 2.0, 0.3}}},
                                                   {{{0.42, 1.0, -0.15}, {1.4, 1.3, 0.15}}},
                                                   {{{-1.4, 1.05, -0.12}, {-0.42, 1.35, 0.18}}},
                                                   {{{0.07, -1.2, -0.2}, {0.43, 0.1, 0.2}}},
                                                   {{{-0.43, -1.2, -0.22}, {-0.07, 0.1, 0.18}}}}};
  std::vector<NamedMesh> parts;
  for (const auto& b : boxes) {
    Mesh m;
    const int n = 4;
    for (int axis = 0; axis < 3; ++axis)
      for (int side : {0, 1}) {
        const int u = (axis + 1) % 3, v = (axis + 2) % 3;
        const uint32_t o = static_cast<uint32_t>(m.positions.size());
        for (int j = 0; j <= n; ++j)
          for (int i = 0; i <= n; ++i) {
            Vec3 p;
            p[axis] = b[side][axis];
            p[u] = i == n ? b[1][u] : b[0][u] + (b[1][u] - b[0][u]) * i / n;
            p[v] = j == n ? b[1][v] : b[0][v] + (b[1][v] - b[0][v]) * j / n;
            m.positions.push_back(p);
          }
        for (int j = 0; j < n; ++j)
          for (int i = 0; i < n; ++i) {
            const uint32_t a = o + j * (n + 1) + i, bb = a + 1, c = a + n + 2, d = a + n + 1;
            if (side) m.triangles.push_back({a, bb, c}), m.triangles.push_back({a, c, d});
            else m.triangles.push_back({a, c, bb}), m.triangles.push_back({a, d, c});
          }
      }
    m.tri_material.assign(m.triangles.size(), 0);
    m.materials.push_back(Material{});
    parts.push_back({"part", m, Json::object(), {}});
  }
  Mesh all = merge_parts(parts);
  RepairReport r;
  repair_mesh(all, RepairOptions{}, r);
  return all;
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
  check_row("six-part character", welded(character()));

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
  resolve_row("six-part character", character());
  benchmark::Shutdown();
  return 0;
}
