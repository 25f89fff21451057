// Repair on read (src/core/mesh_repair.cpp): what artists' and exporters'
// meshes commonly get wrong, fixed before fracture sees them, each fix
// reported. A mesh that needs none comes back unchanged, bit for bit.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "crackkit/json.hpp"
#include "crackkit/mesh.hpp"

namespace crackkit {

struct RepairOptions {
  // Border vertices (on an edge only one triangle uses) within this distance,
  // relative to the bounding box's diagonal, of another border vertex are
  // welded to it: the unwelded seams of exported parts. 0: exact welding only.
  double weld_tolerance = 1e-6;
};

// One kind of fix and how often it was made.
struct RepairFix {
  std::string kind;   // weld_near, collapsed, duplicate, double_sided, orient, outward, cavity, not_orientable,
                      // zero_area, zero_area_kept
  size_t count = 0;
  std::string what;   // one line for a warning
};

struct RepairReport {
  std::vector<RepairFix> fixes;
  bool changed() const { return !fixes.empty(); }
  Json to_json() const;  // [{"kind", "count", "what"}...] for the manifest
};

// In order, on the mesh welded by its exact positions:
//  1. border vertices within the tolerance of an earlier border vertex take
//     its position (seams welded);
//  2. triangles with a corner twice (after 1) are dropped, and repeated
//     triangles: a copy the same way round is dropped, a pair facing
//     opposite ways (a double-sided sheet, the face two parts share) is
//     dropped whole;
//  3. each edge-connected component is oriented consistently, from its
//     lowest triangle, across edges two triangles share (a component that
//     cannot be, a Moebius band, is reported and left);
//  4. each closed component faces outward, or inward when it lies inside an
//     odd number of other closed components (a cavity), by its signed volume
//     and ray parity against the others;
//  5. each zero-area triangle with three distinct corners (a needle or cap:
//     the corners on one line) is removed by flipping its long edge (the
//     neighbour across it split at the middle corner, the same surface), or
//     dropped when that edge is on the border (mesh_repair_caps.cpp).
// A flipped triangle keeps its corner normals where they agree with its new
// winding and gets its own corners, normals negated, where they do not.
// In place; `mesh` is not touched when nothing needs fixing (a closed,
// outward, consistent one-piece solid is recognised in linear time).
void repair_mesh(Mesh& mesh, const RepairOptions& options, RepairReport& report);

}  // namespace crackkit
