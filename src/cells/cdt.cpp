// The one translation unit that holds CGAL's constrained Delaunay
// triangulation: the end caps of every crack volume (polygon with holes).
// CGAL 5.5 has no mark_domain_in_triangulation(), so nesting levels are
// flood-filled here (faces reached from the infinite face without crossing a
// constraint are outside; each constraint crossed adds one level; odd = inside).
#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <deque>
#include <stdexcept>

#include "crackkit/cells.hpp"

namespace crackkit::cells {

namespace {
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
struct FaceInfo {
  int nesting = -1;
};
using Vb = CGAL::Triangulation_vertex_base_with_info_2<int, K>;
using Fbi = CGAL::Triangulation_face_base_with_info_2<FaceInfo, K>;
using Fb = CGAL::Constrained_triangulation_face_base_2<K, Fbi>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
// Constraints may pass through existing vertices (collinear points on a
// boundary, pinches) but never cross: that would need a new point.
using Itag = CGAL::No_constraint_intersection_requiring_constructions_tag;
using CDT = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, Itag>;

void mark_nesting(CDT& cdt) {
  for (auto f = cdt.all_faces_begin(); f != cdt.all_faces_end(); ++f) f->info().nesting = -1;
  std::deque<CDT::Face_handle> border{cdt.infinite_face()};
  int level = 0;
  while (!border.empty()) {
    std::deque<CDT::Face_handle> next;
    // Flood one level; faces across constraints go to the next level.
    while (!border.empty()) {
      CDT::Face_handle start = border.front();
      border.pop_front();
      if (start->info().nesting != -1) continue;
      std::deque<CDT::Face_handle> q{start};
      start->info().nesting = level;
      while (!q.empty()) {
        CDT::Face_handle f = q.front();
        q.pop_front();
        for (int i = 0; i < 3; ++i) {
          CDT::Face_handle n = f->neighbor(i);
          if (n->info().nesting != -1) continue;
          if (cdt.is_constrained(CDT::Edge(f, i))) {
            next.push_back(n);
          } else {
            n->info().nesting = level;
            q.push_back(n);
          }
        }
      }
    }
    border.swap(next);
    ++level;
  }
}
}  // namespace

std::vector<std::array<int, 3>> triangulate_polygon(const std::vector<std::vector<Vec2>>& loops,
                                                    const std::vector<std::vector<int>>& ids) {
  CDT cdt;
  try {
    for (size_t k = 0; k < loops.size(); ++k) {
      const auto& L = loops[k];
      std::vector<CDT::Vertex_handle> vh;
      vh.reserve(L.size());
      for (size_t i = 0; i < L.size(); ++i) {
        CDT::Vertex_handle v = cdt.insert(K::Point_2(L[i].x, L[i].y));
        v->info() = ids[k][i];
        vh.push_back(v);
      }
      for (size_t i = 0; i < vh.size(); ++i) {
        CDT::Vertex_handle a = vh[i], b = vh[(i + 1) % vh.size()];
        if (a != b) cdt.insert_constraint(a, b);
      }
    }
  } catch (const CDT::Intersection_of_constraints_exception&) {
    throw std::runtime_error("the polygon's edges cross each other");
  }
  mark_nesting(cdt);
  std::vector<std::array<int, 3>> tris;
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (f->info().nesting % 2 != 1) continue;
    // CGAL's faces are counter-clockwise.
    tris.push_back({f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info()});
  }
  return tris;
}

}  // namespace crackkit::cells
