// The one translation unit that holds CGAL's 2D arrangement and exact
// predicates (kept small and stable: it takes long to compile). Everything
// else in the component sees the plain PlanarMap of crackkit/cells.hpp.
//
// Kernel: Exact_predicates_exact_constructions_kernel, since overlapping and
// T-junction segments make the arrangement construct split points; segment
// data is consolidated so each edge knows every input segment it lies on.
#include <CGAL/Arr_consolidated_curve_data_traits_2.h>
#include <CGAL/Arr_segment_traits_2.h>
#include <CGAL/Arrangement_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <map>
#include <unordered_map>

#include "crackkit/cells.hpp"

namespace crackkit::cells {

namespace {
using K = CGAL::Exact_predicates_exact_constructions_kernel;
using Seg_traits = CGAL::Arr_segment_traits_2<K>;
using Traits = CGAL::Arr_consolidated_curve_data_traits_2<Seg_traits, int>;
using Arrangement = CGAL::Arrangement_2<Traits>;
using Point = K::Point_2;
using Ki = CGAL::Exact_predicates_inexact_constructions_kernel;
}  // namespace

int PlanarMap::degree(int v) const {
  int d = 0;
  for (const Half& h : half)
    if (h.from == v) ++d;
  return d;
}

std::optional<Crossing> build_planar_map(const std::vector<Vec2>& pts, const std::vector<std::array<int, 2>>& segs,
                                         PlanarMap& out) {
  out = PlanarMap{};
  std::vector<Point> P;
  P.reserve(pts.size());
  for (const Vec2& p : pts) P.emplace_back(p.x, p.y);
  std::vector<Traits::Curve_2> curves;
  curves.reserve(segs.size());
  for (size_t i = 0; i < segs.size(); ++i)
    curves.emplace_back(Seg_traits::Curve_2(P[segs[i][0]], P[segs[i][1]]), static_cast<int>(i));
  Arrangement arr;
  CGAL::insert(arr, curves.begin(), curves.end());

  // Vertices: each must be an end point of one of the segments through it;
  // otherwise two segments cross there.
  std::unordered_map<const void*, int> vid;
  for (auto v = arr.vertices_begin(); v != arr.vertices_end(); ++v) {
    int input = -1;
    std::vector<int> through;
    if (!v->is_isolated()) {
      auto c = v->incident_halfedges(), start = c;
      do {
        for (auto it = c->curve().data().begin(); it != c->curve().data().end(); ++it) {
          int s = *it;
          through.push_back(s);
          for (int e = 0; e < 2; ++e)
            if (P[segs[s][e]] == v->point() && (input < 0 || segs[s][e] < input)) input = segs[s][e];
        }
      } while (++c != start);
    }
    if (input < 0) {
      std::sort(through.begin(), through.end());
      through.erase(std::unique(through.begin(), through.end()), through.end());
      Crossing x;
      x.seg_a = through.size() > 0 ? through[0] : -1;
      x.seg_b = through.size() > 1 ? through[1] : -1;
      x.at = {CGAL::to_double(v->point().x()), CGAL::to_double(v->point().y())};
      return x;
    }
    vid[&*v] = static_cast<int>(out.points.size());
    out.points.push_back(pts[input]);
    out.point_input.push_back(input);
  }
  std::unordered_map<const void*, int> hid, fid;
  for (auto f = arr.faces_begin(); f != arr.faces_end(); ++f) {
    fid[&*f] = static_cast<int>(out.faces.size());
    out.faces.emplace_back();
  }
  for (auto e = arr.edges_begin(); e != arr.edges_end(); ++e) {
    int k = static_cast<int>(out.edge_inputs.size());
    hid[&*e] = 2 * k;
    hid[&*e->twin()] = 2 * k + 1;
    std::vector<int> in(e->curve().data().begin(), e->curve().data().end());
    std::sort(in.begin(), in.end());
    out.edge_inputs.push_back(std::move(in));
  }
  out.half.resize(2 * out.edge_inputs.size());
  for (auto e = arr.halfedges_begin(); e != arr.halfedges_end(); ++e) {
    PlanarMap::Half& h = out.half[hid.at(&*e)];
    h.from = vid.at(&*e->source());
    h.to = vid.at(&*e->target());
    h.next = hid.at(&*e->next());
    h.face = fid.at(&*e->face());
  }
  for (auto f = arr.faces_begin(); f != arr.faces_end(); ++f) {
    PlanarMap::Face& F = out.faces[fid.at(&*f)];
    F.unbounded = f->is_unbounded();
    if (!F.unbounded) F.outer = hid.at(&*f->outer_ccb());
    for (auto h = f->inner_ccbs_begin(); h != f->inner_ccbs_end(); ++h) F.inner.push_back(hid.at(&**h));
  }
  return std::nullopt;
}

std::string check_strict_pslg(const std::vector<Vec2>& pts, const std::vector<std::array<int, 2>>& segs) {
  auto fmt = [](Vec2 p) {
    char b[96];
    std::snprintf(b, sizeof b, "(%.17g, %.17g)", p.x, p.y);
    return std::string(b);
  };
  for (size_t i = 0; i < segs.size(); ++i)
    if (pts[segs[i][0]].x == pts[segs[i][1]].x && pts[segs[i][0]].y == pts[segs[i][1]].y)
      return "edge " + std::to_string(i) + " has zero length at " + fmt(pts[segs[i][0]]);
  PlanarMap m;
  if (auto x = build_planar_map(pts, segs, m))
    return "edges " + std::to_string(x->seg_a) + " and " + std::to_string(x->seg_b) + " cross at " + fmt(x->at);
  std::vector<int> pieces(segs.size(), 0);
  for (size_t e = 0; e < m.edge_inputs.size(); ++e) {
    if (m.edge_inputs[e].size() > 1)
      return "edges " + std::to_string(m.edge_inputs[e][0]) + " and " + std::to_string(m.edge_inputs[e][1]) +
             " overlap";
    for (int s : m.edge_inputs[e]) ++pieces[s];
  }
  for (size_t s = 0; s < segs.size(); ++s)
    if (pieces[s] > 1) {
      // Find the vertex that splits it.
      for (size_t e = 0; e < m.edge_inputs.size(); ++e)
        if (m.edge_inputs[e][0] == static_cast<int>(s)) {
          for (int v : {m.half[2 * e].from, m.half[2 * e].to}) {
            Vec2 p = m.points[v];
            Vec2 a = pts[segs[s][0]], b = pts[segs[s][1]];
            if (!(p.x == a.x && p.y == a.y) && !(p.x == b.x && p.y == b.y))
              return "a vertex at " + fmt(p) + " lies inside edge " + std::to_string(s);
          }
        }
      return "edge " + std::to_string(s) + " is split by another edge";
    }
  return "";
}

double exact_loops_area(const std::vector<std::vector<Vec2>>& loops) {
  K::FT sum = 0;
  for (const auto& loop : loops) {
    const size_t n = loop.size();
    for (size_t i = 0; i < n; ++i) {
      const Vec2 a = loop[i], b = loop[(i + 1) % n];
      sum += K::FT(a.x) * K::FT(b.y) - K::FT(b.x) * K::FT(a.y);
    }
  }
  K::FT half = sum / 2;
  return CGAL::to_double(CGAL::exact(half));
}

double exact_loop_area(const std::vector<Vec2>& loop) { return exact_loops_area({loop}); }

int orientation(Vec2 a, Vec2 b, Vec2 c) {
  return static_cast<int>(CGAL::orientation(Ki::Point_2(a.x, a.y), Ki::Point_2(b.x, b.y), Ki::Point_2(c.x, c.y)));
}

bool segments_intersect(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  return CGAL::do_intersect(Ki::Segment_2(Ki::Point_2(a.x, a.y), Ki::Point_2(b.x, b.y)),
                            Ki::Segment_2(Ki::Point_2(c.x, c.y), Ki::Point_2(d.x, d.y)));
}

bool edges_conflict(Vec2 a, Vec2 b, Vec2 u, Vec2 w) {
  if (!segments_intersect(a, b, u, w)) return false;
  auto same = [](Vec2 p, Vec2 q) { return p.x == q.x && p.y == q.y; };
  auto sgn = [](double v) { return (v > 0) - (v < 0); };
  const bool u_end = same(u, a) || same(u, b), w_end = same(w, a) || same(w, b);
  if (u_end && w_end) return true;  // the same segment
  if (!u_end && !w_end) return true;
  const Vec2 s = u_end ? u : w, o = u_end ? w : u, t = same(s, a) ? b : a;
  // Two segments from one point meet elsewhere only when collinear and
  // pointing the same way (coordinate signs are exact on doubles).
  if (orientation(s, t, o) != 0) return false;
  return sgn(o.x - s.x) == sgn(t.x - s.x) && sgn(o.y - s.y) == sgn(t.y - s.y);
}

int winding(const Vec2* loop, size_t n, Vec2 q) {
  int wn = 0;
  for (size_t k = 0; k < n; ++k) {
    const Vec2 u = loop[k], w = loop[k + 1 == n ? 0 : k + 1];
    if (u.y <= q.y) {
      if (w.y > q.y && orientation(u, w, q) > 0) ++wn;
    } else if (w.y <= q.y && orientation(u, w, q) < 0) {
      --wn;
    }
  }
  return wn;
}

}  // namespace crackkit::cells
