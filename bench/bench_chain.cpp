// The whole generator chain in process (issue 4): grow -> layer -> enclose ->
// volumize -> mesh, for one texture (fig 3.5's) at 257^2 and 1025^2 nodes with
// 4 layers, and the milliseconds each stage takes (counters *_ms, averages per
// iteration). Target: <= 50 ms for the 257^2 chain. Figures only, no
// assertions; bench/run.sh writes them under OUTDIR. The mip chain of the
// texture is made once outside the loop (a game would keep it); sampling the
// grids is counted in grow (level 0) and layer (the others). File IO is not
// timed: every stage works on the previous stage's in-memory result.
#include <benchmark/benchmark.h>

#include <time.h>

#include <chrono>
#include <string>

#include "crackkit/crackmesh.hpp"
#include "crackkit/enclose.hpp"
#include "crackkit/error.hpp"
#include "crackkit/grow.hpp"
#include "crackkit/grown.hpp"
#include "crackkit/layer.hpp"
#include "crackkit/volumize.hpp"

using namespace crackkit;

namespace {

const char* kTexture = "fig35";

void BM_Chain(benchmark::State& st) {
  const int n = static_cast<int>(st.range(0));
  const StrengthTexture tex = read_strength_texture(std::string(CRACKKIT_SOURCE_DIR) + "/data/textures/" + kTexture + ".png");
  LayerParams params;
  params.layers = 4;
  const std::vector<Grey> chain = mip_chain(tex.image, params.layers);
  const CrackMaterial material = load_material("glass");
  GrowSetup setup;
  setup.impact = {n / 2, n / 2};
  Grower grower;
  using clock = std::chrono::steady_clock;
  // This thread's CPU time too: on a shared machine wall time includes waiting.
  auto cpu_ms = [] {
    timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
  };
  double c_stage[5] = {0, 0, 0, 0, 0};
  double t_grow = 0, t_layer = 0, t_enclose = 0, t_volumize = 0, t_mesh = 0;
  size_t cells = 0, triangles = 0, segments = 0;
  int fallbacks = 0;
  long iters = 0;
  for (auto _ : st) {
    double c0 = cpu_ms();
    auto t0 = clock::now();
    GrowDoc doc;
    doc.w = doc.h = n;
    doc.impact = setup.impact;
    doc.material = material;
    doc.cracks = grower.grow(sample_grid(chain[0], n, n), material, setup).cracks;
    auto t1 = clock::now();
    double c1 = cpu_ms();
    std::vector<StrengthGrid> grids;
    std::vector<int> mips;
    for (int k = 0; k < params.layers; ++k) {
      mips.push_back(std::min(k, static_cast<int>(chain.size()) - 1));
      grids.push_back(k == 0 ? sample_grid(chain[0], n, n) : sample_grid(chain[mips.back()], n, n));
    }
    LayerResult lr = build_layers(doc, grids, mips, params);
    auto t2 = clock::now();
    double c2 = cpu_ms();
    LayersInput in = layers_input(lr, doc, params.depth, kTexture);
    Pslg p;
    try {
      p = enclose(in, EncloseMode::Clockwise, "bench");
    } catch (const Error&) {
      ++fallbacks;  // what `make lib` does: --fallback extend
      p = enclose(in, EncloseMode::Extend, "bench");
    }
    auto t3 = clock::now();
    double c3 = cpu_ms();
    CellsDoc d = volumize(p, "bench");
    auto t4 = clock::now();
    double c4 = cpu_ms();
    LoftedPattern lp = loft_cells(d, "bench");
    auto t5 = clock::now();
    double c5 = cpu_ms();
    c_stage[0] += c1 - c0, c_stage[1] += c2 - c1, c_stage[2] += c3 - c2, c_stage[3] += c4 - c3, c_stage[4] += c5 - c4;
    benchmark::DoNotOptimize(lp.triangles.data());
    auto ms = [](auto a, auto b) { return std::chrono::duration<double, std::milli>(b - a).count(); };
    t_grow += ms(t0, t1), t_layer += ms(t1, t2), t_enclose += ms(t2, t3), t_volumize += ms(t3, t4), t_mesh += ms(t4, t5);
    cells = d.cells.size();
    triangles = lp.triangles.size();
    segments = p.layers[0].edges.size();
    ++iters;
  }
  const double k = iters ? 1.0 / iters : 0;
  st.counters["grow_ms"] = t_grow * k;
  st.counters["layer_ms"] = t_layer * k;
  st.counters["enclose_ms"] = t_enclose * k;
  st.counters["volumize_ms"] = t_volumize * k;
  st.counters["mesh_ms"] = t_mesh * k;
  st.counters["total_ms"] = (t_grow + t_layer + t_enclose + t_volumize + t_mesh) * k;
  const char* names[5] = {"grow_cpu_ms", "layer_cpu_ms", "enclose_cpu_ms", "volumize_cpu_ms", "mesh_cpu_ms"};
  double csum = 0;
  for (int i = 0; i < 5; ++i) st.counters[names[i]] = c_stage[i] * k, csum += c_stage[i] * k;
  st.counters["total_cpu_ms"] = csum;
  st.counters["cells"] = static_cast<double>(cells);
  st.counters["pslg_edges_l0"] = static_cast<double>(segments);
  st.counters["triangles"] = static_cast<double>(triangles);
  st.counters["fallbacks"] = fallbacks;
  st.SetLabel(std::string(kTexture) + " " + std::to_string(n) + "^2, 4 layers, glass, clockwise");
}

}  // namespace

BENCHMARK(BM_Chain)->Arg(257)->Arg(1025)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK_MAIN();
