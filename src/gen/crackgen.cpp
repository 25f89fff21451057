// crackgen: options, the generator of each mode, and the pattern written by
// crackmesh's writer (docs/crackgen.md).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>

#include "crackkit/cells.hpp"
#include "crackkit/error.hpp"
#include "crackkit/files.hpp"
#include "crackkit/gen.hpp"
#include "crackkit/image.hpp"
#include "crackkit/json.hpp"
#include "crackkit/volumize.hpp"

namespace fs = std::filesystem;

namespace crackkit {

namespace {

std::string num(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", x);
  return b;
}

void in_range(const std::string& opt, double v, double lo, double hi, const std::string& mode, bool open_lo = false) {
  if (!std::isfinite(v) || v > hi || (open_lo ? v <= lo : v < lo))
    fail_usage(opt + ": " + num(v) + " is out of range" + (mode.empty() ? "" : " for " + mode) + " (" +
               (open_lo ? "above " + num(lo) + ", at most " + num(hi) : num(lo) + " to " + num(hi)) + ")");
}

}  // namespace

void run_crackgen(const GenOptions& in, const std::vector<std::string>& given_list, const WarningSink& warn) {
  GenOptions o = in;
  const std::set<std::string> given(given_list.begin(), given_list.end());
  const std::string& m = o.mode;
  const bool solid = m == "voronoi" || m == "clustered";
  // Which options each mode takes; any other given is a usage error.
  const std::map<std::string, std::set<std::string>> only = {
      {"--cells", {"voronoi", "clustered", "slice"}},
      {"--layers", {"radial", "slice"}},
      {"--radius", {"clustered"}},
      {"--falloff", {"clustered"}},
      {"--uniform", {"clustered"}},
      {"--spokes", {"radial"}},
      {"--rings", {"radial"}},
      {"--ring-growth", {"radial"}},
      {"--jitter", {"radial"}},
      {"--crossed", {"slice"}},
      {"--noise", {"slice"}},
      {"--frequency", {"slice"}},
      {"--image", {"cutout"}},
      {"--invert", {"cutout"}},
      {"--threshold", {"cutout"}},
      {"--simplify", {"cutout"}},
      {"--min-cell", {"cutout"}},
  };
  for (const auto& [opt, modes] : only)
    if (given.count(opt) && !modes.count(m)) {
      std::string list;
      for (const std::string& x : modes) list += (list.empty() ? "" : ", ") + x;
      fail_usage(opt + ": not an option of " + m + " (only " + list + ")");
    }
  if (m == "cutout" && o.image.empty()) fail_usage("cutout needs --image FILE");

  // Defaults per mode, then the documented limits (docs/crackgen.md).
  if (!given.count("--cells")) o.cells = m == "voronoi" ? 20 : m == "clustered" ? 30 : 6;
  if (!given.count("--depth")) o.depth = solid ? 1.0 : 0.1;
  if (!given.count("--layers")) o.layers = m == "radial" || (m == "slice" && o.noise > 0) ? 3 : 1;
  if (o.name.empty()) o.name = m == "cutout" ? fs::path(o.image).stem().string() : m;
  if (solid) in_range("--cells", o.cells, kGenMinCells, kGenMaxCells3d, m);
  if (m == "slice") in_range("--cells", o.cells, kGenMinCells, kGenMaxSliceCells, m);
  in_range("--depth", o.depth, 0, 100, "", true);
  in_range("--impact", o.impact.x, 0, 1, "");
  in_range("--impact", o.impact.y, 0, 1, "");
  if (m == "radial" && (o.impact.x < 0.05 || o.impact.x > 0.95 || o.impact.y < 0.05 || o.impact.y > 0.95))
    fail_usage("--impact: radial needs the impact inside [0.05, 0.95]^2 (the rings around it)");
  in_range("--layers", o.layers, 1, 16, "");
  in_range("--radius", o.radius, 0, 10, "", true);
  in_range("--falloff", o.falloff, 0.1, 10, "");
  in_range("--uniform", o.uniform, 0, 1, "");
  in_range("--spokes", o.spokes, 3, 64, "");
  in_range("--rings", o.rings, 0, 32, "");
  in_range("--ring-growth", o.ring_growth, 0.5, 4, "");
  in_range("--jitter", o.jitter, 0, 1, "");
  in_range("--noise", o.noise, 0, 0.45, "");
  in_range("--frequency", o.frequency, 0, 64, "", true);
  in_range("--threshold", o.threshold, 0, 1, "", true);
  in_range("--simplify", o.simplify, 0, 100, "");
  in_range("--min-cell", o.min_cell, 1, 1e6, "");

  const std::string json_path = pattern_json_path(o.output, o.json);
  if (m == "cutout") {
    check_not_same_file(o.image, o.output);
    check_not_same_file(o.image, json_path);
  }
  check_pattern_side_file(json_path);
  check_output_path(o.output);
  check_output_path(json_path);
  if (!o.debug_png.empty()) check_image_output(o.debug_png);

  LoftedPattern lp;
  std::vector<std::string> warnings;
  std::string image_sha, walls = "cells3d";
  std::vector<double> depths;
  int lofted_layers = 1;
  Json params = {{"mode", m}, {"seed", static_cast<long long>(o.seed)}};
  const GenBox box = gen_box(o.impact, o.depth);
  if (solid) {
    std::vector<Vec3> seeds = m == "voronoi"
                                  ? uniform_seeds(o.cells, box, o.seed)
                                  : clustered_seeds(o.cells, box, o.radius, o.falloff, o.uniform, o.seed);
    lp = voronoi_cells(seeds, box, m);
    depths = {0, o.depth};
    params["cells"] = o.cells;
    if (m == "clustered") params["radius"] = o.radius, params["falloff"] = o.falloff, params["uniform"] = o.uniform;
  } else {
    CellsDoc d;
    if (m == "radial") {
      d = radial_cells(o, warnings);
      params["spokes"] = o.spokes, params["rings"] = o.rings, params["ring_growth"] = o.ring_growth;
      params["jitter"] = o.jitter, params["layers"] = o.layers;
    } else if (m == "slice") {
      d = slice_cells(o, warnings);
      params["cells"] = o.cells, params["crossed"] = o.crossed, params["noise"] = o.noise;
      params["frequency"] = o.frequency, params["layers"] = o.layers;
    } else {
      d = cutout_cells(o, image_sha);
      params["invert"] = o.invert, params["threshold"] = o.threshold, params["simplify"] = o.simplify;
      params["min_cell"] = o.min_cell;
    }
    for (const CellsLayer& L : d.layers) depths.push_back(L.depth);
    const std::string what = m == "cutout" ? display_name(o.image) : m;
    lp = loft_cells(d, what, d.layers.size() < 2);
    walls = d.layers.size() < 2 ? "straight" : "loft";
    lofted_layers = static_cast<int>(d.layers.size());
    if (d.layers.size() >= 2) {
      // As crackmesh --walls auto: layers whose cuts move past each other can
      // make a lofted volume cross itself; then the walls go straight down.
      for (const auto& v : lp.volumes)
        if (cells::volume_self_intersects(lp.vertices, lp.triangles, v.first, v.count)) {
          warnings.push_back("lofted volume " + std::to_string(v.id) +
                             " intersects itself; writing straight walls from layer 0");
          lp = loft_cells(d, what, true);
          walls = "straight";
          lofted_layers = 1;
          break;
        }
    }
  }
  if (warn)
    for (const std::string& w : warnings) warn(w);

  Json pj = make_header("crackkit.pattern", 1, "crackgen");
  pj["texture"] = o.name;
  pj["texture_sha256"] = image_sha;
  pj["material"] = o.material;
  pj["mode"] = m;
  pj["crush"] = nullptr;
  pj["impact_uv"] = Json::array({o.impact.x, o.impact.y});
  pj["scale"] = lp.scale;
  pj["depth"] = o.depth;
  pj["layer_depths"] = depths;
  Json lz = Json::array();
  for (double z : lp.level_z) lz.push_back(z);
  pj["levels_z"] = lz;
  pj["walls"] = walls;
  pj["walls_layers"] = lofted_layers;
  pj["crackgen"] = params;
  std::vector<std::string> header = {
      "crackkit pattern: one closed volume per object, pattern space (impact at the origin,",
      "surface z = 0, depth along -z, 1 unit = the pattern's width)",
      "generator: " + make_header("x", 1, "crackgen")["generator"].get<std::string>(),
      "crackgen " + m + " seed " + std::to_string(o.seed),
  };
  if (m == "cutout") {
    pj["source"] = {{"image", pattern_relative(json_path, o.image)}, {"sha256", image_sha}};
    header.push_back("source: " + pattern_relative(json_path, o.image) + " sha256 " + image_sha);
  }
  if (!o.debug_png.empty()) draw_pattern_png(lp, o.debug_png);
  write_pattern(lp, std::move(pj), header, o.output, json_path);
}

}  // namespace crackkit
