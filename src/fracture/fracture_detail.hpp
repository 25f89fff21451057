// Private to src/fracture: what its files share (docs/architecture.md,
// "fracture"). The target's data fracture() keeps between cracks
// (FractureTarget::Data, target.cpp), the pattern's (FracturePattern::Data,
// walls.cpp), a piece under construction (Work: attributes.cpp, pieces.cpp,
// interfaces.cpp, refracture.cpp) and the small helpers on welded geometry.
#pragma once
#include <array>
#include <chrono>
#include <cstdint>
#include <cstring>
#include <future>
#include <map>
#include <memory>
#include <mutex>
#include <numeric>
#include <vector>

#include "crackkit/fracture.hpp"
#include "crackkit/fracture_split.hpp"

namespace crackkit {

// What fracture() needs of a target whatever the pattern and placement.
struct FractureTarget::Data {
  const Mesh* mesh = nullptr;                   // the target, or `valid` when parts were set aside
  fracture_detail::GeoMesh geo;                 // welded by position
  std::vector<std::array<Vec3, 3>> corner_normal;
  bool closed = false;
  Bounds bounds;
  Mesh valid;             // the components that are oriented 2-manifolds (only when some are not)
  Mesh whole;             // the others, kept whole (uncut)
  size_t whole_components = 0, whole_bad_edges = 0;
  // Whether it is closed and intersects itself. Every closed target is
  // checked (a self-intersection away from the cracks still gives pieces
  // whose volumes do not add up to the solid's), on a thread of its own from
  // the moment it is prepared: the cut goes on meanwhile in the core time it
  // leaves idle, and fracture() waits for the answer before it returns. A
  // self-intersecting target is cut as the solid it bounds, resolved by the
  // first fracture that asks (opt.resolve_self_intersections) and kept for
  // the next ones; `resolved` is null when CGAL cannot resolve it.
  std::shared_future<bool> self_intersection_check;
  bool self_intersecting() const { return closed && self_intersection_check.get(); }
  mutable std::once_flag resolving;
  mutable Mesh solid;
  mutable std::shared_ptr<const Data> resolved;
};

struct FracturePattern::Data {
  const Pattern* pattern = nullptr;
  fracture_detail::Walls walls;  // in pattern space
};

namespace fracture_detail {

using Clock = std::chrono::steady_clock;
inline double secs_since(Clock::time_point a) { return std::chrono::duration<double>(Clock::now() - a).count(); }

// A double's bits, -0 as +0 (one position).
inline uint64_t bits(double d) {
  d = d == 0 ? 0.0 : d;
  uint64_t u;
  std::memcpy(&u, &d, 8);
  return u;
}
// Positions hashed by their bits (-0 = +0, as operator== has it).
struct PosHash {
  size_t operator()(const Vec3& p) const {
    uint64_t x = bits(p.x) * 0x9E3779B97F4A7C15ULL;
    x ^= bits(p.y) + 0x7F4A7C159E3779B9ULL + (x << 6) + (x >> 2);
    x ^= bits(p.z) * 0xC2B2AE3D27D4EB4FULL + (x << 6) + (x >> 2);
    return static_cast<size_t>(x ^ (x >> 31));
  }
};
// Disjoint sets of 0..n-1; a union keeps the smaller root, so roots are the
// sets' smallest members whatever the order of the unions.
struct UnionFind {
  std::vector<uint32_t> parent;
  explicit UnionFind(size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  uint32_t find(uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void unite(uint32_t a, uint32_t b) {
    uint32_t x = find(a), y = find(b);
    if (x != y) parent[std::max(x, y)] = std::min(x, y);
  }
};

inline Vec3 tri_normal_raw(Vec3 a, Vec3 b, Vec3 c) { return cross(b - a, c - a); }

inline bool overlap(const Bounds& a, const Bounds& b) {
  for (int k = 0; k < 3; ++k)
    if (a.hi[k] < b.lo[k] || b.hi[k] < a.lo[k]) return false;
  return true;
}

// Pattern-space (world-scaled) planar projection for caps and UV-less targets.
inline Vec2 planar_uv(Vec3 q, Vec3 n) {
  double ax = std::abs(n.x), ay = std::abs(n.y), az = std::abs(n.z);
  if (az >= ax && az >= ay) return {q.x, q.y};
  if (ax >= ay) return {q.y, q.z};
  return {q.x, q.z};
}

// target.cpp
// Welds a mesh's positions (exact equality); triangle order and count kept.
GeoMesh weld(const Mesh& m);
// Edge use on a welded mesh: closed (every edge used once each way),
// open-but-oriented, or broken (an edge used twice the same way or by > 2 faces).
enum class Topo { Closed, Open, NonManifold };
Topo topology(const GeoMesh& g, size_t* bad_edges = nullptr);
double geo_volume(const GeoMesh& g);
// FractureTarget's data (the constructor's work; also for a resolved solid).
std::shared_ptr<const FractureTarget::Data> prepare_target(const Mesh& mesh, bool keep_broken_components);

using Source = FractureTarget::Data;

// A piece under construction: welded geometry kept beside the attributed mesh
// (the mesh splits vertices at attribute seams; the geometry does not).
struct Work {
  Piece piece;
  GeoMesh geo;           // welded positions, same triangles as piece.mesh
  std::vector<char> cap;  // per triangle
};

// attributes.cpp
// split_by_walls' JoinTest: whether target triangles t and u (t's corner k ->
// k + 1 is u's j + 1 -> j, coplanar) carry one attribute field: the same
// material, the same normal and UV bits at the edge's two corners, and at
// u's far corner the normal and UV that t's corners extrapolate to (a
// UV-less target: the same planar projection). Cut as one polygon, each new
// corner still takes its attributes from the triangle it lies in; across a
// new triangle the interpolation then differs from the old piecewise one by
// no more than these tolerances: 1e-6 for the unit normal, 1e-5 of the UVs'
// size (the precision OBJ files print them with).
bool seamless(const Source& src, uint32_t t, int k, uint32_t u, int j);
// Attributed mesh of a set of triangles of a split part.
Work attribute(const SplitPart& part, const std::vector<uint32_t>& tris, const Source& src, const Placement& pl,
               const std::vector<Material>& materials, int interior);

// pieces.cpp
// Connected components of a welded mesh, in order of first triangle.
std::vector<std::vector<uint32_t>> islands(const GeoMesh& g);
// A piece's area, volume, centroid, mass and whether it is closed by position.
void measure(Work& w, bool closed_target, double density);
Work concat(const Work& a, const Work& b);
Work subset(const Work& w, const std::vector<char>& drop);
// Builds pieces from the split parts, merges small ones, fills the result.
FractureResult assemble(const std::vector<SplitPart>& parts, const Source& src, const Placement& pl,
                        const FractureOptions& opt, const std::vector<int>& volume_ids, bool closed,
                        int impact_index);

// interfaces.cpp
// Which cap triangle of which piece lies on a cap triangle of another piece
// (the two sides of one wall: coplanar, opposite normals, overlapping). Spatial
// hash of cap triangles by their bounding boxes; centroids are tested.
struct CapMatch {
  std::vector<std::vector<int>> other;  // per piece, per triangle: matched piece or -1
  std::map<std::pair<int, int>, double> area;
};
CapMatch match_caps(const std::vector<Work>& ws);

// walls.cpp
// The pattern's walls in pattern space: every distinct triangle of its
// volumes once (welded by position), with the cells on each side, checked to
// tile a closed region, and their planar facets. Per pattern, not per
// placement (FracturePattern keeps it).
Walls wall_topology(const Pattern& pattern);
// The walls placed in world space; `box` grows by every placed point.
Walls place_walls(const Walls& topology, const Placement& pl, Bounds& box);
// Pattern volumes in world space, and their hull (the faces no two volumes
// share) as a last volume kept outside: what the corefine split and the naive
// baseline take. `box` grows by every placed point.
std::vector<SplitVolume> place_volumes(const Walls& topology, const Placement& pl, Bounds& box);
// The k-th move of a placement off a special position (split_by_walls): a
// translation by k millionths of the pattern's width along a fixed direction
// no mesh is likely to align with. k = 0: the placement itself.
Placement nudged(const Placement& pl, int k);
constexpr int kMaxNudges = 8;

}  // namespace fracture_detail
}  // namespace crackkit
