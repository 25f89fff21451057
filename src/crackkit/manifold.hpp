// How a triangle mesh looks to an engine or tool that welds vertices by their
// coordinates (physics cooking, Blender's merge by distance, another boolean):
// the check behind every piece's `closed` (docs/fracture.md, "Closed by
// position").
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "crackkit/vec.hpp"

namespace crackkit {

// How the triangles of an indexed mesh use its edges (vertex ids as given).
struct EdgeUse {
  size_t collapsed = 0;           // triangles with a corner twice
  size_t extra_directed = 0;      // sum over directed edges of (uses - 1)
  size_t boundary_edges = 0;      // undirected edges used once
  size_t overused_edges = 0;      // used more than twice
  size_t misoriented_edges = 0;   // a direction used more than once
  size_t duplicate_triangles = 0; // the same three vertices twice
};
// Linear time: directed edges bucketed by their first vertex.
// `duplicates` false: duplicate_triangles is not counted (left 0), which
// saves a pass where only the edges matter.
EdgeUse edge_use(size_t vertex_count, const std::vector<std::array<uint32_t, 3>>& triangles, bool duplicates = true);

struct PositionTopology {
  size_t vertices = 0;            // distinct positions
  size_t boundary_edges = 0;      // undirected edges used once
  size_t overused_edges = 0;      // used more than twice
  size_t misoriented_edges = 0;   // a directed edge used more than once
  size_t zero_area = 0;           // triangles whose welded corners are collinear (or coincide)
  size_t duplicate_triangles = 0; // the same three positions twice
  // A closed, consistently oriented 2-manifold.
  bool closed() const { return boundary_edges == 0 && open_clean(); }
  // An oriented 2-manifold, possibly with a border.
  bool open_clean() const { return overused_edges == 0 && misoriented_edges == 0 && zero_area == 0 && duplicate_triangles == 0; }
};

// Welds positions by their exact coordinates (-0 = +0): remap[i] is the index
// of positions[i] among `unique`, in order of first appearance. Linear time.
void weld_by_position(const std::vector<Vec3>& positions, std::vector<uint32_t>& remap, std::vector<Vec3>& unique);

// Welds `positions` by exact coordinates and counts the defects above. With
// `as_float`, the coordinates are first taken relative to `origin` and
// rounded to float, as a glTF writer stores a piece re-centred at `origin`.
PositionTopology topology_by_position(const std::vector<Vec3>& positions,
                                      const std::vector<std::array<uint32_t, 3>>& triangles, bool as_float = false,
                                      Vec3 origin = {});

}  // namespace crackkit
