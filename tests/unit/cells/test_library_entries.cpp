// The geometry contracts (docs/formats.md, "Contracts between stages") on library-like entries made in the
// test from the bundled textures: crackgrow and cracklayer (built binaries)
// grow and layer each pattern; enclose, volumize and loft run in-process.
// On every entry: PSLG planar; cell areas sum to the enclosed area; every
// chain borders two cells or a cell and the outside; every volume closed,
// consistently oriented and positive; shared walls identical with opposite
// orientation; volumes sum to enclosed area x depth where the enclosure's
// walls are vertical (rect, extend, and clockwise joins shared by all layers).
// All of it after crackmesh's chain simplification (default tolerance), whose
// ends must stay and whose layers must stay planar. And the shipped library
// itself (`make lib`'s rules, built here): every entry within the wall budget.
#include <gtest/gtest.h>

#include <cmath>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>

#include "cells_check.hpp"
#include "crackkit/enclose.hpp"
#include "crackkit/error.hpp"
#include "crackkit/json.hpp"
#include "crackkit/files.hpp"
#include "crackkit/pattern.hpp"
#include "crackkit/simplify.hpp"

using namespace crackkit;
namespace fs = std::filesystem;

namespace {
fs::path scratch() {
  fs::path d = fs::temp_directory_path() / ("crackkit_cells_lib_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}
std::string bin(const std::string& tool) { return std::string(CRACKKIT_BIN_DIR) + "/" + tool; }

// Grows and layers one pattern; returns LAYERS.json's path ("" if the tools are missing).
std::string grow_and_layer(const std::string& texture, const std::string& material, double u, double v, int layers) {
  fs::path d = scratch();
  char name[160];
  std::snprintf(name, sizeof name, "%s_%s_%g_%g_%d", texture.c_str(), material.c_str(), u, v, layers);
  fs::path grow = d / (std::string(name) + ".grow.json"), lay = d / (std::string(name) + ".layers.json");
  std::string tex = std::string(CRACKKIT_SOURCE_DIR) + "/data/textures/" + texture + ".png";
  char impact[64];
  std::snprintf(impact, sizeof impact, "%g,%g", u, v);
  std::string cmd = bin("crackgrow") + " -q " + tex + " -o " + grow.string() + " --impact " + impact +
                    " --material " + material + " && " + bin("cracklayer") + " -q " + grow.string() + " -o " +
                    lay.string() + " --layers " + std::to_string(layers);
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  return lay.string();
}

int g_fallbacks = 0, g_entries = 0, g_straight = 0, g_full_depth = 0, g_pinches = 0;

struct Entry {
  std::string texture, material;
  double u, v;
  EncloseMode mode;
  int layers = 4;
};

void check_entry(const Entry& e, int* vertical) {
  const std::string what = e.texture + "/" + e.material + " at " + std::to_string(e.u) + "," + std::to_string(e.v) +
                           " " + enclose_mode_name(e.mode);
  std::string lay = grow_and_layer(e.texture, e.material, e.u, e.v, e.layers);
  LayersInput in = read_layers_input(lay);
  Pslg p;
  EncloseMode mode = e.mode;
  try {
    p = enclose(in, mode, lay);
  } catch (const Error& err) {
    // What `make lib` does (crackenclose --fallback extend): counted, and few.
    ASSERT_EQ(mode, EncloseMode::Clockwise) << what << ": " << err.message();
    ++g_fallbacks;
    std::printf("fallback to extend: %s: %s\n", what.c_str(), err.message().c_str());
    mode = EncloseMode::Extend;
    p = enclose(in, mode, lay);
  }
  ++g_entries;
  cells_check::pslg_planar(p, what);
  CellsDoc d = volumize(p, "pslg.json");
  cells_check::cells_tile(d, what);
  cells_check::rings_simple(d, what);  // no pinch left (src/cells/pinch.cpp)
  g_pinches += d.pinches_resolved;
  EXPECT_TRUE(d.layers[0].outside_dangling.empty() || mode != EncloseMode::Clockwise) << what;
  {
    // What crackmesh lofts: the simplified chains.
    const CellsDoc grid = d;
    simplify_chains(d, kDefaultSimplify);
    for (size_t l = 0; l < d.layers.size(); ++l)
      for (size_t c = 0; c < d.chains.size(); ++c) {
        const auto &a = grid.layers[l].chain_points[c], &b = d.layers[l].chain_points[c];
        ASSERT_GE(b.size(), 2u) << what;
        EXPECT_TRUE(a.front() == b.front() && a.back() == b.back()) << what << ": chain " << c << " moved an end";
      }
    cells_check::chains_planar(d, what + " simplified");
    cells_check::cells_tile(d, what + " simplified");
    cells_check::rings_simple(d, what + " simplified");
  }
  LoftedPattern lp = loft_cells(d, "cells.json");
  auto s = cells_check::loft_valid(lp, what);
  // Lofted walls can cross where a layer's cracks move past each other;
  // crackmesh --walls auto then keeps the crossing chains at the route of the
  // layer above (loft_full_depth): the layers must stay planar with the same
  // cells, each changed chain must be its route one layer up, and no volume
  // may cross itself. Where that cannot help, straight walls never cross.
  int crossing = 0;
  for (const auto& v : lp.volumes) crossing += cells::volume_self_intersects(lp.vertices, lp.triangles, v.first, v.count);
  if (crossing > 0) {
    CellsDoc kept = d;
    FullDepthLoft full = loft_full_depth(kept, "cells.json");
    if (full.crossed < 0) {
      ++g_full_depth;
      EXPECT_GT(full.kept, 0u) << what;
      cells_check::chains_planar(kept, what + " routes kept");
      cells_check::cells_tile(kept, what + " routes kept");
      cells_check::rings_simple(kept, what + " routes kept");
      size_t changed = 0;
      for (size_t l = 1; l < d.layers.size(); ++l)
        for (size_t c = 0; c < d.chains.size(); ++c)
          if (!(kept.layers[l].chain_points[c] == d.layers[l].chain_points[c])) {
            ++changed;
            bool from_above = false;
            for (size_t m = 0; m < l; ++m) from_above |= kept.layers[l].chain_points[c] == d.layers[m].chain_points[c];
            EXPECT_TRUE(from_above) << what << ": chain " << c << " layer " << l
                                    << " changed to something else than a route above";
          }
      EXPECT_GT(changed, 0u) << what;
      EXPECT_LE(changed, full.kept) << what;  // a chain layer can be given a route twice
      auto fs = cells_check::loft_valid(full.lp, what + " routes kept");
      for (const auto& v : full.lp.volumes)
        EXPECT_FALSE(cells::volume_self_intersects(full.lp.vertices, full.lp.triangles, v.first, v.count))
            << what << " routes kept: volume " << v.id;
      EXPECT_GT(fs.total, 0) << what;
    } else {
      ++g_straight;
      LoftedPattern st = loft_cells(d, "cells.json", true);
      auto ss = cells_check::loft_valid(st, what + " straight");
      for (const auto& v : st.volumes)
        EXPECT_FALSE(cells::volume_self_intersects(st.vertices, st.triangles, v.first, v.count)) << what << " straight";
      const double enclosed0 = d.layers[0].enclosed_area * st.scale * st.scale;
      EXPECT_NEAR(ss.total, enclosed0 * d.depth, 1e-9 * ss.total) << what << " straight";
    }
  }
  EXPECT_GT(d.cells.size(), mode == EncloseMode::Rect ? 0u : 1u) << what;
  if (cells_check::outer_walls_vertical(d)) {
    ++*vertical;
    const double enclosed = d.layers[0].enclosed_area * lp.scale * lp.scale;
    EXPECT_NEAR(s.total, enclosed * d.depth, 1e-9 * s.total) << what;
  } else {
    // Sloped outer walls: the volume lies between the smallest and largest
    // layer area times the depth.
    double lo = 1e300, hi = 0;
    for (const CellsLayer& L : d.layers) lo = std::min(lo, L.enclosed_area), hi = std::max(hi, L.enclosed_area);
    const double k = lp.scale * lp.scale * d.depth;
    EXPECT_GE(s.total, lo * k * (1 - 1e-9)) << what;
    EXPECT_LE(s.total, hi * k * (1 + 1e-9)) << what;
  }
  if (mode == EncloseMode::Rect || mode == EncloseMode::Extend) {
    EXPECT_EQ(d.layers[0].enclosed_area, (in.w - 1.0) * (in.h - 1.0)) << what;
  }
}
}  // namespace

// Every bundled texture at the centre and one quadrant centre (report §4.4.1), glass, clockwise.
TEST(LibraryEntries, EveryTextureClockwise) {
  g_fallbacks = 0;
  int vertical = 0, n = 0;
  for (const char* t : {"fig35", "radial", "flat2", "plate", "glassy", "bowl", "fbm", "wood", "fbm16"})
    for (auto uv : {std::array<double, 2>{0.5, 0.5}, std::array<double, 2>{0.25, 0.75}}) {
      check_entry({t, "glass", uv[0], uv[1], EncloseMode::Clockwise}, &vertical);
      ++n;
    }
  std::printf("%d of %d entries have vertical outer walls, %d fell back to extend, %d lofted every layer by keeping "
              "crossing chains at the route above, %d to straight walls, %d pinches resolved\n",
              vertical, n, g_fallbacks, g_full_depth, g_straight, g_pinches);
  EXPECT_LE(g_fallbacks * 8, n);  // clockwise gives up on few entries
}


// The four other materials, all five impacts, on fig 3.5's texture.
TEST(LibraryEntries, MaterialsAndImpactsOnFig35) {
  g_fallbacks = 0;
  int vertical = 0;
  for (const char* m : {"ceramic", "stone", "wood"})
    for (auto uv : {std::array<double, 2>{0.5, 0.5}, std::array<double, 2>{0.25, 0.25}, std::array<double, 2>{0.75, 0.25},
                    std::array<double, 2>{0.25, 0.75}, std::array<double, 2>{0.75, 0.75}})
      check_entry({"fig35", m, uv[0], uv[1], EncloseMode::Clockwise}, &vertical);
  EXPECT_LE(g_fallbacks * 8, 15);
}

// The other two modes, and one-layer patterns (straight walls).
TEST(LibraryEntries, RectExtendAndOneLayer) {
  int vertical = 0;
  for (const char* t : {"fig35", "radial", "wood"}) {
    check_entry({t, "glass", 0.5, 0.5, EncloseMode::Rect}, &vertical);
    check_entry({t, "glass", 0.75, 0.25, EncloseMode::Extend}, &vertical);
    check_entry({t, "glass", 0.5, 0.5, EncloseMode::Clockwise, 1}, &vertical);
  }
  EXPECT_GE(vertical, 6);  // rect and extend always
}

// The library `make lib` ships, built here by its own rules (mk/library.mk,
// debug pictures off): every entry is a valid pattern whose walls are within
// crackmesh's default wall budget (stats.wall_triangles_unique: each wall
// once, as the fracture cuts them), crackgen's entries too; and at least 95%
// of crackmesh's entries loft through every layer (issue 17), each other one
// saying why.
TEST(LibraryEntries, ShippedLibraryIsLean) {
  fs::path out = scratch() / "shipped";
  std::string cmd = "make --no-print-directory -s -j2 -C " + std::string(CRACKKIT_SOURCE_DIR) +
                    " -f mk/pipeline.mk BIN=" + std::string(CRACKKIT_BIN_DIR) + " OUT=" + out.string() +
                    " LIB_DEBUG_PNG=0 library >/dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  Library lib = read_library((out / "lib" / "library.json").string());
  ASSERT_GE(lib.entries.size(), 75u);
  std::vector<long long> walls;
  int generated = 0, lofted = 0, full_depth = 0;
  for (const LibraryEntry& e : lib.entries) {
    Json j = parse_json(read_file(e.pattern), e.pattern);
    const long long w = j["stats"]["wall_triangles"].get<long long>();
    const long long unique = j["stats"]["wall_triangles_unique"].get<long long>();
    EXPECT_LE(unique, static_cast<long long>(kDefaultWallBudget)) << e.pattern;
    // Layer k is routed on mip level k at most, and simplified at 2^k times the tolerance
    // (crackmesh's entries; crackgen's, LIB_GEN, simplify no grid paths).
    const std::string generator = j["generator"].get<std::string>();
    if (generator.rfind("crackgen ", 0) == 0) {
      ++generated;
    } else {
      const double deepest = std::ldexp(1.0, static_cast<int>(j["layer_depths"].size()) - 1);
      EXPECT_LE(j["simplify"]["max_deviation"].get<double>(), j["simplify"]["tolerance"].get<double>() * deepest)
          << e.pattern;
      ++lofted;
      if (j["walls"] == "loft" && j["walls_layers"].get<size_t>() == j["layer_depths"].size()) ++full_depth;
      else EXPECT_TRUE(j.contains("walls_reason")) << e.pattern;
    }
    walls.push_back(unique);
    Pattern p = read_pattern(e.pattern);
    EXPECT_EQ(p.wall_triangles, w) << e.pattern;
    for (const PatternVolume& v : p.volumes) EXPECT_TRUE(is_closed_manifold(v.mesh)) << e.pattern << " volume " << v.id;
  }
  EXPECT_EQ(generated, 3) << "crackgen's entries (mk/library.mk LIB_GEN)";
  EXPECT_GE(full_depth * 100, lofted * 95) << full_depth << " of " << lofted << " entries loft through every layer";
  std::printf("%d of %d crackmesh entries loft through every layer\n", full_depth, lofted);
  std::sort(walls.begin(), walls.end());
  std::printf("%zu entries: distinct wall triangles min %lld, median %lld, max %lld\n", walls.size(), walls.front(),
              walls[walls.size() / 2], walls.back());
  fs::remove_all(out);
}
