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
#include <algorithm>
#include <cmath>
#include <memory>
#include <numeric>
#include <span>

#include "crackkit/parallel.hpp"
#include "split_detail.hpp"
#include "split_retriangulate.hpp"

namespace crackkit::fracture_detail {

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
  T.select += secs_since(t0);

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
  T.intersect += secs_since(t1);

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
  T.triangulate += secs_since(t2);

  // 4. Untouched target triangles and walls: the cell (inside/outside) of a
  // labelled vertex of their component, else one ray per component.
  auto t3 = Clock::now();
  // Per triangle of `g` not in `cut`: the label its component's labelled
  // vertices agree on, else `unlabelled(first triangle of the component)`.
  auto label_uncut = [&](const GeoMesh& g, const std::vector<char>& cut, const std::vector<int>& vertex_label,
                         auto&& unlabelled) {
    UnionFind comp = components(g, cut);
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
  T.label += secs_since(t3);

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
  T.assemble += secs_since(t4);
  return out;
}

}  // namespace crackkit::fracture_detail
