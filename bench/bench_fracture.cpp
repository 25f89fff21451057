// fracture benchmark (issue 5): geodesic icospheres of ~1k, 10k, 100k and 1M
// triangles x radial crack patterns of 8, 32 and 64 volumes, made in code.
// Per case: wall time of fracture() (one call, one core), triangles/s, the
// process's peak RSS after the case (cases run in ascending size, so it is the
// peak of the largest case so far), where the split's time goes, and the naive
// baseline (CGAL corefine_and_compute_intersection of the whole target with
// each volume + the difference with the hull) in the same run, as a ratio.
// Then the fitted scaling exponent in n (least squares of log t on log n over
// 10k..1M) per pattern.
//
// Environment: CRACKKIT_BENCH_MAX_TRIS (default 1100000) skips larger spheres;
// CRACKKIT_BENCH_NAIVE_MAX_TRIS (default 120000) skips the naive baseline above
// it (64 booleans of a 1M mesh take minutes on the 2 cores here).
#include <benchmark/benchmark.h>
#include <sys/resource.h>
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <unordered_map>
#include <vector>

#include "../tests/unit/fracture/fracture_fixtures.hpp"
#include "crackkit/fracture.hpp"

using namespace crackkit;

namespace {

// Class I geodesic sphere: every icosahedron face cut into f^2 triangles.
Mesh geodesic_sphere(int f) {
  const double t = (1 + std::sqrt(5.0)) / 2;
  std::vector<Vec3> v = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                         {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  std::vector<std::array<int, 3>> faces = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                           {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                           {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                           {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  Mesh m;
  m.materials.push_back({"surface", {0.7, 0.7, 0.7, 1}, ""});
  for (Vec3& p : v) p = normalized(p);
  // Grid points of neighbouring faces meet on their shared edges; they are
  // welded by position quantised far below the spacing.
  struct KeyHash {
    size_t operator()(const std::array<int64_t, 3>& k) const {
      uint64_t h = static_cast<uint64_t>(k[0]) * 0x9E3779B97F4A7C15ULL;
      h ^= static_cast<uint64_t>(k[1]) * 0xC2B2AE3D27D4EB4FULL + (h << 6) + (h >> 2);
      h ^= static_cast<uint64_t>(k[2]) * 0x165667B19E3779F9ULL + (h << 6) + (h >> 2);
      return static_cast<size_t>(h);
    }
  };
  std::unordered_map<std::array<int64_t, 3>, uint32_t, KeyHash> index;
  auto vertex = [&](Vec3 q) {
    std::array<int64_t, 3> key{std::llround(q.x * 1e9), std::llround(q.y * 1e9), std::llround(q.z * 1e9)};
    auto it = index.find(key);
    if (it != index.end()) return it->second;
    Vec3 p = normalized(q);
    uint32_t id = static_cast<uint32_t>(m.positions.size());
    m.positions.push_back(p);
    m.normals.push_back(p);
    m.uvs.push_back({0.5 + std::atan2(p.y, p.x) / (2 * M_PI), 0.5 - std::asin(std::clamp(p.z, -1.0, 1.0)) / M_PI});
    index.emplace(key, id);
    return id;
  };
  for (const auto& c : faces) {
    Vec3 A = v[c[0]], B = v[c[1]], C = v[c[2]];
    auto P = [&](int i, int j) { return vertex(A + (B - A) * (double(i) / f) + (C - A) * (double(j) / f)); };
    for (int j = 0; j < f; ++j)
      for (int i = 0; i + j < f; ++i) {
        m.triangles.push_back({P(i, j), P(i + 1, j), P(i, j + 1)});
        if (i + j + 1 < f) m.triangles.push_back({P(i + 1, j), P(i + 1, j + 1), P(i, j + 1)});
      }
  }
  // Orient outwards (the construction's winding depends on the corner order).
  for (auto& tr : m.triangles) {
    Vec3 a = m.positions[tr[0]], b = m.positions[tr[1]], c = m.positions[tr[2]];
    if (dot(cross(b - a, c - a), a + b + c) < 0) std::swap(tr[1], tr[2]);
  }
  m.tri_material.assign(m.triangles.size(), 0);
  return m;
}

double thread_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec + ts.tv_nsec * 1e-9;
}

long peak_rss_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss / 1024;
}

double env_or(const char* name, double d) {
  const char* s = std::getenv(name);
  return s && *s ? std::atof(s) : d;
}

struct Row {
  int freq = 0;
  size_t tris = 0;
  int vols = 0;
  double t = 0, t_naive = -1, cpu = 0, cpu_naive = -1;
  long rss = 0;
  size_t pieces = 0;
  FractureStats st;
};
std::vector<Row> g_rows;

Pattern pattern_of(int vols) {
  int rings = vols / 8;
  return fixtures::loft(fixtures::radial(rings, 8, 0.5), 0.3, 2);
}

void run_case(benchmark::State& state, int freq, int vols) {
  Mesh target = geodesic_sphere(freq);
  Pattern pat = pattern_of(vols);
  FractureOptions opt;
  opt.spin_deg = 0;
  SurfaceHit hit = snap_to_surface(target, {0.05, 0.03, 1.0});
  Placement pl = place_pattern(target, pat, hit, std::nullopt, opt);
  Row row{};
  row.freq = freq;
  row.tris = target.triangles.size();
  row.vols = vols;
  for (auto _ : state) {
    auto t0 = std::chrono::steady_clock::now();
    double c0 = thread_cpu_s();
    FractureResult r = fracture(target, pat, pl, opt);
    row.cpu = thread_cpu_s() - c0;
    row.t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    row.pieces = r.pieces.size();
    row.st = r.stats;
    benchmark::DoNotOptimize(r.pieces.data());
  }
  row.rss = peak_rss_mb();
  if (row.tris <= env_or("CRACKKIT_BENCH_NAIVE_MAX_TRIS", 120000)) {
    auto t0 = std::chrono::steady_clock::now();
    double c0 = thread_cpu_s();
    std::vector<double> nv = fracture_naive_volumes(target, pat, pl);
    row.cpu_naive = thread_cpu_s() - c0;
    row.t_naive = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    benchmark::DoNotOptimize(nv.data());
  }
  state.counters["triangles"] = static_cast<double>(row.tris);
  state.counters["volumes"] = vols;
  state.counters["pieces"] = static_cast<double>(row.pieces);
  state.counters["tri_per_s"] = row.tris / row.t;
  state.counters["peak_rss_MB"] = static_cast<double>(row.rss);
  state.counters["naive_s"] = row.t_naive;
  state.counters["naive_ratio"] = row.t_naive > 0 ? row.t_naive / row.t : -1;
  state.counters["cpu_ms"] = row.cpu * 1e3;
  state.counters["naive_cpu_ratio"] = row.cpu_naive > 0 ? row.cpu_naive / row.cpu : -1;
  g_rows.push_back(row);
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  double max_tris = env_or("CRACKKIT_BENCH_MAX_TRIS", 1100000);
  for (int freq : {7, 22, 71, 224}) {
    if (20.0 * freq * freq > max_tris) continue;
    for (int vols : {8, 32, 64}) {
      std::string name = "fracture/sphere_" + std::to_string(20 * freq * freq) + "/volumes_" + std::to_string(vols);
      benchmark::RegisterBenchmark(name.c_str(), [freq, vols](benchmark::State& s) { run_case(s, freq, vols); })
          ->Iterations(1)
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime();
    }
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();

  std::printf("\nfracture: icosphere x radial pattern, one fracture() call, one core\n");
  std::printf("wall = elapsed, cpu = this thread's CPU time (the machine is shared: cpu is the fair figure)\n");
  std::printf("%9s %5s %7s %9s %9s %12s %7s %10s %10s %9s  | split: %6s %6s %8s %8s %8s\n", "triangles", "vols",
              "pieces", "wall_ms", "cpu_ms", "tri_per_cpu_s", "rss_MB", "naive_cpu", "naive_wall", "cpu_ratio",
              "select", "build", "corefine", "classify", "assemble");
  for (const Row& r : g_rows) {
    char naive[32] = "skipped", nwall[32] = "skipped", ratio[32] = "-";
    if (r.t_naive > 0) {
      std::snprintf(naive, sizeof naive, "%.1f", r.cpu_naive * 1e3);
      std::snprintf(nwall, sizeof nwall, "%.1f", r.t_naive * 1e3);
      std::snprintf(ratio, sizeof ratio, "%.1fx", r.cpu_naive / r.cpu);
    }
    std::printf("%9zu %5d %7zu %9.2f %9.2f %12.0f %7ld %10s %10s %9s  | ms:    %6.1f %6.1f %8.1f %8.1f %8.1f\n", r.tris,
                r.vols, r.pieces, r.t * 1e3, r.cpu * 1e3, r.tris / r.cpu, r.rss, naive, nwall, ratio, r.st.seconds_select * 1e3,
                r.st.seconds_build * 1e3, r.st.seconds_corefine * 1e3, r.st.seconds_classify * 1e3,
                r.st.seconds_assemble * 1e3);
  }
  for (int vols : {8, 32, 64}) {
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    int n = 0;
    for (const Row& r : g_rows)
      if (r.vols == vols && r.tris >= 9000) {
        double x = std::log(static_cast<double>(r.tris)), y = std::log(r.cpu);
        sx += x, sy += y, sxx += x * x, sxy += x * y, ++n;
      }
    if (n >= 2)
      std::printf("scaling exponent of cpu time (10k..%s, %d volumes): %.3f\n", max_tris >= 1e6 ? "1M" : "max", vols,
                  (n * sxy - sx * sy) / (n * sxx - sx * sx));
  }
  return 0;
}
