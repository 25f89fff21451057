// Crack growth on the node grid: the report's §3.2 growth (roots from the impact,
// force spent per node by strength) made to work well: 8-connected forward
// steps, a two-node look-ahead (§5.2.4), seeded meander, branches in weak
// areas and at near ties, junctions where a crack meets another.
//
// The core keeps flat arrays over the grid (owner crack, index in its path, an
// edge mask, the crushed band) so a step costs a handful of array reads and no
// allocation beyond a path's own growth.
#include <algorithm>
#include <cmath>

#include "crackkit/error.hpp"
#include "crackkit/grow.hpp"
#include "crackkit/rng.hpp"

namespace crackkit {

namespace {

// Direction d: 0 = +i, then clockwise as the texture is seen (rows go down).
constexpr int DX[8] = {1, 1, 0, -1, -1, -1, 0, 1};
constexpr int DY[8] = {0, 1, 1, 1, 0, -1, -1, -1};
constexpr double SQ2 = 1.4142135623730951;
constexpr double LEN[8] = {1, SQ2, 1, SQ2, 1, SQ2, 1, SQ2};
constexpr int kMaxCracks = 20000;

inline int wrap8(int d) { return d & 7; }

int nearest_dir(double x, double y) {
  double a = std::atan2(y, x);
  int d = static_cast<int>(std::lround(a / (M_PI / 4)));
  return wrap8(d + 8);
}

struct Candidate {
  int dir = -1;     // direction of the actual step taken
  int node = -1;    // node index it reaches
  bool collide = false;
  double score = 1e300;
};

struct Live {
  double gx = 1, gy = 0;  // general direction
  double force = 0;
  double since_branch = 0;  // grid widths since this crack last branched
  double run = 0;           // grid widths this crack has run
  int heading = 0;
  int depth = 0;
  bool ring = false;   // a concentric crack: its general direction follows its circle
  double ring_r = 0;   // that circle's radius, grid units
  double sense = 1;    // +1: round towards growing angle, -1: the other way
};

}  // namespace

const char* end_name(End e) {
  switch (e) {
    case End::Edge: return "edge";
    case End::Collision: return "collision";
    default: return "exhausted";
  }
}

StrengthGrid sample_grid(const Grey& img, int w, int h) {
  StrengthGrid g;
  g.w = w;
  g.h = h;
  g.s.resize(static_cast<size_t>(w) * h);
  // Separable bilinear weights: node [i, j] samples pixel-centre coordinates
  // (i (tw-1)/(w-1), j (th-1)/(h-1)), so the corners hit the corner pixels.
  std::vector<int> x0(w), x1(w);
  std::vector<float> fx(w);
  for (int i = 0; i < w; ++i) {
    double x = static_cast<double>(i) * (img.width - 1) / (w - 1);
    int a = std::min(static_cast<int>(std::floor(x)), img.width - 1);
    x0[i] = a;
    x1[i] = std::min(a + 1, img.width - 1);
    fx[i] = static_cast<float>(x - a);
  }
  for (int j = 0; j < h; ++j) {
    double y = static_cast<double>(j) * (img.height - 1) / (h - 1);
    int b = std::min(static_cast<int>(std::floor(y)), img.height - 1);
    int b1 = std::min(b + 1, img.height - 1);
    float fy = static_cast<float>(y - b);
    const float* r0 = &img.v[static_cast<size_t>(b) * img.width];
    const float* r1 = &img.v[static_cast<size_t>(b1) * img.width];
    float* out = &g.s[static_cast<size_t>(j) * w];
    for (int i = 0; i < w; ++i) {
      float t = r0[x0[i]] + (r0[x1[i]] - r0[x0[i]]) * fx[i];
      float u = r1[x0[i]] + (r1[x1[i]] - r1[x0[i]]) * fx[i];
      out[i] = t + (u - t) * fy;
    }
  }
  return g;
}

GrowResult Grower::grow(const StrengthGrid& g, const CrackMaterial& m, const GrowSetup& setup) {
  const int W = g.w, H = g.h;
  if (W < kMinGridSide || H < kMinGridSide) fail_usage("--grid: at least 3x3 nodes");
  const size_t N = static_cast<size_t>(W) * H;
  owner_.assign(N, -1);
  index_.resize(N);
  edges_.assign(N, 0);
  blocked_.assign(N, 0);

  GrowResult r;
  r.w = W;
  r.h = H;
  r.impact = setup.impact;
  const double unit = 1.0 / (W - 1);  // grid widths per straight step
  Pcg32 rng(setup.seed, 0x6372616b67726f77ULL);  // "crakgrow" stream
  // The impact model (impact_model.cpp): radial count, crushed disc, rings.
  r.plan = plan_impact(m, setup, W, H);
  int nroots = r.plan.radials;
  double R = r.plan.crush_radius;
  r.rotation = rng.uniform() * 2 * M_PI / nroots;

  // Per-direction cost factor of the grain (wood): 1 + a sin^2(step - grain).
  double aniso[8];
  const double grain = m.grain_angle * M_PI / 180.0;
  for (int d = 0; d < 8; ++d) {
    double a = std::atan2(DY[d], DX[d]) - grain;
    aniso[d] = 1.0 + m.grain_anisotropy * std::sin(a) * std::sin(a);
  }
  int far_off[8][2];
  const double far_nodes = std::max(2.0, m.farsight_distance * (W - 1));
  for (int d = 0; d < 8; ++d) {
    far_off[d][0] = static_cast<int>(std::lround(DX[d] * far_nodes / LEN[d]));
    far_off[d][1] = static_cast<int>(std::lround(DY[d] * far_nodes / LEN[d]));
  }
  const float* S = g.s.data();
  auto resist = [&](int node) { return m.floor + (1.0 - m.floor) * (1.0 - S[node]); };
  auto boundary = [&](int i, int j) { return i == 0 || j == 0 || i == W - 1 || j == H - 1; };
  const double branch_rate = m.branch_rate * r.plan.branch_scale;
  const double branch_tie_rate = m.branch_tie_rate * r.plan.branch_scale;

  std::vector<Crack>& cracks = r.cracks;
  std::vector<Live> live_state;
  cracks.reserve(64);

  // Roots: evenly spread general directions, turned by a seeded angle.
  const GridPt c0 = setup.impact;
  if (c0.i < 1 || c0.j < 1 || c0.i > W - 2 || c0.j > H - 2) fail_usage("impact node must lie inside the grid");
  std::vector<GridPt> starts;
  if (R > 0) {
    if (r.plan.crush_auto) {
      // The model's disc: grow it a node at a time until the turned star's
      // rim nodes are all distinct (plan_impact sized it; rounding of the rim
      // nodes can still want one more), giving up radials only at the border.
      while (!rim_starts(c0, R, nroots, r.rotation, starts).empty()) {
        if (c0.i - R - 4 >= 0 && c0.j - R - 4 >= 0 && c0.i + R + 4 <= W - 1 && c0.j + R + 4 <= H - 1) {
          R += 1;
        } else {
          --nroots;
          r.plan.limit = "the crushed disc more radial cracks need does not fit inside the grid here";
        }
      }
      r.plan.radials = nroots;
      r.plan.crush_radius = R;
    } else {
      if (c0.i - R - 3 < 0 || c0.j - R - 3 < 0 || c0.i + R + 3 > W - 1 || c0.j + R + 3 > H - 1)
        fail_usage("--impact-radius: the crushed disc (radius " + std::to_string(R) + " nodes around node [" +
                   std::to_string(c0.i) + "," + std::to_string(c0.j) + "]) must end 3 nodes inside the grid");
      std::string why = rim_starts(c0, R, nroots, r.rotation, starts);
      // The model's count on a given disc gives way to what its rim seats.
      while (!why.empty() && r.plan.from_force && nroots > 1) {
        why = rim_starts(c0, R, --nroots, r.rotation, starts);
        r.plan.limit = "the rim of the crushed disc holds at most " + std::to_string(nroots) + " roots";
      }
      if (!why.empty()) fail_usage("--roots " + std::to_string(nroots) + ": " + why);
      r.plan.radials = nroots;
    }
    r.crush = {true, static_cast<double>(c0.i), static_cast<double>(c0.j), R};
    // Nodes closer than R + 0.5 are crushed: no crack enters them, so no crack
    // edge comes within R of the centre and the disc can become its own cell.
    int rr = static_cast<int>(std::ceil(R + 1));
    for (int j = std::max(0, c0.j - rr); j <= std::min(H - 1, c0.j + rr); ++j)
      for (int i = std::max(0, c0.i - rr); i <= std::min(W - 1, c0.i + rr); ++i)
        if (std::hypot(i - c0.i, j - c0.j) < R + 0.5) blocked_[static_cast<size_t>(j) * W + i] = 1;
  } else {
    if (nroots > kMaxPointRoots)
      fail_usage("--roots " + std::to_string(nroots) + ": a point impact has at most 8 roots (give --impact-radius for more)");
    starts.assign(nroots, c0);
  }
  for (int k = 0; k < nroots; ++k) {
    Crack c;
    c.id = k;
    c.path.reserve(256);
    c.path.push_back(starts[k]);
    c.force = setup.force;
    cracks.push_back(std::move(c));
    Live st;
    double a = r.rotation + 2 * M_PI * k / nroots;
    st.gx = std::cos(a);
    st.gy = std::sin(a);
    st.heading = nearest_dir(st.gx, st.gy);
    st.force = setup.force;
    live_state.push_back(st);
    size_t n = static_cast<size_t>(starts[k].j) * W + starts[k].i;
    if (owner_[n] < 0) {
      owner_[n] = k;
      index_[n] = 0;
    }
  }

  // Evaluates the step from node p in direction d for crack c.
  auto evaluate = [&](int c, int pi, int pj, int d, const Live& st) {
    Candidate cand;
    const int p = pj * W + pi;
    const int start = cracks[c].path.front().j * W + cracks[c].path.front().i;
    auto usable = [&](int q, int dir) {
      return !blocked_[q] && !(edges_[p] & (1u << dir)) && q != start && owner_[q] != c;
    };
    int qd = d;
    int q = p + DY[d] * W + DX[d];
    if (!usable(q, d)) return cand;
    bool collide = owner_[q] >= 0;
    if (d & 1) {
      // A diagonal step crossing another diagonal of the same square is where
      // the two cracks meet: end on the nearer end of that diagonal instead.
      int e1d = wrap8(d - 1), e2d = wrap8(d + 1);
      int e1 = p + DY[e1d] * W + DX[e1d];
      if (edges_[e1] & (1u << wrap8(d + 2))) {
        int e2 = p + DY[e2d] * W + DX[e2d];
        bool u1 = usable(e1, e1d), u2 = usable(e2, e2d);
        if (!u1 && !u2) return cand;
        if (u1 && (!u2 || resist(e1) <= resist(e2))) {
          q = e1;
          qd = e1d;
        } else {
          q = e2;
          qd = e2d;
        }
        collide = true;
      }
    }
    double here = resist(q) * aniso[qd];
    double ahead = here;
    int qi = q % W, qj = q / W;
    if (!collide && !boundary(qi, qj)) {
      ahead = 1e300;
      for (int k = -1; k <= 1; ++k) {
        int d2 = wrap8(qd + k);
        int q2 = q + DY[d2] * W + DX[d2];
        ahead = std::min(ahead, resist(q2) * aniso[d2]);
      }
    }
    // Stress shadow: a free node beside another crack is dearer, so cracks do
    // not run alongside each other (or a branch back into its parent) but
    // still meet one head-on.
    double near = 0;
    if (!collide && m.repel > 0 && !boundary(q % W, q / W)) {
      for (int k = 0; k < 8; ++k) {
        int o = owner_[q + DY[k] * W + DX[k]];
        if (o >= 0 && o != c) {
          near = m.repel;
          break;
        }
      }
    }
    // Far sight: the texture a short way ahead along the step, so a crack
    // turns aside before it runs into a strong region rather than inside it.
    double far = 0;
    if (m.farsight > 0) {
      int fi = std::clamp(qi + far_off[qd][0], 0, W - 1), fj = std::clamp(qj + far_off[qd][1], 0, H - 1);
      far = m.farsight * resist(fj * W + fi);
    }
    double cosang = (DX[qd] * st.gx + DY[qd] * st.gy) / LEN[qd];
    cand.dir = qd;
    cand.node = q;
    cand.collide = collide;
    // Near the impact the stress is radial: a root holds its direction
    // (steer x launch_steer) for its first `launch` grid widths.
    double steer = st.ring ? m.ring_steer : m.steer;
    if (!cracks[c].branch && st.run < m.launch) steer *= m.launch_steer;
    cand.score = here + near + far + m.lookahead * ahead + steer * (1.0 - cosang) + m.meander * rng.uniform();
    return cand;
  };

  // Takes the step; returns whether the crack is still growing.
  auto advance = [&](int c, const Candidate& cd) {
    Crack& cr = cracks[c];
    Live& st = live_state[c];
    GridPt p = cr.path.back();
    int pn = p.j * W + p.i;
    int q = cd.node;
    GridPt qp{q % W, q / W};
    edges_[pn] |= static_cast<uint8_t>(1u << cd.dir);
    edges_[q] |= static_cast<uint8_t>(1u << wrap8(cd.dir + 4));
    cr.path.push_back(qp);
    ++r.steps;
    double len = LEN[cd.dir] * unit;
    st.force -= m.cost * resist(q) * aniso[cd.dir] * len;
    st.since_branch += len;
    st.run += len;
    st.heading = cd.dir;
    if (cd.collide) {
      cr.end = End::Collision;
      cr.junction_crack = owner_[q];
      cr.junction_node = index_[q];
      return false;
    }
    owner_[q] = c;
    index_[q] = static_cast<int32_t>(cr.path.size() - 1);
    if (boundary(qp.i, qp.j)) {
      cr.end = End::Edge;
      return false;
    }
    if (st.force <= 0) {
      cr.end = End::Exhausted;
      return false;
    }
    return true;
  };

  // Concentric cracks (glass, ceramic): once the radials and their branches
  // have run, each ring radius starts one crack per sector between two
  // consecutive radials, on the first radial that reaches it, running round
  // the impact until it meets the next radial (or anything else). In a plate
  // the circumferential cracks open after the radial ones, from the bending
  // of the wedges between them; they end on the radials they span.
  auto ring_direction = [&](Live& st, GridPt p) {
    double dx = p.i - c0.i, dy = p.j - c0.j, rho = std::hypot(dx, dy);
    if (rho <= 0) return;
    double ex = dx / rho, ey = dy / rho;
    double pull = std::clamp(0.35 * (st.ring_r - rho), -1.0, 1.0);  // back onto the circle
    double gx = -st.sense * ey + pull * ex, gy = st.sense * ex + pull * ey, gl = std::hypot(gx, gy);
    st.gx = gx / gl;
    st.gy = gy / gl;
  };
  auto seed_rings = [&](std::vector<int>& out) {
    const int n = nroots;
    for (double rw : r.plan.rings) {
      const double rg = rw * (W - 1);
      if (rg < R + 2) continue;
      for (int k = 0; k < n; ++k) {
        if (static_cast<int>(cracks.size()) >= kMaxCracks) return;
        // Prefer the radial the sector starts on; else the one it ends on, going back.
        for (int side = 0; side < 2; ++side) {
          const int a = side == 0 ? k : (k + 1) % n;
          const std::vector<GridPt>& path = cracks[a].path;
          int at = -1;
          for (size_t q = 1; q + 1 < path.size(); ++q)
            if (std::hypot(path[q].i - c0.i, path[q].j - c0.j) >= rg) {
              at = static_cast<int>(q);
              break;
            }
          if (at < 0 || boundary(path[at].i, path[at].j)) continue;
          Live st;
          st.ring = true;
          st.ring_r = rg;
          st.sense = side == 0 ? 1.0 : -1.0;
          ring_direction(st, path[at]);
          st.heading = nearest_dir(st.gx, st.gy);
          st.force = setup.force;
          st.depth = m.branch_depth;  // rings do not branch
          Crack rc;
          rc.id = static_cast<int>(cracks.size());
          rc.branch = true;
          rc.ring = true;
          rc.parent = a;
          rc.force = setup.force;
          rc.path.push_back(path[at]);
          cracks.push_back(std::move(rc));
          live_state.push_back(st);
          out.push_back(cracks.back().id);
          break;
        }
      }
    }
  };

  std::vector<int> live, next;
  for (int k = 0; k < nroots; ++k) live.push_back(k);
  bool first_round = true;
  for (int phase = 0; phase < 2; ++phase) {
    if (phase == 1) seed_rings(live);
    while (!live.empty()) {
      next.clear();
      for (int c : live) {
        GridPt p = cracks[c].path.back();
        if (live_state[c].ring) ring_direction(live_state[c], p);
        Live st = live_state[c];
        Candidate cand[3];
        for (int k = 0; k < 3; ++k) cand[k] = evaluate(c, p.i, p.j, wrap8(st.heading + (k == 0 ? 0 : (k == 1 ? -1 : 1))), st);
        if (first_round && cand[0].dir >= 0 && !cand[0].collide) cand[0].score = -1e300;  // roots leave along their direction
        std::sort(cand, cand + 3, [](const Candidate& a, const Candidate& b) {
          return a.score < b.score || (a.score == b.score && a.dir < b.dir);
        });
        if (cand[0].dir < 0) {  // nowhere to go
          cracks[c].end = End::Exhausted;
          continue;
        }
        const Candidate best = cand[0];
        // Branching (report §5.2.4): in weak areas or where the runner-up is about
        // as weak as the choice; the branch takes the second-best look-ahead
        // direction, the next-best when that one is taken.
        bool spawn = false;
        if (st.depth < m.branch_depth && st.force >= m.branch_min_force &&
            st.since_branch >= m.branch_spacing && static_cast<int>(cracks.size()) < kMaxCracks) {
          double stepw = LEN[best.dir] * unit;
          double prob = 0;
          if (S[p.j * W + p.i] >= m.branch_weak) prob += branch_rate * stepw;
          if (cand[1].dir >= 0 && cand[1].score - best.score < m.branch_tie) prob += branch_tie_rate * stepw;
          if (prob > 0 && rng.uniform() < prob) spawn = true;
        }
        bool alive = advance(c, best);
        if (alive) next.push_back(c);
        if (spawn) {
          for (int k = 1; k < 3; ++k) {
            const Candidate& b = cand[k];
            if (b.dir < 0 || b.collide || b.node == best.node || owner_[b.node] >= 0) continue;
            // Not into another crack's stress shadow: a branch born beside a
            // third crack would only close a sliver of a cell a step later.
            bool shadowed = false;
            int bi = b.node % W, bj = b.node / W;
            if (!boundary(bi, bj))
              for (int k = 0; k < 8 && !shadowed; ++k) {
                int o = owner_[b.node + DY[k] * W + DX[k]];
                shadowed = o >= 0 && o != c;
              }
            if (shadowed) continue;
            Live& ps = live_state[c];
            Live bs;
            double side = (DX[best.dir] * DY[b.dir] - DY[best.dir] * DX[b.dir]) >= 0 ? 1.0 : -1.0;
            double a = side * m.branch_angle * M_PI / 180.0;
            bs.gx = ps.gx * std::cos(a) - ps.gy * std::sin(a);
            bs.gy = ps.gx * std::sin(a) + ps.gy * std::cos(a);
            bs.heading = b.dir;
            bs.force = ps.force * m.branch_share;
            ps.force -= bs.force;
            ps.since_branch = 0;
            bs.depth = ps.depth + 1;
            Crack nb;
            nb.id = static_cast<int>(cracks.size());
            nb.branch = true;
            nb.parent = c;
            nb.force = bs.force;
            nb.path.reserve(64);
            nb.path.push_back(p);
            const int id = nb.id;
            cracks.push_back(std::move(nb));
            live_state.push_back(bs);
            if (advance(id, b)) next.push_back(id);
            break;
          }
        }
      }
      first_round = false;
      live.swap(next);
    }
  }

  // A root that could not take a single step has no edge: drop it and
  // renumber, moving references to its start node onto a root sharing it.
  bool any_single = false;
  for (const Crack& c : cracks) any_single |= c.path.size() < 2;
  if (any_single) {
    std::vector<int> remap(cracks.size(), -1);
    std::vector<Crack> kept;
    for (const Crack& c : cracks)
      if (c.path.size() >= 2) {
        remap[c.id] = static_cast<int>(kept.size());
        kept.push_back(c);
      }
    for (Crack& c : kept) {
      c.id = remap[c.id];
      if (c.parent >= 0) c.parent = remap[c.parent];
      if (c.end == End::Collision) {
        int t = remap[c.junction_crack];
        if (t < 0) {
          GridPt node = cracks[c.junction_crack].path[c.junction_node];
          for (const Crack& o : kept)
            if (o.path.front() == node) {
              t = o.id;
              break;
            }
          c.junction_node = 0;
        }
        c.junction_crack = t;
      }
    }
    cracks = std::move(kept);
  }
  return r;
}

std::string check_cracks(const std::vector<Crack>& cracks, int w, int h) {
  const size_t N = static_cast<size_t>(w) * h;
  std::vector<int32_t> owner(N, -1), index(N, 0);
  std::vector<uint8_t> edges(N, 0);
  auto name = [](GridPt p) { return "[" + std::to_string(p.i) + "," + std::to_string(p.j) + "]"; };
  for (const Crack& c : cracks) {
    std::string who = "crack " + std::to_string(c.id);
    if (c.path.size() < 2) return who + ": path has fewer than 2 nodes";
    int last = static_cast<int>(c.path.size()) - 1;
    for (int k = 0; k <= last; ++k) {
      GridPt p = c.path[k];
      if (p.i < 0 || p.j < 0 || p.i >= w || p.j >= h) return who + ": node " + name(p) + " is outside the grid";
      size_t n = static_cast<size_t>(p.j) * w + p.i;
      if (k > 0) {
        GridPt o = c.path[k - 1];
        int dx = p.i - o.i, dy = p.j - o.j;
        if (std::abs(dx) > 1 || std::abs(dy) > 1 || (dx == 0 && dy == 0))
          return who + ": nodes " + name(o) + " and " + name(p) + " are not 8-neighbours";
        int d = nearest_dir(dx, dy);
        size_t on = static_cast<size_t>(o.j) * w + o.i;
        if (edges[on] & (1u << d)) return who + ": edge " + name(o) + "-" + name(p) + " is used twice";
        if (d & 1) {
          GridPt e{o.i + DX[wrap8(d - 1)], o.j + DY[wrap8(d - 1)]};
          if (edges[static_cast<size_t>(e.j) * w + e.i] & (1u << wrap8(d + 2)))
            return who + ": step " + name(o) + "-" + name(p) + " crosses another diagonal step";
        }
        edges[on] |= static_cast<uint8_t>(1u << d);
        edges[n] |= static_cast<uint8_t>(1u << wrap8(d + 4));
      }
      if (owner[n] == c.id) return who + ": revisits node " + name(p);
      if (owner[n] >= 0) {
        const Crack& o = cracks[owner[n]];
        bool end_here = k == 0 || k == last;
        bool end_there = index[n] == 0 || index[n] == static_cast<int>(o.path.size()) - 1;
        if (!end_here && !end_there)
          return who + ": crosses crack " + std::to_string(o.id) + " at node " + name(p);
        if (!end_here) {
          // Both ends elsewhere: this crack passes through an end of the other,
          // which is how a later crack's start/end sits on it. Keep the first owner.
        }
      } else {
        owner[n] = c.id;
        index[n] = k;
      }
    }
  }
  return "";
}

}  // namespace crackkit
