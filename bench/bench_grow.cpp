// crackgrow / cracklayer timings (issue 3): growth at 257^2 and 1025^2 on three
// bundled textures, and cracklayer with 4 layers. Targets: grow <= 20 ms at
// 257^2 and <= 100 ms at 1025^2 (a pattern grown at impact time). Figures
// only, no assertions; bench/run.sh writes them under OUTDIR.
#include <benchmark/benchmark.h>

#include <map>
#include <string>

#include "crackkit/grow.hpp"
#include "crackkit/layer.hpp"

using namespace crackkit;

namespace {

const char* kTextures[] = {"fig35", "radial", "fbm"};

const StrengthTexture& texture(const std::string& name) {
  static std::map<std::string, StrengthTexture> cache;
  auto it = cache.find(name);
  if (it == cache.end())
    it = cache.emplace(name, read_strength_texture(std::string(CRACKKIT_SOURCE_DIR) + "/data/textures/" + name + ".png"))
             .first;
  return it->second;
}

GrowSetup setup_for(int n) {
  GrowSetup s;
  s.impact = {n / 2, n / 2};
  s.force = 1.0;
  s.roots = 4;
  s.seed = 1;
  return s;
}

// Growth alone, on a grid sampled once (the grower's arrays are reused, as a
// game would reuse them between impacts).
void BM_Grow(benchmark::State& st) {
  const std::string name = kTextures[st.range(0)];
  const int n = static_cast<int>(st.range(1));
  StrengthGrid g = sample_grid(texture(name).image, n, n);
  CrackMaterial m = load_material("glass");
  Grower grower;
  long nodes = 0;
  for (auto _ : st) {
    GrowResult r = grower.grow(g, m, setup_for(n));
    nodes = 0;
    for (const Crack& c : r.cracks) nodes += static_cast<long>(c.path.size());
    benchmark::DoNotOptimize(r.cracks.data());
  }
  st.SetLabel(name + " " + std::to_string(n) + "^2");
  st.counters["nodes"] = static_cast<double>(nodes);
}

// Sampling the texture at the grid plus growth: what crackgrow does in memory.
void BM_SampleAndGrow(benchmark::State& st) {
  const std::string name = kTextures[st.range(0)];
  const int n = static_cast<int>(st.range(1));
  CrackMaterial m = load_material("glass");
  Grower grower;
  for (auto _ : st) {
    StrengthGrid g = sample_grid(texture(name).image, n, n);
    GrowResult r = grower.grow(g, m, setup_for(n));
    benchmark::DoNotOptimize(r.cracks.data());
  }
  st.SetLabel(name + " " + std::to_string(n) + "^2");
}

// cracklayer's work with 4 layers: mip chain, sampling each level, re-routing.
void BM_Layers4(benchmark::State& st) {
  const std::string name = kTextures[st.range(0)];
  const int n = static_cast<int>(st.range(1));
  const StrengthTexture& tex = texture(name);
  GrowDoc doc;
  doc.w = doc.h = n;
  doc.impact = {n / 2, n / 2};
  doc.material = load_material("glass");
  {
    Grower grower;
    doc.cracks = grower.grow(sample_grid(tex.image, n, n), doc.material, setup_for(n)).cracks;
  }
  LayerParams p;
  p.layers = 4;
  int segments = 0;
  for (auto _ : st) {
    std::vector<Grey> chain = mip_chain(tex.image, p.layers);
    std::vector<StrengthGrid> grids;
    std::vector<int> mips;
    for (int k = 0; k < p.layers; ++k) {
      mips.push_back(std::min(k, static_cast<int>(chain.size()) - 1));
      grids.push_back(sample_grid(chain[mips.back()], n, n));
    }
    LayerResult r = build_layers(doc, grids, mips, p);
    segments = r.layers[0].segments;
    benchmark::DoNotOptimize(r.layers.data());
  }
  st.SetLabel(name + " " + std::to_string(n) + "^2, 4 layers");
  st.counters["segments"] = segments;
}

void Args(benchmark::internal::Benchmark* b) {
  for (int t = 0; t < 3; ++t)
    for (int n : {257, 1025}) b->Args({t, n});
  b->Unit(benchmark::kMillisecond);
}

}  // namespace

BENCHMARK(BM_Grow)->Apply(Args);
BENCHMARK(BM_SampleAndGrow)->Apply(Args);
BENCHMARK(BM_Layers4)->Apply(Args);
BENCHMARK_MAIN();
