// crackenclose: from crack paths to a closed planar straight-line graph per
// layer (report §4.3.3.1; docs/crackenclose.md).
//
// Every crack is cut at its topology nodes (its ends and every node where
// another crack starts or ends on it) into pieces; a piece is one chain of the
// PSLG, its runs of equal grid steps merged into single segments (diagonal
// steps stay diagonal). The chains get the same ids in every layer, so the
// layers have the same cells. Then, by mode:
//
//  clockwise  The report joins the crack end points sorted by angle around the
//             impact. Its flaw (figure 4.4): a joining edge can cross a crack.
//             Here the end points are taken in the order they appear around
//             the outer boundary of the crack graph (read from the exact
//             arrangement; for cracks that radiate from the impact this is
//             the angular order) and each join is routed inside the outside
//             region: the straight segment when it touches no crack, else a
//             walk that hugs the cracks' outer side through points a quarter
//             node off the grid lines (never on any grid step), pulled taut
//             with exact segment tests. Joins touch cracks only at their two
//             tips, so each pair of consecutive tips closes exactly one cell
//             in every layer. A join that is valid in every layer is shared
//             by all of them (vertical outer walls).
//  rect       The grid's boundary encloses everything; dangling tips stay
//             dangling inside their cells.
//  extend     Like rect, and every dangling tip is continued straight along
//             its last direction (one of the 8 grid directions, read on
//             layer 0) node by node until it meets a crack, an earlier
//             extension or the boundary.
//
// The crushed disc of an area impact is a polygon through the roots' start
// nodes and points on the disc's circle: its own cell.
//
// Planarity of the result is checked with exact predicates (CGAL, in
// arrangement.cpp) before anything is written.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <set>
#include <unordered_map>

#include "crackkit/cells.hpp"
#include "crackkit/enclose.hpp"
#include "crackkit/error.hpp"
#include "crackkit/files.hpp"

namespace crackkit {

namespace {

using Node = EncloseNode;

std::string node_text(Node n) { return "[" + std::to_string(n.i) + "," + std::to_string(n.j) + "]"; }
std::string pt_text(Vec2 p) {
  char b[80];
  std::snprintf(b, sizeof b, "(%g, %g)", p.x, p.y);
  return b;
}
Vec2 to_vec(Node n) { return {static_cast<double>(n.i), static_cast<double>(n.j)}; }
long long node_key(Node n) { return (static_cast<long long>(n.j) << 32) ^ static_cast<unsigned>(n.i); }

// Chain identity, shared by all layers.
enum Kind { kCrack = 0, kExtension = 1, kDisc = 2, kJoin = 3, kBorder = 4 };
const char* kind_name(int k) {
  static const char* n[] = {"crack", "extension", "disc", "join", "border"};
  return n[k];
}
struct Key {
  int kind = 0, a = -1, b = -1, c = -1;
  auto tie() const { return std::tie(kind, a, b, c); }
  bool operator<(const Key& o) const { return tie() < o.tie(); }
  bool operator==(const Key& o) const { return tie() == o.tie(); }
};
std::string key_text(const Key& k) {
  switch (k.kind) {
    case kCrack:
      return "piece " + std::to_string(k.b) + (k.c > 0 ? "." + std::to_string(k.c) : "") + " of crack " + std::to_string(k.a);
    case kExtension:
      return "the extension of crack " + std::to_string(k.a) + (k.b ? "'s end" : "'s start");
    case kDisc:
      return "the crushed disc's rim";
    case kJoin:
      return "join " + std::to_string(k.a);
    default:
      return "a border piece";
  }
}

// One layer's graph under construction.
struct Graph {
  std::map<std::pair<double, double>, int> vid;
  std::vector<Vec2> v;
  struct E {
    int a, b;
    Key key;
    int s0 = -1, s1 = -1;
  };
  std::vector<E> e;
  int vertex(Vec2 p) {
    auto it = vid.emplace(std::make_pair(p.x, p.y), static_cast<int>(v.size()));
    if (it.second) v.push_back(p);
    return it.first->second;
  }
  void edge(Vec2 a, Vec2 b, Key k, int s0 = -1, int s1 = -1) { e.push_back({vertex(a), vertex(b), k, s0, s1}); }
};

const int DI[8] = {1, 1, 0, -1, -1, -1, 0, 1};
const int DJ[8] = {0, 1, 1, 1, 0, -1, -1, -1};
int dir_of(Node a, Node b) {
  int di = b.i - a.i, dj = b.j - a.j;
  for (int d = 0; d < 8; ++d)
    if (DI[d] == di && DJ[d] == dj) return d;
  return -1;
}

// Adds the nodes path[s..t] as segments, runs of one direction merged.
int add_path(Graph& g, const std::vector<Node>& path, int s, int t, Key k) {
  int merged = 0;
  int run_start = s;
  for (int i = s + 1; i <= t; ++i) {
    bool last = i == t;
    if (!last && dir_of(path[i - 1], path[i]) == dir_of(path[i], path[i + 1])) {
      ++merged;
      continue;
    }
    g.edge(to_vec(path[run_start]), to_vec(path[i]), k, run_start, i);
    run_start = i;
  }
  return merged;
}

// ----- obstacle tests (exact predicates) -----------------------------------

struct Seg {
  Vec2 a, b;
};

// Do segments pq and ab meet anywhere but at one shared end point (and not
// along a collinear overlap)?
// With `touch`: the shared end point must also be one of these points.
bool blocks(Vec2 p, Vec2 q, Vec2 a, Vec2 b, const std::set<std::pair<double, double>>* touch = nullptr) {
  if (!cells::segments_intersect(p, q, a, b)) return false;
  auto same = [](Vec2 x, Vec2 y) { return x.x == y.x && x.y == y.y; };
  Vec2 shared, u, w;
  if (same(p, a)) shared = p, u = q, w = b;
  else if (same(p, b)) shared = p, u = q, w = a;
  else if (same(q, a)) shared = q, u = p, w = b;
  else if (same(q, b)) shared = q, u = p, w = a;
  else return true;
  if (touch && !touch->count({shared.x, shared.y})) return true;
  if (cells::orientation(shared, u, w) != 0) return false;
  return dot(u - shared, w - shared) > 0;  // collinear: overlapping if they leave the shared point together
}

// Do pq and ab cross at one point inside both (exact)?
bool crosses(Vec2 p, Vec2 q, Vec2 a, Vec2 b) {
  int o1 = cells::orientation(p, q, a), o2 = cells::orientation(p, q, b);
  int o3 = cells::orientation(a, b, p), o4 = cells::orientation(a, b, q);
  return o1 * o2 < 0 && o3 * o4 < 0;
}

// A uniform bucket grid over segments, for "does this segment touch any?".
class SegIndex {
 public:
  SegIndex(double x0, double y0, double x1, double y1) : x0_(x0 - 2), y0_(y0 - 2) {
    nx_ = std::max(1, static_cast<int>((x1 - x0 + 4) / kCell) + 1);
    ny_ = std::max(1, static_cast<int>((y1 - y0 + 4) / kCell) + 1);
    cells_.resize(static_cast<size_t>(nx_) * ny_);
  }
  void add(Seg s, int tag = -1) {
    int id = static_cast<int>(segs_.size());
    segs_.push_back(s);
    tags_.push_back(tag);
    stamp_.push_back(0);
    for_cells(s, [&](size_t c) { cells_[c].push_back(id); });
  }
  // The first stored segment that blocks pq, or -1 (for diagnostics).
  int which(Vec2 p, Vec2 q) const {
    for (size_t i = 0; i < segs_.size(); ++i)
      if (blocks(p, q, segs_[i].a, segs_[i].b)) return static_cast<int>(i);
    return -1;
  }
  Seg seg(int i) const { return segs_[i]; }
  // Points where a segment may end on a stored one (the tips); others block.
  void touch_only_at(const std::set<std::pair<double, double>>* pts) { touch_ = pts; }
  // Any stored segment (whose tag is not `skip`) that blocks pq (with
  // `proper`: that pq crosses at a point inside both)?
  bool hits(Vec2 p, Vec2 q, int skip = -2, bool proper = false) {
    ++now_;
    bool hit = false;
    for_cells({p, q}, [&](size_t c) {
      if (hit) return;
      for (int id : cells_[c]) {
        if (stamp_[id] == now_) continue;
        stamp_[id] = now_;
        if (tags_[id] == skip) continue;
        if (proper ? crosses(p, q, segs_[id].a, segs_[id].b) : blocks(p, q, segs_[id].a, segs_[id].b, touch_)) {
          hit = true;
          return;
        }
      }
    });
    return hit;
  }

 private:
  static constexpr double kCell = 16;
  template <class F>
  void for_cells(Seg s, F f) {
    auto cx = [&](double x) { return std::clamp(static_cast<int>((x - x0_) / kCell), 0, nx_ - 1); };
    auto cy = [&](double y) { return std::clamp(static_cast<int>((y - y0_) / kCell), 0, ny_ - 1); };
    int i0 = cx(std::min(s.a.x, s.b.x)), i1 = cx(std::max(s.a.x, s.b.x));
    int j0 = cy(std::min(s.a.y, s.b.y)), j1 = cy(std::max(s.a.y, s.b.y));
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) f(static_cast<size_t>(j) * nx_ + i);
  }
  double x0_, y0_;
  int nx_ = 1, ny_ = 1;
  std::vector<std::vector<int>> cells_;
  std::vector<Seg> segs_;
  std::vector<int> tags_;
  std::vector<unsigned> stamp_;
  const std::set<std::pair<double, double>>* touch_ = nullptr;
  unsigned now_ = 0;
};

// ----- per-layer crack topology ---------------------------------------------

struct Topo {
  std::vector<std::vector<int>> cuts;  // per crack: topology indices, ascending, with 0 and last
};

Topo topology(const EncloseLayer& L) {
  std::unordered_map<long long, int> count;  // cracks through a node
  std::unordered_map<long long, int> ends;   // starts/ends of cracks at a node
  for (const EncloseCrack& c : L.cracks) {
    std::set<long long> mine;
    for (Node n : c.path) mine.insert(node_key(n));
    for (long long k : mine) ++count[k];
    ++ends[node_key(c.path.front())];
    ++ends[node_key(c.path.back())];
  }
  Topo t;
  for (const EncloseCrack& c : L.cracks) {
    std::vector<int> cuts;
    const int n = static_cast<int>(c.path.size());
    for (int i = 0; i < n; ++i) {
      long long k = node_key(c.path[i]);
      if (i == 0 || i == n - 1 || count[k] > 1 || ends.count(k)) cuts.push_back(i);
    }
    t.cuts.push_back(std::move(cuts));
  }
  return t;
}

// ----- the crushed disc -------------------------------------------------------

void add_disc(Graph& g, const LayersInput& in, const EncloseLayer& L) {
  const double ci = in.crush_ci, cj = in.crush_cj, R = in.crush_radius;
  struct Anchor {
    double ang;
    Node n;
    int root;
  };
  std::vector<Anchor> an;
  for (const EncloseCrack& c : L.cracks)
    if (!c.branch) {
      Node s = c.path.front();
      an.push_back({std::atan2(s.j - cj, s.i - ci), s, c.id});
    }
  std::sort(an.begin(), an.end(), [](const Anchor& a, const Anchor& b) { return a.ang < b.ang; });
  // Rim points: each anchor, then circle points at radius R strictly between
  // it and the next (about one per 1.5 grid units of arc, at least 2).
  auto circle = [&](double a) { return Vec2{ci + R * std::cos(a), cj + R * std::sin(a)}; };
  if (an.empty()) {
    int n = std::max(8, static_cast<int>(std::ceil(2 * M_PI * R / 1.5)));
    for (int k = 0; k < n; ++k)
      g.edge(circle(2 * M_PI * k / n), circle(2 * M_PI * (k + 1) / n), Key{kDisc, -1, -1, -1});
    return;
  }
  for (size_t k = 0; k < an.size(); ++k) {
    const Anchor& a = an[k];
    const Anchor& b = an[(k + 1) % an.size()];
    double span = b.ang - a.ang;
    if (span <= 0) span += 2 * M_PI;
    int n = std::max(2, static_cast<int>(std::ceil(span * R / 1.5)));
    Vec2 prev = to_vec(a.n);
    Key key{kDisc, a.root, -1, -1};
    for (int s = 1; s < n; ++s) {
      Vec2 q = circle(a.ang + span * s / n);
      g.edge(prev, q, key);
      prev = q;
    }
    g.edge(prev, to_vec(b.n), key);
  }
}

// ----- clockwise joins ----------------------------------------------------------

// The eight points a quarter/half node off a grid node that lie on no grid
// step (axis steps need an integer coordinate, diagonal steps equal or
// complementary fractions): (±1/2, ±1/4) and (±1/4, ±1/2), by angle.
const double SAFE[8][2] = {{0.5, 0.25},   {0.25, 0.5},   {-0.25, 0.5}, {-0.5, 0.25},
                           {-0.5, -0.25}, {-0.25, -0.5}, {0.25, -0.5}, {0.5, -0.25}};

double ang_of(Vec2 d) {
  double a = std::atan2(d.y, d.x);
  return a < 0 ? a + 2 * M_PI : a;
}
double ccw_from(double from, double to) {  // angle swept counter-clockwise from `from` to `to`, in [0, 2pi)
  double d = to - from;
  while (d < 0) d += 2 * M_PI;
  while (d >= 2 * M_PI) d -= 2 * M_PI;
  return d;
}

struct Tip {
  Vec2 p;
  Vec2 e;  // direction from the tip along its only edge
};

// Around a tip, counter-clockwise from its edge e, come: the cell of the
// join leaving it (between e and that join), the outside, then the cell of
// the join arriving at it (between that join and e). So a leaving join must
// turn less far from e than the arriving one. Fixed margins keep room for
// the other join whichever is placed first: the offset walk leaves within
// 27 degrees of e and arrives within 27 degrees before e, so a leaving join
// stays below 300 degrees and an arriving one above 30.
constexpr double kLeaveMax = 300 * M_PI / 180, kArriveMin = 30 * M_PI / 180;
double ccw_from(double from, double to);
double ang_of(Vec2 d);
double turn(const Tip& t, Vec2 d) { return ccw_from(ang_of(t.e), ang_of(d)); }
// other: the arriving join's direction (when leaving) or the leaving one's
// (when arriving), if already placed; {0,0} if not.
bool tip_side_ok(const Tip& t, Vec2 d, bool leaving, Vec2 other = {0, 0}) {
  if (d.x == 0 && d.y == 0) return false;
  const double a = turn(t, d);
  if (a == 0) return false;  // along the tip's own edge
  const bool has_other = !(other.x == 0 && other.y == 0);
  if (leaving) return a < kLeaveMax && (!has_other || a < turn(t, other));
  return a > kArriveMin && (!has_other || a > turn(t, other));
}

struct Contour {
  std::vector<int> halfs;     // the outer CCB (outside on the left)
  std::vector<int> tip_pos;   // positions in halfs arriving at a tip, in tip order
  std::vector<Vec2> tips;
};

// The outer boundary of the crack graph of one layer, from the arrangement.
Contour outer_contour(const Graph& g, const std::string& file, const std::string& where, Vec2 impact,
                      cells::PlanarMap& m) {
  std::vector<std::array<int, 2>> segs;
  for (const auto& e : g.e) segs.push_back({e.a, e.b});
  if (auto x = cells::build_planar_map(g.v, segs, m))
    fail_input(file, where + ": " + key_text(g.e[x->seg_a].key) + " and " + key_text(g.e[x->seg_b].key) +
                         " cross at " + pt_text(x->at));
  int unb = -1;
  for (size_t f = 0; f < m.faces.size(); ++f)
    if (m.faces[f].unbounded) unb = static_cast<int>(f);
  const auto& inner = m.faces[unb].inner;
  if (inner.empty())
    throw CannotEnclose(file, where + ": no cracks to enclose (clockwise needs cracks; --mode rect makes the whole grid one cell)");
  if (inner.size() > 1)
    throw CannotEnclose(file, where + ": the cracks form " + std::to_string(inner.size()) +
                                  " separate groups; clockwise joins one connected pattern (try --mode rect or extend)");
  Contour c;
  int h = inner[0];
  do {
    c.halfs.push_back(h);
    h = m.half[h].next;
  } while (h != inner[0]);
  std::vector<int> deg(m.points.size(), 0);
  for (const auto& hh : m.half) ++deg[hh.from];
  std::vector<std::pair<double, int>> order;
  for (size_t i = 0; i < c.halfs.size(); ++i) {
    int v = m.half[c.halfs[i]].to;
    if (deg[v] == 1) {
      Vec2 p = m.points[v];
      Vec2 d = p - impact;
      order.push_back({(d.x == 0 && d.y == 0) ? -1.0 : ang_of(d), static_cast<int>(i)});
    }
  }
  if (order.empty()) return c;
  // Start at the tip with the smallest angle around the impact; keep contour order.
  size_t first = 0;
  for (size_t i = 1; i < order.size(); ++i)
    if (order[i].first < order[first].first) first = i;
  for (size_t k = 0; k < order.size(); ++k) {
    int pos = order[(first + k) % order.size()].second;
    c.tip_pos.push_back(pos);
    c.tips.push_back(m.points[m.half[c.halfs[pos]].to]);
  }
  return c;
}

// The nodes of the contour from tip k to tip k+1 (both included), unit steps
// along grid-aligned segments.
std::vector<Vec2> sub_walk(const Contour& c, const cells::PlanarMap& m, size_t k) {
  const size_t n = c.halfs.size();
  size_t p0 = c.tip_pos[k], p1 = c.tip_pos[(k + 1) % c.tip_pos.size()];
  std::vector<Vec2> nodes{m.points[m.half[c.halfs[p0]].to]};
  size_t i = (p0 + 1) % n;
  while (true) {
    const auto& h = m.half[c.halfs[i]];
    Vec2 a = m.points[h.from], b = m.points[h.to];
    Vec2 d = b - a;
    double steps = std::max(std::fabs(d.x), std::fabs(d.y));
    bool grid = a.x == std::floor(a.x) && a.y == std::floor(a.y) && b.x == std::floor(b.x) && b.y == std::floor(b.y) &&
                (d.x == 0 || d.y == 0 || std::fabs(d.x) == std::fabs(d.y));
    if (grid && steps > 1) {
      for (int s = 1; s < static_cast<int>(steps); ++s) nodes.push_back(a + d * (s / steps));
    }
    nodes.push_back(b);
    if (i == p1) break;
    i = (i + 1) % n;
  }
  return nodes;
}

// The raw offset walk along a sub-walk's outer side.
std::vector<Vec2> offset_walk(const std::vector<Vec2>& nodes) {
  std::vector<Vec2> w{nodes.front()};
  auto push = [&](Vec2 q) {
    if (!(w.back().x == q.x && w.back().y == q.y)) w.push_back(q);
  };
  const size_t n = nodes.size();
  for (size_t i = 0; i < n; ++i) {
    const Vec2 c = nodes[i];
    std::vector<std::pair<double, Vec2>> pts;  // (ccw offset from a_out, point)
    if (i == 0) {
      double a_out = ang_of(nodes[1] - c);
      double best = 1e9;
      Vec2 bp{};
      for (const auto& s : SAFE) {
        double o = ccw_from(a_out, ang_of({s[0], s[1]}));
        if (o > 0 && o < best) best = o, bp = {c.x + s[0], c.y + s[1]};
      }
      push(bp);
      continue;
    }
    if (i == n - 1) {
      double a_in = ang_of(nodes[i - 1] - c);
      double best = 1e9;
      Vec2 bp{};
      for (const auto& s : SAFE) {
        double o = ccw_from(ang_of({s[0], s[1]}), a_in);
        if (o > 0 && o < best) best = o, bp = {c.x + s[0], c.y + s[1]};
      }
      push(bp);
      push(c);
      continue;
    }
    double a_in = ang_of(nodes[i - 1] - c), a_out = ang_of(nodes[i + 1] - c);
    double sweep = ccw_from(a_out, a_in);
    if (sweep == 0) sweep = 2 * M_PI;
    for (const auto& s : SAFE) {
      double o = ccw_from(a_out, ang_of({s[0], s[1]}));
      if (o > 0 && o < sweep) pts.push_back({o, {c.x + s[0], c.y + s[1]}});
    }
    std::sort(pts.begin(), pts.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
    // Along a straight run keep only the two points nearest the crack (a
    // quarter node off it): the walks on the two sides of a channel one node
    // wide then never share a point.
    const Vec2 vin = nodes[i - 1] - c, vout = nodes[i + 1] - c;
    if (cross(vin, vout) == 0 && dot(vin, vout) < 0 && pts.size() > 2) pts = {pts.front(), pts.back()};
    for (const auto& q : pts) push(q.second);
  }
  return w;
}

// ----- the per-layer builder ----------------------------------------------------

struct LayerBuild {
  Graph g;
  // clockwise:
  cells::PlanarMap m;                    // the arrangement of the cracks alone
  Contour contour;                       // its outer boundary
  std::vector<Vec2> tips;                // in join order
  std::vector<Tip> tip_edges;            // each tip with its edge's direction
  std::unique_ptr<SegIndex> idx;         // cracks and joins placed so far
  std::set<std::pair<double, double>> tip_set;
  std::vector<std::vector<Vec2>> joins;  // each join's points, tip to tip
  std::vector<Vec2> leave_dir, arrive_dir;  // per tip: direction of the join leaving / arriving ({0,0}: none yet)
  // Every sub-walk's raw offset walk (tagged by its join): a join must not
  // cross another join's walk, so that walk stays free for its own join and
  // no join wraps around a tip or a stretch of cracks that is not its own.
  std::unique_ptr<SegIndex> walks;
  std::vector<std::vector<Vec2>> raw;  // per join: its raw walk
};

}  // namespace

EncloseMode parse_enclose_mode(const std::string& s) {
  if (s == "clockwise") return EncloseMode::Clockwise;
  if (s == "rect") return EncloseMode::Rect;
  if (s == "extend") return EncloseMode::Extend;
  fail_usage("--mode: \"" + s + "\" is not one of clockwise, rect, extend");
}
const char* enclose_mode_name(EncloseMode m) {
  return m == EncloseMode::Clockwise ? "clockwise" : (m == EncloseMode::Rect ? "rect" : "extend");
}

Pslg enclose(const LayersInput& in, EncloseMode mode, const std::string& file, EncloseStats* stats) {
  EncloseStats st;
  const int W = in.w, H = in.h;
  const size_t nl = in.layers.size();
  std::vector<LayerBuild> lb(nl);
  std::vector<Topo> topo;
  for (const EncloseLayer& L : in.layers) topo.push_back(topology(L));
  auto where_of = [&](size_t k) { return "layer " + std::to_string(in.layers[k].index); };

  // Extend mode: which tips, in which direction (from layer 0).
  struct Ext {
    int crack;
    int end;  // 1: at the path's end, 0: at its start
    int dir;
  };
  std::vector<Ext> exts;
  auto on_border = [&](Node n) { return n.i == 0 || n.j == 0 || n.i == W - 1 || n.j == H - 1; };
  if (mode == EncloseMode::Extend) {
    const EncloseLayer& L = in.layers[0];
    std::unordered_map<long long, std::set<long long>> nb;
    for (const EncloseCrack& c : L.cracks)
      for (size_t i = 1; i < c.path.size(); ++i) {
        nb[node_key(c.path[i - 1])].insert(node_key(c.path[i]));
        nb[node_key(c.path[i])].insert(node_key(c.path[i - 1]));
      }
    for (const EncloseCrack& c : L.cracks) {
      if (c.path.size() < 2) continue;
      for (int end : {0, 1}) {
        Node t = end ? c.path.back() : c.path.front();
        if (on_border(t) || nb[node_key(t)].size() != 1) continue;
        // Direction: from the node up to 4 steps back to the tip, snapped to the 8 grid directions.
        int n = static_cast<int>(c.path.size());
        int back = std::min(4, n - 1);
        Node p = end ? c.path[n - 1 - back] : c.path[back];
        double a = std::atan2(static_cast<double>(t.j - p.j), static_cast<double>(t.i - p.i));
        int d = static_cast<int>(std::lround(a / (M_PI / 4)));
        d = ((d % 8) + 8) % 8;
        exts.push_back({c.id, end, d});
      }
    }
    st.tips = static_cast<int>(exts.size());
  }

  // Extensions, tip by tip over all layers at once: a tip is extended only
  // when its straight run meets the same thing (the same piece of the same
  // crack, extension or border stretch, in the same order) in every layer,
  // so the layers keep one topology; otherwise it stays dangling.
  struct ExtLayer {
    std::unordered_map<long long, std::pair<int, int>> occ;  // node -> (crack, index) or (-(ext+2), index)
    std::set<std::pair<long long, long long>> steps;
    std::map<int, std::set<int>> extra_cuts;  // crack -> path indices where an extension ends on it
    std::vector<std::vector<Node>> paths;     // per extension (empty: not extended)
    std::vector<std::set<int>> ext_cuts;      // per extension: indices where a later one ends on it
    std::vector<double> border_hits;          // perimeter positions of extension ends on the border
  };
  std::vector<ExtLayer> ext_layers(nl);
  auto step_key = [&](Node a, Node b) {
    long long x = node_key(a), y = node_key(b);
    return std::make_pair(std::min(x, y), std::max(x, y));
  };
  auto perim_of = [&](Node n) {
    const double x = n.i, y = n.j, w1 = W - 1, h1 = H - 1;
    if (y == 0) return x;
    if (x == w1) return w1 + y;
    if (y == h1) return w1 + h1 + (w1 - x);
    return 2 * w1 + h1 + (h1 - y);
  };
  if (mode == EncloseMode::Extend) {
    for (size_t k = 0; k < nl; ++k) {
      ExtLayer& E = ext_layers[k];
      for (const EncloseCrack& c : in.layers[k].cracks)
        for (size_t i = 0; i < c.path.size(); ++i) {
          E.occ.emplace(node_key(c.path[i]), std::make_pair(c.id, static_cast<int>(i)));
          if (i > 0) E.steps.insert(step_key(c.path[i - 1], c.path[i]));
        }
      E.paths.assign(exts.size(), {});
      E.ext_cuts.assign(exts.size(), {});
    }
    for (size_t x = 0; x < exts.size(); ++x) {
      std::vector<std::vector<Node>> cand(nl);
      std::vector<std::array<long long, 4>> target(nl);
      for (size_t k = 0; k < nl; ++k) {
        ExtLayer& E = ext_layers[k];
        const EncloseLayer& L = in.layers[k];
        const EncloseCrack* c = nullptr;
        size_t ci = 0;
        for (size_t q = 0; q < L.cracks.size(); ++q)
          if (L.cracks[q].id == exts[x].crack) c = &L.cracks[q], ci = q;
        Node t = exts[x].end ? c->path.back() : c->path.front();
        std::vector<Node>& path = cand[k];
        path.push_back(t);
        const int d = exts[x].dir;
        Node prev = t;
        while (true) {
          Node q{prev.i + DI[d], prev.j + DJ[d]};
          if (DI[d] != 0 && DJ[d] != 0) {
            Node c1{prev.i + DI[d], prev.j}, c2{prev.i, prev.j + DJ[d]};
            if (E.steps.count(step_key(c1, c2))) {
              // Would cross a diagonal step: end on one of its nodes instead.
              path.push_back(E.steps.count(step_key(prev, c1)) ? c2 : c1);
              break;
            }
          }
          path.push_back(q);
          if (E.occ.count(node_key(q)) || on_border(q)) break;
          prev = q;
        }
        (void)ci;
        // What it met, independent of the layer's geometry.
        Node hit = path.back();
        auto it = E.occ.find(node_key(hit));
        if (it != E.occ.end() && it->second.first >= 0) {
          const int hc = it->second.first, idx = it->second.second;
          size_t hci = 0;
          for (size_t q = 0; q < L.cracks.size(); ++q)
            if (L.cracks[q].id == hc) hci = q;
          const auto& cuts = topo[k].cuts[hci];
          long long piece = std::upper_bound(cuts.begin(), cuts.end(), idx) - cuts.begin() - 1;
          bool at_node = std::binary_search(cuts.begin(), cuts.end(), idx);
          long long rank = 0;
          for (int e : E.extra_cuts[hc])
            if (e < idx && e > cuts[piece]) ++rank;
          target[k] = {at_node ? 1 : 0, hc, piece, at_node ? -1 : rank};
        } else if (it != E.occ.end()) {
          const int hx = -(it->second.first + 2), idx = it->second.second;
          long long rank = 0;
          for (int e : E.ext_cuts[hx]) rank += e < idx;
          target[k] = {2, hx, rank, 0};
        } else {
          // The border: between which of the fixed anchors (corners, crack ends, earlier hits)?
          double pos = perim_of(hit);
          long long before = 0;
          for (const EncloseCrack& cc : L.cracks)
            for (Node n : {cc.path.front(), cc.path.back()})
              if (on_border(n) && perim_of(n) < pos) ++before;
          for (double b : E.border_hits) before += b < pos;
          const double w1 = W - 1, h1 = H - 1;
          long long side = pos < w1 ? 0 : pos < w1 + h1 ? 1 : pos < 2 * w1 + h1 ? 2 : 3;
          target[k] = {3, side, before, 0};
        }
      }
      bool same = true;
      for (size_t k = 1; k < nl; ++k) same &= target[k] == target[0];
      if (!same) {
        ++st.tips_dangling;
        continue;
      }
      for (size_t k = 0; k < nl; ++k) {
        ExtLayer& E = ext_layers[k];
        const auto& path = cand[k];
        Node hit = path.back();
        auto it = E.occ.find(node_key(hit));
        if (it != E.occ.end()) {
          if (it->second.first >= 0) E.extra_cuts[it->second.first].insert(it->second.second);
          else E.ext_cuts[-(it->second.first + 2)].insert(it->second.second);
        } else {
          E.border_hits.push_back(perim_of(hit));
        }
        for (size_t i = 1; i + 1 < path.size(); ++i)
          E.occ.emplace(node_key(path[i]), std::make_pair(-static_cast<int>(x) - 2, static_cast<int>(i)));
        for (size_t i = 1; i < path.size(); ++i) E.steps.insert(step_key(path[i - 1], path[i]));
        E.paths[x] = path;
      }
    }
  } else {
    for (auto& E : ext_layers) E.paths.assign(exts.size(), {}), E.ext_cuts.assign(exts.size(), {});
  }

  for (size_t k = 0; k < nl; ++k) {
    const EncloseLayer& L = in.layers[k];
    Graph& g = lb[k].g;
    // Splits of crack pieces (extend mode): crack -> path indices where something ends on it.
    std::map<int, std::set<int>>& extra_cuts = ext_layers[k].extra_cuts;
    std::vector<std::vector<Node>>& ext_paths = ext_layers[k].paths;
    std::vector<std::set<int>>& ext_cuts = ext_layers[k].ext_cuts;
    // Crack pieces.
    for (size_t ci = 0; ci < L.cracks.size(); ++ci) {
      const EncloseCrack& c = L.cracks[ci];
      std::vector<int> cuts = topo[k].cuts[ci];
      std::set<int> sub_cuts;
      if (extra_cuts.count(c.id))
        for (int x : extra_cuts[c.id])
          if (!std::binary_search(cuts.begin(), cuts.end(), x)) sub_cuts.insert(x);
      for (size_t p = 0; p + 1 < cuts.size(); ++p) {
        int sub = 0, s = cuts[p];
        for (int x : sub_cuts)
          if (x > cuts[p] && x < cuts[p + 1]) {
            st.merged_steps += add_path(g, c.path, s, x, Key{kCrack, c.id, static_cast<int>(p), sub++});
            s = x;
          }
        st.merged_steps += add_path(g, c.path, s, cuts[p + 1], Key{kCrack, c.id, static_cast<int>(p), sub});
      }
    }
    for (size_t x = 0; x < exts.size(); ++x) {
      const auto& path = ext_paths[x];
      if (path.empty()) continue;  // left dangling: the layers disagree on what it would meet
      int sub = 0, s = 0;
      for (int cut : ext_cuts[x]) {
        add_path(g, path, s, cut, Key{kExtension, exts[x].crack, exts[x].end, sub++});
        s = cut;
      }
      add_path(g, path, s, static_cast<int>(path.size()) - 1, Key{kExtension, exts[x].crack, exts[x].end, sub});
    }
    if (in.crush) add_disc(g, in, L);

    if (mode != EncloseMode::Clockwise) {
      // The grid's boundary, cut at every vertex on it; pieces keyed by the
      // vertex they start from (corner, crack end, extension end).
      std::vector<std::pair<double, Vec2>> on;  // (perimeter position, point)
      const double w1 = W - 1, h1 = H - 1;
      auto perim = [&](Vec2 p) {
        if (p.y == 0) return p.x;
        if (p.x == w1) return w1 + p.y;
        if (p.y == h1) return w1 + h1 + (w1 - p.x);
        return 2 * w1 + h1 + (h1 - p.y);
      };
      for (Vec2 c : {Vec2{0, 0}, Vec2{w1, 0}, Vec2{w1, h1}, Vec2{0, h1}}) on.push_back({perim(c), c});
      for (const Vec2& p : g.v)
        if ((p.x == 0 || p.y == 0 || p.x == w1 || p.y == h1) && !((p.x == 0 || p.x == w1) && (p.y == 0 || p.y == h1)))
          on.push_back({perim(p), p});
      std::sort(on.begin(), on.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
      // Anchor codes: corners 0-3; crack c's start/end 4 + 2c (+1); extension x 1e6 + x.
      std::map<std::pair<double, double>, int> code;
      code[{0, 0}] = 0, code[{w1, 0}] = 1, code[{w1, h1}] = 2, code[{0, h1}] = 3;
      for (const EncloseCrack& c : L.cracks) {
        code.emplace(std::make_pair(double(c.path.front().i), double(c.path.front().j)), 4 + 2 * c.id);
        code.emplace(std::make_pair(double(c.path.back().i), double(c.path.back().j)), 5 + 2 * c.id);
      }
      for (size_t x = 0; x < exts.size(); ++x)
        if (!ext_paths[x].empty())
          code.emplace(std::make_pair(double(ext_paths[x].back().i), double(ext_paths[x].back().j)), 1000000 + static_cast<int>(x));
      for (size_t i = 0; i < on.size(); ++i) {
        Vec2 a = on[i].second, b = on[(i + 1) % on.size()].second;
        auto it = code.find({a.x, a.y});
        g.edge(a, b, Key{kBorder, it == code.end() ? -1 : it->second, -1, -1});
      }
    } else {
      // Clockwise: the outer contour and its tips; joined below, over all layers at once.
      LayerBuild& b = lb[k];
      b.contour = outer_contour(g, file, where_of(k), to_vec(in.impact), b.m);
      b.tips = b.contour.tips;
      if (k > 0) {
        bool same = b.tips.size() == lb[0].tips.size();
        for (size_t t = 0; same && t < b.tips.size(); ++t)
          same = b.tips[t].x == lb[0].tips[t].x && b.tips[t].y == lb[0].tips[t].y;
        if (!same)
          fail_input(file, where_of(k) + ": its crack tips lie in another order around the pattern than in " +
                               where_of(0) + " (the layers' topologies differ)");
      }
      for (size_t t = 0; t < b.tips.size(); ++t) {
        const auto& h = b.m.half[b.contour.halfs[b.contour.tip_pos[t]]];  // arrives at the tip
        b.tip_edges.push_back({b.m.points[h.to], b.m.points[h.from] - b.m.points[h.to]});
      }
      double x0 = 0, y0 = 0, x1 = W - 1.0, y1 = H - 1.0;
      for (const Vec2& q : g.v) x0 = std::min(x0, q.x), y0 = std::min(y0, q.y), x1 = std::max(x1, q.x), y1 = std::max(y1, q.y);
      b.idx = std::make_unique<SegIndex>(x0, y0, x1, y1);
      for (const Vec2& tp : b.tips) b.tip_set.insert({tp.x, tp.y});
      b.idx->touch_only_at(&b.tip_set);
      for (const auto& e : g.e) b.idx->add({g.v[e.a], g.v[e.b]});
    }
  }

  if (mode == EncloseMode::Clockwise) {
    const size_t nt = lb[0].tips.size();
    st.tips = static_cast<int>(nt);
    for (auto& b : lb) {
      b.leave_dir.assign(nt, {0, 0});
      b.arrive_dir.assign(nt, {0, 0});
      double x0 = 0, y0 = 0, x1 = W - 1.0, y1 = H - 1.0;
      for (const Vec2& q : b.g.v) x0 = std::min(x0, q.x), y0 = std::min(y0, q.y), x1 = std::max(x1, q.x), y1 = std::max(y1, q.y);
      b.walks = std::make_unique<SegIndex>(x0, y0, x1, y1);
      for (size_t t = 0; t < nt; ++t) {
        b.raw.push_back(offset_walk(sub_walk(b.contour, b.m, t)));
        const auto& w = b.raw.back();
        for (size_t i = 0; i + 1 < w.size(); ++i) b.walks->add({w[i], w[i + 1]}, static_cast<int>(t));
      }
    }
    std::vector<size_t> all(nl);
    for (size_t k = 0; k < nl; ++k) all[k] = k;
    for (size_t t = 0; t < nt; ++t) {
      // Is one segment of a join (points a -> b, `first`/`last` at the tips)
      // clear in every layer of `ls`, given the path so far?
      auto seg_ok = [&](const std::vector<size_t>& ls, Vec2 a, Vec2 b, bool first, bool last,
                        const std::vector<Vec2>& sofar) {
        for (size_t k : ls) {
          const Tip& ta = lb[k].tip_edges[t];
          const Tip& tb = lb[k].tip_edges[(t + 1) % nt];
          if (first && !tip_side_ok(ta, b - a, true, lb[k].arrive_dir[t])) return false;
          if (last) {
            Vec2 other = nt == 1 ? (sofar.size() >= 2 ? sofar[1] - sofar[0] : Vec2{0, 0})
                                 : (t + 1 == nt ? lb[k].leave_dir[0] : Vec2{0, 0});
            if (!tip_side_ok(tb, a - b, false, other)) return false;
          }
          if (lb[k].idx->hits(a, b)) return false;
          // Other joins' walks may be touched (two walks share the points of
          // a one-node gap between cracks) but not crossed.
          if (lb[k].walks->hits(a, b, static_cast<int>(t), true)) return false;
        }
        for (size_t j = 0; j + 1 < sofar.size(); ++j) {
          bool adjacent = j + 2 == sofar.size();
          bool loop_ends = nt == 1 && j == 0 && last;
          if (adjacent || loop_ends) {
            if (blocks(a, b, sofar[j], sofar[j + 1])) return false;
          } else if (cells::segments_intersect(a, b, sofar[j], sofar[j + 1])) {
            return false;
          }
        }
        return true;
      };
      // The offset walk along layer kw's contour, pulled taut against the layers ls.
      auto route = [&](size_t kw, const std::vector<size_t>& ls, std::vector<Vec2>& res) {
        const std::vector<Vec2>& w = lb[kw].raw[t];
        const size_t last = w.size() - 1;
        res.assign(1, w[0]);
        size_t i = 0;
        // A shortcut must not cross the rest of the walk either, or the walk
        // would have to cross back over it later.
        auto ok = [&](size_t a, size_t b) {
          if (!seg_ok(ls, w[a], w[b], a == 0, b == last, res)) return false;
          const double bx0 = std::min(w[a].x, w[b].x), bx1 = std::max(w[a].x, w[b].x);
          const double by0 = std::min(w[a].y, w[b].y), by1 = std::max(w[a].y, w[b].y);
          for (size_t q = b; q < last; ++q) {
            const Vec2 u = w[q], v = w[q + 1];
            if (std::max(u.x, v.x) < bx0 || std::min(u.x, v.x) > bx1 || std::max(u.y, v.y) < by0 ||
                std::min(u.y, v.y) > by1)
              continue;
            bool touch_ok = q == b || (nt == 1 && a == 0 && q + 1 == last);
            if (touch_ok ? blocks(w[a], w[b], u, v) : cells::segments_intersect(w[a], w[b], u, v)) return false;
          }
          return true;
        };
        while (i < last) {
          // The farthest raw point visible from here (a narrow channel's far
          // side is reached across its mouth, not by walking in and out).
          size_t best = 0;
          for (size_t j = last; j > i; --j)
            if (ok(i, j)) {
              best = j;
              break;
            }
          if (best == 0) return false;
          res.push_back(w[best]);
          i = best;
        }
        return true;
      };
      const Vec2 pa = lb[0].tips[t], pb = lb[0].tips[(t + 1) % nt];
      std::vector<std::vector<Vec2>> paths(nl);
      std::vector<Vec2> shared;
      bool straight = nt > 1 && seg_ok(all, pa, pb, true, true, {pa});
      if (straight || route(0, all, shared)) {
        // One join for every layer: the enclosure's outer wall is vertical here.
        if (straight) shared = {pa, pb};
        for (size_t k = 0; k < nl; ++k) paths[k] = shared;
        ++st.joins_shared;
        ++(straight ? st.joins_straight : st.joins_routed);
      } else {
        bool any_routed = false;
        for (size_t k = 0; k < nl; ++k) {
          if (nt > 1 && seg_ok({k}, pa, pb, true, true, {pa})) {
            paths[k] = {pa, pb};
          } else if (route(k, {k}, paths[k])) {
            any_routed = true;
          } else {
            throw CannotEnclose(file, where_of(k) + ": cannot route the join from tip " + pt_text(pa) + " to tip " +
                                          pt_text(pb) + " around the cracks (try --mode rect or extend)");
          }
        }
        ++(any_routed ? st.joins_routed : st.joins_straight);
      }
      for (size_t k = 0; k < nl; ++k) {
        const auto& path = paths[k];
        lb[k].leave_dir[t] = path[1] - path[0];
        lb[k].arrive_dir[(t + 1) % nt] = path[path.size() - 2] - path.back();
        for (size_t i = 0; i + 1 < path.size(); ++i) {
          lb[k].g.edge(path[i], path[i + 1], Key{kJoin, static_cast<int>(t), -1, -1});
          lb[k].idx->add({path[i], path[i + 1]});
        }
        lb[k].joins.push_back(path);
      }
    }
  }

  // Chains: ids from layer 0's keys; the same set in every layer.
  std::set<Key> keys0;
  for (const auto& e : lb[0].g.e) keys0.insert(e.key);
  std::map<Key, int> id;
  for (const Key& kk : keys0) id.emplace(kk, static_cast<int>(id.size()));
  Pslg p;
  for (const auto& [kk, i] : id) {
    PslgChain c;
    c.id = i;
    c.kind = kind_name(kk.kind);
    if (kk.kind == kCrack || kk.kind == kExtension) c.crack = kk.a;
    if (kk.kind == kCrack) c.piece = kk.b, c.sub = kk.c;
    if (kk.kind == kExtension) c.piece = kk.b, c.sub = kk.c;
    if (kk.kind == kJoin) c.piece = kk.a;
    if (kk.kind == kDisc && kk.a >= 0) c.crack = kk.a;
    if (kk.kind == kBorder && kk.a >= 0) c.piece = kk.a;
    p.chains.push_back(c);
  }
  for (size_t k = 0; k < nl; ++k) {
    const Graph& g = lb[k].g;
    std::set<Key> ks;
    for (const auto& e : g.e) ks.insert(e.key);
    if (ks != keys0) {
      for (const Key& kk : ks)
        if (!keys0.count(kk))
          fail_input(file, where_of(k) + ": " + key_text(kk) + " is not in " + where_of(0) +
                               " (the layers' topologies differ)");
      for (const Key& kk : keys0)
        if (!ks.count(kk))
          fail_input(file, where_of(k) + ": " + key_text(kk) + " of " + where_of(0) + " is missing here (the layers' topologies differ)");
    }
    PslgLayer pl;
    pl.index = in.layers[k].index;
    pl.depth = in.layers[k].depth;
    pl.mip = in.layers[k].mip;
    pl.vertices = g.v;
    std::vector<std::array<int, 2>> segs;
    for (const auto& e : g.e) {
      pl.edges.push_back({e.a, e.b, id.at(e.key), e.s0, e.s1});
      segs.push_back({e.a, e.b});
    }
    std::string problem = cells::check_strict_pslg(pl.vertices, segs);
    if (!problem.empty()) {
      // In clockwise mode the cracks alone were found planar (outer_contour),
      // so a crossing here is a join's; in extend mode it may be an
      // extension's. Either way the mode could not enclose them, and
      // crackenclose's fallback takes over (rect, last, finds crossing
      // cracks of the input itself: those stay bad input).
      if (mode != EncloseMode::Rect)
        throw CannotEnclose(file, where_of(k) + ": the graph is not planar: " + problem);
      fail_input(file, where_of(k) + ": the graph is not planar: " + problem);
    }
    p.layers.push_back(std::move(pl));
  }
  p.has_grid = true;
  p.grid_w = W;
  p.grid_h = H;
  p.impact = to_vec(in.impact);
  p.depth = in.depth;
  Json info;
  info["texture"] = in.texture_name;
  info["texture_path"] = in.texture_path;
  info["texture_sha256"] = in.texture_sha256;
  info["material"] = in.material;
  info["mode"] = enclose_mode_name(mode);
  if (in.has_uv) info["impact_uv"] = Json::array({in.impact_uv.x, in.impact_uv.y});
  else info["impact_uv"] = Json::array({in.impact.i / (W - 1.0), in.impact.j / (H - 1.0)});
  if (in.crush)
    info["crush"] = {{"centre", Json::array({in.crush_ci, in.crush_cj})}, {"radius", in.crush_radius}};
  else
    info["crush"] = nullptr;
  p.info = info;
  if (stats) *stats = st;
  return p;
}

}  // namespace crackkit
