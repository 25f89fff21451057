// crackgen's generators in process (issue 16): the time to make each mode's
// pattern, from options to the closed volumes ready to write (Voronoi cells
// by exact clipping; the planar modes' graph, arrangement and loft; cutout
// including the bitmap's read): the Time column, ms per pattern; counters:
// cells, triangles. Figures only, no targets; bench/run.sh writes them
// under OUTDIR.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "crackkit/gen.hpp"
#include "crackkit/image.hpp"

using namespace crackkit;

namespace {

void report(benchmark::State& st, const LoftedPattern& lp) {
  st.counters["cells"] = static_cast<double>(lp.volumes.size());
  st.counters["triangles"] = static_cast<double>(lp.triangles.size());
}

void BM_Voronoi(benchmark::State& st) {
  const GenBox b = gen_box({0.5, 0.5}, 1.0);
  LoftedPattern lp;
  for (auto _ : st) lp = voronoi_cells(uniform_seeds(static_cast<int>(st.range(0)), b, 1), b, "voronoi");
  report(st, lp);
}
BENCHMARK(BM_Voronoi)->Arg(20)->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond);

void BM_Clustered(benchmark::State& st) {
  const GenBox b = gen_box({0.5, 0.5}, 1.0);
  LoftedPattern lp;
  for (auto _ : st)
    lp = voronoi_cells(clustered_seeds(static_cast<int>(st.range(0)), b, 0.3, 2.0, 0.1, 1), b, "clustered");
  report(st, lp);
}
BENCHMARK(BM_Clustered)->Arg(30)->Arg(300)->Unit(benchmark::kMillisecond);

GenOptions planar(const std::string& mode) {
  GenOptions o;
  o.mode = o.name = mode;
  o.depth = 0.1;
  o.layers = 3;
  return o;
}

void BM_Radial(benchmark::State& st) {
  GenOptions o = planar("radial");
  o.spokes = static_cast<int>(st.range(0));
  o.rings = static_cast<int>(st.range(1));
  std::vector<std::string> w;
  LoftedPattern lp;
  for (auto _ : st) lp = loft_cells(radial_cells(o, w), "radial");
  report(st, lp);
}
BENCHMARK(BM_Radial)->Args({10, 4})->Args({24, 10})->Unit(benchmark::kMillisecond);

void BM_Slice(benchmark::State& st) {
  GenOptions o = planar("slice");
  o.cells = static_cast<int>(st.range(0));
  o.crossed = st.range(1) != 0;
  o.noise = st.range(1) ? 0.2 : 0;
  o.layers = st.range(1) ? 3 : 1;
  std::vector<std::string> w;
  LoftedPattern lp;
  for (auto _ : st) lp = loft_cells(slice_cells(o, w), "slice", o.layers == 1);
  report(st, lp);
}
BENCHMARK(BM_Slice)->Args({6, 0})->Args({16, 1})->Args({100, 1})->Unit(benchmark::kMillisecond);

void BM_Cutout(benchmark::State& st) {
  // A brick wall, 256 x 256 pixels, mortar 3 pixels wide.
  const int W = 256, H = 256;
  Canvas cv(W, H, {1, 1, 1});
  for (int y = 0; y <= H; y += 32) cv.line(0, y, W, y, {0, 0, 0}, 3.0);
  for (int row = 0; row < H / 32; ++row)
    for (int x = row % 2 ? 32 : 0; x <= W; x += 64) cv.line(x, row * 32, x, row * 32 + 32, {0, 0, 0}, 3.0);
  const std::string path = (std::filesystem::temp_directory_path() / "bench_gen_bricks.png").string();
  cv.save_png(path);
  GenOptions o = planar("cutout");
  o.image = path;
  o.layers = 1;
  std::string sha;
  LoftedPattern lp;
  for (auto _ : st) lp = loft_cells(cutout_cells(o, sha), "cutout", true);
  report(st, lp);
  std::filesystem::remove(path);
}
BENCHMARK(BM_Cutout)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
