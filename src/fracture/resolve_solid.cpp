// A closed target that intersects itself, resolved into the solid it bounds
// (FractureOptions::solid_rule; docs/fracture.md "Self-intersections" has the
// measurement that chose the default). Every rule starts from an exact
// arrangement of the surface with itself, so no rule guesses where two parts
// cross:
//  - Autorefine (the default): CGAL 5.5's
//    PMP::experimental::autorefine_and_remove_self_intersections, every
//    intersection made an edge, the patches inside the solid removed and the
//    rest stitched;
//  - Winding: PMP::experimental::autorefine (the same refinement, nothing
//    removed), then per patch between intersection curves the winding number
//    just in front of it, by an exact ray crossing count (CGAL's filtered
//    orientation on doubles; Jacobson et al. 2013, "Robust inside-outside
//    segmentation using generalized winding numbers", give the rule: the solid
//    is where the winding number is positive), keeping the patches with
//    nothing in front (winding 0), i.e. the boundary of w > 0;
//  - OuterHull: the Winding result without its inward shells (cavities
//    filled): the faces that bound the unbounded cell, as an outer hull
//    (Attene 2014, "Direct repair of self-intersecting meshes") keeps;
//  - ComponentUnion: CGAL's PMP::corefine_and_compute_union of the target's
//    closed components one after another; only for outward parts that do not
//    intersect themselves (the artists' case: limbs pushed into a body; no
//    cavities), and the reference the measurement compares the others with.
// Each rule's new points are rounded to doubles; the result is welded by
// position and its rounding twins snapped together (snap_close_points), and
// the caller repairs and checks it again. Kept apart from split_cgal.cpp so
// each CGAL translation unit stays small.
#include <CGAL/Polygon_mesh_processing/corefinement.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>
#include <unordered_map>

#include "cgal_mesh.hpp"
#include "crackkit/fracture.hpp"
#include "crackkit/fracture_split.hpp"
#include "crackkit/geometry.hpp"

namespace crackkit::fracture_detail {
namespace {

using namespace cgal;

// Merges the points of g within `eps` of one another (each into the lowest
// id of its cluster, through a grid of eps-cells) and drops the triangles
// that collapse; `source` follows the triangles.
void snap_close_points(GeoMesh& g, std::vector<int>& source, double eps) {
  struct Cell {
    int64_t x, y, z;
    bool operator==(const Cell& o) const { return x == o.x && y == o.y && z == o.z; }
  };
  struct CellHash {
    size_t operator()(const Cell& c) const {
      return std::hash<int64_t>()(c.x * 73856093 ^ c.y * 19349663 ^ c.z * 83492791);
    }
  };
  auto cell_of = [&](const Vec3& p) {
    return Cell{static_cast<int64_t>(std::floor(p.x / eps)), static_cast<int64_t>(std::floor(p.y / eps)),
                static_cast<int64_t>(std::floor(p.z / eps))};
  };
  std::unordered_map<Cell, std::vector<uint32_t>, CellHash> grid;
  for (uint32_t v = 0; v < g.points.size(); ++v) grid[cell_of(g.points[v])].push_back(v);
  std::vector<uint32_t> parent(g.points.size());
  for (uint32_t v = 0; v < parent.size(); ++v) parent[v] = v;
  auto find = [&](uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (uint32_t v = 0; v < g.points.size(); ++v) {
    const Cell c = cell_of(g.points[v]);
    for (int64_t dz = -1; dz <= 1; ++dz)
      for (int64_t dy = -1; dy <= 1; ++dy)
        for (int64_t dx = -1; dx <= 1; ++dx) {
          auto it = grid.find(Cell{c.x + dx, c.y + dy, c.z + dz});
          if (it == grid.end()) continue;
          for (uint32_t w : it->second)
            if (w > v && length(g.points[w] - g.points[v]) <= eps) {
              uint32_t a = find(v), b = find(w);
              if (a != b) parent[std::max(a, b)] = std::min(a, b);
            }
        }
  }
  size_t kept = 0;
  for (size_t t = 0; t < g.tris.size(); ++t) {
    std::array<uint32_t, 3> tri{find(g.tris[t][0]), find(g.tris[t][1]), find(g.tris[t][2])};
    if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2]) continue;
    g.tris[kept] = tri;
    source[kept++] = source[t];
  }
  g.tris.resize(kept);
  source.resize(kept);
}


// The faces of m that `keep` accepts (all when null), welded by their exact
// coordinates, with their source triangles; then the rounding twins snapped.
template <class Keep>
bool export_faces(const SM& m, GeoMesh& out, std::vector<int>& source, Keep&& keep) {
  auto fsrc = m.property_map<FD, int>("f:src").first;
  out = GeoMesh{};
  source.clear();
  std::unordered_map<Vec3, uint32_t, cgal::PosHash> index;
  for (FD f : m.faces()) {
    if (!keep(f)) continue;
    std::array<uint32_t, 3> tri{};
    int k = 0;
    for (VD v : CGAL::vertices_around_face(m.halfedge(f), m)) {
      if (k == 3) return false;
      const P3& p = m.point(v);
      const Vec3 q{p.x(), p.y(), p.z()};
      auto [it, fresh] = index.emplace(q, static_cast<uint32_t>(out.points.size()));
      if (fresh) out.points.push_back(q);
      tri[k++] = it->second;
    }
    if (k != 3) return false;
    out.tris.push_back(tri);
    source.push_back(fsrc[f]);
  }
  // The refinement rounds its new points to doubles: one point where an
  // intersection falls on an edge of both parts can come out as two, a
  // rounding error apart, with a sliver between them. Points within 1e-9 of
  // the diagonal (far below any modelled feature, far above the rounding)
  // are one; the slivers collapse, and the solid stays closed (a collapsed
  // sliver's two other edges are one edge, used once each way).
  Vec3 lo = out.points.empty() ? Vec3{} : out.points[0], hi = lo;
  for (const Vec3& p : out.points)
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], p[k]), hi[k] = std::max(hi[k], p[k]);
  const double eps = 1e-9 * length(hi - lo);
  if (eps > 0) snap_close_points(out, source, eps);
  return !out.tris.empty();
}

bool by_cgal_autorefine(const GeoMesh& target, GeoMesh& out, std::vector<int>& source) {
  SM m;
  build_mesh(target, nullptr, false, m, "the target");
  SourceVisitor vis;
  vis.m1 = &m;
  if (!PMP::experimental::autorefine_and_remove_self_intersections(m, CGAL::parameters::visitor(vis))) return false;
  return export_faces(m, out, source, [](FD) { return true; });
}

// The winding number just in front of face f (at its centroid, on the side
// its normal points to): signed crossings of a segment from there out of the
// mesh's box with every other face, each decided by exact orientations on
// the doubles (the centroid and the segment's far end are rounded once; the
// predicates on them are exact). Across an outward face the number drops by
// one from back to front. False when the segment meets an edge, a corner or
// a face coplanar with its start (special position): the caller tries
// another direction or face.
bool winding_in_front(const std::vector<std::array<P3, 3>>& tri, size_t f, const K::Vector_3& dir, double reach,
                      int& winding) {
  const auto& t = tri[f];
  const P3 c(((t[0].x() + t[1].x()) + t[2].x()) / 3, ((t[0].y() + t[1].y()) + t[2].y()) / 3,
             ((t[0].z() + t[1].z()) + t[2].z()) / 3);
  const P3 q = c + dir * reach;
  const double lo[3] = {std::min(c.x(), q.x()), std::min(c.y(), q.y()), std::min(c.z(), q.z())};
  const double hi[3] = {std::max(c.x(), q.x()), std::max(c.y(), q.y()), std::max(c.z(), q.z())};
  int w = 0;
  for (size_t g = 0; g < tri.size(); ++g) {
    if (g == f) continue;
    const auto& u = tri[g];
    bool apart = false;
    for (int k = 0; k < 3 && !apart; ++k) {
      const double a = u[0][k], b = u[1][k], e = u[2][k];
      apart = std::max({a, b, e}) < lo[k] || std::min({a, b, e}) > hi[k];
    }
    if (apart) continue;
    const CGAL::Orientation sc = CGAL::orientation(u[0], u[1], u[2], c), sq = CGAL::orientation(u[0], u[1], u[2], q);
    if (sc == sq && sc != CGAL::COPLANAR) continue;  // both ends on one side
    if (sq == CGAL::COPLANAR) return false;
    // Where the segment's line meets g's plane: inside g, on its border, or outside.
    const CGAL::Orientation o1 = CGAL::orientation(c, q, u[0], u[1]), o2 = CGAL::orientation(c, q, u[1], u[2]),
                            o3 = CGAL::orientation(c, q, u[2], u[0]);
    const bool has_neg = o1 == CGAL::NEGATIVE || o2 == CGAL::NEGATIVE || o3 == CGAL::NEGATIVE;
    const bool has_pos = o1 == CGAL::POSITIVE || o2 == CGAL::POSITIVE || o3 == CGAL::POSITIVE;
    if (has_neg && has_pos) continue;  // outside g
    const bool on_border = o1 == CGAL::COPLANAR || o2 == CGAL::COPLANAR || o3 == CGAL::COPLANAR;
    // The start on g (a face coincident with f there) or the segment through
    // g's border: special position.
    if (sc == CGAL::COPLANAR || on_border) return false;
    w += sc == CGAL::NEGATIVE ? 1 : -1;  // leaving g's solid through its front: +1
  }
  winding = w;
  return true;
}

bool by_winding(const GeoMesh& target, GeoMesh& out, std::vector<int>& source, bool fill_cavities) {
  SM m;
  build_mesh(target, nullptr, false, m, "the target");
  auto ecm = m.add_property_map<ED, bool>("e:intersection", false).first;
  SourceVisitor vis;
  vis.m1 = &m;
  PMP::experimental::autorefine(m, CGAL::parameters::visitor(vis).edge_is_constrained_map(ecm));
  // Faces, their corners, and the patches between intersection curves.
  std::vector<FD> faces;
  std::vector<std::array<P3, 3>> tri;
  std::vector<int> slot(m.number_of_faces() + m.number_of_removed_faces(), -1);
  for (FD f : m.faces()) {
    std::array<P3, 3> t;
    int k = 0;
    for (VD v : CGAL::vertices_around_face(m.halfedge(f), m)) {
      if (k == 3) return false;
      t[k++] = m.point(v);
    }
    if (k != 3) return false;
    slot[f] = static_cast<int>(faces.size());
    faces.push_back(f);
    tri.push_back(t);
  }
  std::vector<int> patch(faces.size(), -1);
  int patches = 0;
  for (size_t s = 0; s < faces.size(); ++s) {
    if (patch[s] >= 0) continue;
    std::vector<size_t> stack{s};
    patch[s] = patches;
    while (!stack.empty()) {
      const FD g = faces[stack.back()];
      stack.pop_back();
      for (HD h : CGAL::halfedges_around_face(m.halfedge(g), m)) {
        if (ecm[m.edge(h)] || m.is_border(m.opposite(h))) continue;
        const int n = slot[m.face(m.opposite(h))];
        if (n >= 0 && patch[n] < 0) patch[n] = patches, stack.push_back(static_cast<size_t>(n));
      }
    }
    ++patches;
  }
  // Per patch, its faces from the largest down, until one gives a clear
  // answer along one of a few fixed directions (none special to a mesh).
  std::vector<std::vector<size_t>> members(patches);
  std::vector<double> area(faces.size());
  for (size_t s = 0; s < faces.size(); ++s) {
    members[patch[s]].push_back(s);
    area[s] = std::sqrt(CGAL::to_double(CGAL::cross_product(tri[s][1] - tri[s][0], tri[s][2] - tri[s][0]).squared_length()));
  }
  Vec3 lo{tri[0][0].x(), tri[0][0].y(), tri[0][0].z()}, hi = lo;
  for (const auto& t : tri)
    for (const P3& p : t)
      for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], p[k]), hi[k] = std::max(hi[k], p[k]);
  const double reach = 3 * length(hi - lo) + 1e-300;
  static const double kDirs[4][3] = {{0.5773502691896258, 0.5773719, 0.5772986},
                                     {-0.2672612419124244, 0.8017837257372732, 0.5345224838248488},
                                     {0.7071067811865476, -0.0001234, -0.7071067811865475},
                                     {0.0312, -0.9990, 0.0321}};
  std::vector<char> keep_patch(patches, 0);
  for (int p = 0; p < patches; ++p) {
    std::vector<size_t>& mem = members[p];
    std::stable_sort(mem.begin(), mem.end(), [&](size_t a, size_t b) { return area[a] > area[b]; });
    bool decided = false;
    for (size_t i = 0; i < mem.size() && i < 16 && !decided; ++i) {
      const auto& t = tri[mem[i]];
      const K::Vector_3 n = CGAL::cross_product(t[1] - t[0], t[2] - t[0]);
      for (const auto& d : kDirs) {
        K::Vector_3 dir(d[0], d[1], d[2]);
        const double dn = CGAL::to_double(dir * n);
        if (std::abs(dn) < 0.2 * std::sqrt(CGAL::to_double(n.squared_length()))) continue;
        if (dn < 0) dir = -dir;  // out of its front
        int w = 0;
        if (!winding_in_front(tri, mem[i], dir, reach, w)) continue;
        keep_patch[p] = w == 0;  // nothing in front, solid (w = 1) behind
        decided = true;
        break;
      }
    }
    if (!decided) return false;
  }
  if (!export_faces(m, out, source, [&](FD f) { return keep_patch[patch[slot[f]]] != 0; })) return false;
  if (!fill_cavities) return true;
  // The outer hull: the shells (vertex-connected after the weld) that face
  // inward, the cavities, go.
  std::vector<uint32_t> parent(out.points.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (const auto& t : out.tris)
    for (int k = 1; k < 3; ++k) {
      uint32_t a = find(t[0]), b = find(t[k]);
      if (a != b) parent[std::max(a, b)] = std::min(a, b);
    }
  std::unordered_map<uint32_t, double> volume;
  for (const auto& t : out.tris)
    volume[find(t[0])] += dot(out.points[t[0]], cross(out.points[t[1]], out.points[t[2]]));
  size_t kept = 0;
  for (size_t t = 0; t < out.tris.size(); ++t)
    if (volume[find(out.tris[t][0])] > 0) out.tris[kept] = out.tris[t], source[kept++] = source[t];
  out.tris.resize(kept);
  source.resize(kept);
  return kept > 0;
}

// Keeps f:src through the union: faces copied from the other mesh bring theirs.
struct UnionVisitor : SourceVisitor {
  void after_face_copy(FD f_old, const SM& from, FD f_new, SM& to) {
    to.property_map<FD, int>("f:src").first[f_new] = from.property_map<FD, int>("f:src").first[f_old];
  }
};

bool by_component_union(const GeoMesh& target, GeoMesh& out, std::vector<int>& source) {
  // Vertex-connected components, each its own Surface_mesh, f:src the target's triangle.
  const size_t nv = target.points.size();
  std::vector<uint32_t> parent(nv);
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (const auto& t : target.tris)
    for (int k = 1; k < 3; ++k) {
      uint32_t a = find(t[0]), b = find(t[k]);
      if (a != b) parent[std::max(a, b)] = std::min(a, b);
    }
  std::unordered_map<uint32_t, std::vector<uint32_t>> comps;
  std::vector<uint32_t> roots;
  for (uint32_t t = 0; t < target.tris.size(); ++t) {
    const uint32_t r = find(target.tris[t][0]);
    if (comps.find(r) == comps.end()) roots.push_back(r);
    comps[r].push_back(t);
  }
  // Each part must bound a volume outward: an inward shell (a cavity) is
  // no operand of a union (CGAL would take it as a solid's complement).
  for (uint32_t r : roots) {
    double v = 0;
    for (uint32_t t : comps[r]) {
      const auto& tr = target.tris[t];
      v += dot(target.points[tr[0]], cross(target.points[tr[1]], target.points[tr[2]]));
    }
    if (!(v > 0)) return false;
  }
  SM acc;
  for (size_t i = 0; i < roots.size(); ++i) {
    SM part;
    build_mesh(target, &comps[roots[i]], false, part, "the target");
    if (i == 0) {
      acc = std::move(part);
      continue;
    }
    UnionVisitor vis;
    vis.m1 = &acc;
    try {
      if (!PMP::corefine_and_compute_union(acc, part, acc, CGAL::parameters::visitor(vis).throw_on_self_intersection(true)))
        return false;
    } catch (const PMP::Corefinement::Self_intersection_exception&) {
      return false;  // a part intersects itself: not this rule's case
    }
  }
  return export_faces(acc, out, source, [](FD) { return true; });
}

}  // namespace

bool resolve_self_intersections(const GeoMesh& target, GeoMesh& out, std::vector<int>& source, SolidRule rule) {
  switch (rule) {
    case SolidRule::Winding: return by_winding(target, out, source, false);
    case SolidRule::OuterHull: return by_winding(target, out, source, true);
    case SolidRule::ComponentUnion: return by_component_union(target, out, source);
    case SolidRule::Autorefine: break;
  }
  return by_cgal_autorefine(target, out, source);
}

}  // namespace crackkit::fracture_detail
