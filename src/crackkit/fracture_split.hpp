// Internal to the fracture component: the geometric kernels that need CGAL
// (src/fracture/split_cgal.cpp, resolve_solid.cpp), behind plain types so
// only those files pay CGAL's compile time. Positions only; attributes are the caller's business,
// recovered through `src` (which input triangle each output triangle lies in).
#pragma once
#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "crackkit/vec.hpp"

namespace crackkit {
enum class SolidRule;  // crackkit/fracture.hpp
}

namespace crackkit::fracture_detail {

struct GeoMesh {
  std::vector<Vec3> points;
  std::vector<std::array<uint32_t, 3>> tris;
};

struct SplitVolume {
  GeoMesh mesh;             // closed, outward oriented, no self-intersection
  bool keep_inside = true;  // true: target ∩ volume; false: target − volume (the pattern's hull)
};

struct SplitPart {
  int volume = 0;   // index into the volumes given
  GeoMesh mesh;     // welded by exact coordinates
  // Per triangle: >= 0: the target triangle it lies in; < 0: -(1 + f) with f
  // the triangle of volumes[volume].mesh it lies in (a cap; for a
  // keep_inside=false volume the cap is flipped).
  std::vector<int> src;
  // Per triangle with src >= 0, when not empty: the target triangle each
  // corner lies in (a facet's triangle spans several; its src is one of them).
  std::vector<std::array<int, 3>> corner_src;
  size_t cap_triangles = 0;
};

struct SplitTimings {
  double select = 0, build = 0, corefine = 0, classify = 0, assemble = 0;
};

// For each volume, the part of the target it keeps (inside or outside), closed
// by caps when `caps` (the volume's faces inside the target). Empty parts are
// omitted. Only target triangles whose bounding box meets the volume's take
// part in its corefinement (CGAL PMP::corefine, exact predicates); the others
// are classified wholesale (outside it). Throws Error(BadInput) on
// self-intersections met near a cut or a target CGAL cannot represent.
// `target_closed` says whether a volume's faces can be classified by
// point-in-target tests (caps need it).
std::vector<SplitPart> split_by_volumes(const GeoMesh& target, bool target_closed, bool caps,
                                        const std::vector<SplitVolume>& volumes, SplitTimings* timings = nullptr);

// ---------------------------------------------------------------------------
// The one-pass split (split.cpp): the target cut once against the pattern's
// walls, each shared wall taken once.

// Planar polygons made of a mesh's triangles, each a disk with every corner
// on its boundary, cut as one polygon: a crack line crossing an edge inside a
// facet gets no vertex there.
struct Facets {
  struct Facet {
    std::vector<uint32_t> loop;  // boundary, counter-clockwise about the normal (point ids)
    std::vector<uint32_t> tris;  // its triangles, ascending
  };
  std::vector<Facet> list;
  std::vector<uint32_t> of;  // per triangle: its facet (UINT32_MAX: none)
  // Per triangle edge k (corner k -> k+1): its index in the facet's loop, or
  // -1 when the edge is inside the facet.
  std::vector<std::array<int32_t, 3>> slot;
};
// The pattern's walls: every distinct triangle of the placed volumes once.
struct Walls {
  GeoMesh mesh;  // oriented outward from cells[t][0]
  // Per triangle: {the cell behind it, the cell in front of it}; -1 = outside
  // every cell (the triangle is on the pattern's hull).
  std::vector<std::array<int, 2>> cells;
  int cell_count = 0;
  // Planar facets (find_facets): edge-connected wall triangles that are
  // coplanar in the pattern's own coordinates, have the same cells on each
  // side and form a disk. A crack wall is a vertical extrusion there, so each
  // of its quads is one facet.
  std::shared_ptr<const Facets> facets;  // shared by every placement of one pattern
};
// Sets walls.facets, for walls still in pattern space (where coplanarity is
// decided, exactly).
void find_facets(Walls& walls);
// Whether two target triangles on one edge (t's corner k -> k + 1 is u's
// corner j + 1 -> j) carry one attribute field across it, so that where they
// are coplanar and a crack crosses the edge they may be cut as one polygon.
using JoinTest = std::function<bool(uint32_t t, int k, uint32_t u, int j)>;

// Thrown by split_by_walls when the placed pattern is not in general position
// with the target (an exact predicate is zero: a vertex on a wall's plane, an
// edge through a wall's edge), or when a new vertex rounds onto another one.
// The caller moves the pattern by a tiny amount and cuts again.
struct NotGeneralPosition {
  std::string what;
};

struct SplitCounts {
  size_t pairs = 0;        // target x wall triangle pairs whose boxes meet
  size_t segments = 0;     // target ∩ wall segments
  size_t new_points = 0;   // crossing points
  size_t cut_target = 0;   // target triangles re-triangulated
  size_t target_facets = 0;  // the polygons they form (a facet: coplanar triangles cut as one)
  size_t cut_walls = 0;    // wall triangles re-triangulated (caps)
};

struct OnePassTimings {
  double select = 0;       // boxes, pairs
  double intersect = 0;    // exact predicates, crossing points, segments
  double triangulate = 0;  // constrained Delaunay of every cut triangle
  double label = 0;        // cells of untouched triangles and walls
  double assemble = 0;     // parts
};

// Parts as split_by_volumes gives them: part.volume = the cell (0 ..
// cell_count - 1) or cell_count for the target outside every cell; caps
// (src < 0, -(1 + wall triangle)) where `caps` and the target is closed.
// Exact: every decision is an exact orientation predicate on the input
// doubles (CGAL's filtered Epick predicates); only the crossing points
// themselves are rounded. Throws NotGeneralPosition (see above).
// `joins` (null: never): cut target triangles that are coplanar (exactly),
// share an edge a crack crosses and pass the test are cut as one polygon (a
// facet; corner_src says which triangle each corner lies in).
// `threads`: workers for the re-triangulation (0: one per hardware thread);
// the result is the same whatever the number.
std::vector<SplitPart> split_by_walls(const GeoMesh& target, bool target_closed, bool caps, const Walls& walls,
                                      const JoinTest& joins, unsigned threads = 1,
                                      OnePassTimings* timings = nullptr,
                                      SplitCounts* counts = nullptr);

// Whether the target intersects itself: CGAL PMP::does_self_intersect's
// answer (the same pair tests; a degenerate triangle counts), found through a
// uniform grid rather than its box_intersection_d, over `threads` workers
// (0: one per hardware thread). Checked on every closed target before it is
// cut (self_intersect.cpp).
bool self_intersects(const GeoMesh& target, unsigned threads = 1);
// CGAL's own PMP::does_self_intersect, the oracle of the tests.
bool self_intersects_cgal(const GeoMesh& target);
// Resolves the target's self-intersections by `rule` (resolve_solid.cpp;
// by default as CGAL's experimental autorefinement does: every intersection
// made an edge, the patches inside the solid removed, the rest stitched), so
// `out` bounds the solid the target encloses (overlapping parts: their
// union). `source`: per triangle of `out`, the target triangle it lies in.
// False when the rule gives up. The new points are rounded to doubles and
// points within 1e-9 of the diagonal snapped together, so `out` may hold
// repeated or facing triangles and must be repaired and checked again.
bool resolve_self_intersections(const GeoMesh& target, GeoMesh& out, std::vector<int>& source, SolidRule rule);

// Naive baseline (bench, cross-check): corefine_and_compute_intersection of the
// whole target with each volume (keep_inside) or corefine_and_compute_difference
// (keep_inside=false). Returns each result's volume.
std::vector<double> naive_boolean_volumes(const GeoMesh& target, const std::vector<SplitVolume>& volumes);

}  // namespace crackkit::fracture_detail
