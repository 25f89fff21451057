// crackvolumize: the cells (faces) of each layer's PSLG, every one, from an
// exact CGAL 2D arrangement (docs/formats.md, "Contracts between stages"),
// with the same cell ids in every layer so crackmesh can loft them. Format crackkit.cells: docs/format-cells.md.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "crackkit/json.hpp"
#include "crackkit/pslg.hpp"
#include "crackkit/vec.hpp"

namespace crackkit {

// A chain: a maximal run of arrangement edges through vertices of degree 2
// that carry the same PSLG chain (or, with no chains given, the same PSLG
// edge). Its direction follows the PSLG edges it came from.
struct CellChain {
  int id = 0;
  int label = -1;             // PSLG chain id, or -1
  std::array<int, 2> edge{};  // with no PSLG chain: the vertex pair (a < b) of its PSLG edge
  int ordinal = 0;            // among chains of the same label, in order along it
  std::string kind;           // from the PSLG chain table ("" when none)
  int crack = -1;
};

// One side of a chain: the chain walked forward (+1) or backward (-1).
struct ChainSide {
  int chain = 0;
  int dir = 1;
  friend bool operator==(ChainSide a, ChainSide b) { return a.chain == b.chain && a.dir == b.dir; }
  friend bool operator<(ChainSide a, ChainSide b) {
    return a.chain != b.chain ? a.chain < b.chain : a.dir < b.dir;
  }
};

// A cell's boundary is the same sequence of chain sides in every layer: the
// outer ring counter-clockwise in (x, y) (math orientation: the cell on the
// left), each hole clockwise; `across[i]` is the cell on the other side of
// ring element i, or -1 for the outside.
struct CellRing {
  std::vector<ChainSide> sides;
  std::vector<int> across;
};

struct Cell {
  int id = 0;
  CellRing outer;
  std::vector<CellRing> holes;
  std::vector<int> dangling;    // chains that end inside the cell (both sides in it)
  std::vector<int> neighbours;  // ascending, without -1
  bool outside = false;         // some side borders the outside
};

struct CellsLayer {
  int index = 0;
  double depth = 0;
  int mip = -1;
  std::vector<std::vector<Vec2>> chain_points;  // per chain id, in the chain's direction
  std::vector<double> area;                     // per cell: exact area, rounded once
  std::vector<Vec2> centroid;                   // per cell
  double enclosed_area = 0;                     // area inside the graph's outer boundary (exact, rounded once)
  std::vector<int> outside_dangling;            // chains with the outside on both sides (not part of any cell)
};

struct CellsDoc {
  Json info = Json::object();  // pass-through from the PSLG ("pattern")
  bool has_grid = false;
  int grid_w = 0, grid_h = 0;
  Vec2 impact;
  double depth = 0;
  std::vector<CellChain> chains;
  std::vector<Cell> cells;
  std::vector<CellsLayer> layers;
  int pinches_resolved = 0;  // see resolve_pinches (not written: stats.pinches in CELLS.json)
};

// Points of a ring in one layer (the chains' points, each chain's last point
// left out as the next one starts there).
std::vector<Vec2> ring_points(const CellsLayer& L, const CellRing& r);

// Resolves every pinch of p in place: where a bounded face meets a vertex in
// two or more wedges (a hole touching its ring, two holes touching), the
// wedges are moved a small step apart and joined to the vertex by new
// "pinch" chains, so every cell lofts into a 2-manifold volume
// (src/cells/pinch.cpp). Same graph in every layer, same new chains. Returns
// how many pinches it resolved.
int resolve_pinches(Pslg& p);

// The cells of every layer (after resolve_pinches on a copy of p). `file` names the input in messages. Throws
// Error(BadInput): crossing edges (naming both and the point), a layer that
// encloses nothing, layers whose cells differ.
CellsDoc volumize(const Pslg& p, const std::string& file);

Json cells_to_json(const CellsDoc& d, const Json& extra);
CellsDoc cells_from_json(const Json& j, const std::string& file);
CellsDoc read_cells(const std::string& path);

struct VolumizeOptions {
  std::string input, output, debug_png;
};
void run_crackvolumize(const VolumizeOptions& o);

// --debug-png: the cells of each layer filled in distinct colours, one panel a layer.
void draw_cells_png(const CellsDoc& d, const std::string& path);

}  // namespace crackkit
