// The geometry kernels of the cells component, behind a CGAL-free interface so
// CGAL stays in two translation units: src/cells/arrangement.cpp (2D
// arrangement, exact predicates, exact areas) and src/cells/cdt.cpp
// (constrained Delaunay triangulation of polygons with holes).
#pragma once
#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "crackkit/vec.hpp"

namespace crackkit::cells {

// A planar map: the CGAL 2D arrangement (exact predicates and constructions)
// of a set of segments, copied out into plain arrays. Halfedge h and h ^ 1 are
// twins; halfedges of a CCB have their face on the left (math orientation,
// x right, y up, whatever the caller's y means); bounded faces' outer CCBs run
// counter-clockwise, holes clockwise.
struct PlanarMap {
  struct Half {
    int from = -1, to = -1;  // vertex indices
    int next = -1;           // next halfedge along the same CCB
    int face = -1;
  };
  std::vector<Vec2> points;       // vertex positions (each is an input point: crossings are refused)
  std::vector<int> point_input;   // the input point index of each vertex (smallest if duplicated)
  std::vector<Half> half;         // 2 per edge
  std::vector<std::vector<int>> edge_inputs;  // per edge (h / 2): input segments it lies on, ascending
  struct Face {
    bool unbounded = false;
    int outer = -1;          // a halfedge of the outer CCB (-1 for the unbounded face)
    std::vector<int> inner;  // a halfedge of each inner CCB (holes, or the whole graph for the unbounded face)
  };
  std::vector<Face> faces;
  int degree(int v) const;  // number of edges at vertex v
};

// Why a set of segments is not a planar straight-line graph.
struct Crossing {
  int seg_a = -1, seg_b = -1;  // two input segments that cross ...
  Vec2 at;                     // ... at this point (rounded), interior to both
};

// Builds the arrangement of segs (pairs of indices into pts; no zero-length
// segment: the caller checks). Overlapping collinear segments merge, an end
// lying inside another segment splits it (T-junction). Returns the first
// proper crossing instead of a map when two segments cross away from their
// end points.
std::optional<Crossing> build_planar_map(const std::vector<Vec2>& pts, const std::vector<std::array<int, 2>>& segs,
                                         PlanarMap& out);

// A strict PSLG check for what crackenclose writes: no crossing, no overlap,
// no end point inside another segment. Returns "" or the first problem, naming
// the two segments by index.
std::string check_strict_pslg(const std::vector<Vec2>& pts, const std::vector<std::array<int, 2>>& segs);

// Exact signed area (shoelace in exact arithmetic, rounded once) of a closed
// loop, and of a set of loops summed (holes negative when clockwise).
double exact_loop_area(const std::vector<Vec2>& loop);
double exact_loops_area(const std::vector<std::vector<Vec2>>& loops);

// Exact orientation of (a, b, c): +1 left turn, -1 right turn, 0 collinear.
int orientation(Vec2 a, Vec2 b, Vec2 c);
// Exact: do closed segments ab and cd have any point in common?
bool segments_intersect(Vec2 a, Vec2 b, Vec2 c, Vec2 d);
// Does edge uw get in the way of edge ab of the same planar graph? Any common
// point counts except a shared end point where the two only meet there.
bool edges_conflict(Vec2 a, Vec2 b, Vec2 u, Vec2 w);
// Winding number of the closed loop loop[0..n) around q (Sunday's crossing
// rule, exact orientation).
int winding(const Vec2* loop, size_t n, Vec2 q);

// Constrained Delaunay triangulation (CGAL) of a polygon with holes: loops[0]
// is the outer boundary, the others holes (any orientation); ids[k][i] names
// loops[k][i]. Points repeated across or within loops (pinches) must carry the
// same id. Returns triangles (by id) covering exactly the region inside the
// outer loop and outside the holes, counter-clockwise in (x, y). Throws
// std::runtime_error when constraints intersect (a self-crossing polygon).
std::vector<std::array<int, 3>> triangulate_polygon(const std::vector<std::vector<Vec2>>& loops,
                                                    const std::vector<std::vector<int>>& ids);

// Does the closed volume made of tris[first, first + count) intersect itself
// (CGAL Polygon_mesh_processing, src/cells/selfx.cpp)?
bool volume_self_intersects(const std::vector<Vec3>& vertices, const std::vector<std::array<uint32_t, 3>>& tris,
                            size_t first, size_t count);
// The pairs of its triangles (indices into tris, sorted) that intersect
// other than at a shared edge or vertex.
std::vector<std::pair<size_t, size_t>> volume_self_intersections(const std::vector<Vec3>& vertices,
                                                                 const std::vector<std::array<uint32_t, 3>>& tris,
                                                                 size_t first, size_t count);

}  // namespace crackkit::cells
