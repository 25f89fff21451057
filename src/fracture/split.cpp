// The one-pass split of fracture (docs/fracture.md, "Method"): the target is
// cut once against the pattern's walls, each shared wall taken once, and the
// cells are read off the pattern instead of being found by point-in-volume
// tests.
//
// Why it is exact and cheap. The walls tile the pattern's region: two walls
// meet only along a shared wall edge or vertex. So inside one target triangle
// t the cut segments t ∩ w meet only where a wall edge crosses t, and inside
// one wall triangle w they meet only where a target edge crosses w: no two
// segments cross anywhere else, and no segment-segment intersection is ever
// computed. Every new vertex is one of two kinds,
//   X = a target edge crossing a wall triangle,
//   Y = a wall edge crossing a target triangle,
// and whether it exists, and which of its segment's two ends it is, is decided
// by orientation predicates on the input doubles only (CGAL's Epick
// orientation: a floating-point filter, exact arithmetic only where the
// filter cannot decide) — the indirect-predicate idea of Attene, "Indirect
// Predicates for Geometric Constructions" (CAD 2020), in its simplest form:
// the construction is never compared, only its defining input. Which cell lies
// on which side of a segment follows from the segment's direction along
// n_t × n_w (left of it, seen from t's outside, is the wall's back, its own
// cell); which side of a segment on a wall is inside the target follows the
// same way. Only the points are rounded to doubles, and each cut triangle is
// re-triangulated by CGAL's constrained Delaunay triangulation of those
// rounded points with the known segments as constraints.
//
// Special position (a predicate that is zero: a target vertex on a wall's
// plane, an edge through a wall edge, coplanar faces) and the rare rounding
// accident (two new points on one double, constraints that cross after
// rounding) throw NotGeneralPosition; fracture() then moves the pattern by a
// tiny amount and cuts again (simulation of simplicity done for real: the
// crack's exact position is arbitrary anyway, and the moved input is cut
// exactly).
//
// Facets. Coplanar triangles that a crack crosses are cut as one polygon: on
// the walls, those coplanar in pattern space with the same cells (each quad
// of an extruded wall); on the target, cut triangles that are coplanar on
// the input doubles and carry one attribute field (the caller's JoinTest).
// A crossing point on an edge inside a facet is left out, the two segments
// meeting there (one ends, one starts, same cells: known from the same
// signs) joined: no decision changes, only fewer points and triangles.
//
// split_cgal.cpp's per-volume corefinement stays as the test oracle.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <memory>
#include <numeric>
#include <span>

#include "crackkit/fracture_split.hpp"
#include "crackkit/parallel.hpp"

namespace crackkit::fracture_detail {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using P3 = K::Point_3;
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
using Clock = std::chrono::steady_clock;

constexpr uint32_t kNone = UINT32_MAX;

double secs(Clock::time_point a) { return std::chrono::duration<double>(Clock::now() - a).count(); }

[[noreturn]] void special(const char* what) { throw NotGeneralPosition{what}; }

// Sign of ((b - a) x (c - a)) . (d - a), exactly.
int orient(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  return static_cast<int>(
      CGAL::orientation(P3(a.x, a.y, a.z), P3(b.x, b.y, b.z), P3(c.x, c.y, c.z), P3(d.x, d.y, d.z)));
}

// The hot orientations of the cut, orient(p, q, r, s) with p, q (and r) fixed
// over several calls: CGAL's Epick filter for it (Static_filters/
// Orientation_3.h) with the fixed points' differences and minor computed
// once, the same operations in the same order, so the same decisions; where
// that filter cannot decide, CGAL's whole predicate (the filter again, then
// intervals, then exact arithmetic).
int orient_decided(double det, double mx, double my, double mz, const Vec3& p, const Vec3& q, const Vec3& r,
                   const Vec3& s) {
  const double eps = 5.1107127829973299e-15 * mx * my * mz;
  const double lo = std::min({mx, my, mz}), hi = std::max({mx, my, mz});
  if (lo < 1e-97) {
    if (lo == 0) return 0;
  } else if (hi < 1e102) {
    if (det > eps) return 1;
    if (det < -eps) return -1;
  }
  return orient(p, q, r, s);
}
struct OrientFrom {  // p, q fixed
  const Vec3 &p, &q;
  double pqx, pqy, pqz, ax, ay, az;
  OrientFrom(const Vec3& p_, const Vec3& q_) : p(p_), q(q_) {
    pqx = q.x - p.x, pqy = q.y - p.y, pqz = q.z - p.z;
    ax = std::abs(pqx), ay = std::abs(pqy), az = std::abs(pqz);
  }
  int operator()(const Vec3& r, const Vec3& s) const {
    const double prx = r.x - p.x, pry = r.y - p.y, prz = r.z - p.z;
    const double psx = s.x - p.x, psy = s.y - p.y, psz = s.z - p.z;
    const double mx = std::max({ax, std::abs(prx), std::abs(psx)});
    const double my = std::max({ay, std::abs(pry), std::abs(psy)});
    const double mz = std::max({az, std::abs(prz), std::abs(psz)});
    const double m01 = pqx * pry - prx * pqy, m02 = pqx * psy - psx * pqy, m12 = prx * psy - psx * pry;
    return orient_decided(m01 * psz - m02 * prz + m12 * pqz, mx, my, mz, p, q, r, s);
  }
};
struct PlaneSide {  // orient(p, q, r, s): p, q, r fixed
  const Vec3 &p, &q, &r;
  double pqx, pqy, pqz, prx, pry, prz, m01, ax, ay, az;
  PlaneSide(const Vec3& p_, const Vec3& q_, const Vec3& r_) : p(p_), q(q_), r(r_) {
    pqx = q.x - p.x, pqy = q.y - p.y, pqz = q.z - p.z;
    prx = r.x - p.x, pry = r.y - p.y, prz = r.z - p.z;
    m01 = pqx * pry - prx * pqy;
    ax = std::max(std::abs(pqx), std::abs(prx)), ay = std::max(std::abs(pqy), std::abs(pry));
    az = std::max(std::abs(pqz), std::abs(prz));
  }
  int operator()(const Vec3& s) const {
    const double psx = s.x - p.x, psy = s.y - p.y, psz = s.z - p.z;
    const double m02 = pqx * psy - psx * pqy, m12 = prx * psy - psx * pry;
    return orient_decided(m01 * psz - m02 * prz + m12 * pqz, std::max(ax, std::abs(psx)), std::max(ay, std::abs(psy)),
                          std::max(az, std::abs(psz)), p, q, r, s);
  }
};

// Whether the line through a, b meets the triangle q inside (+1), outside (0),
// or on its border (special position), from the three edge orientations.
int line_through_triangle(const Vec3& a, const Vec3& b, const Vec3* q) {
  const OrientFrom ab(a, b);
  int s0 = ab(q[0], q[1]), s1 = ab(q[1], q[2]), s2 = ab(q[2], q[0]);
  if (s0 != 0 && s0 == s1 && s1 == s2) return 1;
  bool pos = s0 > 0 || s1 > 0 || s2 > 0, neg = s0 < 0 || s1 < 0 || s2 < 0;
  if (pos && neg) return 0;
  special("an edge of the target passes through an edge of a crack wall (or the reverse)");
}

struct EdgeKey {
  uint64_t edge;  // lo << 32 | hi
  uint32_t tri;
  bool operator==(const EdgeKey& o) const { return edge == o.edge && tri == o.tri; }
};
struct EdgeKeyHash {
  // splitmix64's finaliser over both words: the low bits (the table's index)
  // depend on every bit of the key.
  static uint64_t mix(uint64_t x) {
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
    return x ^ (x >> 31);
  }
  size_t operator()(const EdgeKey& k) const { return static_cast<size_t>(mix(k.edge ^ mix(k.tri + 0x9E3779B97F4A7C15ULL))); }
};
// Open addressing from an EdgeKey to a point id (std::unordered_map
// allocates a node per entry; this is the hot map of the cut).
class EdgeMap {
 public:
  explicit EdgeMap(size_t n) {
    size_t cap = 64;
    while (cap < 2 * n) cap <<= 1;
    keys_.resize(cap);
    vals_.assign(cap, kEmpty);
  }
  // The value at `k`, and whether it was just inserted (as kNone).
  std::pair<uint32_t*, bool> try_emplace(const EdgeKey& k) {
    size_t mask = keys_.size() - 1;
    for (size_t i = EdgeKeyHash()(k) & mask;; i = (i + 1) & mask) {
      if (vals_[i] == kEmpty) {
        if (++size_ * 2 > keys_.size()) {
          grow();
          return try_emplace(k);
        }
        keys_[i] = k;
        vals_[i] = kNone;
        return {&vals_[i], true};
      }
      if (keys_[i] == k) return {&vals_[i], false};
    }
  }

 private:
  static constexpr uint32_t kEmpty = UINT32_MAX - 1;
  void grow() {
    std::vector<EdgeKey> keys = std::move(keys_);
    std::vector<uint32_t> vals = std::move(vals_);
    keys_.assign(keys.size() * 2, EdgeKey{});
    vals_.assign(keys.size() * 2, kEmpty);
    size_ = 0;
    for (size_t i = 0; i < keys.size(); ++i)
      if (vals[i] != kEmpty) *try_emplace(keys[i]).first = vals[i];
  }
  std::vector<EdgeKey> keys_;
  std::vector<uint32_t> vals_;
  size_t size_ = 0;
};

struct PosHash {
  size_t operator()(const Vec3& p) const {
    auto bits = [](double d) {
      d = d == 0 ? 0.0 : d;
      uint64_t u;
      std::memcpy(&u, &d, 8);
      return u;
    };
    uint64_t x = bits(p.x) * 0x9E3779B97F4A7C15ULL;
    x ^= bits(p.y) + 0x7F4A7C159E3779B9ULL + (x << 6) + (x >> 2);
    x ^= bits(p.z) * 0xC2B2AE3D27D4EB4FULL + (x << 6) + (x >> 2);
    return static_cast<size_t>(x ^ (x >> 31));
  }
};

// Open addressing over the crossing points' positions (std::unordered_set
// allocates a node per point): whether a position was met already.
class FreshSet {
 public:
  explicit FreshSet(const std::vector<Vec3>& points, size_t n) : points_(points) {
    size_t cap = 64;
    while (cap < 2 * n) cap <<= 1;
    slots_.assign(cap, kNone);
  }
  // Adds points_[id] unless a point at its position is there; false then.
  bool insert(uint32_t id) {
    if (2 * ++size_ > slots_.size()) grow();
    return place(id);
  }

 private:
  bool place(uint32_t id) {
    const Vec3& p = points_[id];
    const size_t mask = slots_.size() - 1;
    for (size_t i = PosHash()(p) & mask;; i = (i + 1) & mask) {
      if (slots_[i] == kNone) {
        slots_[i] = id;
        return true;
      }
      if (points_[slots_[i]] == p) return false;
    }
  }
  void grow() {
    std::vector<uint32_t> old = std::move(slots_);
    slots_.assign(old.size() * 2, kNone);
    for (uint32_t id : old)
      if (id != kNone) place(id);
  }
  const std::vector<Vec3>& points_;
  std::vector<uint32_t> slots_;
  size_t size_ = 0;
};

// One end of a segment t ∩ w.
struct End {
  uint32_t pid = kNone;
  int8_t tedge = -1;  // on edge k (corner k -> k+1) of the target triangle, or -1 (a Y point)
  int8_t wedge = -1;  // on edge k of the wall triangle, or -1 (an X point)
};
struct Segment {
  uint32_t t, w;
  End start, end;  // along n_t x n_w
};

// Points: target vertices, then wall vertices, then the new crossing points.
struct Points {
  const GeoMesh* target;
  const GeoMesh* walls;
  std::vector<Vec3> fresh;
  std::vector<double> param;  // of a fresh point along its edge (lo -> hi)
  uint32_t nt, nw;
  const Vec3& operator[](uint32_t pid) const {
    if (pid < nt) return target->points[pid];
    if (pid < nt + nw) return walls->points[pid - nt];
    return fresh[pid - nt - nw];
  }
  uint32_t size() const { return nt + nw + static_cast<uint32_t>(fresh.size()); }
};

// A point on the segment a -> b where the plane (o, n) crosses it.
Vec3 crossing(const Vec3& a, const Vec3& b, const Vec3& o, const Vec3& n, double& lambda) {
  double da = dot(n, a - o), db = dot(n, b - o);
  lambda = da / (da - db);
  lambda = std::min(1.0, std::max(0.0, lambda));
  return a + (b - a) * lambda;
}

// Re-triangulates one cut triangle (target or wall) with CGAL's constrained
// Delaunay triangulation and labels its faces by the segments' sides.
class Retriangulator {
 public:
  explicit Retriangulator(const Points& pts) : pts_(pts), vh_(pts.size(), CDT::Vertex_handle()) {}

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
  // corners: the polygon's pids, counter-clockwise about its normal (a
  // triangle, or a wall facet's loop); on_edge[k]: pids on edge k (corner k
  // -> k+1) in order from corner k; inner: pids inside; segs: (start, end,
  // left label, right label) as seen from the polygon's outside (its normal).
  // Fills faces and the label of the region at each corner.
  void run(std::span<const uint32_t> corners, std::span<const std::vector<uint32_t>> on_edge,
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

 private:
  void flood(int mark) {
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
  const Points& pts_;
  std::vector<CDT::Vertex_handle> vh_;
  std::vector<uint32_t> used_;
  std::vector<std::pair<uint64_t, size_t>> keys_;
  std::vector<CDT::Face_handle> stack_;
  std::vector<int> region_label_;
  CDT cdt_;
};

// Vertex-connected components of the triangles not in `skip`.
struct Components {
  std::vector<uint32_t> parent;
  uint32_t find(uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  Components(const GeoMesh& g, const std::vector<char>& skip) : parent(g.tris.size()) {
    std::iota(parent.begin(), parent.end(), 0);
    std::vector<uint32_t> at(g.points.size(), kNone);
    for (uint32_t t = 0; t < g.tris.size(); ++t) {
      if (skip[t]) continue;
      for (uint32_t v : g.tris[t]) {
        if (at[v] == kNone) {
          at[v] = t;
        } else {
          uint32_t x = find(at[v]), y = find(t);
          if (x != y) parent[std::max(x, y)] = std::min(x, y);
        }
      }
    }
  }
};

// A fixed set of directions no mesh is likely to align with.
const Vec3 kRayDirs[4] = {{0.5773502691896258, 0.5773719, 0.5772986},
                          {-0.2672612419124244, 0.8017837257372732, 0.5345224838248488},
                          {0.7071067811865476, -0.0001234, -0.7071067811865475},
                          {-0.4082482904638631, -0.4082482904638630, 0.8164965809277260}};

// Moeller-Trumbore with the barycentrics, for the rare untouched components.
bool ray_tri(Vec3 o, Vec3 d, Vec3 a, Vec3 b, Vec3 c, double& t, double& u, double& v) {
  Vec3 e1 = b - a, e2 = c - a, pv = cross(d, e2);
  double det = dot(e1, pv);
  if (std::abs(det) < 1e-300) return false;
  double inv = 1 / det;
  Vec3 tv = o - a;
  u = dot(tv, pv) * inv;
  if (u < 0 || u > 1) return false;
  Vec3 qv = cross(tv, e1);
  v = dot(d, qv) * inv;
  if (v < 0 || u + v > 1) return false;
  t = dot(e2, qv) * inv;
  return t > 0;
}
bool near_border(double u, double v) { return u < 1e-9 || v < 1e-9 || u + v > 1 - 1e-9; }

// The cell containing p (cell_count: none), by the nearest wall a ray meets.
int cell_at(const Walls& walls, Vec3 p) {
  const GeoMesh& g = walls.mesh;
  for (const Vec3& d : kRayDirs) {
    double best = 1e300;
    int bw = -1;
    bool clear = true;
    for (uint32_t w = 0; w < g.tris.size() && clear; ++w) {
      double t, u, v;
      const auto& tr = g.tris[w];
      if (!ray_tri(p, d, g.points[tr[0]], g.points[tr[1]], g.points[tr[2]], t, u, v)) continue;
      if (near_border(u, v) || std::abs(t - best) <= 1e-9 * std::max(t, best)) clear = false;
      if (t < best) best = t, bw = static_cast<int>(w);
    }
    if (!clear) continue;
    if (bw < 0) return walls.cell_count;
    const auto& tr = g.tris[bw];
    int s = orient(g.points[tr[0]], g.points[tr[1]], g.points[tr[2]], p);
    if (s == 0) special("a target point lies on a crack wall");
    int c = walls.cells[bw][s > 0 ? 1 : 0];
    return c < 0 ? walls.cell_count : c;
  }
  special("no clear ray from an uncut target part to the crack walls");
}

// Whether p is inside the closed target, by ray parity.
bool inside_target(const GeoMesh& g, Vec3 p) {
  for (const Vec3& d : kRayDirs) {
    int hits = 0;
    bool clear = true;
    for (const auto& tr : g.tris) {
      double t, u, v;
      if (!ray_tri(p, d, g.points[tr[0]], g.points[tr[1]], g.points[tr[2]], t, u, v)) continue;
      if (near_border(u, v)) {
        clear = false;
        break;
      }
      ++hits;
    }
    if (clear) return hits % 2 == 1;
  }
  special("no clear ray from an uncut crack wall to the target");
}

}  // namespace

namespace {

// Facets grown over the triangles `member` marks, joined where `twin`
// (3 t + k -> 3 u + j, or UINT32_MAX) allows: from the lowest free triangle,
// breadth first, a neighbour across a twin edge joins when its third corner
// is new to the facet. So a facet is a tree of triangles, a disk whose
// corners all lie on its boundary, one simple loop; a triangle whose corner
// is already there (a fan closing, a loop of cracks round a vertex) starts
// another facet.
template <class Twin>
void grow_facets(const GeoMesh& g, const std::vector<uint8_t>& member, Twin&& twin, Facets& out) {
  out.list.clear();
  out.of.assign(g.tris.size(), UINT32_MAX);
  out.slot.resize(g.tris.size());
  std::vector<uint32_t> stamp(g.points.size(), UINT32_MAX);  // the facet a point is a corner of
  std::vector<uint32_t> queue;
  std::vector<uint32_t> joined;                // triangle edges inside the facet
  std::vector<std::array<uint32_t, 3>> bound;  // (from, to, 3 t + k)
  for (uint32_t t0 = 0; t0 < g.tris.size(); ++t0) {
    if (!member[t0] || out.of[t0] != UINT32_MAX) continue;
    const uint32_t id = static_cast<uint32_t>(out.list.size());
    Facets::Facet f;
    queue.assign(1, t0);
    joined.clear();
    out.of[t0] = id;
    for (uint32_t v : g.tris[t0]) stamp[v] = id;
    for (size_t qi = 0; qi < queue.size(); ++qi) {
      const uint32_t q = queue[qi];
      for (int k = 0; k < 3; ++k) {
        const uint32_t uj = twin(3 * q + static_cast<uint32_t>(k));
        if (uj == UINT32_MAX) continue;
        const uint32_t u = uj / 3, far = g.tris[u][(uj % 3 + 2) % 3];
        if (!member[u] || out.of[u] != UINT32_MAX || stamp[far] == id) continue;
        out.of[u] = id;
        stamp[far] = id;
        joined.push_back(3 * q + static_cast<uint32_t>(k));
        joined.push_back(uj);
        queue.push_back(u);
      }
    }
    std::sort(queue.begin(), queue.end());
    f.tris = queue;
    if (f.tris.size() == 1) {
      out.slot[t0] = {0, 1, 2};
      f.loop = {g.tris[t0][0], g.tris[t0][1], g.tris[t0][2]};
      out.list.push_back(std::move(f));
      continue;
    }
    std::sort(joined.begin(), joined.end());
    bound.clear();
    for (uint32_t t : f.tris) {
      out.slot[t] = {-1, -1, -1};
      for (uint32_t k = 0; k < 3; ++k)
        if (!std::binary_search(joined.begin(), joined.end(), 3 * t + k))
          bound.push_back({g.tris[t][k], g.tris[t][(k + 1) % 3], 3 * t + k});
    }
    std::sort(bound.begin(), bound.end());  // one edge from each corner: a simple loop
    const std::array<uint32_t, 3>* e = &bound[0];
    do {
      out.slot[(*e)[2] / 3][(*e)[2] % 3] = static_cast<int32_t>(f.loop.size());
      f.loop.push_back((*e)[0]);
      e = &*std::lower_bound(bound.begin(), bound.end(), std::array<uint32_t, 3>{(*e)[1], 0, 0});
    } while (e != &bound[0] && f.loop.size() <= bound.size());
    out.list.push_back(std::move(f));
  }
}

// Per directed edge (a << 32 | b), sorted, with its triangle edge 3 t + k.
std::vector<std::pair<uint64_t, uint32_t>> half_edges(const GeoMesh& g) {
  std::vector<std::pair<uint64_t, uint32_t>> half;
  half.reserve(3 * g.tris.size());
  for (uint32_t t = 0; t < g.tris.size(); ++t)
    for (int k = 0; k < 3; ++k)
      half.emplace_back((static_cast<uint64_t>(g.tris[t][k]) << 32) | g.tris[t][(k + 1) % 3], 3 * t + k);
  std::sort(half.begin(), half.end());
  return half;
}

// Per triangle edge: the one triangle edge on it the other way when exactly
// two triangles hold it, and `join(t, k, u, j)` says so (the edge is t's
// corner k -> k+1, u's corner j -> j+1); else UINT32_MAX.
template <class Join>
std::vector<uint32_t> twins_where(const GeoMesh& g, Join&& join) {
  auto half = half_edges(g);
  std::vector<uint32_t> twin(half.size(), UINT32_MAX);
  auto count = [&](uint64_t key) {
    auto r = std::equal_range(half.begin(), half.end(), std::make_pair(key, 0u),
                              [](const auto& x, const auto& y) { return x.first < y.first; });
    return std::make_pair(r.first, r.second - r.first);
  };
  for (size_t i = 0; i < half.size(); ++i) {
    uint32_t a = static_cast<uint32_t>(half[i].first >> 32), b = static_cast<uint32_t>(half[i].first);
    auto [same, ns] = count(half[i].first);
    auto [other, no] = count((static_cast<uint64_t>(b) << 32) | a);
    if (ns != 1 || no != 1) continue;
    uint32_t tk = half[i].second, uj = other->second;
    if (join(tk / 3, static_cast<int>(tk % 3), uj / 3, static_cast<int>(uj % 3))) twin[tk] = uj;
  }
  return twin;
}

}  // namespace

void find_facets(Walls& walls) {
  const GeoMesh& g = walls.mesh;
  const std::vector<Vec3>& pp = g.points;  // in pattern space
  // Joined across an edge held by exactly two triangles, opposite ways, with
  // the same cells, whose four corners are coplanar in pattern space.
  std::vector<uint32_t> twin = twins_where(g, [&](uint32_t t, int k, uint32_t u, int j) {
    if (walls.cells[u] != walls.cells[t]) return false;
    const auto &a = g.tris[t], &b = g.tris[u];
    return orient(pp[a[k]], pp[a[(k + 1) % 3]], pp[a[(k + 2) % 3]], pp[b[(j + 2) % 3]]) == 0;
  });
  auto facets = std::make_shared<Facets>();
  grow_facets(g, std::vector<uint8_t>(g.tris.size(), 1), [&](uint32_t tk) { return twin[tk]; }, *facets);
  walls.facets = std::move(facets);
}

std::vector<SplitPart> split_by_walls(const GeoMesh& target, bool target_closed, bool caps, const Walls& walls,
                                      const JoinTest& joins, unsigned threads, OnePassTimings* timings,
                                      SplitCounts* counts) {
  OnePassTimings tm_local;
  SplitCounts ct_local;
  OnePassTimings& T = timings ? *timings : tm_local;
  SplitCounts& C = counts ? *counts : ct_local;
  caps = caps && target_closed;
  const GeoMesh& W = walls.mesh;
  const Facets& WF = *walls.facets;
  const int rest = walls.cell_count;
  auto cell_label = [&](int c) { return c < 0 ? rest : c; };

  // 1. Pairs of target and wall triangles whose (closed, exact) boxes meet,
  // through a uniform grid over the walls' box: each wall listed in the cells
  // its box covers, each target triangle looks in the cells its box covers.
  auto t0 = Clock::now();
  struct Box {
    double lo[3], hi[3];
  };
  auto tri_box = [](const GeoMesh& g, uint32_t t) {
    Box b;
    const auto& tr = g.tris[t];
    for (int k = 0; k < 3; ++k) {
      double x = g.points[tr[0]][k], y = g.points[tr[1]][k], z = g.points[tr[2]][k];
      b.lo[k] = std::min({x, y, z});
      b.hi[k] = std::max({x, y, z});
    }
    return b;
  };
  auto meet = [](const Box& a, const Box& b) {
    for (int k = 0; k < 3; ++k)
      if (a.hi[k] < b.lo[k] || b.hi[k] < a.lo[k]) return false;
    return true;
  };
  std::vector<Box> wbox(W.tris.size());
  double wlo[3] = {1e300, 1e300, 1e300}, whi[3] = {-1e300, -1e300, -1e300};
  for (uint32_t w = 0; w < W.tris.size(); ++w) {
    wbox[w] = tri_box(W, w);
    for (int k = 0; k < 3; ++k) wlo[k] = std::min(wlo[k], wbox[w].lo[k]), whi[k] = std::max(whi[k], wbox[w].hi[k]);
  }
  // About 8 cells per wall triangle, shaped like the walls' box.
  double ext[3], vol = 1;
  for (int k = 0; k < 3; ++k) ext[k] = std::max(whi[k] - wlo[k], 1e-300), vol *= ext[k];
  double cell = std::cbrt(vol / std::max<double>(8.0 * W.tris.size(), 1.0));
  int64_t n[3];
  for (int k = 0; k < 3; ++k) n[k] = std::clamp<int64_t>(static_cast<int64_t>(ext[k] / std::max(cell, 1e-300)), 1, 256);
  auto cell_of = [&](double x, int k) {
    return std::clamp<int64_t>(static_cast<int64_t>((x - wlo[k]) / ext[k] * static_cast<double>(n[k])), 0, n[k] - 1);
  };
  std::vector<uint32_t> cstart(static_cast<size_t>(n[0] * n[1] * n[2]) + 1, 0), clist;
  auto for_cells = [&](const Box& b, auto&& f) {
    int64_t lo[3], hi[3];
    for (int k = 0; k < 3; ++k) lo[k] = cell_of(b.lo[k], k), hi[k] = cell_of(b.hi[k], k);
    for (int64_t z = lo[2]; z <= hi[2]; ++z)
      for (int64_t y = lo[1]; y <= hi[1]; ++y)
        for (int64_t x = lo[0]; x <= hi[0]; ++x) f(static_cast<size_t>((z * n[1] + y) * n[0] + x));
  };
  for (uint32_t w = 0; w < W.tris.size(); ++w) for_cells(wbox[w], [&](size_t c) { ++cstart[c + 1]; });
  for (size_t c = 0; c + 1 < cstart.size(); ++c) cstart[c + 1] += cstart[c];
  clist.resize(cstart.back());
  {
    std::vector<uint32_t> fill(cstart.begin(), cstart.end() - 1);
    for (uint32_t w = 0; w < W.tris.size(); ++w) for_cells(wbox[w], [&](size_t c) { clist[fill[c]++] = w; });
  }
  const Box all{{wlo[0], wlo[1], wlo[2]}, {whi[0], whi[1], whi[2]}};
  // Runs of target triangles over the workers, their pairs joined in order.
  const uint32_t tri_run = 512;
  std::vector<std::vector<std::pair<uint32_t, uint32_t>>> run_pairs((target.tris.size() + tri_run - 1) / tri_run);
  std::vector<std::vector<uint32_t>> stamps(worker_count(threads));
  parallel_for(run_pairs.size(), threads, [&](size_t r, unsigned worker) {
    std::vector<uint32_t>& stamp = stamps[worker];
    if (stamp.empty()) stamp.assign(W.tris.size(), UINT32_MAX);
    std::vector<uint32_t> mine;
    const uint32_t end = static_cast<uint32_t>(std::min<size_t>(target.tris.size(), (r + 1) * size_t{tri_run}));
    for (uint32_t t = static_cast<uint32_t>(r) * tri_run; t < end; ++t) {
      Box b = tri_box(target, t);
      if (!meet(b, all)) continue;
      mine.clear();
      for_cells(b, [&](size_t c) {
        for (uint32_t i = cstart[c]; i < cstart[c + 1]; ++i) {
          uint32_t w = clist[i];
          if (stamp[w] == t) continue;
          stamp[w] = t;
          if (meet(b, wbox[w])) mine.push_back(w);
        }
      });
      std::sort(mine.begin(), mine.end());  // pairs by (t, w): deterministic
      for (uint32_t w : mine) run_pairs[r].emplace_back(t, w);
    }
  });
  std::vector<std::pair<uint32_t, uint32_t>> pairs;
  {
    size_t n = 0;
    for (const auto& rp : run_pairs) n += rp.size();
    pairs.reserve(n);
    for (const auto& rp : run_pairs) pairs.insert(pairs.end(), rp.begin(), rp.end());
  }
  C.pairs = pairs.size();
  T.select += secs(t0);

  // 2. Segments t ∩ w and their end points, by exact predicates.
  auto t1 = Clock::now();
  Points pts{&target, &W, {}, {}, static_cast<uint32_t>(target.points.size()), static_cast<uint32_t>(W.points.size())};
  std::unique_ptr<FreshSet> fresh_at;  // once the points' number is known
  std::vector<Segment> segs;
  auto fresh_point = [&](Vec3 p, double lambda, const Vec3* corners_a, const Vec3* corners_b) {
    for (int k = 0; k < 3; ++k)
      if (p == corners_a[k] || p == corners_b[k]) special("a crossing point rounds onto a vertex");
    pts.fresh.push_back(p);
    if (!fresh_at->insert(static_cast<uint32_t>(pts.fresh.size() - 1)))
      special("two crossing points round to one position");
    pts.param.push_back(lambda);
    return pts.nt + pts.nw + static_cast<uint32_t>(pts.fresh.size() - 1);
  };
  // First, in parallel over runs of pairs: each pair's exact predicates and
  // crossing points. A point on an edge that two target triangles (or walls)
  // share is found from both, to the same bits: it is built on the edge's
  // canonical direction.
  struct Found {
    EdgeKey key;      // (target edge, wall) for an X point, (wall edge, target triangle) for a Y point
    Vec3 point;
    double lambda;
    int8_t edge;      // on this edge of the target triangle (X) or of the wall (Y)
    bool x, start;
  };
  struct Cut {
    size_t pair;
    std::array<Found, 2> end;
  };
  const size_t run = 512;
  std::vector<std::vector<Cut>> cuts((pairs.size() + run - 1) / run);
  parallel_for(cuts.size(), threads, [&](size_t c, unsigned) {
    for (size_t pi = c * run; pi < std::min(pairs.size(), (c + 1) * run); ++pi) {
      auto [t, w] = pairs[pi];
      const auto& tt = target.tris[t];
      const auto& wt = W.tris[w];
      const Vec3 P[3] = {target.points[tt[0]], target.points[tt[1]], target.points[tt[2]]};
      const Vec3 Q[3] = {W.points[wt[0]], W.points[wt[1]], W.points[wt[2]]};
      int sT[3], sW[3];
      const PlaneSide wall_plane(Q[0], Q[1], Q[2]);
      for (int i = 0; i < 3; ++i) {
        sT[i] = wall_plane(P[i]);
        if (sT[i] == 0) special("a target vertex lies on a crack wall's plane");
      }
      if (sT[0] == sT[1] && sT[1] == sT[2]) continue;
      const PlaneSide target_plane(P[0], P[1], P[2]);
      for (int j = 0; j < 3; ++j) {
        sW[j] = target_plane(Q[j]);
        if (sW[j] == 0) special("a crack wall's vertex lies on a target triangle's plane");
      }
      if (sW[0] == sW[1] && sW[1] == sW[2]) continue;
      Found found[6];
      int n = 0;
      // The edges of one triangle (vertex ids, signs against the other
      // triangle's plane, points of `mesh`) that cross the other triangle
      // (corners o). `entry_sign`: the sign of the first corner of the edge
      // along which the segment enters this triangle (along n_t x n_w: -1 for
      // the target, whose entry edge starts behind the wall; +1 for the wall).
      auto cross_edges = [&](const std::array<uint32_t, 3>& ids, const int* sg, const GeoMesh& mesh, const Vec3* o,
                             uint32_t other, int entry_sign, bool x) {
        for (int i = 0; i < 3; ++i) {
          int k = (i + 1) % 3;
          if (sg[i] == sg[k]) continue;
          uint32_t lo = std::min(ids[i], ids[k]), hi = std::max(ids[i], ids[k]);
          const Vec3 &A = mesh.points[lo], &B = mesh.points[hi];
          if (!line_through_triangle(A, B, o)) continue;
          if (n == 6) special("too many crossings");
          Found& f = found[n++];
          f.key = EdgeKey{(static_cast<uint64_t>(lo) << 32) | hi, other};
          f.point = crossing(A, B, o[0], cross(o[1] - o[0], o[2] - o[0]), f.lambda);
          f.edge = static_cast<int8_t>(i);
          f.x = x;
          f.start = sg[i] == entry_sign && sg[k] == -entry_sign;
        }
      };
      cross_edges(tt, sT, target, Q, w, -1, true);  // X points: target edges through the wall
      cross_edges(wt, sW, W, P, t, +1, false);      // Y points: wall edges through the target triangle
      if (n == 0) continue;
      if (n != 2 || found[0].start == found[1].start)
        special("a target triangle and a crack wall meet in more than a segment");
      cuts[c].push_back({pi, {found[0], found[1]}});  // in the order found: ids are handed out in it
    }
  });
  // Then in pair order: one id per point, and the segments.
  size_t ncuts = 0;
  for (const auto& in_run : cuts) ncuts += in_run.size();
  EdgeMap xcache(2 * ncuts), ycache(2 * ncuts);  // (target edge, wall) / (wall edge, target) -> point
  segs.reserve(ncuts);
  pts.fresh.reserve(2 * ncuts);
  pts.param.reserve(2 * ncuts);
  fresh_at = std::make_unique<FreshSet>(pts.fresh, 2 * ncuts);
  for (const auto& in_run : cuts)
    for (const Cut& cut : in_run) {
      auto [t, w] = pairs[cut.pair];
      const auto& tt = target.tris[t];
      const auto& wt = W.tris[w];
      const Vec3 P[3] = {target.points[tt[0]], target.points[tt[1]], target.points[tt[2]]};
      const Vec3 Q[3] = {W.points[wt[0]], W.points[wt[1]], W.points[wt[2]]};
      End ends[2];
      for (int k = 0; k < 2; ++k) {
        const Found& f = cut.end[k];
        auto [it, fresh] = (f.x ? xcache : ycache).try_emplace(f.key);
        if (fresh) *it = fresh_point(f.point, f.lambda, P, Q);
        ends[k].pid = *it;
        (f.x ? ends[k].tedge : ends[k].wedge) = f.edge;
      }
      bool first_starts = cut.end[0].start;
      segs.push_back(Segment{t, w, first_starts ? ends[0] : ends[1], first_starts ? ends[1] : ends[0]});
    }
  C.segments = segs.size();
  C.new_points = pts.fresh.size();
  T.intersect += secs(t1);

  // 3. Target facets: the cut triangles joined across a coplanar edge that a
  // crack crosses (and `joins` allows). Each is cut as one polygon, so the
  // crossing point on that edge is no vertex of the result.
  auto t2 = Clock::now();
  Facets tf;
  {
    std::vector<uint8_t> cut(target.tris.size(), 0);
    for (const Segment& sg : segs) cut[sg.t] = 1;
    // The two triangle edges of each crossing point on a target edge, as the
    // segments found it from both sides.
    std::vector<std::array<uint32_t, 2>> on;  // (pid, 3 t + k)
    for (const Segment& sg : segs)
      for (const End* e : {&sg.start, &sg.end})
        if (e->tedge >= 0) on.push_back({e->pid, 3 * sg.t + static_cast<uint32_t>(e->tedge)});
    std::sort(on.begin(), on.end());
    on.erase(std::unique(on.begin(), on.end()), on.end());
    std::vector<std::pair<uint32_t, uint32_t>> twins;  // (3 t + k, 3 u + j), both ways, sorted
    for (size_t i = 0; joins && i + 1 < on.size(); ++i) {
      if (on[i][0] != on[i + 1][0] || (i + 2 < on.size() && on[i + 2][0] == on[i][0])) continue;
      const uint32_t tk = on[i][1], uj = on[i + 1][1], t = tk / 3, u = uj / 3;
      const int k = static_cast<int>(tk % 3), j = static_cast<int>(uj % 3);
      const auto &a = target.tris[t], &b = target.tris[u];
      if (a[k] != b[(j + 1) % 3] || a[(k + 1) % 3] != b[j]) continue;  // not one edge, opposite ways
      const auto& P = target.points;
      if (orient(P[a[0]], P[a[1]], P[a[2]], P[b[(j + 2) % 3]]) != 0 || !joins(t, k, u, j)) continue;
      twins.emplace_back(tk, uj);
      twins.emplace_back(uj, tk);
    }
    std::sort(twins.begin(), twins.end());
    twins.erase(std::unique(twins.begin(), twins.end()), twins.end());
    grow_facets(target, cut, [&](uint32_t tk) {
      auto it = std::lower_bound(twins.begin(), twins.end(), std::make_pair(tk, 0u));
      return it != twins.end() && it->first == tk ? it->second : UINT32_MAX;
    }, tf);
  }
  // A crossing point inside a facet (target or wall) is no vertex of the
  // result: the two segments that meet there (one ends, the other starts,
  // both between the same cells) become one.
  auto dropped = [&](const Segment& sg, const End& e) {
    return e.wedge >= 0 ? WF.slot[sg.w][e.wedge] < 0 : tf.slot[sg.t][e.tedge] < 0;
  };

  // 4. Every cut facet (target, and wall when caps are wanted)
  // re-triangulated, its faces labelled: independent tasks, spread over the
  // workers, merged in task order.
  auto sort_edge = [&](std::vector<uint32_t>& e, bool reversed) {
    std::sort(e.begin(), e.end(), [&](uint32_t a, uint32_t b) {
      double pa = pts.param[a - pts.nt - pts.nw], pb = pts.param[b - pts.nt - pts.nw];
      return reversed ? pa > pb : pa < pb;
    });
    for (size_t i = 1; i < e.size(); ++i)
      if (pts.param[e[i] - pts.nt - pts.nw] == pts.param[e[i - 1] - pts.nt - pts.nw])
        special("two crossings on one edge at one parameter");
  };
  auto set_corner = [](std::vector<int>& lab, uint32_t v, int l) {
    if (lab[v] == INT32_MIN) lab[v] = l;
    else if (lab[v] != l) special("a vertex gets two cells (rounding)");
  };
  struct Task {
    bool wall;
    uint32_t facet;        // of the target or of the walls
    size_t begin, end;     // its segments: segs[order[begin..end)]
    std::vector<Retriangulator::Face> faces;
    std::vector<int> corner_label;
    std::vector<std::array<int, 3>> corner_src;  // a target facet of several triangles: per face (SplitPart)
  };
  // Segments by target facet, then (caps) by wall facet; facets in order.
  std::vector<uint32_t> order;
  order.reserve(2 * segs.size());
  std::vector<Task> tasks;
  auto add_tasks = [&](bool wall, auto&& facet_of) {
    size_t base = order.size();
    for (uint32_t i = 0; i < segs.size(); ++i) order.push_back(i);
    std::stable_sort(order.begin() + base, order.end(),
                     [&](uint32_t a, uint32_t b) { return facet_of(segs[a]) < facet_of(segs[b]); });
    for (size_t i = base; i < order.size();) {
      size_t j = i;
      const uint32_t f = facet_of(segs[order[i]]);
      while (j < order.size() && facet_of(segs[order[j]]) == f) ++j;
      tasks.push_back({wall, f, i, j, {}, {}, {}});
      i = j;
    }
  };
  add_tasks(false, [&](const Segment& sg) { return tf.of[sg.t]; });
  const size_t target_tasks = tasks.size();
  if (caps) add_tasks(true, [&](const Segment& sg) { return WF.of[sg.w]; });
  std::vector<std::unique_ptr<Retriangulator>> workers(worker_count(threads));
  struct Scratch {  // per worker, kept from task to task (their room with them)
    std::vector<std::vector<uint32_t>> on_edge;
    std::vector<uint32_t> inner, corners;
    std::vector<std::array<int, 4>> sides, raw;
    std::vector<std::pair<uint32_t, uint32_t>> end_tri, from_dropped;
  };
  std::vector<Scratch> scratch(workers.size());
  std::vector<size_t> cost(tasks.size());  // a wall's triangulation grows with its points
  for (size_t i = 0; i < tasks.size(); ++i) cost[i] = (tasks[i].end - tasks[i].begin) * (tasks[i].wall ? 4 : 1);
  parallel_for_costliest_first(cost, threads, [&](size_t ti, unsigned worker) {
    auto& retri = workers[worker];
    if (!retri) retri = std::make_unique<Retriangulator>(pts);
    Task& task = tasks[ti];
    Scratch& sc = scratch[worker];
    std::vector<std::vector<uint32_t>>& on_edge = sc.on_edge;
    std::vector<uint32_t>& inner = sc.inner;
    std::vector<std::array<int, 4>>& sides = sc.sides;
    std::vector<std::pair<uint32_t, uint32_t>>& end_tri = sc.end_tri;  // (kept crossing point, the target triangle it lies in)
    inner.clear(), sides.clear(), end_tri.clear();
    // The task's points (on the polygon's edge k, in order from corner k, or
    // inside) and its segments with the labels left and right of them, the
    // segments through dropped points joined. `slot`: the polygon edge an
    // end lies on, or -1.
    auto gather = [&](const Task& tk, std::span<const uint32_t> ids, auto&& slot, auto&& labels) {
      on_edge.resize(ids.size());
      for (auto& e : on_edge) e.clear();
      std::vector<std::array<int, 4>>& raw = sc.raw;
      std::vector<std::pair<uint32_t, uint32_t>>& from_dropped = sc.from_dropped;  // (dropped start pid, raw index)
      raw.clear(), from_dropped.clear();
      for (size_t s = tk.begin; s < tk.end; ++s) {
        const Segment& sg = segs[order[s]];
        for (const End* e : {&sg.start, &sg.end}) {
          if (dropped(sg, *e)) continue;
          end_tri.emplace_back(e->pid, sg.t);
          int k = slot(sg, *e);
          if (k >= 0) on_edge[k].push_back(e->pid);
          else inner.push_back(e->pid);
        }
        if (dropped(sg, sg.start)) from_dropped.emplace_back(sg.start.pid, static_cast<uint32_t>(raw.size()));
        std::array<int, 2> lr = labels(sg);
        raw.push_back({static_cast<int>(sg.start.pid), static_cast<int>(sg.end.pid), lr[0], lr[1]});
      }
      std::sort(inner.begin(), inner.end());
      inner.erase(std::unique(inner.begin(), inner.end()), inner.end());
      for (size_t e = 0; e < ids.size(); ++e) sort_edge(on_edge[e], ids[e] > ids[(e + 1) % ids.size()]);
      if (from_dropped.empty()) {
        sides.swap(raw);
        return;
      }
      std::sort(from_dropped.begin(), from_dropped.end());
      for (size_t i = 1; i < from_dropped.size(); ++i)
        if (from_dropped[i].first == from_dropped[i - 1].first) special("two segments start at one crossing point");
      std::vector<char> starts_dropped(raw.size(), 0);
      for (auto [pid, i] : from_dropped) starts_dropped[i] = 1;
      size_t joined = 0;
      for (size_t i = 0; i < raw.size(); ++i) {
        if (starts_dropped[i]) continue;
        std::array<int, 4> s = raw[i];
        for (;;) {
          uint32_t e = static_cast<uint32_t>(s[1]);
          auto it = std::lower_bound(from_dropped.begin(), from_dropped.end(), std::make_pair(e, 0u));
          if (it == from_dropped.end() || it->first != e) break;  // s ends at a kept point
          const auto& nx = raw[it->second];
          if (nx[2] != s[2] || nx[3] != s[3] || ++joined > from_dropped.size())
            special("segments through a facet's inner edge disagree");
          s[1] = nx[1];
        }
        sides.push_back(s);
      }
      if (joined != from_dropped.size()) special("a cut loop lies inside a facet");
    };
    // The polygon's points as pids (wall points follow the target's).
    auto run = [&](const Facets::Facet& fc, uint32_t offset) {
      std::vector<uint32_t>& corners = sc.corners;
      corners.resize(fc.loop.size());
      for (size_t i = 0; i < corners.size(); ++i) corners[i] = fc.loop[i] + offset;
      task.corner_label.resize(corners.size());
      retri->run(corners, on_edge, inner, sides, task.faces, task.corner_label);
    };
    if (!task.wall) {
      const Facets::Facet& fc = tf.list[task.facet];
      // Left of start -> end, seen from t's outside: the wall's back (its own cell).
      gather(
          task, fc.loop, [&](const Segment& sg, const End& e) { return e.tedge >= 0 ? tf.slot[sg.t][e.tedge] : -1; },
          [&](const Segment& sg) {
            const auto& c = walls.cells[sg.w];
            return std::array<int, 2>{cell_label(c[0]), cell_label(c[1])};
          });
      if (fc.loop.size() == 3) {
        std::array<uint32_t, 3> tri{fc.loop[0], fc.loop[1], fc.loop[2]};
        std::array<int, 3> corner3;
        if (!retri->run_one_segment(tri, on_edge, inner, sides, task.faces, corner3))
          retri->run(tri, on_edge, inner, sides, task.faces, corner3);
        task.corner_label.assign(corner3.begin(), corner3.end());
      } else {
        run(fc, 0);
        // Each corner's target triangle: a crossing point's from its
        // segment, a vertex's from the facet's triangles.
        for (uint32_t t : fc.tris)
          for (uint32_t v : target.tris[t]) end_tri.emplace_back(v, t);
        std::sort(end_tri.begin(), end_tri.end());
        auto tri_of = [&](uint32_t pid) {
          return static_cast<int>(
              std::lower_bound(end_tri.begin(), end_tri.end(), std::make_pair(pid, 0u))->second);
        };
        task.corner_src.reserve(task.faces.size());
        for (const auto& f : task.faces) task.corner_src.push_back({tri_of(f.pid[0]), tri_of(f.pid[1]), tri_of(f.pid[2])});
      }
    } else {
      const Facets::Facet& fc = WF.list[task.facet];
      // Left of start -> end, seen from w's front: outside the target.
      gather(
          task, fc.loop,
          [&](const Segment& sg, const End& e) { return e.wedge >= 0 ? WF.slot[sg.w][e.wedge] : -1; },
          [](const Segment&) { return std::array<int, 2>{0, 1}; });
      run(fc, pts.nt);
      // Keep the inside faces only.
      std::erase_if(task.faces, [](const Retriangulator::Face& f) { return f.label != 1; });
    }
  });
  std::vector<uint32_t> face_begin(tf.list.size() + 1, 0);  // per target facet, into faces
  std::vector<Retriangulator::Face> faces;
  std::vector<std::array<int, 3>> face_src;  // per face of faces: its corners' target triangles
  std::vector<char> touched(target.tris.size(), 0);
  std::vector<int> vlabel(target.points.size(), INT32_MIN);
  std::vector<uint32_t> cap_begin(WF.list.size() + 1, 0);  // per wall facet, into cap_faces
  std::vector<Retriangulator::Face> cap_faces;
  std::vector<char> wall_touched(W.tris.size(), 0), facet_touched(WF.list.size(), 0);
  std::vector<int> wlabel(W.points.size(), INT32_MIN);  // 1 inside the target, 0 outside
  for (size_t ti = 0; ti < tasks.size(); ++ti) {
    Task& task = tasks[ti];
    const Facets::Facet& fc = (task.wall ? WF.list : tf.list)[task.facet];
    auto& into = task.wall ? cap_faces : faces;
    auto& begin = task.wall ? cap_begin : face_begin;
    begin[task.facet] = static_cast<uint32_t>(into.size());  // facets come in order
    into.insert(into.end(), task.faces.begin(), task.faces.end());
    begin[task.facet + 1] = static_cast<uint32_t>(into.size());
    if (!task.wall) {
      if (task.corner_src.empty()) {
        const int t = static_cast<int>(fc.tris[0]);
        face_src.resize(faces.size(), {t, t, t});
      } else {
        face_src.insert(face_src.end(), task.corner_src.begin(), task.corner_src.end());
      }
    }
    for (size_t k = 0; k < fc.loop.size(); ++k) set_corner(task.wall ? wlabel : vlabel, fc.loop[k], task.corner_label[k]);
    if (task.wall) facet_touched[task.facet] = 1;
    else
      for (uint32_t t : fc.tris) touched[t] = 1;
  }
  for (uint32_t w = 0; w < W.tris.size(); ++w) wall_touched[w] = facet_touched[WF.of[w]];
  C.cut_target = std::count(touched.begin(), touched.end(), 1);
  C.target_facets = target_tasks;
  C.cut_walls = std::count(wall_touched.begin(), wall_touched.end(), 1);
  T.triangulate += secs(t2);

  // 4. Untouched target triangles and walls: the cell (inside/outside) of a
  // labelled vertex of their component, else one ray per component.
  auto t3 = Clock::now();
  // Per triangle of `g` not in `cut`: the label its component's labelled
  // vertices agree on, else `unlabelled(first triangle of the component)`.
  auto label_uncut = [&](const GeoMesh& g, const std::vector<char>& cut, const std::vector<int>& vertex_label,
                         auto&& unlabelled) {
    Components comp(g, cut);
    std::vector<int> root_label(g.tris.size(), INT32_MIN), label(g.tris.size(), INT32_MIN);
    for (uint32_t t = 0; t < g.tris.size(); ++t) {
      if (cut[t]) continue;
      for (uint32_t v : g.tris[t])
        if (vertex_label[v] != INT32_MIN) set_corner(root_label, comp.find(t), vertex_label[v]);
    }
    for (uint32_t t = 0; t < g.tris.size(); ++t) {
      if (cut[t]) continue;
      uint32_t r = comp.find(t);
      if (root_label[r] == INT32_MIN) root_label[r] = unlabelled(t);
      label[t] = root_label[r];
    }
    return label;
  };
  std::vector<int> tlabel = label_uncut(target, touched, vlabel, [&](uint32_t t) {
    const auto& tr = target.tris[t];
    Vec3 c = (target.points[tr[0]] + target.points[tr[1]] + target.points[tr[2]]) / 3;
    bool in_box = true;
    for (int k = 0; k < 3; ++k) in_box = in_box && c[k] >= wlo[k] && c[k] <= whi[k];
    return in_box ? cell_at(walls, c) : rest;
  });
  std::vector<char> wall_inside(W.tris.size(), 0);
  if (caps) {
    std::vector<int> wl = label_uncut(W, wall_touched, wlabel, [&](uint32_t w) {
      return inside_target(target, W.points[W.tris[w][0]]) ? 1 : 0;
    });
    for (uint32_t w = 0; w < W.tris.size(); ++w) wall_inside[w] = wl[w] == 1;
  }
  T.label += secs(t3);

  // 5. Parts, one per cell (and the rest), welded by point id = by position.
  auto t4 = Clock::now();
  std::vector<SplitPart> parts(rest + 1);
  for (int c = 0; c <= rest; ++c) parts[c].volume = c;
  std::vector<uint32_t> local(pts.size(), kNone);
  auto emit = [&](int label, std::array<uint32_t, 3> pid, int src, std::array<int, 3> corner_src) {
    SplitPart& p = parts[label];
    p.mesh.tris.push_back(pid);  // point ids for now; made local below
    p.src.push_back(src);
    p.corner_src.push_back(corner_src);
  };
  for (uint32_t t = 0; t < target.tris.size(); ++t) {
    if (!touched[t]) {
      const int s = static_cast<int>(t);
      emit(tlabel[t], target.tris[t], s, {s, s, s});
      continue;
    }
    const uint32_t f = tf.of[t];
    if (tf.list[f].tris[0] == t)  // a facet's faces in place of its lowest triangle, their src
      for (uint32_t i = face_begin[f]; i < face_begin[f + 1]; ++i)
        emit(faces[i].label, faces[i].pid, static_cast<int>(t), face_src[i]);
  }
  if (caps) {
    auto cap = [&](uint32_t w, std::array<uint32_t, 3> pid) {
      const auto& c = walls.cells[w];
      int src = -(1 + static_cast<int>(w));
      emit(cell_label(c[0]), pid, src, {src, src, src});
      emit(cell_label(c[1]), {pid[0], pid[2], pid[1]}, src, {src, src, src});
    };
    for (int c = 0; c <= rest; ++c) parts[c].cap_triangles = parts[c].mesh.tris.size();
    for (uint32_t w = 0; w < W.tris.size(); ++w) {
      if (wall_inside[w]) cap(w, {W.tris[w][0] + pts.nt, W.tris[w][1] + pts.nt, W.tris[w][2] + pts.nt});
      const uint32_t f = WF.of[w];
      if (WF.list[f].tris[0] == w && facet_touched[f])
        for (uint32_t i = cap_begin[f]; i < cap_begin[f + 1]; ++i) cap(w, cap_faces[i].pid);
    }
    for (int c = 0; c <= rest; ++c) parts[c].cap_triangles = parts[c].mesh.tris.size() - parts[c].cap_triangles;
  }
  std::vector<SplitPart> out;
  for (SplitPart& p : parts) {
    if (p.mesh.tris.empty()) continue;
    std::vector<uint32_t> seen;
    for (auto& tr : p.mesh.tris)
      for (uint32_t& id : tr) {
        if (local[id] == kNone) {
          local[id] = static_cast<uint32_t>(p.mesh.points.size());
          p.mesh.points.push_back(pts[id]);
          seen.push_back(id);
        }
        id = local[id];
      }
    for (uint32_t id : seen) local[id] = kNone;
    out.push_back(std::move(p));
  }
  T.assemble += secs(t4);
  return out;
}

}  // namespace crackkit::fracture_detail
