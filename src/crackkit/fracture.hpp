// Fracture: break a triangle mesh into sealed pieces with a crack pattern placed
// at an impact point (report §4.4-4.5, docs/fracture.md). This is the
// library the `fracture` tool and crackview (in-process, live) both call.
//
// Typical in-process use (what crackview does on "Crack"):
//
//   crackkit::Mesh target = crackkit::read_mesh("cup.obj");
//   crackkit::Library lib = crackkit::read_library("library.json");
//   crackkit::FractureOptions opt;                       // force 1, seed 1, density 1
//   crackkit::TargetQueries q(target);                   // BVH, bounds: once per target
//   crackkit::SurfaceHit hit = crackkit::snap_to_surface(q, {0, 0.1, 0.5});
//   // or: auto hit = crackkit::ray_hit(q, origin, dir);  (std::optional)
//   size_t e = crackkit::choose_library_entry(lib, opt.texture, opt.material,
//                                             crackkit::surface_uv(q, hit));
//   crackkit::Pattern pat = crackkit::read_pattern(lib.entries[e].pattern);
//   crackkit::Placement pl = crackkit::place_pattern(q, pat, hit, std::nullopt, opt);
//   crackkit::FractureResult r = crackkit::fracture(target, pat, pl, opt);
//   // r.pieces[i].mesh is in world coordinates; r.pieces[i].velocity etc.
//
// Guarantees (tests/unit/fracture check them): for a closed, consistently
// oriented 2-manifold target every piece is a closed 2-manifold (welded, no
// T-junctions); the pieces' volumes sum to the target's (relative error below
// 1e-6: CGAL exact predicates with inexact (double) constructions, the new
// vertices are rounded to double; measured errors are ~1e-13, see
// docs/fracture.md); pieces do not overlap. An open target is split along the
// walls without caps (pieces' areas sum to the target's area). Same inputs ->
// same pieces, same order, same bits.
#pragma once
#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "crackkit/bvh.hpp"
#include "crackkit/mesh.hpp"
#include "crackkit/pattern.hpp"
#include "crackkit/repair.hpp"
#include "crackkit/vec.hpp"

namespace crackkit {

// FractureOptions::solid_rule.
enum class SolidRule { Autorefine, Winding, OuterHull, ComponentUnion };

struct FractureOptions {
  // Force, relative to the target (1 = the default sizing; see place_pattern).
  // More force: a wider cracked zone (width grows as sqrt(force)), deeper
  // cracks (depth grows as force) and faster pieces (speed grows as force).
  double force = 1.0;
  // Library entry filter (choose_library_entry): "" = any.
  std::string texture, material;
  // Pattern spin about the impact direction in degrees; unset = drawn from
  // Pcg32(seed), so the same seed gives the same spin.
  std::optional<double> spin_deg;
  uint64_t seed = 1;
  double density = 1.0;                     // mass = density x volume (target units^3)
  std::string interior_material = "interior";  // material of cap faces
  double min_piece_volume = 0;              // smaller pieces merge into a neighbour
  // Open targets are always split without caps; closed ones get caps unless this is false.
  bool caps = true;
  // A closed target that self-intersects where the cracks cut it is resolved
  // first (CGAL's autorefinement: the solid it bounds, overlaps as their
  // union) and fractured as that solid, with a warning; false: refused.
  bool resolve_self_intersections = true;
  // How the solid a self-intersecting target bounds is made (docs/fracture.md,
  // "Self-intersections", has the measurement behind the default):
  // Autorefine: CGAL's autorefine_and_remove_self_intersections; Winding: the
  // boundary of where the winding number is positive, on CGAL's autorefined
  // surface; OuterHull: that without its cavities; ComponentUnion: CGAL's
  // boolean union of the closed components (for parts that are each clean).
  SolidRule solid_rule = SolidRule::Autorefine;
  // fracture(const Mesh&, ...): the target's components that are not
  // oriented 2-manifolds are kept whole, the rest cut (FractureTarget).
  bool keep_broken_components = true;
  // How the target is cut: OnePass (the default: one exact pass over the
  // pattern's walls, src/fracture/split.cpp) or Corefine (one CGAL
  // corefinement per volume, the older and slower path, kept as the reference
  // the tests compare with).
  enum class Split { OnePass, Corefine };
  Split split = Split::OnePass;
  // Worker threads for the independent steps of the cut and of the pieces
  // (0: one per hardware thread). The result is the same bits whatever it is.
  unsigned threads = 0;
};

// A point on the target's surface.
struct SurfaceHit {
  Vec3 point;             // on the surface
  int triangle = -1;      // index into Mesh::triangles
  Vec3 barycentric;       // of `point` in that triangle (weights of its corners 0,1,2)
  Vec3 normal;            // outward unit normal there (interpolated normals when the mesh has them)
  double distance = 0;    // from the query point (snap) or ray origin (ray_hit)
};

// Per-target data for the surface queries, built once and kept between
// impacts (crackview's CrackSession and the fracture tool hold one): a BVH over
// the target's triangles (crackkit/bvh.hpp) and its bounding box. It refers to
// `mesh`, which must outlive it unchanged. Every query on it returns exactly
// what the Mesh overload (a scan over every triangle) returns.
class TargetQueries {
 public:
  explicit TargetQueries(const Mesh& mesh);
  TargetQueries(Mesh&&) = delete;  // it would refer to a temporary
  const Mesh& mesh() const { return *mesh_; }
  const TriangleBvh& bvh() const { return bvh_; }
  const Bounds& bounds() const { return bounds_; }  // bounds_of(mesh.positions)

 private:
  const Mesh* mesh_;
  TriangleBvh bvh_;
  Bounds bounds_;
};

// Nearest surface point to `p` (exact-enough double arithmetic; ties: the
// lowest triangle id). Throws Error(BadInput, "", "impact ... is far from the
// surface ...") when the distance exceeds `max_distance` (< 0: no limit;
// the tool uses 10% of the target's bounding-box diagonal). The Mesh overload
// scans every triangle (the reference; fine for one query); the TargetQueries
// one walks the BVH.
SurfaceHit snap_to_surface(const TargetQueries& q, Vec3 p, double max_distance = -1);
SurfaceHit snap_to_surface(const Mesh& m, Vec3 p, double max_distance = -1);

// First hit of the ray origin + t*dir, 0 < t < 1e300, both faces
// (Moeller-Trumbore; ties: the lowest triangle id); nullopt on a miss.
std::optional<SurfaceHit> ray_hit(const TargetQueries& q, Vec3 origin, Vec3 dir);
std::optional<SurfaceHit> ray_hit(const Mesh& m, Vec3 origin, Vec3 dir);

// The (u,v) used to pick a library entry (report §4.4.1): the mesh's own UV at
// the hit (barycentric) when it has UVs, folded into [0,1] as the hit
// triangle's material samples its texture (wrap_uv: repeat unless the file
// says mirrored repeat or clamp); otherwise a planar projection on the
// two largest axes of the target's bounding box (u along the largest, v along
// the second, both in [0,1], v = 1 at the top of the box along that axis).
Vec2 surface_uv(const TargetQueries& q, const SurfaceHit& hit);
Vec2 surface_uv(const Mesh& m, const SurfaceHit& hit);

// Index of the library entry to use: among entries whose texture equals
// `texture` (when not empty) and material equals `material` (when not empty),
// the one whose impact (u,v) is nearest `uv` (ties: the first in the file).
// Throws Error(BadInput, library.path, ...) when no entry matches.
size_t choose_library_entry(const Library& lib, const std::string& texture, const std::string& material, Vec2 uv);

// The texture to pick library entries by when none is asked for: the stem of
// a base-colour texture of one of the target's materials that the library has
// entries for, else "" (any). fracture and crackview both use it.
std::string target_texture_in_library(const Mesh& target, const Library& lib);

// Where the pattern goes. world(p) = origin + axis_x*(scale_xy*p.x) +
// axis_y*(scale_xy*p.y) + axis_z*(scale_z*lift(p.z)), axis_z = -direction, so
// pattern depth (-z) runs along the impact direction. lift() raises the top
// band of the pattern (z above `lift_below`) so the volumes poke out of the
// surface by `lift` pattern units: no wall is ever coplanar with the impacted
// surface and concave surfaces near the impact crack too (an affine map per
// band, so the volumes stay closed and non-overlapping).
struct Placement {
  Vec3 origin;                  // the impact point on the surface
  Vec3 direction{0, 0, -1};     // unit, into the target
  Vec3 axis_x{1, 0, 0}, axis_y{0, 1, 0};  // unit, pattern x / y in world
  double scale_xy = 1, scale_z = 1;       // world units per pattern unit
  double lift_top = 0, lift_below = 0, lift = 0;  // band (lift_below, lift_top] raised by `lift`
  double spin_deg = 0;          // as used (for the manifest)
  double force = 1;
  Vec3 to_world(Vec3 p) const;
  Vec3 to_pattern(Vec3 w) const;  // inverse (without the lift: planar cap UVs use x, y)
};

// Places `pattern` at `hit`. direction: unset = the inward surface normal at the
// hit (-hit.normal); a zero vector throws Error(Usage). Sizing (documented in
// docs/fracture.md): D = the target's largest bounding-box extent,
// scale_xy = 0.6 * D * sqrt(force) (the pattern's width is one unit);
// the cracks reach depth = force * max(1.2 * t, 0.25 * scale_xy) where t is the
// target's thickness at the hit along the direction (the first exit of the ray),
// scale_z = depth / pattern.depth. The x axis is the world axis least aligned
// with the direction, made orthogonal, then spun by spin_deg about the direction.
// `reference_bounds`: size from these bounds instead of the target's (multiple
// impacts size every pattern by the original object). The thickness ray walks
// the BVH of `q`; the Mesh overload scans the triangles (same placement).
Placement place_pattern(const TargetQueries& q, const Pattern& pattern, const SurfaceHit& hit,
                        std::optional<Vec3> direction, const FractureOptions& opt,
                        const Bounds* reference_bounds = nullptr);
Placement place_pattern(const Mesh& target, const Pattern& pattern, const SurfaceHit& hit,
                        std::optional<Vec3> direction, const FractureOptions& opt,
                        const Bounds* reference_bounds = nullptr);

// One piece. The mesh is in world coordinates (the writer re-centres it).
struct Piece {
  int id = 0;              // index in FractureResult::pieces
  int source_volume = -1;  // pattern volume id it came from; -1 = the uncracked rest
  int impact = 0;          // which impact made it (0-based; pieces no impact hit keep theirs)
  Mesh mesh;               // target materials + interior material; normals and UVs always present
  double volume = 0;       // signed volume (closed pieces); 0 for open targets
  double area = 0;         // total surface area
  double interior_area = 0;  // area of cap faces
  double mass = 0;         // density * volume (open targets: density * area)
  Vec3 centroid;           // of the solid (closed) or of the surface (open)
  Vec3 velocity;           // initial velocity, world units per second (see fracture())
  // Closed, oriented 2-manifold by position: after welding vertices by their
  // coordinates (as doubles, and as the floats a glTF stores re-centred at
  // the centroid) every edge is used exactly twice, once each way, and no
  // triangle has zero area (crackkit/manifold.hpp). Open targets: the same
  // without "exactly twice" (at most twice).
  bool closed = false;
};

// Two pieces that share an interface (cap faces on the same wall).
struct Adjacency {
  int a = 0, b = 0;     // piece ids, a < b
  double area = 0;      // shared interface area
  bool bonded = false;  // a crack that holds (crackkit/hold.hpp): the two still stick together
};

struct FractureStats {
  size_t target_triangles = 0, output_triangles = 0;
  size_t volumes_hit = 0;         // pattern volumes that cut the target
  size_t wall_triangles = 0;      // distinct wall triangles of the placed pattern
  // One-pass split: target x wall pairs whose boxes meet, segments, crossing
  // points, re-triangulated target and wall triangles.
  size_t pairs = 0, segments = 0, new_points = 0, cut_target = 0, target_facets = 0, cut_walls = 0;
  int nudges = 0;                 // times the pattern was moved off a special position (docs/fracture.md)
  double seconds_split = 0, seconds_total = 0;
  double seconds_prepare = 0;     // FractureTarget, FracturePattern (0 when the caller prepared them)
  // Where the time goes. One-pass split: placing the walls, box selection,
  // exact predicates and crossing points (intersect), re-triangulation, labels
  // of the uncut parts, parts (assemble); then pieces (attributes, islands,
  // measures, interfaces). Corefine split: select, build (CGAL meshes and the
  // point-in-target tree), corefine, classify, assemble.
  double seconds_place = 0, seconds_select = 0, seconds_intersect = 0, seconds_triangulate = 0, seconds_label = 0,
         seconds_assemble = 0, seconds_pieces = 0;
  double seconds_build = 0, seconds_corefine = 0, seconds_classify = 0;
};

struct FractureResult {
  std::vector<Piece> pieces;
  std::vector<Adjacency> adjacency;
  bool closed_target = false;
  bool pattern_missed = false;  // no volume touches the target: one piece, the target unchanged
  bool resolved_self_intersections = false;  // the target self-intersected: cut as the solid it bounds
  bool held = false;  // cracked by a hit too weak to break it: every piece at rest, every interface bonded
  std::vector<std::string> warnings;  // for stderr (e.g. "pattern misses the target")
  FractureStats stats;
};

class FracturePattern;

// What fracture() needs of a target whatever the pattern and placement,
// built once and kept between cracks (crackview's session and the fracture
// tool hold one): the target welded by position, its topology checked (a
// non-manifold or inside-out target throws here, as fracture() does), its
// corner normals and bounds. It refers to `mesh`, which must outlive it
// unchanged; copies share the data.
class FractureTarget {
 public:
  // keep_broken_components: a target whose edge-connected components are
  // not all oriented 2-manifolds is cut in the ones that are, the others kept
  // whole (one uncut piece, a warning); false (or none valid): refused.
  explicit FractureTarget(const Mesh& mesh, bool keep_broken_components = false);
  FractureTarget(Mesh&&, bool = false) = delete;  // it would refer to a temporary
  const Mesh& mesh() const;
  bool closed() const;
  struct Data;

 private:
  std::shared_ptr<const Data> data_;
  friend FractureResult fracture(const FractureTarget&, const FracturePattern&, const Placement&,
                                 const FractureOptions&);
};

// What fracture() needs of a pattern whatever the target and placement, built
// once and kept between cracks (crackview keeps one per pattern it uses): its
// walls welded, each wall two volumes share taken once with the cells on its
// sides, checked to tile a closed region (a pattern that does not throws here,
// as fracture() does), and their planar facets. It refers to `pattern`, which
// must outlive it unchanged; copies share the data.
class FracturePattern {
 public:
  explicit FracturePattern(const Pattern& pattern);
  FracturePattern(Pattern&&) = delete;  // it would refer to a temporary
  const Pattern& pattern() const;
  struct Data;

 private:
  std::shared_ptr<const Data> data_;
  friend FractureResult fracture(const FractureTarget&, const FracturePattern&, const Placement&,
                                 const FractureOptions&);
};

// Breaks `target` with `pattern` placed by `placement` (report §4.5, done
// robustly): pieces = target ∩ volume_i (empty ones dropped, islands split)
// plus the rest = target − ∪ volumes; caps from the volume walls inside the
// target (interior material, planar UVs = pattern-space x/y on the wall's
// dominant plane). Source UVs/normals/materials are interpolated at new vertices.
// Pieces below opt.min_piece_volume merge into the neighbour they share the
// most interface with. Velocity: v = force * scale_xy * exp(-r / scale_xy) *
// (c - impact)/r for a piece with centroid c at distance r from the impact;
// the uncracked rest gets 0.
// Throws Error(BadInput, "", ...) for targets it cannot split (non-manifold,
// self-intersecting near the cracked zone, inconsistent orientation).
FractureResult fracture(const Mesh& target, const Pattern& pattern, const Placement& placement,
                        const FractureOptions& opt);
// The same on a prepared target and pattern (no per-target or per-pattern
// work: what a game does per hit), or a prepared target only.
FractureResult fracture(const FractureTarget& target, const FracturePattern& pattern, const Placement& placement,
                        const FractureOptions& opt);
FractureResult fracture(const FractureTarget& target, const Pattern& pattern, const Placement& placement,
                        const FractureOptions& opt);

// A further impact on already broken pieces (the report's multiple impacts):
// every piece the placed pattern cuts is fractured again, the others are kept;
// ids are renumbered in order, adjacency recomputed between new pieces and kept
// elsewhere. `impact_index` goes into Piece::impact of the new pieces.
FractureResult fracture_again(const FractureResult& previous, const Pattern& pattern, const Placement& placement,
                              const FractureOptions& opt, int impact_index);

// The naive baseline for the benchmark (and a cross-check in tests): CGAL
// corefine_and_compute_intersection of the whole target with each volume, and
// corefine_and_compute_difference with the union; positions only. Returns the
// pieces' volumes (closed targets only).
std::vector<double> fracture_naive_volumes(const Mesh& target, const Pattern& pattern, const Placement& placement);

// ---------------------------------------------------------------------------
// The whole `fracture` tool as one call (tools/fracture/main.cpp is thin).
struct FractureJob {
  std::string target;                 // mesh file
  std::string library, pattern;       // exactly one of these and `grow` set
  // A strength texture: each impact's pattern is grown for it in process
  // (`grow_pattern`, the tool's crackkit::PatternGrower, given the impact's
  // (u, v) and index), `grow_parameters` going into the manifest.
  std::string grow;
  // `impact_radius`: the crushed zone's radius as a fraction of the
  // pattern's width (0: a point impact).
  std::function<Pattern(Vec2 uv, size_t impact, double impact_radius)> grow_pattern;
  double impact_radius = 0;           // world units: an area impact (needs grow_pattern)
  Json grow_parameters;
  std::vector<Vec3> impacts;          // at least one unless ray
  std::optional<std::array<double, 6>> ray;  // origin + direction: the first impact
  std::optional<Vec3> direction;
  FractureOptions options;
  // Each impact's force, in order (the ray first): empty, options.force for
  // every one; one value, that for every one.
  std::vector<double> forces;
  // A hit under this force cracks the target without breaking it apart
  // (crackkit/hold.hpp); default the pattern's material's (physics.json).
  std::optional<double> break_force;
  bool repair = true;                 // repair_mesh on the target first (--no-repair: refuse what needs it)
  RepairOptions repair_options;
  std::string output, manifest, debug_png;
  bool overwrite = false;
  std::string command_line;           // not written (outputs stay path-free); kept for messages
};

// Reads, places, fractures, writes pieces (+ manifest, + picture). Every error
// is an Error with its exit code and nothing is left behind. `warn` receives
// warnings (e.g. a pattern that misses the target).
void run_fracture(const FractureJob& job, const std::function<void(const std::string&)>& warn);

// The manifest document (crackkit.pieces, docs/format-pieces.md).
Json pieces_manifest(const FractureResult& r, const Json& parameters);

// The velocity a hit placed at `pl` gives piece p: away from the impact,
// proportional to the force, falling off over the pattern's size
// (docs/fracture.md); zero for a piece no pattern volume made.
Vec3 piece_velocity(const Piece& p, const Placement& pl);

// World units per pattern unit across the pattern (place_pattern's
// scale_xy) for a target of bounds `b` hit with `force`.
double pattern_width(const Bounds& b, double force);

// Pieces as the writer wants them: re-centred at the centroid, extras filled.
std::vector<NamedMesh> pieces_to_named_meshes(const FractureResult& r);

}  // namespace crackkit
