// cracklayer: every layer keeps layer 0's planar graph (same cells), stays
// planar, and deeper layers follow their coarser mip level (issue 3, docs/cracklayer.md).
#include <algorithm>
#include <fstream>
#include <map>
#include <set>

#include "crackkit/files.hpp"
#include "crackkit/layer.hpp"
#include "grow_test_util.hpp"

using namespace growtest;

namespace {

constexpr int DX[8] = {1, 1, 0, -1, -1, -1, 0, 1};
constexpr int DY[8] = {0, 1, 1, 1, 0, -1, -1, -1};

GrowDoc doc_from(const std::string& texture, int n, const std::string& material, uint64_t seed, double radius = 0,
                 int roots = 4) {
  StrengthTexture t = read_strength_texture(data("textures/" + texture + ".png"));
  GrowDoc d;
  d.w = d.h = n;
  d.material = load_material(material);
  GrowSetup s;
  s.impact = {n / 2, n / 2};
  s.seed = seed;
  s.radius = radius;
  s.roots = roots;
  Grower g;
  GrowResult r = g.grow(sample_grid(t.image, n, n), d.material, s);
  d.impact = r.impact;
  d.crush = r.crush;
  d.cracks = r.cracks;
  return d;
}

LayerResult layers_for(const GrowDoc& d, const Grey& tex, int n_layers) {
  std::vector<Grey> chain = mip_chain(tex, n_layers);
  std::vector<StrengthGrid> grids;
  std::vector<int> mips;
  for (int k = 0; k < n_layers; ++k) {
    mips.push_back(std::min(k, static_cast<int>(chain.size()) - 1));
    grids.push_back(sample_grid(chain[mips.back()], d.w, d.h));
  }
  LayerParams p;
  p.layers = n_layers;
  return build_layers(d, grids, mips, p);
}

// The rotation system of a layer: at each topology node, the cyclic order of
// the graph edges (segments between topology nodes) leaving it. Same graph and
// same rotation system = same embedding = same cells.
std::map<std::pair<int, int>, std::vector<std::string>> rotation(const std::vector<Crack>& cracks, int w, int h) {
  auto topo = topology_indices(cracks, w, h);
  std::map<std::pair<int, int>, std::vector<std::pair<int, std::string>>> at;
  for (size_t c = 0; c < cracks.size(); ++c)
    for (size_t t = 0; t + 1 < topo[c].size(); ++t) {
      const auto& p = cracks[c].path;
      int a = topo[c][t], b = topo[c][t + 1];
      std::string id = std::to_string(c) + "." + std::to_string(t);
      auto dir = [](GridPt from, GridPt to) {
        for (int d = 0; d < 8; ++d)
          if (DX[d] == to.i - from.i && DY[d] == to.j - from.j) return d;
        return -1;
      };
      at[{p[a].i, p[a].j}].push_back({dir(p[a], p[a + 1]), id + "+"});
      at[{p[b].i, p[b].j}].push_back({dir(p[b], p[b - 1]), id + "-"});
    }
  std::map<std::pair<int, int>, std::vector<std::string>> out;
  for (auto& [node, v] : at) {
    std::sort(v.begin(), v.end());
    std::vector<std::string> ids;
    for (auto& e : v) ids.push_back(e.second);
    // Cyclic order: start the list at its smallest id.
    std::rotate(ids.begin(), std::min_element(ids.begin(), ids.end()), ids.end());
    out[node] = ids;
  }
  return out;
}

void expect_same_cells(const LayerResult& r, const GrowDoc& d, const std::string& what) {
  auto rot0 = rotation(d.cracks, d.w, d.h);
  auto topo0 = topology_indices(d.cracks, d.w, d.h);
  for (const Layer& L : r.layers) {
    std::string at = what + " layer " + std::to_string(L.index);
    expect_valid(L.cracks, d.w, d.h, at);
    ASSERT_EQ(L.cracks.size(), d.cracks.size()) << at;
    auto topo = topology_indices(L.cracks, d.w, d.h);
    for (size_t c = 0; c < d.cracks.size(); ++c) {
      const Crack &a = d.cracks[c], &b = L.cracks[c];
      EXPECT_EQ(b.id, a.id) << at;
      EXPECT_EQ(b.branch, a.branch) << at;
      EXPECT_EQ(b.parent, a.parent) << at;
      EXPECT_EQ(b.path.front(), a.path.front()) << at;
      EXPECT_EQ(b.path.back(), a.path.back()) << at;
      EXPECT_EQ(b.end, a.end) << at;
      EXPECT_EQ(b.junction_crack, a.junction_crack) << at;
      // The same topology nodes, in the same order along the crack.
      ASSERT_EQ(topo[c].size(), topo0[c].size()) << at << " crack " << c;
      for (size_t t = 0; t < topo[c].size(); ++t) EXPECT_EQ(b.path[topo[c][t]], a.path[topo0[c][t]]) << at;
    }
    EXPECT_EQ(rotation(L.cracks, d.w, d.h), rot0) << at << ": the cyclic order of edges at a node changed";
  }
}

}  // namespace

// Bundled textures, every material, area and point impacts: each of 4 layers
// is valid and planar with layer 0's graph and embedding, and the deeper
// layers really move.
TEST(Layer, SameCellsInEveryLayer) {
  int moved = 0, checked = 0;
  for (const char* t : {"fig35", "radial", "fbm", "wood", "plate"}) {
    if (!have(std::string("textures/") + t + ".png")) continue;
    Grey tex = read_strength_texture(data(std::string("textures/") + t + ".png")).image;
    for (const std::string& m : builtin_material_names())
      for (uint64_t seed : {1u, 5u}) {
        GrowDoc d = doc_from(t, 193, m, seed, seed == 5 ? 6.0 : 0.0, seed == 5 ? 7 : 4);
        LayerResult r = layers_for(d, tex, 4);
        ASSERT_EQ(r.layers.size(), 4u);
        expect_same_cells(r, d, std::string(t) + "/" + m + "/" + std::to_string(seed));
        for (int k = 0; k < 4; ++k) {
          EXPECT_EQ(r.layers[k].mip, k);
          EXPECT_NEAR(r.layers[k].depth, 0.1 * k / 3, 1e-12);
        }
        for (const Layer& L : r.layers) moved += L.rerouted;
        ++checked;
      }
  }
  EXPECT_GT(checked, 0);
  EXPECT_GT(moved, checked);  // deeper layers differ
}

// Layer 0 is the grown pattern unchanged; one layer gives just that.
TEST(Layer, OneLayerIsTheGrownPattern) {
  if (!have("textures/fig35.png")) GTEST_SKIP();
  Grey tex = read_strength_texture(data("textures/fig35.png")).image;
  GrowDoc d = doc_from("fig35", 129, "glass", 3);
  LayerResult r = layers_for(d, tex, 1);
  ASSERT_EQ(r.layers.size(), 1u);
  EXPECT_EQ(cracks_to_json(r.layers[0].cracks), cracks_to_json(d.cracks));
  EXPECT_EQ(r.layers[0].depth, 0.0);
  EXPECT_TRUE(r.links.empty());
}

// Deeper layers follow the coarser texture: where a mip level differs, the
// re-routed edge is cheaper on that level than the edge it replaced.
TEST(Layer, ReroutesAreCheaperOnTheirLevel) {
  if (!have("textures/fbm.png")) GTEST_SKIP();
  Grey tex = read_strength_texture(data("textures/fbm.png")).image;
  GrowDoc d = doc_from("fbm", 193, "glass", 2);
  std::vector<Grey> chain = mip_chain(tex, 4);
  LayerResult r = layers_for(d, tex, 4);
  const CrackMaterial& m = d.material;
  for (int k = 1; k < 4; ++k) {
    StrengthGrid g = sample_grid(chain[k], d.w, d.h);
    auto cost = [&](const std::vector<Crack>& cracks) {
      double c = 0;
      for (const Crack& cr : cracks)
        for (size_t n = 1; n < cr.path.size(); ++n)
          c += std::hypot(cr.path[n].i - cr.path[n - 1].i, cr.path[n].j - cr.path[n - 1].j) *
               (m.floor + (1 - m.floor) * (1 - g.at(cr.path[n].i, cr.path[n].j)));
      return c;
    };
    EXPECT_LE(cost(r.layers[k].cracks), cost(r.layers[k - 1].cracks) + 1e-9) << "layer " << k;
    EXPECT_GT(r.layers[k].rerouted, 0) << "layer " << k;
  }
}

// The homotopy guard: a route that would swing round another crack (moving it
// into another cell) is refused even where it would be cheaper.
TEST(Layer, NeverSwingsAroundAnotherCrack) {
  const int n = 41;
  GrowDoc d;
  d.w = d.h = n;
  d.impact = {20, 20};
  d.material = load_material("glass");
  Crack a;  // a straight crack along row 20
  a.id = 0;
  for (int i = 5; i <= 35; ++i) a.path.push_back({i, 20});
  a.end = End::Exhausted;
  Crack b;  // a short island just below it
  b.id = 1;
  b.path = {{20, 22}, {20, 23}};
  b.end = End::Exhausted;
  d.cracks = {a, b};
  // Weak along row 25 (below the island), strong elsewhere.
  StrengthGrid strong = grid_of(n, n, [](int, int) { return 0.0f; });
  StrengthGrid weak = grid_of(n, n, [](int, int j) { return j == 25 ? 1.0f : 0.0f; });
  LayerParams p;
  p.layers = 2;
  LayerResult r = build_layers(d, {strong, weak}, {0, 1}, p);
  for (GridPt q : r.layers[1].cracks[0].path)
    if (q.i == 20) EXPECT_LT(q.j, 22) << "the re-route swung below the island";
  expect_same_cells(r, d, "island");
  // The same set-up with the weak row above (nothing in the way) does move.
  StrengthGrid above = grid_of(n, n, [](int, int j) { return j == 16 ? 1.0f : 0.0f; });
  LayerResult r2 = build_layers(d, {strong, above}, {0, 1}, p);
  int on_row = 0;
  for (GridPt q : r2.layers[1].cracks[0].path) on_row += q.j == 16;
  EXPECT_GT(on_row, 10);
  expect_same_cells(r2, d, "island, weak row above");
}

// Links pair every topology node of consecutive layers, and their indices
// point at that node in each layer.
TEST(Layer, LinksPairTopologyNodes) {
  if (!have("textures/radial.png")) GTEST_SKIP();
  Grey tex = read_strength_texture(data("textures/radial.png")).image;
  GrowDoc d = doc_from("radial", 129, "glass", 1);
  LayerResult r = layers_for(d, tex, 3);
  auto topo = topology_indices(d.cracks, d.w, d.h);
  std::set<std::pair<int, int>> points;
  for (size_t c = 0; c < d.cracks.size(); ++c)
    for (int k : topo[c]) points.insert({d.cracks[c].path[k].i, d.cracks[c].path[k].j});
  EXPECT_EQ(r.links.size(), 2 * points.size());
  bool impact = false;
  for (const Link& l : r.links) {
    EXPECT_EQ(r.layers[l.layer].cracks[l.crack].path[l.node_a], l.point);
    EXPECT_EQ(r.layers[l.layer + 1].cracks[l.crack].path[l.node_b], l.point);
    impact |= l.kind == "impact" && l.point == d.impact;
  }
  EXPECT_TRUE(impact);
}

// The stage: bytes are deterministic, layers < 1 / wrong format / newer
// version / another texture are refused, and no output is left behind.
TEST(Layer, StageDeterminismAndRefusals) {
  if (!have("textures/fig35.png")) GTEST_SKIP();
  GrowOptions g;
  g.texture = data("textures/fig35.png");
  g.output = scratch("g.json").string();
  g.grid_w = g.grid_h = 129;
  run_crackgrow(g);
  LayerOptions o;
  o.grow = g.output;
  o.output = scratch("l1.json").string();
  run_cracklayer(o);
  LayerOptions o2 = o;
  o2.output = scratch("l2.json").string();
  run_cracklayer(o2);
  EXPECT_EQ(read_file(o.output), read_file(o2.output));
  Json j = parse_json(read_file(o.output), "l1");
  EXPECT_EQ(j["format"], "crackkit.layers");
  EXPECT_EQ(j["layers"].size(), 4u);
  EXPECT_EQ(j["layers"][0]["cracks"], parse_json(read_file(g.output), "g")["cracks"]);

  fs::path out = scratch("never.json");
  fs::remove(out);
  auto refuse = [&](const std::function<void(LayerOptions&)>& edit) {
    LayerOptions b = o;
    b.output = out.string();
    edit(b);
    auto e = error_of([&] { run_cracklayer(b); });
    EXPECT_FALSE(fs::exists(out)) << e.first;
    return e;
  };
  EXPECT_EQ(refuse([](LayerOptions& b) { b.params.layers = 0; }),
            std::make_pair(std::string("--layers: 0 must be at least 1"), 2));
  EXPECT_EQ(refuse([&](LayerOptions& b) { b.texture = data("textures/radial.png"); }).second, 1);
  Json v = parse_json(read_file(g.output), "g");
  v["version"] = 7;
  write_file_atomic(scratch("v7.json").string(), dump_canonical(v));
  auto e = refuse([&](LayerOptions& b) { b.grow = scratch("v7.json").string(); });
  EXPECT_EQ(e.second, 1);
  EXPECT_NE(e.first.find("7"), std::string::npos) << e.first;
  v["version"] = 1;
  v["format"] = "crackkit.pslg";
  write_file_atomic(scratch("pslg.json").string(), dump_canonical(v));
  EXPECT_EQ(refuse([&](LayerOptions& b) { b.grow = scratch("pslg.json").string(); }).second, 1);
  EXPECT_EQ(refuse([&](LayerOptions& b) { b.grow = scratch("missing.json").string(); }).second, 1);
}
