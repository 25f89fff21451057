// fracture(): the driver (docs/fracture.md, "Method"). The target and the
// pattern prepared (target.cpp, walls.cpp), the walls placed, the target cut
// once against them (split.cpp; the reference corefinement of split_cgal.cpp
// where asked), moved off a special position and cut again where the cut
// says so, the pieces built (pieces.cpp); a self-intersecting target cut as
// the solid it bounds (resolve_solid.cpp); the naive baseline.
#include "fracture_detail.hpp"

#include <algorithm>
#include <chrono>
#include <optional>

#include "crackkit/error.hpp"
#include "crackkit/geometry.hpp"
#include "crackkit/repair.hpp"

namespace crackkit {
using namespace fracture_detail;

FractureResult fracture(const Mesh& target, const Pattern& pattern, const Placement& pl, const FractureOptions& opt) {
  auto t0 = Clock::now();
  FractureTarget prepared(target, opt.keep_broken_components);
  double prepare = secs_since(t0);
  FractureResult r = fracture(prepared, pattern, pl, opt);
  r.stats.seconds_prepare = prepare;
  r.stats.seconds_total += prepare;
  return r;
}

FractureResult fracture(const FractureTarget& prepared, const Pattern& pattern, const Placement& pl,
                        const FractureOptions& opt) {
  if (!(opt.density > 0)) fail_usage("the density must be positive");
  auto t0 = Clock::now();
  FracturePattern pp(pattern);
  double prepare = secs_since(t0);
  FractureResult r = fracture(prepared, pp, pl, opt);
  r.stats.seconds_prepare += prepare;
  r.stats.seconds_total += prepare;
  return r;
}

namespace {

// Thrown by fracture_once when the cut fails and the target self-intersects.
struct SelfIntersecting {};

// The solid a closed, self-intersecting target bounds (resolve_self_intersections),
// each triangle's corners with the attributes of the target triangle it lies
// in (its own vertices, so no seam is lost). False when it cannot be resolved.
bool resolved_solid(const Source& src, SolidRule rule, Mesh& out) {
  GeoMesh g;
  std::vector<int> from;
  if (!src.closed || !resolve_self_intersections(src.geo, g, from, rule)) return false;
  const Mesh& m = *src.mesh;
  out = Mesh{};
  out.materials = m.materials;
  for (size_t t = 0; t < g.tris.size(); ++t) {
    const int s = from[t];
    if (s < 0 || static_cast<size_t>(s) >= m.triangles.size()) return false;
    const auto& st = m.triangles[s];
    std::array<uint32_t, 3> tri{};
    for (int k = 0; k < 3; ++k) {
      Vec3 p = g.points[g.tris[t][k]];
      Vec3 l = barycentric(p, m.positions[st[0]], m.positions[st[1]], m.positions[st[2]]);
      tri[k] = static_cast<uint32_t>(out.positions.size());
      out.positions.push_back(p);
      out.normals.push_back(
          normalized(src.corner_normal[s][0] * l.x + src.corner_normal[s][1] * l.y + src.corner_normal[s][2] * l.z));
      if (m.has_uvs()) out.uvs.push_back(m.uvs[st[0]] * l.x + m.uvs[st[1]] * l.y + m.uvs[st[2]] * l.z);
    }
    out.triangles.push_back(tri);
    out.tri_material.push_back(m.tri_material.empty() ? 0 : m.tri_material[s]);
  }
  return true;
}

// The target's components that are not oriented 2-manifolds, as one uncut,
// motionless piece after the others (normals and UVs as Piece promises).
void add_whole(const Source& src, const FractureOptions& opt, FractureResult& r) {
  if (src.whole.triangles.empty()) return;
  Piece p;
  p.id = static_cast<int>(r.pieces.size());
  p.mesh = src.whole;
  if (!p.mesh.has_normals() || !p.mesh.has_uvs()) {  // per corner: flat normals, zero UVs where missing
    Mesh m;
    m.materials = p.mesh.materials;
    m.tri_material = p.mesh.tri_material;
    for (const auto& t : p.mesh.triangles) {
      Vec3 n = normalized(tri_normal_raw(p.mesh.positions[t[0]], p.mesh.positions[t[1]], p.mesh.positions[t[2]]));
      std::array<uint32_t, 3> o{};
      for (int k = 0; k < 3; ++k) {
        o[k] = static_cast<uint32_t>(m.positions.size());
        m.positions.push_back(p.mesh.positions[t[k]]);
        m.normals.push_back(p.mesh.has_normals() ? p.mesh.normals[t[k]] : n);
        m.uvs.push_back(p.mesh.has_uvs() ? p.mesh.uvs[t[k]] : Vec2{0, 0});
      }
      m.triangles.push_back(o);
    }
    p.mesh = std::move(m);
  }
  if (p.mesh.materials.empty()) p.mesh.materials.push_back(Material{});
  p.area = surface_area(p.mesh);
  Bounds b = bounds(p.mesh);
  p.centroid = (b.lo + b.hi) * 0.5;
  p.mass = opt.density * p.area;
  p.closed = false;
  r.pieces.push_back(std::move(p));
  r.stats.output_triangles += src.whole.triangles.size();
  r.warnings.push_back(std::to_string(src.whole_components) + " component" + (src.whole_components == 1 ? "" : "s") +
                       " of the target " + (src.whole_components == 1 ? "is" : "are") +
                       " not an oriented 2-manifold (" + std::to_string(src.whole_bad_edges) +
                       " non-manifold, doubly used or degenerate edges/triangles): kept whole, uncut, as piece " +
                       std::to_string(r.pieces.size() - 1));
}

FractureResult fracture_once(const Source& src, const Pattern& pattern, const Walls& topology, const Placement& pl,
                             const FractureOptions& opt) {
  auto t0 = Clock::now();
  if (!(opt.density > 0)) fail_usage("the density must be positive");
  const Mesh& target = *src.mesh;
  const bool closed = src.closed;
  const Bounds& tb = src.bounds;
  std::vector<int> ids;  // part.volume -> pattern volume id; the rest (last) -1
  for (const PatternVolume& pv : pattern.volumes) ids.push_back(pv.id);
  ids.push_back(-1);

  FractureResult r;
  for (int attempt = 0;; ++attempt) {
    const Placement p = nudged(pl, attempt);
    FractureStats st;
    st.nudges = attempt;
    Bounds pb;
    std::vector<SplitPart> parts;
    auto tp = Clock::now();
    if (opt.split == FractureOptions::Split::Corefine) {
      std::vector<SplitVolume> vols = place_volumes(topology, p, pb);
      st.seconds_place = secs_since(tp);
      auto ts = Clock::now();
      SplitTimings tm;
      if (overlap(tb, pb)) parts = split_by_volumes(src.geo, closed, opt.caps, vols, &tm);
      st.seconds_split = secs_since(ts);
      st.seconds_select = tm.select, st.seconds_build = tm.build, st.seconds_corefine = tm.corefine;
      st.seconds_classify = tm.classify, st.seconds_assemble = tm.assemble;
    } else {
      Walls walls = place_walls(topology, p, pb);
      st.wall_triangles = walls.mesh.tris.size();
      st.seconds_place = secs_since(tp);
      auto ts = Clock::now();
      OnePassTimings tm;
      SplitCounts ct;
      if (overlap(tb, pb)) {
        try {
          parts = split_by_walls(src.geo, closed, opt.caps, walls,
                                 [&](uint32_t t, int k, uint32_t u, int j) { return seamless(src, t, k, u, j); },
                                 opt.threads, &tm, &ct);
        } catch (const NotGeneralPosition& e) {
          if (attempt < kMaxNudges) continue;
          if (src.closed ? src.self_intersecting() : self_intersects(src.geo, opt.threads)) throw SelfIntersecting{};
          fail_input("", "cannot cut the target: the pattern is still in special position after " +
                             std::to_string(kMaxNudges) + " moves (" + e.what + ")");
        }
      }
      st.seconds_split = secs_since(ts);
      st.seconds_select = tm.select, st.seconds_intersect = tm.intersect, st.seconds_triangulate = tm.triangulate;
      st.seconds_label = tm.label, st.seconds_assemble = tm.assemble;
      st.pairs = ct.pairs, st.segments = ct.segments, st.new_points = ct.new_points;
      st.cut_target = ct.cut_target, st.target_facets = ct.target_facets, st.cut_walls = ct.cut_walls;
    }
    auto tpc = Clock::now();
    size_t hit = 0;
    for (const SplitPart& part : parts) hit += ids[part.volume] >= 0 ? 1 : 0;
    if (hit == 0) {
      r = FractureResult{};
      r.closed_target = closed;
      r.pattern_missed = true;
      Work w;
      w.piece.mesh = target;
      w.piece.source_volume = -1;
      w.geo = src.geo;
      w.cap.assign(src.geo.tris.size(), 0);
      measure(w, closed, opt.density);
      r.pieces.push_back(w.piece);
      r.warnings.push_back("the pattern misses the target: one piece, the target unchanged");
    } else {
      r = assemble(parts, src, p, opt, ids, closed, 0);
    }
    st.seconds_pieces = secs_since(tpc);
    st.output_triangles = r.stats.output_triangles;
    st.volumes_hit = hit;
    st.target_triangles = target.triangles.size();
    r.stats = st;
    size_t open = 0;
    for (const Piece& pc : r.pieces) open += pc.closed ? 0 : 1;
    // A piece that rounding left open (two new points on one float, say): move and cut again.
    if (open == 0 || r.pattern_missed || attempt == kMaxNudges || opt.split == FractureOptions::Split::Corefine) {
      if (open > 0 && !r.pattern_missed)
        r.warnings.push_back(std::to_string(open) + " piece(s) are not closed 2-manifolds after welding by position");
      break;
    }
  }
  r.stats.seconds_total = secs_since(t0);
  return r;
}

// fracture_once on the target, or (opt permitting) on the solid a
// self-intersecting target bounds.
FractureResult fracture_resolving(const Source& src, const Pattern& pattern, const Walls& walls, const Placement& pl,
                                  const FractureOptions& opt) {
  const std::string refused = "the target intersects itself";
  if (!src.closed || src.self_intersection_check.wait_for(std::chrono::seconds(0)) != std::future_status::ready ||
      !src.self_intersection_check.get()) {
    // Cut as it is while the check runs; the check's answer decides.
    std::optional<FractureResult> r;
    try {
      r = fracture_once(src, pattern, walls, pl, opt);
    } catch (const SelfIntersecting&) {  // the cut failed there; an open target cannot be resolved
      if (!src.closed) fail_input("", refused + " where the cracks cut it (repair it first, e.g. with PMP::autorefine)");
    } catch (const Error&) {
      if (!src.self_intersecting()) throw;
    }
    if (!src.self_intersecting()) return std::move(*r);
  }
  if (!opt.resolve_self_intersections) fail_input("", refused + " (repair it first, e.g. with PMP::autorefine)");
  double prepare = 0;
  std::call_once(src.resolving, [&] {
    auto t0 = Clock::now();
    if (resolved_solid(src, opt.solid_rule, src.solid)) {
      // Welded by position, and cleared of what the snapping of close
      // points (resolve_self_intersections) can leave: a triangle twice, or a
      // pair facing opposite ways.
      RepairReport fixes;
      repair_mesh(src.solid, RepairOptions{0.0}, fixes);
      src.resolved = prepare_target(src.solid, false);
    }
    prepare = secs_since(t0);
  });
  if (!src.resolved || src.resolved->self_intersecting())
    fail_input("", refused + ", and " +
                       (opt.solid_rule == SolidRule::Winding     ? std::string("the winding-number rule")
                        : opt.solid_rule == SolidRule::OuterHull ? std::string("the outer hull")
                        : opt.solid_rule == SolidRule::ComponentUnion ? std::string("the union of its parts")
                                                                      : std::string("CGAL's autorefinement")) +
                       " cannot resolve it");
  try {
    FractureResult r = fracture_once(*src.resolved, pattern, walls, pl, opt);
    r.stats.seconds_prepare += prepare;
    r.stats.seconds_total += prepare;
    r.warnings.push_back(refused + ": fractured as the solid it bounds (its self-intersections resolved by CGAL's "
                                   "autorefinement, overlapping parts joined)");
    r.resolved_self_intersections = true;
    return r;
  } catch (const SelfIntersecting&) {
    fail_input("", refused + ", and is still cut inconsistently once resolved");
  }
}


}  // namespace

FractureResult fracture(const FractureTarget& prepared, const FracturePattern& prepared_pattern, const Placement& pl,
                        const FractureOptions& opt) {
  const Source& src = *prepared.data_;
  FractureResult r = fracture_resolving(src, *prepared_pattern.data_->pattern, prepared_pattern.data_->walls, pl, opt);
  add_whole(src, opt, r);
  return r;
}

std::vector<double> fracture_naive_volumes(const Mesh& target, const Pattern& pattern, const Placement& pl) {
  Bounds box;
  return naive_boolean_volumes(weld(target), place_volumes(wall_topology(pattern), pl, box));
}

}  // namespace crackkit
