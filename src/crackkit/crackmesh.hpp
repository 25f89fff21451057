// crackmesh: every cell lofted through the layers into one closed crack
// volume (docs/formats.md, "Contracts between stages"), written as a pattern OBJ (one `o volume_<id>` per
// volume, pattern space) plus PATTERN.json; and the crack library
// (library.json) over many patterns. Formats: docs/format-cells.md.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "crackkit/error.hpp"
#include "crackkit/json.hpp"
#include "crackkit/pattern.hpp"
#include "crackkit/roughness.hpp"
#include "crackkit/simplify.hpp"
#include "crackkit/vec.hpp"
#include "crackkit/volumize.hpp"

namespace crackkit {

// The lofted pattern in memory, in pattern space (impact at the origin,
// x along the grid's columns, y = -rows, surface z = 0, depth along -z, one
// unit = the grid's width: W - 1 node steps).
struct LoftedPattern {
  std::vector<Vec3> vertices;  // shared: a wall vertex appears once, however many volumes use it
  std::vector<std::array<uint32_t, 3>> triangles;  // volume by volume, outward
  struct Volume {
    int id = 0;
    size_t first = 0, count = 0;  // triangle range
    double volume = 0;
    Vec3 centroid;
    double top_area = 0;  // area of its end cap at the surface (pattern units^2)
    std::vector<int> neighbours;
    bool outside = false;
  };
  std::vector<Volume> volumes;
  std::vector<double> level_z;  // z of each ring level lofted through (surface first)
  std::vector<size_t> level_layer;  // the layer whose chains each level shows
  // Where each triangle came from: its chain (-1: an end cap) and, for a
  // wall, its level pair l (between level_z[l] and level_z[l + 1]).
  std::vector<int32_t> triangle_chain;
  std::vector<uint32_t> triangle_level;
  double scale = 1;             // pattern units per grid unit (1 / (W - 1))
  // Triangles in the OBJ: walls (counted in every volume that uses them, as
  // the OBJ writes them), caps; and walls counted once however many volumes
  // share them (what a cut against the pattern's walls meets).
  size_t wall_triangles = 0, cap_triangles = 0, unique_wall_triangles = 0;
};

// A volume's volume and centroid from its triangles (divergence theorem,
// about a corner of its own: less cancellation than about the origin).
void measure_volume(const LoftedPattern& p, LoftedPattern::Volume& v);

// Grid (PSLG) space -> pattern space, as crackmesh applies it.
Vec2 to_pattern_xy(const CellsDoc& d, Vec2 grid);

// Lofts every cell. Walls: for each chain and each pair of consecutive
// levels, a triangle strip stitched between the chain's two polylines by
// normalised arc length (no point added), computed once per chain so the
// two volumes on either side use the same vertices and the same triangles
// in opposite orientation. Ends: the cell's ring (with holes) at the top and
// bottom levels, triangulated by CGAL constrained Delaunay. Throws
// Error(BadInput) naming `file` for cells it cannot close.
// straight: extrude layer 0's cells straight down through the slab instead
// (prisms: never self-intersecting; see docs/crackmesh.md on lofted walls).
LoftedPattern loft_cells(const CellsDoc& d, const std::string& file, bool straight = false);

// Lofts every cell through every layer, and where a lofted volume intersects
// itself, keeps each chain whose wall takes part at its route one layer up in
// the deeper layer of the crossing (a vertical wall between the two), when
// that keeps the deeper layer's cells (src/cells/full_depth.cpp); repeated
// until no volume crosses itself or no such swap is left. d's layers change.
struct FullDepthLoft {
  LoftedPattern lp;
  size_t kept = 0;   // chain layers given the route of the layer above
  int crossed = -1;  // a volume that still intersects itself, -1 when none
};
FullDepthLoft loft_full_depth(CellsDoc& d, const std::string& file);

inline constexpr double kDefaultSimplify = 1.5;
inline constexpr size_t kDefaultWallBudget = 1500;

// crackmesh's stage without files: the cells' chains simplified (crackkit/
// simplify.hpp), every cell lofted, and what is kept when a lofted volume
// crosses itself or the walls exceed the budget (docs/crackmesh.md).
struct MeshParams {
  // auto: loft, and where a lofted volume intersects itself loft through
  // fewer layers (straight below), else straight walls; loft: always loft;
  // straight: extrude layer 0.
  std::string walls = "auto";
  double simplify = kDefaultSimplify;       // grid units; 0 = none
  size_t wall_budget = kDefaultWallBudget;  // 0 = none: coarser tolerances (up to 4x) while over it
  // Relief on the shared walls of the pattern kept (crackkit/roughness.hpp),
  // within the wall budget; amplitude 0 = flat walls.
  Roughness roughness{kDefaultRoughness, kDefaultRoughnessScale, 1};
};
struct MeshedPattern {
  LoftedPattern lp;
  std::string walls;            // "loft" or "straight"
  size_t lofted_layers = 1;     // layers the walls loft through
  size_t routes_kept = 0;       // chain layers lofted straight down from the layer above (FullDepthLoft::kept)
  std::string reason;           // why fewer than all ("" when all)
  std::string warning;          // the same for a user (the tool prints it)
  std::string budget_warning;   // "" or: still over the wall budget at the coarsest tolerance
  SimplifyStats simp;
  RoughnessStats rough;
};
// Throws Error (BadInput naming `file`, Usage for bad parameters).
MeshedPattern mesh_pattern(const CellsDoc& d, const std::string& file, const MeshParams& params);
// The pattern in memory, as read_pattern would read it back from the files
// crackmesh writes (the same numbers: the OBJ keeps every bit), `path` and
// `obj` empty.
Pattern pattern_of(const MeshedPattern& m, const CellsDoc& d);

struct MeshOptions {
  std::vector<std::string> inputs;  // CELLS.json, or (with library) PATTERN.json files
  std::string output;               // PATTERN.obj, or library.json
  std::string json;                 // PATTERN.json ("" = output with .json)
  std::string debug_png;
  bool library = false;
  // auto: loft, and fall back to straight walls (with a warning) when a
  // lofted volume intersects itself; loft: always loft; straight: extrude layer 0.
  std::string walls = "auto";
  // Chain simplification tolerance, grid units (crackkit/simplify.hpp); 0 = none.
  // The default was measured on the shipped library (docs/crackmesh.md).
  double simplify = kDefaultSimplify;
  // Most wall triangles (as the OBJ counts them) a pattern may have before
  // coarser tolerances are tried; 0 = no budget.
  size_t wall_budget = kDefaultWallBudget;
  Roughness roughness{kDefaultRoughness, kDefaultRoughnessScale, 1};  // amplitude 0 = off
};
void run_crackmesh(const MeshOptions& o, const WarningSink& warn);

// OBJ bytes of a lofted pattern (deterministic; shortest round-trip numbers).
std::string pattern_obj_bytes(const LoftedPattern& p, const std::vector<std::string>& header);

// The pattern's output paths, as crackmesh and crackgen check them: the OBJ
// must be a file named .obj; PATTERN.json defaults to its name with .json and
// may not be the OBJ. Returns PATTERN.json's path; throws Error(Usage).
std::string pattern_json_path(const std::string& obj, const std::string& json);
// Refuses (Error(Usage)) to overwrite an existing side file that is not a crackkit.pattern.
void check_pattern_side_file(const std::string& json_path);
// `path` relative to PATTERN.json's folder, as PATTERN.json names files.
std::string pattern_relative(const std::string& json_path, const std::string& path);
// Writes the pattern OBJ and PATTERN.json (docs/format-cells.md): `pj` holds
// the stage's own fields (header, texture, material, depth, layer_depths, ...);
// obj, obj_sha256, extent, volumes, total_volume and stats are added from lp.
// The OBJ first, PATTERN.json last, both atomically; the OBJ is removed when
// PATTERN.json cannot be written.
void write_pattern(const LoftedPattern& lp, Json pj, const std::vector<std::string>& header, const std::string& obj_path,
                   const std::string& json_path);

// library.json over the given PATTERN.json files: entries sorted by texture,
// material, impact v then u; paths relative to library.json's folder. Each
// pattern is read (read_pattern) and must be valid.
Json library_json(const std::string& library_path, const std::vector<std::string>& patterns);

// An exploded view of the volumes (each pushed away from the pattern's
// centre), flat shaded: what --debug-png draws.
void draw_pattern_png(const LoftedPattern& p, const std::string& path, double explode = 0.35);

}  // namespace crackkit
