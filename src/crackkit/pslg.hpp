// crackkit.pslg: the planar straight-line graphs crackenclose writes and
// crackvolumize reads, one per layer (docs/format-cells.md). A hand-written
// or foreign PSLG needs only `layers: [{vertices, edges}]`; every other field
// is optional and passed through to the cells and the pattern.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "crackkit/json.hpp"
#include "crackkit/vec.hpp"

namespace crackkit {

// Where a chain of edges came from. Chains are numbered once for the whole
// file: the same chain id in two layers is the same piece of the pattern.
struct PslgChain {
  int id = 0;
  std::string kind;  // "crack", "join", "border", "extension", "disc" (or anything a foreign writer uses)
  int crack = -1;    // crack id for "crack" and "extension"
  int piece = -1;    // which piece of the crack (between topology nodes), join number, border side run...
  int sub = -1;      // extend mode: piece split where an extension meets it
};

struct PslgEdge {
  int a = 0, b = 0;
  int chain = -1;       // -1: none given
  int s0 = -1, s1 = -1; // crack edges: the path node indices it covers in that layer
};

struct PslgLayer {
  int index = 0;
  double depth = 0;  // below the surface, pattern units
  int mip = -1;      // -1: not given
  std::vector<Vec2> vertices;
  std::vector<PslgEdge> edges;
};

struct Pslg {
  // Pass-through description of the pattern (all optional in a hand-written file).
  Json info = Json::object();  // texture, material, grid, impact, impact_uv, crush, mode, ...
  double depth = 0;            // slab depth, pattern units (0: not given)
  bool has_grid = false;
  int grid_w = 0, grid_h = 0;
  Vec2 impact;                 // grid space
  std::vector<PslgChain> chains;
  std::vector<PslgLayer> layers;
};

// Canonical JSON of a PSLG (header written by the caller's tool name).
Json pslg_to_json(const Pslg& p, const std::string& tool, const Json& extra);

// Reads and checks the structure (finite numbers, indices in range, no
// zero-length edge, chain ids known). Geometry (crossings) is checked by the
// stage that builds the arrangement. Throws Error(BadInput) naming the file
// and the JSON path.
Pslg read_pslg(const std::string& path);
Pslg pslg_from_json(const Json& j, const std::string& file);

}  // namespace crackkit
