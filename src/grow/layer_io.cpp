// cracklayer's files: GROW.json + texture in, LAYERS.json out (docs/format-grow.md),
// and its debug picture (one panel per layer over that layer's mip level).
#include <algorithm>
#include <cmath>
#include <filesystem>

#include "crackkit/error.hpp"
#include "crackkit/files.hpp"
#include "crackkit/layer.hpp"

namespace fs = std::filesystem;

namespace crackkit {

namespace {

Json pt(GridPt p) { return Json::array({p.i, p.j}); }

std::string relative_to_output(const std::string& file, const std::string& output) {
  std::error_code ec;
  fs::path f = fs::weakly_canonical(fs::absolute(file, ec), ec);
  fs::path dir = output == "-" ? fs::current_path(ec) : fs::weakly_canonical(fs::absolute(output, ec), ec).parent_path();
  fs::path rel = f.lexically_relative(dir);
  if (rel.empty()) return fs::path(file).filename().string();
  return rel.generic_string();
}

}  // namespace

Json layers_to_json(const LayerResult& r, const GrowDoc& doc, const LayerOptions& o, const std::string& grow_sha256) {
  Json j = make_header("crackkit.layers", 1, "cracklayer");
  Json p;
  p["layers"] = o.params.layers;
  p["depth"] = o.params.depth;
  p["corridor"] = o.params.corridor;
  p["texture"] = o.texture.empty() ? Json(nullptr) : Json(relative_to_output(o.texture, o.output));
  j["parameters"] = p;
  j["grow"] = Json{{"path", o.grow == "-" ? std::string("<stdin>") : relative_to_output(o.grow, o.output)},
                   {"sha256", grow_sha256}};
  j["texture"] = Json{{"sha256", doc.texture_sha256}, {"channel", doc.channel}, {"invert", doc.invert}};
  j["grid"] = Json::array({doc.w, doc.h});
  j["impact"] = pt(doc.impact);
  j["crush"] = doc.crush.on ? Json{{"centre", Json::array({doc.crush.ci, doc.crush.cj})}, {"radius", doc.crush.radius}}
                            : Json(nullptr);
  j["material"] = doc.material.name;
  j["depth"] = o.params.depth;
  Json layers = Json::array();
  for (const Layer& L : r.layers) {
    Json l;
    l["index"] = L.index;
    l["depth"] = L.depth;
    l["mip"] = L.mip;
    l["segments"] = L.segments;
    l["rerouted"] = L.rerouted;
    l["cracks"] = cracks_to_json(L.cracks);
    layers.push_back(std::move(l));
  }
  j["layers"] = std::move(layers);
  Json links = Json::array();
  for (const Link& k : r.links)
    links.push_back(Json{{"layers", Json::array({k.layer, k.layer + 1})},
                         {"point", pt(k.point)},
                         {"crack", k.crack},
                         {"node", Json::array({k.node_a, k.node_b})},
                         {"kind", k.kind}});
  j["links"] = std::move(links);
  return j;
}

void run_cracklayer(const LayerOptions& o) {
  if (o.params.layers < 1) fail_usage("--layers: " + std::to_string(o.params.layers) + " must be at least 1");
  if (!(o.params.depth > 0)) fail_usage("--depth: must be greater than 0");
  check_not_same_file(o.grow, o.output);
  std::string grow_bytes = read_file(o.grow);
  GrowDoc doc = parse_grow(grow_bytes, display_name(o.grow));
  std::string tex_path = o.texture;
  if (tex_path.empty()) {
    if (o.grow == "-") fail_usage("--texture: needed when GROW.json comes from stdin");
    fs::path base = fs::path(o.grow).parent_path();
    tex_path = (base / doc.texture_path).lexically_normal().string();
  }
  StrengthTexture tex = read_strength_texture(tex_path, doc.channel, doc.invert);
  if (tex.sha256 != doc.texture_sha256)
    fail_input(display_name(tex_path), "is not the texture " + display_name(o.grow) + " was grown on (sha256 " +
                                           tex.sha256.substr(0, 12) + "..., expected " +
                                           doc.texture_sha256.substr(0, 12) + "...)");
  std::vector<Grey> chain = mip_chain(tex.image, o.params.layers);
  std::vector<StrengthGrid> grids;
  std::vector<int> mips;
  for (int k = 0; k < o.params.layers; ++k) {
    int level = std::min(k, static_cast<int>(chain.size()) - 1);
    mips.push_back(level);
    grids.push_back(sample_grid(chain[level], doc.w, doc.h));
  }
  LayerResult r = build_layers(doc, grids, mips, o.params);
  Json j = layers_to_json(r, doc, o, sha256_hex(grow_bytes));
  if (!o.debug_png.empty()) {
    int n = o.params.layers;
    int cols = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n))));
    int rows = (n + cols - 1) / cols;
    int side = std::max(doc.w, doc.h);
    int target = std::max(160, 1024 / cols);
    // Each panel: the layer's mip level, layer 0 faint beneath, the layer on top.
    int scale = std::max(1, static_cast<int>(std::lround(static_cast<double>(target) / side)));
    int pw = doc.w * scale, ph = doc.h * scale;
    Canvas all(cols * pw + (cols - 1) * 4, rows * ph + (rows - 1) * 4, {0.1f, 0.1f, 0.1f});
    for (int k = 0; k < n; ++k) {
      Canvas panel(pw, ph);
      const Grey& g = chain[mips[k]];
      for (int y = 0; y < ph; ++y)
        for (int x = 0; x < pw; ++x) {
          double ni = (x + 0.5) / scale - 0.5, nj = (y + 0.5) / scale - 0.5;
          float v = 0.15f + 0.6f * g.bilinear(ni * (g.width - 1) / (doc.w - 1), nj * (g.height - 1) / (doc.h - 1));
          panel.pixel(x, y, {v, v, v});
        }
      if (k > 0) draw_cracks(panel, r.layers[0].cracks, doc.w, doc.h, doc.impact, doc.crush, false, 0.35f);
      draw_cracks(panel, r.layers[k].cracks, doc.w, doc.h, doc.impact, doc.crush, true, 1.0f);
      int ox = (k % cols) * (pw + 4), oy = (k / cols) * (ph + 4);
      const auto& px = panel.rgb();
      for (int y = 0; y < ph; ++y)
        for (int x = 0; x < pw; ++x) {
          const float* q = &px[(static_cast<size_t>(y) * pw + x) * 3];
          all.pixel(ox + x, oy + y, {q[0], q[1], q[2]});
        }
    }
    all.save_png(o.debug_png);
  }
  write_file_atomic(o.output, dump_canonical(j));
}

}  // namespace crackkit
