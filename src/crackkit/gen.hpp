// crackgen: the classic fracture-pattern generators (docs/crackgen.md), each
// writing the same pattern (PATTERN.obj + PATTERN.json, crackkit.pattern,
// docs/format-cells.md) that crackmesh writes, so fracture, crackmesh
// --library and crackview take them unchanged.
//
// Two kinds of pattern, two constructions:
// - voronoi, clustered: true 3D cells, the Voronoi diagram of seed points
//   clipped to the pattern's box, each cell a convex polyhedron built by
//   half-space clipping with CGAL's exact kernel (src/gen/voronoi.cpp);
// - radial, slice, cutout: a planar graph per layer (spokes and rings,
//   slicing lines, the borders of a bitmap's regions), made into cells by
//   crackvolumize's exact arrangement and lofted through the layers by
//   crackmesh's loft (src/gen/planar.cpp): the same contracts by construction.
// Either way every volume is closed and outward, and the volumes tile their
// region with shared walls (neighbours use the same triangles, opposite ways).
#pragma once
#include <string>
#include <vector>

#include "crackkit/crackmesh.hpp"
#include "crackkit/error.hpp"
#include "crackkit/vec.hpp"

namespace crackkit {

// The documented limits of the options (docs/crackgen.md, "Limits").
inline constexpr int kGenMinCells = 2;
inline constexpr int kGenMaxCells3d = 5000;     // voronoi, clustered
inline constexpr int kGenMaxSliceCells = 1024;  // slice
inline constexpr int kGenMaxCutoutPixels = 4096;

// The pattern's box in pattern space: x in [-u, 1 - u], y in [v - 1, v]
// (impact (u, v) in texture coordinates, v down), z in [-depth, 0].
struct GenBox {
  Vec3 lo, hi;
};
GenBox gen_box(Vec2 impact_uv, double depth);

// 3D Voronoi cells of `seeds` clipped to `box` (seeds strictly inside it,
// pairwise distinct). Throws Error(BadInput) naming `what` when a cell comes
// out empty (which exact arithmetic never gives for distinct seeds).
LoftedPattern voronoi_cells(const std::vector<Vec3>& seeds, const GenBox& box, const std::string& what);

// Seeds: `n` uniform points in the box; or clustered around the impact (the
// origin on the surface): a share `uniform` of them uniform, the rest at
// distance radius * t^falloff (t uniform in [0, 1)) in a uniform direction
// below the surface, kept when inside the box.
std::vector<Vec3> uniform_seeds(int n, const GenBox& box, uint64_t seed);
std::vector<Vec3> clustered_seeds(int n, const GenBox& box, double radius, double falloff, double uniform,
                                  uint64_t seed);

struct GenOptions {
  std::string mode;  // voronoi, clustered, radial, slice, cutout
  std::string output, json, debug_png;
  std::string name;              // PATTERN.json "texture" ("" = the mode, cutout: the image's stem)
  std::string material = "generated";
  int cells = 0;                 // 0 = the mode's default
  uint64_t seed = 1;
  double depth = 0;              // 0 = the mode's default
  Vec2 impact{0.5, 0.5};
  int layers = 0;                // 0 = the mode's default (planar modes)
  // clustered
  double radius = 0.3, falloff = 2.0, uniform = 0.1;
  // radial
  int spokes = 10, rings = 4;
  double ring_growth = 1.5, jitter = 0.3;
  // slice
  bool crossed = false;
  double noise = 0, frequency = 3;
  // cutout
  std::string image;
  bool invert = false;
  double threshold = 0.5, simplify = 1.5;
  int min_cell = 16;             // pixels: smaller light regions count as lines
};

// The planar modes, as cells documents ready for crackmesh's loft (pattern
// space through to_pattern_xy). `warnings` gets what was softened (jitter or
// noise reduced so the layers stay planar graphs).
CellsDoc radial_cells(const GenOptions& o, std::vector<std::string>& warnings);
CellsDoc slice_cells(const GenOptions& o, std::vector<std::string>& warnings);
CellsDoc cutout_cells(const GenOptions& o, std::string& image_sha256);

// The whole tool: options checked (exit 2 for values out of range), the
// pattern made, written with crackmesh's writer.
void run_crackgen(const GenOptions& o, const std::vector<std::string>& given, const WarningSink& warn);

}  // namespace crackkit
