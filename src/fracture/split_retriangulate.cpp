// Retriangulator (split_retriangulate.hpp): a cut polygon's constrained
// Delaunay triangulation, its regions flooded between the constraints and
// labelled by the segments on their borders.
#include "split_retriangulate.hpp"

namespace crackkit::fracture_detail {

using retri::CDT;
using retri::P2;

bool Retriangulator::run_one_segment(const std::array<uint32_t, 3>& corners, std::span<const std::vector<uint32_t>> on_edge,
                     const std::vector<uint32_t>& inner, const std::vector<std::array<int, 4>>& segs,
                     std::vector<Face>& faces, std::array<int, 3>& corner_label) {
  if (segs.size() != 1 || !inner.empty()) return false;
  // The boundary, counter-clockwise about the normal: c0, (e0), c1, (e1), c2, (e2).
  std::array<uint32_t, 5> ring;
  std::array<int, 5> corner_at;  // ring slot -> corner index, or -1
  int n = 0;
  for (int e = 0; e < 3; ++e) {
    corner_at[n] = e;
    ring[n++] = corners[e];
    if (on_edge[e].size() > 1) return false;
    for (uint32_t p : on_edge[e]) corner_at[n] = -1, ring[n++] = p;
  }
  if (n != 5) return false;
  const uint32_t S = static_cast<uint32_t>(segs[0][0]), E = static_cast<uint32_t>(segs[0][1]);
  int is = -1, ie = -1;
  for (int i = 0; i < 5; ++i) is = ring[i] == S ? i : is, ie = ring[i] == E ? i : ie;
  if (is < 0 || ie < 0) return false;
  const Vec3 a = pts_[corners[0]], b = pts_[corners[1]], c = pts_[corners[2]];
  Vec3 nrm = cross(b - a, c - a);
  int k = 0;
  for (int i = 1; i < 3; ++i)
    if (std::abs(nrm[i]) > std::abs(nrm[k])) k = i;
  const int u = (k + 1) % 3, v = (k + 2) % 3;
  const CGAL::Orientation ccw = nrm[k] < 0 ? CGAL::RIGHT_TURN : CGAL::LEFT_TURN;
  auto p2 = [&](uint32_t pid) { return P2(pts_[pid][u], pts_[pid][v]); };
  auto turns = [&](uint32_t x, uint32_t y, uint32_t z) { return CGAL::orientation(p2(x), p2(y), p2(z)) == ccw; };
  // Left of S -> E: the ring from E round to S; right: from S round to E.
  size_t first = faces.size();
  auto polygon = [&](int from, int to, int label) {
    std::array<uint32_t, 4> q{};
    int m = 0;
    for (int i = from;; i = (i + 1) % 5) {
      q[m++] = ring[i];
      if (corner_at[i] >= 0) corner_label[corner_at[i]] = label;
      if (i == to) break;
    }
    if (m == 3) {
      if (!turns(q[0], q[1], q[2])) return false;
      faces.push_back({{q[0], q[1], q[2]}, label});
      return true;
    }
    bool d02 = turns(q[0], q[1], q[2]) && turns(q[0], q[2], q[3]);
    bool d13 = turns(q[1], q[2], q[3]) && turns(q[1], q[3], q[0]);
    if (d02 && d13) {  // both valid: the Delaunay one
      CGAL::Oriented_side in = CGAL::side_of_oriented_circle(p2(q[0]), p2(q[1]), p2(q[2]), p2(q[3]));
      d02 = ccw == CGAL::LEFT_TURN ? in != CGAL::ON_POSITIVE_SIDE : in != CGAL::ON_NEGATIVE_SIDE;
    }
    if (d02) {
      faces.push_back({{q[0], q[1], q[2]}, label});
      faces.push_back({{q[0], q[2], q[3]}, label});
    } else if (d13) {
      faces.push_back({{q[1], q[2], q[3]}, label});
      faces.push_back({{q[1], q[3], q[0]}, label});
    } else {
      return false;
    }
    return true;
  };
  if (!polygon(ie, is, segs[0][2]) || !polygon(is, ie, segs[0][3])) {
    faces.resize(first);
    return false;
  }
  return true;
}

void Retriangulator::run(std::span<const uint32_t> corners, std::span<const std::vector<uint32_t>> on_edge,
         const std::vector<uint32_t>& inner, const std::vector<std::array<int, 4>>& segs, std::vector<Face>& faces,
         std::span<int> corner_label) {
  const size_t nc = corners.size();
  Vec3 n{0, 0, 0};
  if (nc == 3) {
    const Vec3 a = pts_[corners[0]], b = pts_[corners[1]], c = pts_[corners[2]];
    n = cross(b - a, c - a);
  } else {  // Newell's normal of the (planar) loop
    for (size_t i = 0; i < nc; ++i) n = n + cross(pts_[corners[i]], pts_[corners[(i + 1) % nc]]);
  }
  int k = 0;
  for (int i = 1; i < 3; ++i)
    if (std::abs(n[i]) > std::abs(n[k])) k = i;
  const bool flip = n[k] < 0;  // the projection on (k+1, k+2) mirrors the triangle
  const int u = (k + 1) % 3, v = (k + 2) % 3;
  cdt_.clear();
  used_.clear();
  auto add = [&](uint32_t pid) {
    const Vec3& p = pts_[pid];
    CDT::Vertex_handle h = cdt_.insert(P2(p[u], p[v]));
    h->info() = pid;
    vh_[pid] = h;
    used_.push_back(pid);
  };
  for (uint32_t p : corners) add(p);
  for (const auto& e : on_edge)
    for (uint32_t p : e) add(p);
  for (uint32_t p : inner) add(p);
  if (cdt_.number_of_vertices() != used_.size()) special("two points of one cut face project onto one point");
  // A constraint through another point is split there by the CDT: then it
  // is no longer an edge, and the point lies on it after rounding.
  auto constrain = [&](uint32_t p, uint32_t q) {
    // Most constraints (the polygon's border pieces) are edges already:
    // CGAL's insert_constraint would find the edge (walking round p, an
    // orientation test per neighbour, exact where they are nearly
    // collinear, as border points are) and mark it, nothing else. Marked
    // here directly, the triangulation is the same, in the same order.
    CDT::Face_handle f;
    int i;
    if (cdt_.dimension() == 2 && cdt_.is_edge(vh_[p], vh_[q], f, i)) {
      cdt_.mark_constraint(f, i);
      return;
    }
    cdt_.insert_constraint(vh_[p], vh_[q]);
    if (!cdt_.is_edge(vh_[p], vh_[q])) special("a cut segment passes through a point after rounding");
  };
  try {
    for (size_t e = 0; e < nc; ++e) {
      uint32_t prev = corners[e];
      for (uint32_t p : on_edge[e]) {
        constrain(prev, p);
        prev = p;
      }
      constrain(prev, corners[(e + 1) % nc]);
    }
    for (const auto& s : segs) constrain(static_cast<uint32_t>(s[0]), static_cast<uint32_t>(s[1]));
  } catch (const CDT::Intersection_of_constraints_exception&) {
    special("cut segments cross after rounding");
  }
  // Segment lookup by its end points.
  keys_.clear();
  for (size_t i = 0; i < segs.size(); ++i) {
    uint32_t p = static_cast<uint32_t>(segs[i][0]), q = static_cast<uint32_t>(segs[i][1]);
    keys_.push_back({(static_cast<uint64_t>(std::min(p, q)) << 32) | std::max(p, q), i});
  }
  std::sort(keys_.begin(), keys_.end());

  // Outside the triangle: reached from the infinite face without crossing a constraint.
  for (auto f = cdt_.all_faces_begin(); f != cdt_.all_faces_end(); ++f) f->info() = -3;
  stack_.clear();
  CDT::Face_circulator fc = cdt_.incident_faces(cdt_.infinite_vertex()), done = fc;
  do {
    fc->info() = -2;
    stack_.push_back(fc);
  } while (++fc != done);
  flood(-2);
  int regions = 0;
  region_label_.clear();
  for (auto f = cdt_.finite_faces_begin(); f != cdt_.finite_faces_end(); ++f) {
    if (f->info() != -3) continue;
    f->info() = regions;
    stack_.push_back(f);
    flood(regions);
    region_label_.push_back(INT32_MIN);
    ++regions;
  }
  // Each region's label from the segments on its border.
  for (auto f = cdt_.finite_faces_begin(); f != cdt_.finite_faces_end(); ++f) {
    if (f->info() < 0) continue;
    for (int i = 0; i < 3; ++i) {
      if (!f->is_constrained(i)) continue;
      uint32_t p = f->vertex(CDT::ccw(i))->info(), q = f->vertex(CDT::cw(i))->info();  // f is left of p -> q
      uint64_t key = (static_cast<uint64_t>(std::min(p, q)) << 32) | std::max(p, q);
      auto it = std::lower_bound(keys_.begin(), keys_.end(), std::make_pair(key, size_t{0}));
      if (it == keys_.end() || it->first != key) continue;  // a border piece
      const auto& s = segs[it->second];
      bool left = (static_cast<uint32_t>(s[0]) == p) != flip;
      int l = left ? s[2] : s[3];
      int& r = region_label_[f->info()];
      if (r == INT32_MIN) r = l;
      else if (r != l) special("a cut face's sides disagree (rounding)");
    }
  }
  for (int r : region_label_)
    if (r == INT32_MIN) special("a cut face region has no segment on its border");
  for (auto f = cdt_.finite_faces_begin(); f != cdt_.finite_faces_end(); ++f) {
    if (f->info() < 0) continue;
    Face o;
    o.pid = {f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info()};
    if (flip) std::swap(o.pid[1], o.pid[2]);
    o.label = region_label_[f->info()];
    faces.push_back(o);
  }
  for (size_t i = 0; i < nc; ++i) {
    corner_label[i] = INT32_MIN;
    CDT::Face_circulator g = cdt_.incident_faces(vh_[corners[i]]), end = g;
    do {
      if (!cdt_.is_infinite(g) && g->info() >= 0) {
        corner_label[i] = region_label_[g->info()];
        break;
      }
    } while (++g != end);
  }
  for (uint32_t p : used_) vh_[p] = CDT::Vertex_handle();
}

void Retriangulator::flood(int mark) {
  while (!stack_.empty()) {
    CDT::Face_handle f = stack_.back();
    stack_.pop_back();
    for (int i = 0; i < 3; ++i) {
      if (f->is_constrained(i)) continue;
      CDT::Face_handle g = f->neighbor(i);
      if (g->info() != -3) continue;
      g->info() = mark;
      stack_.push_back(g);
    }
  }
}

}  // namespace crackkit::fracture_detail
