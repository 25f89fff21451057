// bench_impact: does the pattern answer the impact (issue 17, part 7)? Over
// many seeds, on every bundled texture (data/textures/*.png) with the
// library's material (glass), at forces 0.5, 1, 2, 4, 8 from the centre:
//   - the radial count: cracks crossing a circle of 0.1 grid widths around
//     the impact (each crack once), as the issue measures it, and the
//     exponent of its mean in force (least squares of ln n on ln F);
//   - the cells (fragments of the pattern) of the enclosed pattern: count vs
//     force, the distribution of their areas (share of the enclosed area:
//     10th, 50th and 90th percentile; the cumulative exponent b of
//     N(area >= a) ~ a^-b, least squares over the ranked areas), and the
//     sliver share (cells under 1% of the largest cell's area);
// and the radial exponent per material on fig35's texture. The chain runs in
// process exactly as the tools do by default: crackgrow's growth, layer 0
// (every layer has the same cells), crackenclose's clockwise mode with its
// default fallback (extend, then rect), crackvolumize's cells.
// A table on stdout (bench/run.sh also writes it to OUTDIR/bench_impact.txt),
// a JSON file (--benchmark_out=FILE), and one "target ...: PASS/MISS" line per
// texture (radial exponent 0.35..0.65) and per texture for cells at force 4
// over force 0.5 (>= 2). A miss is reported, never an exit status.
//
// Environment: CRACKKIT_BENCH_SEEDS (radial counts, default 24),
// CRACKKIT_BENCH_CELL_SEEDS (cells, default 6), CRACKKIT_BENCH_GRID (257).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "crackkit/enclose.hpp"
#include "crackkit/error.hpp"
#include "crackkit/grow.hpp"
#include "crackkit/grown.hpp"
#include "crackkit/json.hpp"
#include "crackkit/volumize.hpp"

using namespace crackkit;
namespace fs = std::filesystem;

namespace {

const double kForces[] = {0.5, 1, 2, 4, 8};
constexpr int kNF = 5;

int env_int(const char* name, int dflt) {
  const char* s = std::getenv(name);
  return s && *s ? std::max(1, std::atoi(s)) : dflt;
}

// Cracks with a step from inside the circle of radius r (grid units) around
// c to on or outside it: each crack counted once.
int crossing(const std::vector<Crack>& cracks, GridPt c, double r) {
  int n = 0;
  for (const Crack& k : cracks)
    for (size_t q = 1; q < k.path.size(); ++q) {
      double a = std::hypot(k.path[q - 1].i - c.i, k.path[q - 1].j - c.j);
      double b = std::hypot(k.path[q].i - c.i, k.path[q].j - c.j);
      if ((a < r) != (b < r)) {
        ++n;
        break;
      }
    }
  return n;
}

// Least-squares slope of y on x.
double slope(const std::vector<double>& x, const std::vector<double>& y) {
  double n = static_cast<double>(x.size()), sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (size_t i = 0; i < x.size(); ++i) sx += x[i], sy += y[i], sxx += x[i] * x[i], sxy += x[i] * y[i];
  double d = n * sxx - sx * sx;
  return d != 0 ? (n * sxy - sx * sy) / d : 0;
}

LayersInput layer0(const GrowResult& r, const std::string& material) {
  LayersInput in;
  in.w = r.w;
  in.h = r.h;
  in.impact = {r.impact.i, r.impact.j};
  in.material = material;
  in.crush = r.crush.on;
  in.crush_ci = r.crush.ci;
  in.crush_cj = r.crush.cj;
  in.crush_radius = r.crush.radius;
  EncloseLayer el;
  el.cracks = enclose_cracks(r.cracks);
  in.layers.push_back(std::move(el));
  return in;
}

// crackenclose's default: clockwise, then extend, then rect.
Pslg enclose_default(const LayersInput& in, int& fallbacks) {
  std::string reason;
  Pslg p = enclose_with_fallback(in, EncloseMode::Clockwise, "extend", "bench", nullptr, nullptr, &reason);
  fallbacks += !reason.empty();
  return p;
}

struct CellStats {
  double cells = 0;  // mean per pattern
  double p10 = 0, p50 = 0, p90 = 0, cum_exp = 0, sliver = 0;
  int fallbacks = 0, failures = 0;
};

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[static_cast<size_t>(std::min<double>(v.size() - 1, std::floor(q * (v.size() - 1) + 0.5)))];
}

}  // namespace

int main(int argc, char** argv) {
  std::string json_out;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a.rfind("--benchmark_out=", 0) == 0) json_out = a.substr(16);
    else if (a.rfind("--benchmark_", 0) != 0) {
      std::fprintf(stderr, "usage: bench_impact [--benchmark_out=FILE.json]  (settings: environment, see docs/bench.md)\n");
      return 2;
    }
  }
  const int seeds = env_int("CRACKKIT_BENCH_SEEDS", 24), cell_seeds = env_int("CRACKKIT_BENCH_CELL_SEEDS", 6);
  const int grid = env_int("CRACKKIT_BENCH_GRID", 257);
  const std::string data = std::string(CRACKKIT_SOURCE_DIR) + "/data/textures";
  std::vector<std::string> textures;
  for (const auto& e : fs::directory_iterator(data))
    if (e.path().extension() == ".png") textures.push_back(e.path().stem().string());
  std::sort(textures.begin(), textures.end());
  const double r0 = 0.1 * (grid - 1);
  Grower grower;
  Json out = Json::object();
  out["grid"] = grid;
  out["seeds"] = seeds;
  out["cell_seeds"] = cell_seeds;
  out["forces"] = Json::array();
  for (double f : kForces) out["forces"].push_back(f);
  std::vector<std::string> targets;

  auto run = [&](const std::string& tex, const std::string& material, bool cells, double radial[kNF],
                 CellStats cs[kNF]) {
    StrengthTexture t = read_strength_texture(data + "/" + tex + ".png");
    StrengthGrid g = sample_grid(t.image, grid, grid);
    CrackMaterial m = load_material(material);
    for (int fi = 0; fi < kNF; ++fi) {
      double sum = 0;
      std::vector<double> areas_all;
      double cell_sum = 0, sliver = 0;
      int patterns = 0;
      for (int s = 1; s <= seeds; ++s) {
        GrowSetup su;
        su.impact = {grid / 2, grid / 2};
        su.force = kForces[fi];
        su.seed = static_cast<uint64_t>(s);
        GrowResult r = grower.grow(g, m, su);
        sum += crossing(r.cracks, r.impact, r0);
        if (!cells || s > cell_seeds) continue;
        try {
          Pslg p = enclose_default(layer0(r, material), cs[fi].fallbacks);
          CellsDoc d = volumize(p, "bench");
          const CellsLayer& L = d.layers.at(0);
          double mx = 0;
          for (double a : L.area) mx = std::max(mx, a);
          int sl = 0;
          for (double a : L.area) {
            sl += a < 0.01 * mx;
            areas_all.push_back(a / L.enclosed_area);
          }
          cell_sum += d.cells.size();
          sliver += d.cells.empty() ? 0 : static_cast<double>(sl) / d.cells.size();
          ++patterns;
        } catch (const Error& e) {
          ++cs[fi].failures;
          std::fprintf(stderr, "bench_impact: %s force %g seed %d: %s\n", tex.c_str(), kForces[fi], s, e.what());
        }
      }
      radial[fi] = sum / seeds;
      if (!cells || patterns == 0) continue;
      cs[fi].cells = cell_sum / patterns;
      cs[fi].sliver = sliver / patterns;
      cs[fi].p10 = quantile(areas_all, 0.1);
      cs[fi].p50 = quantile(areas_all, 0.5);
      cs[fi].p90 = quantile(areas_all, 0.9);
      // Cumulative exponent over the ranked areas of all patterns at this force.
      std::vector<double> a = areas_all, lx, ly;
      std::sort(a.rbegin(), a.rend());
      for (size_t k = 0; k < a.size(); ++k)
        if (a[k] > 0) lx.push_back(std::log(a[k])), ly.push_back(std::log(k + 1.0));
      cs[fi].cum_exp = -slope(lx, ly);
    }
  };
  auto exponent = [&](const double radial[kNF]) {
    std::vector<double> x, y;
    for (int fi = 0; fi < kNF; ++fi)
      if (radial[fi] > 0) x.push_back(std::log(kForces[fi])), y.push_back(std::log(radial[fi]));
    return slope(x, y);
  };

  std::printf("radial count (cracks crossing r = 0.1 grid widths, mean of %d seeds), glass, centre impact, %dx%d grid\n",
              seeds, grid, grid);
  std::printf("%-8s %7s %7s %7s %7s %7s  %8s\n", "texture", "F=0.5", "F=1", "F=2", "F=4", "F=8", "exponent");
  std::vector<double> exps;
  std::vector<std::array<CellStats, kNF>> all_cells;
  Json jt = Json::object();
  for (const std::string& tex : textures) {
    double radial[kNF];
    std::array<CellStats, kNF> cs{};
    run(tex, "glass", true, radial, cs.data());
    double e = exponent(radial);
    exps.push_back(e);
    all_cells.push_back(cs);
    std::printf("%-8s %7.2f %7.2f %7.2f %7.2f %7.2f  %8.3f\n", tex.c_str(), radial[0], radial[1], radial[2], radial[3],
                radial[4], e);
    Json row;
    row["radial"] = Json::array();
    row["cells"] = Json::array();
    for (int fi = 0; fi < kNF; ++fi) {
      row["radial"].push_back(radial[fi]);
      row["cells"].push_back(Json{{"mean", cs[fi].cells},
                                  {"area_p10", cs[fi].p10},
                                  {"area_p50", cs[fi].p50},
                                  {"area_p90", cs[fi].p90},
                                  {"cumulative_exponent", cs[fi].cum_exp},
                                  {"sliver_share", cs[fi].sliver},
                                  {"fallbacks", cs[fi].fallbacks},
                                  {"failures", cs[fi].failures}});
    }
    row["radial_exponent"] = e;
    jt[tex] = row;
    char line[256];
    std::snprintf(line, sizeof line, "target [issue 17] radial count exponent in force, %s: measured %.3f, limit 0.35..0.65: %s",
                  tex.c_str(), e, e >= 0.35 && e <= 0.65 ? "PASS" : "MISS");
    targets.push_back(line);
  }
  out["textures"] = jt;

  std::printf("\ncells of the enclosed pattern (mean of %d seeds; areas as shares of the enclosed area, pooled)\n",
              cell_seeds);
  std::printf("%-8s %5s %7s %9s %9s %9s %7s %7s %4s %4s\n", "texture", "F", "cells", "area_p10", "area_p50",
              "area_p90", "cum_exp", "sliver", "fb", "fail");
  for (size_t t = 0; t < textures.size(); ++t) {
    for (int fi = 0; fi < kNF; ++fi) {
      const CellStats& c = all_cells[t][fi];
      std::printf("%-8s %5g %7.1f %9.4f %9.4f %9.4f %7.2f %6.1f%% %4d %4d\n", textures[t].c_str(), kForces[fi], c.cells,
                  c.p10, c.p50, c.p90, c.cum_exp, 100 * c.sliver, c.fallbacks, c.failures);
    }
    const CellStats& lo = all_cells[t][0];
    const CellStats& hi = all_cells[t][3];
    bool monotone = true;
    for (int fi = 1; fi < kNF; ++fi) monotone &= all_cells[t][fi].cells >= all_cells[t][fi - 1].cells;
    double ratio = lo.cells > 0 ? hi.cells / lo.cells : 0;
    char line[256];
    std::snprintf(line, sizeof line,
                  "target [issue 17] cells at force 4 / force 0.5 (never fewer at higher force: %s), %s: measured "
                  "%.2fx, limit >= 2x: %s",
                  monotone ? "yes" : "no", textures[t].c_str(), ratio, ratio >= 2 && monotone ? "PASS" : "MISS");
    targets.push_back(line);
  }

  std::printf("\nradial count by material (brittleness), fig35, mean of %d seeds\n", seeds);
  std::printf("%-8s %7s %7s %7s %7s %7s  %8s\n", "material", "F=0.5", "F=1", "F=2", "F=4", "F=8", "exponent");
  Json jm = Json::object();
  for (const std::string& mat : builtin_material_names()) {
    double radial[kNF];
    CellStats none[kNF];
    run("fig35", mat, false, radial, none);
    double e = exponent(radial);
    std::printf("%-8s %7.2f %7.2f %7.2f %7.2f %7.2f  %8.3f\n", mat.c_str(), radial[0], radial[1], radial[2], radial[3],
                radial[4], e);
    jm[mat] = Json{{"radial", Json::array({radial[0], radial[1], radial[2], radial[3], radial[4]})},
                   {"radial_exponent", e}};
  }
  out["materials_fig35"] = jm;

  std::printf("\n");
  for (const std::string& t : targets) std::printf("%s\n", t.c_str());
  if (!json_out.empty()) {
    std::ofstream f(json_out);
    f << dump_canonical(out);
    if (!f) {
      std::fprintf(stderr, "bench_impact: cannot write %s\n", json_out.c_str());
      return 4;
    }
  }
  return 0;
}
