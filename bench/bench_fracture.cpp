// fracture benchmark (issue 5): geodesic icospheres of ~1k, 10k, 100k and 1M
// triangles x radial crack patterns of 8, 32 and 64 volumes, made in code.
// Per case: wall and CPU time of fracture() (one call; CPU of the whole process,
// so worker threads count), triangles/s, the
// process's peak RSS after the case (cases run in ascending size, so it is the
// peak of the largest case so far), where the split's time goes, and the naive
// baseline (CGAL corefine_and_compute_intersection of the whole target with
// each volume + the difference with the hull) in the same run, as a ratio.
// Then the fitted scaling exponent in n (least squares of log t on log n over
// 10k..1M) per pattern, and issue 11's targets on these synthetic patterns
// (the shipped library's are in bench_fracture_library.cpp).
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
#include "bench_api.hpp"
#include "bench_meshes.hpp"
#include "bench_reflect.hpp"
#include "crackkit/fracture.hpp"

using namespace crackkit;
using bench_meshes::geodesic_sphere;

namespace {

double process_cpu_s() {  // every thread's: fracture() may hand work to worker threads
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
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
  std::vector<std::pair<std::string, double>> stats;  // every numeric FractureStats field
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
    double c0 = process_cpu_s();
    FractureResult r = fracture(target, pat, pl, opt);
    row.cpu = process_cpu_s() - c0;
    row.t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    row.pieces = r.pieces.size();
    row.stats.clear();
    bench_reflect::numeric_fields(r.stats, row.stats);
    benchmark::DoNotOptimize(r.pieces.data());
  }
  row.rss = peak_rss_mb();
  if (row.tris <= env_or("CRACKKIT_BENCH_NAIVE_MAX_TRIS", 120000)) {
    auto t0 = std::chrono::steady_clock::now();
    double c0 = process_cpu_s();
    if (bench_api::run_naive(target, pat, pl)) {  // false: the API no longer has it ("skipped")
      row.cpu_naive = process_cpu_s() - c0;
      row.t_naive = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    }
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

  std::printf("\nfracture: icosphere x radial pattern, one fracture() call\n");
  std::printf("wall = elapsed, cpu = the process's CPU time, all threads (the machine is shared: wall grows with its load)\n");
  std::printf("%9s %5s %7s %9s %9s %12s %7s %10s %10s %9s\n", "triangles", "vols", "pieces", "wall_ms", "cpu_ms",
              "tri_per_cpu_s", "rss_MB", "naive_cpu", "naive_wall", "cpu_ratio");
  for (const Row& r : g_rows) {
    char naive[32] = "skipped", nwall[32] = "skipped", ratio[32] = "-";
    if (r.t_naive > 0) {
      std::snprintf(naive, sizeof naive, "%.1f", r.cpu_naive * 1e3);
      std::snprintf(nwall, sizeof nwall, "%.1f", r.t_naive * 1e3);
      std::snprintf(ratio, sizeof ratio, "%.1fx", r.cpu_naive / r.cpu);
    }
    std::printf("%9zu %5d %7zu %9.2f %9.2f %12.0f %7ld %10s %10s %9s\n", r.tris, r.vols, r.pieces, r.t * 1e3,
                r.cpu * 1e3, r.tris / r.cpu, r.rss, naive, nwall, ratio);
  }
  // Where the time goes: every field FractureStats has (bench_reflect.hpp:
  // no field is named here, so the table follows src/fracture's stats as they change).
  std::vector<std::string> names;
  for (const Row& r : g_rows)
    for (const auto& kv : r.stats)
      if (std::find(names.begin(), names.end(), kv.first) == names.end()) names.push_back(kv.first);
  auto label = [](std::string k) {
    size_t at = k.find("seconds_");
    if (at != std::string::npos) k.erase(at, 8), k += "_ms";
    return k;
  };
  std::printf("\nFractureStats per case, every field (seconds_X as X_ms)\n%9s %5s", "triangles", "vols");
  for (const std::string& k : names) std::printf(" %*s", std::max<int>(9, static_cast<int>(label(k).size())), label(k).c_str());
  std::printf("\n");
  for (const Row& r : g_rows) {
    std::printf("%9zu %5d", r.tris, r.vols);
    for (const std::string& k : names) {
      int w = std::max<int>(9, static_cast<int>(label(k).size()));
      double v = -1;
      for (const auto& kv : r.stats)
        if (kv.first == k) v = kv.second;
      if (k.find("seconds_") != std::string::npos) std::printf(" %*.2f", w, v * 1e3);
      else std::printf(" %*.0f", w, v);
    }
    std::printf("\n");
  }
  double exp32 = -1;
  for (int vols : {8, 32, 64}) {
    double sx = 0, sy = 0, sxx = 0, sxy = 0, sc = 0, sxc = 0;
    int n = 0;
    for (const Row& r : g_rows)
      if (r.vols == vols && r.tris >= 9000) {
        double x = std::log(static_cast<double>(r.tris)), y = std::log(r.t), yc = std::log(r.cpu);
        sx += x, sy += y, sxx += x * x, sxy += x * y, sc += yc, sxc += x * yc, ++n;
      }
    if (n >= 2) {
      double e = (n * sxy - sx * sy) / (n * sxx - sx * sx), ec = (n * sxc - sx * sc) / (n * sxx - sx * sx);
      std::printf("scaling exponent (10k..%s, %d volumes): %.3f wall, %.3f cpu\n", max_tris >= 1e6 ? "1M" : "max", vols,
                  e, ec);
      if (vols == 32 && max_tris >= 1e6) exp32 = e;
    }
  }
  // Issue 11's targets on the synthetic patterns (the shipped ones are in
  // bench_fracture_library), judged on wall time as there; a miss is
  // reported, never an exit status.
  double ratio32 = -1, cpu_ratio32 = -1;
  for (const Row& r : g_rows)
    if (r.vols == 32 && r.tris > 90000 && r.tris < 110000 && r.t_naive > 0)
      ratio32 = r.t_naive / r.t, cpu_ratio32 = r.cpu_naive / r.cpu;
  auto verdict = [](bool measured, bool pass) { return !measured ? "not measured" : pass ? "PASS" : "MISS"; };
  std::printf("\n");
  if (ratio32 > 0)
    std::printf("target [synthetic radial] naive per-volume baseline / fracture at 100k x 32: measured %.1fx wall (%.1fx cpu), "
                "limit >= 20x: %s\n",
                ratio32, cpu_ratio32, verdict(true, ratio32 >= 20));
  else
    std::printf("target [synthetic radial] naive per-volume baseline / fracture at 100k x 32: measured -, limit >= 20x: %s\n",
                verdict(false, false));
  if (exp32 > 0)
    std::printf("target [synthetic radial] scaling exponent of wall time 10k..1M, 32 volumes: measured %.3f, limit <= 1.1: %s\n",
                exp32, verdict(true, exp32 <= 1.1));
  else
    std::printf("target [synthetic radial] scaling exponent of wall time 10k..1M, 32 volumes: measured -, limit <= 1.1: %s\n",
                verdict(false, false));
  return 0;
}
