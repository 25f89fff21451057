// Topology-preserving simplification of the crack chains of a cells document
// (src/cells/simplify.cpp), run by crackmesh before it builds walls: grid
// paths are staircases of node steps, and every step would otherwise become
// wall triangles that the fracture has to cut.
#pragma once
#include <cstddef>

#include "crackkit/volumize.hpp"

namespace crackkit {

struct SimplifyStats {
  double tolerance = 0;        // grid units (the CELLS file's units)
  size_t points_before = 0;    // chain points over all layers (each chain's ends included)
  size_t points_after = 0;
  size_t refused = 0;          // shortcuts within tolerance refused because they would change the topology
  double max_deviation = 0;    // largest distance of a removed point from the segment that replaced it (<= tolerance x 2^mip)
};

// Simplifies every chain of every layer of d in place, Douglas-Peucker style,
// with `tolerance` in the CELLS file's units (grid units) for the surface
// layer; 0 leaves d as it is. A chain's two end points (junctions, tips, border points) never move
// and no point is moved, only removed. A shortcut is taken only when it
// keeps the layer's planar graph isotopic to the original one: it touches no
// other edge of that layer (except at its own ends, never along it), and the
// region between it and the points it replaces holds no other vertex (exact
// predicates). Hence every layer keeps its cells, each cell's ring is still
// the same chain sides, and the layers still loft. A chain with the same
// points in several layers is simplified once for all of them (shortcuts
// valid in each), so walls that were vertical stay vertical. A layer routed
// on mip level k (CellsLayer::mip) is simplified with tolerance x 2^k: its
// route followed a texture that much coarser (a shared chain: the finest of
// its layers' tolerances). Cell areas,
// centroids and enclosed areas are recomputed (exact areas, rounded once).
SimplifyStats simplify_chains(CellsDoc& d, double tolerance);

}  // namespace crackkit
