// crackgen's planar modes (docs/crackgen.md): radial (glass), slice and
// cutout. Each builds one planar straight-line graph per layer, with the same
// graph in every layer, and hands it to the cells stages: crackvolumize's
// exact CGAL arrangement finds the cells (and refuses any crossing), and
// crackmesh's loft makes them closed volumes whose walls neighbours share.
// Nothing here constructs a cell by itself, so these patterns satisfy the
// same contracts as crackmesh's, checked by the same code.
//
// radial follows the "glass" fracture of NVIDIA Blast's authoring tools and
// Houdini/Unreal Chaos (radial cracks from the impact crossed by concentric
// ones, spacing growing outwards); slice follows Blast's slicing (parallel or
// crossed cuts, offset variation, noise on the cut surfaces); cutout follows
// Blast's cutout (a bitmap whose lines are the cuts: bricks, tiles, planks).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <map>

#include "crackkit/cells.hpp"
#include "crackkit/error.hpp"
#include "crackkit/files.hpp"
#include "crackkit/gen.hpp"
#include "crackkit/image.hpp"
#include "crackkit/pslg.hpp"
#include "crackkit/rng.hpp"
#include "crackkit/simplify.hpp"
#include "crackkit/volumize.hpp"

namespace crackkit {

namespace {

// A PSLG layer under construction, in pattern space (y up); stored in the
// PSLG's space (y down, origin at the impact) as to_pattern_xy expects.
struct LayerBuilder {
  PslgLayer L;
  int add(Vec2 p) {
    L.vertices.push_back({p.x, -p.y});
    return static_cast<int>(L.vertices.size()) - 1;
  }
  void edge(int a, int b, int chain) { L.edges.push_back({a, b, chain, -1, -1}); }
  void polyline(const std::vector<int>& ids, int chain) {
    for (size_t i = 0; i + 1 < ids.size(); ++i) edge(ids[i], ids[i + 1], chain);
  }
};

// Position of p along the box's boundary, counter-clockwise from (lo.x, lo.y).
double perimeter_param(Vec2 p, const GenBox& b) {
  const double w = b.hi.x - b.lo.x, h = b.hi.y - b.lo.y;
  if (p.y == b.lo.y && p.x < b.hi.x) return p.x - b.lo.x;
  if (p.x == b.hi.x && p.y < b.hi.y) return w + (p.y - b.lo.y);
  if (p.y == b.hi.y && p.x > b.lo.x) return w + h + (b.hi.x - p.x);
  return 2 * w + h + (b.hi.y - p.y);
}

// The box's boundary through its corners and the given points on it (ids).
void border(LayerBuilder& lb, const GenBox& b, std::vector<int> on, int chain) {
  for (Vec2 c : {Vec2{b.lo.x, b.lo.y}, Vec2{b.hi.x, b.lo.y}, Vec2{b.hi.x, b.hi.y}, Vec2{b.lo.x, b.hi.y}}) {
    bool dup = false;
    for (int i : on) dup |= lb.L.vertices[i].x == c.x && -lb.L.vertices[i].y == c.y;
    if (!dup) on.push_back(lb.add(c));
  }
  auto param = [&](int i) { return perimeter_param({lb.L.vertices[i].x, -lb.L.vertices[i].y}, b); };
  std::sort(on.begin(), on.end(), [&](int a, int c) { return param(a) < param(c); });
  for (size_t i = 0; i < on.size(); ++i) lb.edge(on[i], on[(i + 1) % on.size()], chain);
}

// Where the ray from the origin along angle t leaves the box.
Vec2 ray_exit(double t, const GenBox& b) {
  const double c = std::cos(t), s = std::sin(t);
  double best = 1e300;
  if (c > 1e-12) best = std::min(best, b.hi.x / c);
  if (c < -1e-12) best = std::min(best, b.lo.x / c);
  if (s > 1e-12) best = std::min(best, b.hi.y / s);
  if (s < -1e-12) best = std::min(best, b.lo.y / s);
  Vec2 p{c * best, s * best};
  // Exactly on the side it leaves through (the border's parameter needs it).
  const double ex = std::min(std::abs(p.x - b.lo.x), std::abs(p.x - b.hi.x));
  const double ey = std::min(std::abs(p.y - b.lo.y), std::abs(p.y - b.hi.y));
  if (ex <= ey)
    p.x = std::abs(p.x - b.lo.x) < std::abs(p.x - b.hi.x) ? b.lo.x : b.hi.x;
  else
    p.y = std::abs(p.y - b.lo.y) < std::abs(p.y - b.hi.y) ? b.lo.y : b.hi.y;
  return p;
}

std::string layer_problem(const PslgLayer& L) {
  std::vector<std::array<int, 2>> segs;
  for (const PslgEdge& e : L.edges) segs.push_back({e.a, e.b});
  return cells::check_strict_pslg(L.vertices, segs);
}

// Layer depths: evenly through the slab, the first at the surface.
std::vector<double> layer_depths(int layers, double depth) {
  std::vector<double> d;
  for (int l = 0; l < layers; ++l) d.push_back(layers == 1 ? 0.0 : depth * l / (layers - 1));
  return d;
}

Pslg base_pslg(const GenOptions& o, double depth) {
  Pslg p;
  p.depth = depth;
  p.impact = {0, 0};
  p.info = {{"texture", o.name},
            {"material", o.material},
            {"mode", o.mode},
            {"impact_uv", Json::array({o.impact.x, o.impact.y})},
            {"crush", nullptr}};
  return p;
}

// Retries `make(scale)` with the randomness halved until every layer is a
// strict planar graph (no crossing): jitter or noise too strong for the
// spacing would make cuts cross.
template <class Make>
Pslg planar_with_retries(const std::string& what, const char* knob, Make make, std::vector<std::string>& warnings) {
  double scale = 1;
  for (int attempt = 0; attempt < 8; ++attempt, scale *= 0.5) {
    Pslg p = make(scale);
    std::string problem;
    for (const PslgLayer& L : p.layers)
      if (problem.empty()) problem = layer_problem(L);
    if (problem.empty()) {
      if (attempt > 0)
        warnings.push_back(std::string(knob) + " scaled by " + std::to_string(scale) +
                           " so that the cuts do not cross");
      return p;
    }
  }
  fail_input(what, std::string("the cuts cross even with ") + knob + " reduced 128 times");
}

}  // namespace

// ---------------------------------------------------------------------------
// radial: spokes from the impact to the box's border, crossed by rings.

CellsDoc radial_cells(const GenOptions& o, std::vector<std::string>& warnings) {
  const GenBox b = gen_box(o.impact, o.depth);
  const int S = o.spokes, R = o.rings;
  const double rmax = 0.9 * std::min({-b.lo.x, b.hi.x, -b.lo.y, b.hi.y});
  // Ring radii: spacing growing by ring_growth from ring to ring.
  std::vector<double> rho{0};
  {
    double sum = 0, g = 1;
    std::vector<double> steps;
    for (int k = 0; k < R; ++k) steps.push_back(g), sum += g, g *= o.ring_growth;
    double acc = 0;
    for (double s : steps) acc += s, rho.push_back(rmax * acc / sum);
  }
  auto make = [&](double scale) {
    const double J = o.jitter * scale;
    Pcg32 rng(o.seed, 0x5851f42d4c957f2dULL);
    const double offset = rng.uniform();
    // The base pattern (layer 0), then per layer a smaller deviation of it.
    std::vector<double> theta(S);
    // Angles move by up to 0.35 J of the spacing (layers: 0.1 J more), so
    // neighbouring spokes never meet or swap (0.35 + 0.35 + 0.1 + 0.1 < 1).
    for (int s = 0; s < S; ++s) theta[s] = 2 * M_PI * (s + offset + J * rng.uniform(-0.35, 0.35)) / S;
    std::vector<std::vector<double>> radius(R + 1, std::vector<double>(S, 0));
    // The room of ring k: the smaller spacing beside it (the outer ring: to the box).
    const double dmin = rmax / 0.9;
    auto gap = [&](int k) {
      double g = rho[k] - rho[k - 1];
      g = std::min(g, k < R ? rho[k + 1] - rho[k] : dmin - rho[k]);
      return g;
    };
    for (int k = 1; k <= R; ++k)
      for (int s = 0; s < S; ++s) radius[k][s] = rho[k] + J * gap(k) * rng.uniform(-0.3, 0.3);
    std::vector<double> kink(static_cast<size_t>((R + 1) * S));
    for (double& x : kink) x = J * rng.uniform(-0.15, 0.15);
    Pslg p = base_pslg(o, o.depth);
    p.chains = {{0, "spoke", -1, -1, -1}, {1, "ring", -1, -1, -1}, {2, "border", -1, -1, -1}};
    const std::vector<double> depths = layer_depths(o.layers, o.depth);
    for (size_t l = 0; l < depths.size(); ++l) {
      Pcg32 lr(o.seed + 1000003ULL * (l + 1), 0x14057b7ef767814fULL);
      const double Jl = l == 0 ? 0.0 : J / 3;
      std::vector<double> th(S);
      for (int s = 0; s < S; ++s) th[s] = theta[s] + Jl * 2 * M_PI * lr.uniform(-0.3, 0.3) / S;
      std::vector<std::vector<double>> rad = radius;
      for (int k = 1; k <= R; ++k)
        for (int s = 0; s < S; ++s) rad[k][s] += Jl * gap(k) * lr.uniform(-0.3, 0.3);
      LayerBuilder lb;
      lb.L.index = static_cast<int>(l);
      lb.L.depth = depths[l];
      const int centre = lb.add({0, 0});
      std::vector<std::vector<int>> cross(R + 1, std::vector<int>(S, centre));
      std::vector<int> ends;
      for (int s = 0; s < S; ++s) {
        const Vec2 dir{std::cos(th[s]), std::sin(th[s])};
        const Vec2 nrm{-dir.y, dir.x};
        std::vector<int> spoke{centre};
        double prev = 0;
        for (int k = 1; k <= R + 1; ++k) {
          // The spoke's end on the border is layer 0's in every layer: the
          // border stays the same polyline, so the outer walls are the box's.
          const Vec2 end = k <= R ? dir * rad[k][s] : ray_exit(theta[s], b);
          const double r_end = length(end);
          // A kink halfway, off the straight line: cracks in glass are not ruled lines.
          const double mid = 0.5 * (prev + r_end);
          spoke.push_back(lb.add(dir * mid + nrm * (kink[static_cast<size_t>((k - 1) * S + s)] * (r_end - prev))));
          const int id = lb.add(end);
          spoke.push_back(id);
          if (k <= R) cross[k][s] = id;
          else ends.push_back(id);
          prev = r_end;
        }
        lb.polyline(spoke, 0);
      }
      for (int k = 1; k <= R; ++k)
        for (int s = 0; s < S; ++s) {
          const int s2 = (s + 1) % S;
          double t0 = th[s], t1 = th[s2];
          while (t1 <= t0) t1 += 2 * M_PI;
          const int m = std::max(2, static_cast<int>(std::ceil((t1 - t0) / (M_PI / 18))));
          std::vector<int> arc{cross[k][s]};
          for (int i = 1; i < m; ++i) {
            const double f = double(i) / m, t = t0 + (t1 - t0) * f;
            const double r = rad[k][s] * (1 - f) + rad[k][s2] * f;
            arc.push_back(lb.add({r * std::cos(t), r * std::sin(t)}));
          }
          arc.push_back(cross[k][s2]);
          lb.polyline(arc, 1);
        }
      border(lb, b, ends, 2);
      p.layers.push_back(std::move(lb.L));
    }
    return p;
  };
  Pslg p = planar_with_retries("radial", "--jitter", make, warnings);
  return volumize(p, "radial");
}

// ---------------------------------------------------------------------------
// slice: parallel (or crossed) cuts through the box, with noise.

CellsDoc slice_cells(const GenOptions& o, std::vector<std::string>& warnings) {
  const GenBox b = gen_box(o.impact, o.depth);
  int nx = o.cells, ny = 1;
  if (o.crossed) {
    nx = std::max(1, static_cast<int>(std::lround(std::sqrt(double(o.cells)))));
    ny = std::max(1, static_cast<int>(std::lround(double(o.cells) / nx)));
  }
  auto make = [&](double scale) {
    Pcg32 rng(o.seed, 0x853c49e6748fea9bULL);
    // Cut offsets: even spacing, each moved by up to a third of it (Blast's offset variation).
    auto offsets = [&](int n, double lo, double hi) {
      std::vector<double> x;
      for (int i = 1; i < n; ++i) x.push_back(lo + (hi - lo) * (i + (0.33 * scale) * rng.uniform(-1, 1)) / n);
      return x;
    };
    const std::vector<double> xs = offsets(nx, b.lo.x, b.hi.x), ys = offsets(ny, b.lo.y, b.hi.y);
    double min_gap = 1e300;
    auto gaps = [&](const std::vector<double>& c, double lo, double hi) {
      std::vector<double> all{lo};
      all.insert(all.end(), c.begin(), c.end());
      all.push_back(hi);
      for (size_t i = 1; i < all.size(); ++i) min_gap = std::min(min_gap, all[i] - all[i - 1]);
    };
    gaps(xs, b.lo.x, b.hi.x);
    gaps(ys, b.lo.y, b.hi.y);
    const double amp = o.noise * scale * min_gap;
    // Noise of a cut: three octaves of waves along it, drifting with depth,
    // bounded by amp (so neighbouring cuts never meet).
    struct Wave {
      double phase[3], drift[3];
    };
    auto wave = [&] {
      Wave w;
      for (int k = 0; k < 3; ++k) w.phase[k] = rng.uniform(0, 2 * M_PI), w.drift[k] = rng.uniform(-1, 1);
      return w;
    };
    std::vector<Wave> wx, wy;
    for (size_t i = 0; i < xs.size(); ++i) wx.push_back(wave());
    for (size_t j = 0; j < ys.size(); ++j) wy.push_back(wave());
    auto noise = [&](const Wave& w, double t, double zf) {
      double v = 0, norm = 0, a = 1, f = o.frequency;
      for (int k = 0; k < 3; ++k, a *= 0.5, f *= 2) {
        v += a * std::sin(2 * M_PI * f * t + w.phase[k] + 2 * M_PI * w.drift[k] * zf);
        norm += a;
      }
      return amp * v / norm;
    };
    Pslg p = base_pslg(o, o.depth);
    p.chains = {{0, "slice", -1, -1, -1}, {1, "border", -1, -1, -1}};
    const std::vector<double> depths = layer_depths(o.layers, o.depth);
    // Noise samples: 16 per wave of the base frequency, none within 2 amp of a
    // crossing (the crossing's own point is there).
    const double ds = 1.0 / (16 * std::max(o.frequency, 0.25));
    for (size_t l = 0; l < depths.size(); ++l) {
      const double zf = o.depth > 0 ? depths[l] / o.depth : 0;
      LayerBuilder lb;
      lb.L.index = static_cast<int>(l);
      lb.L.depth = depths[l];
      std::vector<int> on_border;
      // Crossing vertices.
      std::vector<std::vector<int>> X(xs.size(), std::vector<int>(ys.size()));
      for (size_t i = 0; i < xs.size(); ++i)
        for (size_t j = 0; j < ys.size(); ++j)
          X[i][j] = lb.add({xs[i] + noise(wx[i], ys[j], zf), ys[j] + noise(wy[j], xs[i], zf)});
      auto cut = [&](bool vertical, size_t i) {
        const double c = vertical ? xs[i] : ys[i];
        const Wave& w = vertical ? wx[i] : wy[i];
        const double lo = vertical ? b.lo.y : b.lo.x, hi = vertical ? b.hi.y : b.hi.x;
        const std::vector<double>& across = vertical ? ys : xs;
        auto at = [&](double t) {
          return vertical ? Vec2{c + noise(w, t, zf), t} : Vec2{t, c + noise(w, t, zf)};
        };
        auto pin = [&](Vec2 q) {  // ends exactly on the border
          if (vertical) q.y = std::min(std::max(q.y, b.lo.y), b.hi.y);
          else q.x = std::min(std::max(q.x, b.lo.x), b.hi.x);
          return q;
        };
        // The ends on the border: layer 0's in every layer (the border stays
        // one polyline through the layers, the outer walls the box's).
        auto end = [&](double t) {
          return vertical ? Vec2{c + noise(w, t, 0), t} : Vec2{t, c + noise(w, t, 0)};
        };
        std::vector<int> ids{lb.add(pin(end(lo)))};
        on_border.push_back(ids.back());
        std::vector<double> stops(across.begin(), across.end());
        stops.push_back(hi);
        double from = lo;
        for (size_t k = 0; k < stops.size(); ++k) {
          const double to = stops[k];
          const double a = from + (k == 0 ? 0 : 2 * amp), z = to - (k + 1 == stops.size() ? 0 : 2 * amp);
          if (amp > 0 && z > a) {
            const int m = static_cast<int>(std::floor((z - a) / ds));
            for (int s = 1; s < m; ++s) ids.push_back(lb.add(at(a + (z - a) * s / m)));
          }
          if (k + 1 < stops.size()) {
            ids.push_back(vertical ? X[i][k] : X[k][i]);
          } else {
            ids.push_back(lb.add(pin(end(hi))));
            on_border.push_back(ids.back());
          }
          from = to;
        }
        lb.polyline(ids, 0);
      };
      for (size_t i = 0; i < xs.size(); ++i) cut(true, i);
      for (size_t j = 0; j < ys.size(); ++j) cut(false, j);
      border(lb, b, on_border, 1);
      p.layers.push_back(std::move(lb.L));
    }
    return p;
  };
  Pslg p = planar_with_retries("slice", "--noise", make, warnings);
  return volumize(p, "slice");
}

// ---------------------------------------------------------------------------
// cutout: the regions of a bitmap between its lines.

CellsDoc cutout_cells(const GenOptions& o, std::string& image_sha256) {
  const std::string file = display_name(o.image);
  StrengthTexture tex = read_strength_texture(o.image, "auto", o.invert);
  image_sha256 = tex.sha256;
  const Grey& g = tex.image;
  const int W = g.width, H = g.height;
  if (W > kGenMaxCutoutPixels || H > kGenMaxCutoutPixels)
    fail_input(file, std::to_string(W) + "x" + std::to_string(H) + " pixels: larger than " +
                         std::to_string(kGenMaxCutoutPixels) + " on a side");
  const size_t N = static_cast<size_t>(W) * H;
  std::vector<int> label(N, -1);  // -1: line
  size_t lines = 0;
  for (size_t i = 0; i < N; ++i)
    if (g.v[i] < o.threshold) ++lines;
  const char* dark = o.invert ? "light" : "dark";
  char thr[32];
  std::snprintf(thr, sizeof thr, "%g", o.threshold);
  if (lines == 0)
    fail_input(file, std::string("blank: no ") + dark + " lines (no pixel " + (o.invert ? "above " : "below ") +
                         "the threshold " + thr + ")");
  if (lines == N) fail_input(file, std::string("no cells: every pixel is a ") + dark + " line pixel");
  // Light regions (4-connected), in scan order; small ones are line.
  int regions = 0;
  std::vector<int> comp(N, -1);
  std::vector<size_t> size;
  for (size_t s = 0; s < N; ++s) {
    if (g.v[s] < o.threshold || comp[s] >= 0) continue;
    const int c = static_cast<int>(size.size());
    size.push_back(0);
    std::deque<size_t> q{s};
    comp[s] = c;
    while (!q.empty()) {
      const size_t p = q.front();
      q.pop_front();
      ++size[c];
      const int x = static_cast<int>(p % W), y = static_cast<int>(p / W);
      const int nx[4] = {x - 1, x + 1, x, x}, ny[4] = {y, y, y - 1, y + 1};
      for (int k = 0; k < 4; ++k) {
        if (nx[k] < 0 || ny[k] < 0 || nx[k] >= W || ny[k] >= H) continue;
        const size_t r = static_cast<size_t>(ny[k]) * W + nx[k];
        if (comp[r] < 0 && !(g.v[r] < o.threshold)) comp[r] = c, q.push_back(r);
      }
    }
  }
  std::vector<int> region_of(size.size(), -1);
  for (size_t c = 0; c < size.size(); ++c)
    if (static_cast<int>(size[c]) >= o.min_cell) region_of[c] = regions++;
  if (regions < 2)
    fail_input(file, "the " + std::string(dark) + " lines enclose no cells (" + std::to_string(regions) +
                         (regions == 1 ? " region" : " regions") + " between them of at least " +
                         std::to_string(o.min_cell) + " pixels; 2 or more needed)");
  if (regions > kGenMaxCells3d)
    fail_input(file, std::to_string(regions) + " cells: more than " + std::to_string(kGenMaxCells3d));
  // Every line pixel goes to the nearest region (breadth first, scan order
  // breaks ties): the cut runs along the middle of each line.
  std::deque<size_t> q;
  for (size_t p = 0; p < N; ++p)
    if (comp[p] >= 0 && region_of[comp[p]] >= 0) label[p] = region_of[comp[p]], q.push_back(p);
  while (!q.empty()) {
    const size_t p = q.front();
    q.pop_front();
    const int x = static_cast<int>(p % W), y = static_cast<int>(p / W);
    const int nx[4] = {x - 1, x + 1, x, x}, ny[4] = {y, y, y - 1, y + 1};
    for (int k = 0; k < 4; ++k) {
      if (nx[k] < 0 || ny[k] < 0 || nx[k] >= W || ny[k] >= H) continue;
      const size_t r = static_cast<size_t>(ny[k]) * W + nx[k];
      if (label[r] < 0) label[r] = label[p], q.push_back(r);
    }
  }
  // Region borders along pixel edges, on the grid of pixel corners (x = column
  // of corners, y = row, y down), merged into straight runs.
  const int CW = W + 1;
  auto corner = [&](int x, int y) { return y * CW + x; };
  std::map<int, std::vector<int>> adj;  // corner -> neighbouring corners
  auto link = [&](int a, int c) { adj[a].push_back(c), adj[c].push_back(a); };
  for (int y = 0; y <= H; ++y)
    for (int x = 0; x < W; ++x)  // horizontal edge (x, y)-(x+1, y)
      if (y == 0 || y == H || label[static_cast<size_t>(y - 1) * W + x] != label[static_cast<size_t>(y) * W + x])
        link(corner(x, y), corner(x + 1, y));
  for (int x = 0; x <= W; ++x)
    for (int y = 0; y < H; ++y)
      if (x == 0 || x == W || label[static_cast<size_t>(y) * W + x - 1] != label[static_cast<size_t>(y) * W + x])
        link(corner(x, y), corner(x, y + 1));
  auto straight_through = [&](int c) {
    const auto& a = adj[c];
    if (a.size() != 2) return false;
    return (a[0] % CW == c % CW && a[1] % CW == c % CW) || (a[0] / CW == c / CW && a[1] / CW == c / CW);
  };
  PslgLayer L;
  L.index = 0;
  L.depth = 0;
  std::map<int, int> vid;
  auto vertex = [&](int c) {
    auto [it, fresh] = vid.emplace(c, static_cast<int>(L.vertices.size()));
    if (fresh) L.vertices.push_back({double(c % CW), double(c / CW)});
    return it->second;
  };
  // Chains: maximal runs through corners where only two border edges meet
  // (one chain id each, so crackmesh's simplification straightens the pixel
  // staircases between junctions); a border with no junction (a region
  // inside another) is one closed chain. Straight runs become one edge.
  std::vector<PslgChain> chains;
  std::map<std::pair<int, int>, bool> done;
  // The image's corners end chains too: a chain round a corner could be
  // simplified across it, and the cells would no longer fill the image.
  auto image_corner = [&](int c) {
    return c == corner(0, 0) || c == corner(W, 0) || c == corner(0, H) || c == corner(W, H);
  };
  auto trace = [&](int start, int first) {
    const int chain = static_cast<int>(chains.size());
    chains.push_back({chain, "cutout", -1, -1, -1});
    int prev = start, cur = first, from = start;
    done[{start, first}] = true;
    for (;;) {
      done[{cur, prev}] = true;
      if (adj[cur].size() != 2 || cur == start || image_corner(cur)) {
        L.edges.push_back({vertex(from), vertex(cur), chain, -1, -1});
        return;
      }
      const auto& a = adj[cur];
      const int next = a[0] == prev ? a[1] : a[0];
      if (!straight_through(cur)) {
        L.edges.push_back({vertex(from), vertex(cur), chain, -1, -1});
        from = cur;
      }
      done[{cur, next}] = true;
      prev = cur;
      cur = next;
    }
  };
  for (const auto& [c, nbs] : adj)
    if (nbs.size() != 2 || image_corner(c))
      for (int n0 : nbs)
        if (!done[{c, n0}]) trace(c, n0);
  for (const auto& [c, nbs] : adj)  // closed borders: start at a turn
    if (nbs.size() == 2 && !straight_through(c) && !done[{c, nbs[0]}]) trace(c, nbs[0]);
  Pslg p;
  p.depth = o.depth;
  p.has_grid = true;
  p.grid_w = W + 1;
  p.grid_h = H + 1;
  p.impact = {o.impact.x * W, o.impact.y * H};
  p.info = {{"texture", o.name},
            {"texture_sha256", tex.sha256},
            {"material", o.material},
            {"mode", o.mode},
            {"impact_uv", Json::array({o.impact.x, o.impact.y})},
            {"crush", nullptr}};
  p.chains = std::move(chains);
  p.layers.push_back(std::move(L));
  CellsDoc d = volumize(p, file);
  simplify_chains(d, o.simplify);
  return d;
}

}  // namespace crackkit
