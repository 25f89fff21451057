// Private to the one-pass split: each cut triangle or facet re-triangulated
// by CGAL's constrained Delaunay triangulation of its rounded points, the cut
// segments as constraints, and its faces labelled by the segments' sides
// (split_retriangulate.cpp; split.cpp runs one per worker).
#pragma once
#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <span>

#include "split_detail.hpp"

namespace crackkit::fracture_detail {

namespace retri {
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using P2 = K::Point_2;
using Vb = CGAL::Triangulation_vertex_base_with_info_2<uint32_t, K>;
using Fbi = CGAL::Triangulation_face_base_with_info_2<int, K>;
using Fb = CGAL::Constrained_triangulation_face_base_2<K, Fbi>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using CdtBase =
    CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::No_constraint_intersection_requiring_constructions_tag>;
// Its mark_constraint made public: what insert_constraint does, and all it
// does, for a constraint that is an edge already (Retriangulator::run).
struct CDT : CdtBase {
  using CdtBase::mark_constraint;
};
}  // namespace retri

// Re-triangulates one cut triangle (target or wall) with CGAL's constrained
// Delaunay triangulation and labels its faces by the segments' sides.
class Retriangulator {
 public:
  explicit Retriangulator(const Points& pts) : pts_(pts), vh_(pts.size(), retri::CDT::Vertex_handle()) {}

  struct Face {
    std::array<uint32_t, 3> pid;  // oriented with the triangle's own normal
    int label;
  };

  // The common cut: one segment from edge to edge splits the triangle into a
  // triangle and a quad, whose diagonal is chosen as a Delaunay triangulation
  // would (and only among diagonals that leave both halves turning the right
  // way after rounding). Returns false, writing nothing, when the segment is
  // not of that kind or no diagonal is valid: run() then triangulates.
  bool run_one_segment(const std::array<uint32_t, 3>& corners, std::span<const std::vector<uint32_t>> on_edge,
                       const std::vector<uint32_t>& inner, const std::vector<std::array<int, 4>>& segs,
                       std::vector<Face>& faces, std::array<int, 3>& corner_label);
  // corners: the polygon's pids, counter-clockwise about its normal (a
  // triangle, or a wall facet's loop); on_edge[k]: pids on edge k (corner k
  // -> k+1) in order from corner k; inner: pids inside; segs: (start, end,
  // left label, right label) as seen from the polygon's outside (its normal).
  // Fills faces and the label of the region at each corner.
  void run(std::span<const uint32_t> corners, std::span<const std::vector<uint32_t>> on_edge,
           const std::vector<uint32_t>& inner, const std::vector<std::array<int, 4>>& segs, std::vector<Face>& faces,
           std::span<int> corner_label);

 private:
  void flood(int mark);
  const Points& pts_;
  std::vector<retri::CDT::Vertex_handle> vh_;
  std::vector<uint32_t> used_;
  std::vector<std::pair<uint64_t, size_t>> keys_;
  std::vector<retri::CDT::Face_handle> stack_;
  std::vector<int> region_label_;
  retri::CDT cdt_;
};

}  // namespace crackkit::fracture_detail
