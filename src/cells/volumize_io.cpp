// crackkit.cells in and out, the crackvolumize stage, and its debug picture.
#include <algorithm>
#include <cmath>
#include <filesystem>

#include "crackkit/error.hpp"
#include "crackkit/files.hpp"
#include "crackkit/image.hpp"
#include "crackkit/volumize.hpp"

namespace fs = std::filesystem;

namespace crackkit {

namespace {
// The input as seen from the output's folder (no absolute paths in outputs).
std::string relative_ref(const std::string& input, const std::string& output) {
  if (input == "-") return "-";
  if (output == "-") return fs::path(input).filename().string();
  fs::path in = fs::absolute(input).lexically_normal();
  fs::path base = fs::absolute(output).lexically_normal().parent_path();
  return in.lexically_proximate(base).generic_string();
}
Json sides_json(const std::vector<ChainSide>& s) {
  Json a = Json::array();
  for (const ChainSide& c : s) a.push_back(Json::array({c.chain, c.dir}));
  return a;
}
std::vector<ChainSide> sides_from(const Json& a, size_t nchains, const std::string& file, const std::string& w) {
  if (!a.is_array() || a.empty()) fail_input(file, w + ": expected a non-empty array of [chain, dir]");
  std::vector<ChainSide> s;
  for (size_t i = 0; i < a.size(); ++i) {
    const std::string wi = w + "[" + std::to_string(i) + "]";
    if (!a[i].is_array() || a[i].size() != 2) fail_input(file, wi + ": expected [chain, dir]");
    long long c = as_int(a[i][0], file, wi + "[0]"), d = as_int(a[i][1], file, wi + "[1]");
    if (c < 0 || static_cast<size_t>(c) >= nchains) fail_input(file, wi + "[0]: chain " + std::to_string(c) + " out of range");
    if (d != 1 && d != -1) fail_input(file, wi + "[1]: dir must be 1 or -1");
    s.push_back({static_cast<int>(c), static_cast<int>(d)});
  }
  return s;
}
std::vector<int> ints_from(const Json& a, const std::string& file, const std::string& w) {
  if (!a.is_array()) fail_input(file, w + ": expected an array");
  std::vector<int> v;
  for (size_t i = 0; i < a.size(); ++i) v.push_back(static_cast<int>(as_int(a[i], file, w + "[" + std::to_string(i) + "]")));
  return v;
}
}  // namespace

Json cells_to_json(const CellsDoc& d, const Json& extra) {
  Json j = make_header("crackkit.cells", 1, "crackvolumize");
  for (auto it = extra.begin(); it != extra.end(); ++it) j[it.key()] = it.value();
  j["pattern"] = d.info;
  if (d.has_grid) j["grid"] = Json::array({d.grid_w, d.grid_h});
  j["impact"] = Json::array({d.impact.x, d.impact.y});
  j["depth"] = d.depth;
  Json chains = Json::array();
  for (const CellChain& c : d.chains) {
    Json cj = {{"id", c.id}, {"ordinal", c.ordinal}};
    if (c.label >= 0)
      cj["label"] = c.label;
    else
      cj["edge"] = Json::array({c.edge[0], c.edge[1]});
    if (!c.kind.empty()) cj["kind"] = c.kind;
    if (c.crack >= 0) cj["crack"] = c.crack;
    chains.push_back(cj);
  }
  j["chains"] = chains;
  Json cells = Json::array();
  for (const Cell& c : d.cells) {
    Json cj;
    cj["id"] = c.id;
    cj["outer"] = sides_json(c.outer.sides);
    cj["across"] = c.outer.across;
    Json holes = Json::array(), hacross = Json::array();
    for (const CellRing& h : c.holes) {
      holes.push_back(sides_json(h.sides));
      hacross.push_back(h.across);
    }
    cj["holes"] = holes;
    cj["holes_across"] = hacross;
    cj["dangling"] = c.dangling;
    cj["neighbours"] = c.neighbours;
    cj["outside"] = c.outside;
    cells.push_back(cj);
  }
  j["cells"] = cells;
  Json layers = Json::array();
  for (const CellsLayer& L : d.layers) {
    Json lj;
    lj["index"] = L.index;
    lj["depth"] = L.depth;
    if (L.mip >= 0) lj["mip"] = L.mip;
    lj["enclosed_area"] = L.enclosed_area;
    lj["areas"] = L.area;
    Json cen = Json::array();
    for (const Vec2& c : L.centroid) cen.push_back(Json::array({c.x, c.y}));
    lj["centroids"] = cen;
    Json ch = Json::array();
    for (const auto& pts : L.chain_points) {
      Json pj = Json::array();
      for (const Vec2& q : pts) pj.push_back(Json::array({q.x, q.y}));
      ch.push_back(pj);
    }
    lj["chains"] = ch;
    lj["outside_dangling"] = L.outside_dangling;
    layers.push_back(lj);
  }
  j["layers"] = layers;
  return j;
}

CellsDoc cells_from_json(const Json& j, const std::string& file) {
  CellsDoc d;
  if (j.contains("pattern")) d.info = need_object(j, "pattern", file);
  if (j.contains("grid")) {
    const Json& g = need_array(j, "grid", file);
    if (g.size() != 2) fail_input(file, "grid: expected [W, H]");
    d.grid_w = static_cast<int>(as_int(g[0], file, "grid[0]"));
    d.grid_h = static_cast<int>(as_int(g[1], file, "grid[1]"));
    if (d.grid_w < 2 || d.grid_h < 2 || d.grid_w > 65536 || d.grid_h > 65536)
      fail_input(file, "grid: W and H must be 2 to 65536");
    d.has_grid = true;
  }
  if (j.contains("impact")) {
    const Json& a = need_array(j, "impact", file);
    if (a.size() != 2) fail_input(file, "impact: expected [x, y]");
    d.impact = {as_number(a[0], file, "impact[0]"), as_number(a[1], file, "impact[1]")};
  }
  d.depth = need_number(j, "depth", file);
  if (!(d.depth > 0)) fail_input(file, "depth: must be positive");
  const Json& chains = need_array(j, "chains", file);
  for (size_t i = 0; i < chains.size(); ++i) {
    const std::string w = "chains[" + std::to_string(i) + "]";
    CellChain c;
    c.id = static_cast<int>(need_int(chains[i], "id", file, w));
    if (c.id != static_cast<int>(i)) fail_input(file, w + ".id: expected " + std::to_string(i) + " (ids in order)");
    if (chains[i].contains("label")) c.label = static_cast<int>(need_int(chains[i], "label", file, w));
    if (chains[i].contains("kind")) c.kind = need_string(chains[i], "kind", file, w);
    if (chains[i].contains("crack")) c.crack = static_cast<int>(need_int(chains[i], "crack", file, w));
    d.chains.push_back(c);
  }
  const size_t nc = d.chains.size();
  const Json& cells = need_array(j, "cells", file);
  if (cells.empty()) fail_input(file, "cells: empty (nothing to mesh)");
  for (size_t i = 0; i < cells.size(); ++i) {
    const std::string w = "cells[" + std::to_string(i) + "]";
    const Json& cj = cells[i];
    Cell c;
    c.id = static_cast<int>(need_int(cj, "id", file, w));
    if (c.id != static_cast<int>(i)) fail_input(file, w + ".id: expected " + std::to_string(i) + " (ids in order)");
    c.outer.sides = sides_from(need_array(cj, "outer", file, w), nc, file, w + ".outer");
    if (cj.contains("across")) c.outer.across = ints_from(cj["across"], file, w + ".across");
    if (cj.contains("holes")) {
      const Json& hs = need_array(cj, "holes", file, w);
      for (size_t h = 0; h < hs.size(); ++h)
        c.holes.push_back({sides_from(hs[h], nc, file, w + ".holes[" + std::to_string(h) + "]"), {}});
    }
    if (cj.contains("holes_across")) {
      const Json& ha = need_array(cj, "holes_across", file, w);
      for (size_t h = 0; h < ha.size() && h < c.holes.size(); ++h)
        c.holes[h].across = ints_from(ha[h], file, w + ".holes_across[" + std::to_string(h) + "]");
    }
    if (cj.contains("dangling")) c.dangling = ints_from(cj["dangling"], file, w + ".dangling");
    if (cj.contains("neighbours")) c.neighbours = ints_from(cj["neighbours"], file, w + ".neighbours");
    if (cj.contains("outside") && cj["outside"].is_boolean()) c.outside = cj["outside"].get<bool>();
    d.cells.push_back(std::move(c));
  }
  const Json& layers = need_array(j, "layers", file);
  if (layers.empty()) fail_input(file, "layers: empty");
  for (size_t k = 0; k < layers.size(); ++k) {
    const std::string w = "layers[" + std::to_string(k) + "]";
    const Json& lj = layers[k];
    CellsLayer L;
    L.index = static_cast<int>(need_int(lj, "index", file, w));
    L.depth = need_number(lj, "depth", file, w);
    if (L.depth < 0) fail_input(file, w + ".depth: must not be negative");
    if (k > 0 && !(L.depth > d.layers.back().depth)) fail_input(file, w + ".depth: layers must go deeper in order");
    if (L.depth > d.depth) fail_input(file, w + ".depth: below the slab's depth");
    if (lj.contains("mip")) L.mip = static_cast<int>(need_int(lj, "mip", file, w));
    if (lj.contains("enclosed_area")) L.enclosed_area = need_number(lj, "enclosed_area", file, w);
    const Json& ch = need_array(lj, "chains", file, w);
    if (ch.size() != nc)
      fail_input(file, w + ".chains: " + std::to_string(ch.size()) + " chains, expected " + std::to_string(nc));
    for (size_t c = 0; c < nc; ++c) {
      const std::string wc = w + ".chains[" + std::to_string(c) + "]";
      if (!ch[c].is_array() || ch[c].size() < 2) fail_input(file, wc + ": a chain needs at least two points");
      std::vector<Vec2> pts;
      for (size_t q = 0; q < ch[c].size(); ++q) {
        const std::string wq = wc + "[" + std::to_string(q) + "]";
        if (!ch[c][q].is_array() || ch[c][q].size() != 2) fail_input(file, wq + ": expected [x, y]");
        pts.push_back({as_number(ch[c][q][0], file, wq + "[0]"), as_number(ch[c][q][1], file, wq + "[1]")});
        if (q > 0 && pts[q].x == pts[q - 1].x && pts[q].y == pts[q - 1].y)
          fail_input(file, wq + ": repeats the previous point (zero-length edge)");
      }
      L.chain_points.push_back(std::move(pts));
    }
    if (lj.contains("areas")) {
      for (const Json& a : need_array(lj, "areas", file, w)) L.area.push_back(as_number(a, file, w + ".areas[]"));
    }
    if (lj.contains("centroids"))
      for (const Json& c : need_array(lj, "centroids", file, w))
        if (c.is_array() && c.size() == 2)
          L.centroid.push_back({as_number(c[0], file, w + ".centroids[]"), as_number(c[1], file, w + ".centroids[]")});
    if (lj.contains("outside_dangling")) L.outside_dangling = ints_from(lj["outside_dangling"], file, w + ".outside_dangling");
    d.layers.push_back(std::move(L));
  }
  for (const Cell& c : d.cells) {
    auto check_ids = [&](const std::vector<int>& ids, const std::string& what, bool allow_outside) {
      for (int n : ids)
        if ((n < 0 && !(allow_outside && n == -1)) || n >= static_cast<int>(d.cells.size()) || (!allow_outside && n == c.id))
          fail_input(file, "cells[" + std::to_string(c.id) + "]." + what + ": " + std::to_string(n) + " is not another cell");
    };
    check_ids(c.neighbours, "neighbours", false);
    check_ids(c.outer.across, "across", true);
    for (int dc : c.dangling)
      if (dc < 0 || static_cast<size_t>(dc) >= nc)
        fail_input(file, "cells[" + std::to_string(c.id) + "].dangling: chain " + std::to_string(dc) + " out of range");
  }
  // Rings must close in every layer: each side ends where the next begins.
  for (const Cell& c : d.cells) {
    std::vector<const CellRing*> rings{&c.outer};
    for (const CellRing& h : c.holes) rings.push_back(&h);
    for (const CellsLayer& L : d.layers)
      for (const CellRing* r : rings)
        for (size_t i = 0; i < r->sides.size(); ++i) {
          const ChainSide a = r->sides[i], b = r->sides[(i + 1) % r->sides.size()];
          const auto& pa = L.chain_points[a.chain];
          const auto& pb = L.chain_points[b.chain];
          Vec2 end = a.dir > 0 ? pa.back() : pa.front();
          Vec2 start = b.dir > 0 ? pb.front() : pb.back();
          if (end.x != start.x || end.y != start.y)
            fail_input(file, "cells[" + std::to_string(c.id) + "]: its ring does not close in layer " +
                                 std::to_string(L.index) + " (chain " + std::to_string(a.chain) + " ends at " +
                                 std::to_string(end.x) + "," + std::to_string(end.y) + ", chain " +
                                 std::to_string(b.chain) + " starts elsewhere)");
        }
  }
  return d;
}

CellsDoc read_cells(const std::string& path) {
  const std::string file = display_name(path);
  return cells_from_json(read_json_file(path, "crackkit.cells", 1), file);
}

void draw_cells_png(const CellsDoc& d, const std::string& path) {
  // Bounds of everything, in PSLG space.
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (const CellsLayer& L : d.layers)
    for (const auto& pts : L.chain_points)
      for (const Vec2& q : pts) {
        x0 = std::min(x0, q.x), y0 = std::min(y0, q.y), x1 = std::max(x1, q.x), y1 = std::max(y1, q.y);
      }
  if (d.has_grid) {
    x0 = std::min(x0, 0.0), y0 = std::min(y0, 0.0);
    x1 = std::max(x1, d.grid_w - 1.0), y1 = std::max(y1, d.grid_h - 1.0);
  }
  const int panel = 512, pad = 8;
  const double span = std::max({x1 - x0, y1 - y0, 1e-9});
  const double sc = (panel - 2 * pad) / span;
  const int n = static_cast<int>(d.layers.size());
  Canvas cv(panel * n, panel, {0.08f, 0.08f, 0.08f});
  for (int k = 0; k < n; ++k) {
    const CellsLayer& L = d.layers[k];
    // y as in the grid (row 0 at the top), like the texture.
    auto px = [&](Vec2 q) { return std::array<double, 2>{k * panel + pad + (q.x - x0) * sc, pad + (q.y - y0) * sc}; };
    for (const Cell& c : d.cells) {
      // Outer ring filled, holes filled back with the background (even-odd per polygon).
      std::vector<std::array<double, 2>> poly;
      for (const Vec2& q : ring_points(L, c.outer)) poly.push_back(px(q));
      cv.fill_polygon(poly, palette(c.id), 0.85f);
      for (const CellRing& h : c.holes) {
        std::vector<std::array<double, 2>> hp;
        for (const Vec2& q : ring_points(L, h)) hp.push_back(px(q));
        cv.fill_polygon(hp, {0.08f, 0.08f, 0.08f}, 1.0f);
      }
    }
    // Holes hold other cells: fill those again on top.
    for (const Cell& c : d.cells)
      if (!c.holes.empty())
        for (const Cell& o : d.cells)
          if (o.id != c.id) {
            bool inside_hole = false;
            for (const CellRing& h : c.holes)
              for (int a : h.across) inside_hole |= a == o.id;
            if (!inside_hole) continue;
            std::vector<std::array<double, 2>> poly;
            for (const Vec2& q : ring_points(L, o.outer)) poly.push_back(px(q));
            cv.fill_polygon(poly, palette(o.id), 0.85f);
          }
    for (size_t ch = 0; ch < L.chain_points.size(); ++ch) {
      const auto& pts = L.chain_points[ch];
      bool dangling = std::find(L.outside_dangling.begin(), L.outside_dangling.end(), static_cast<int>(ch)) !=
                      L.outside_dangling.end();
      for (const Cell& c : d.cells) dangling |= std::find(c.dangling.begin(), c.dangling.end(), static_cast<int>(ch)) != c.dangling.end();
      std::array<float, 3> col = dangling ? std::array<float, 3>{1.0f, 1.0f, 0.2f} : std::array<float, 3>{1.0f, 1.0f, 1.0f};
      for (size_t i = 0; i + 1 < pts.size(); ++i) {
        auto a = px(pts[i]), b = px(pts[i + 1]);
        cv.line(a[0], a[1], b[0], b[1], col, dangling ? 2.0 : 1.0);
      }
    }
    for (size_t c = 0; c < L.centroid.size(); ++c) {
      auto q = px(L.centroid[c]);
      cv.disc(q[0], q[1], 2.0, {0, 0, 0});
    }
  }
  cv.save_png(path);
}

void run_crackvolumize(const VolumizeOptions& o) {
  check_not_same_file(o.input, o.output);
  const std::string file = display_name(o.input);
  std::string bytes = read_file(o.input);
  Json j = parse_json(bytes, file);
  check_header(j, "crackkit.pslg", 1, file);
  Pslg p = pslg_from_json(j, file);
  CellsDoc d = volumize(p, file);
  Json extra;
  extra["source"] = {{"pslg", relative_ref(o.input, o.output)},
                     {"sha256", sha256_hex(bytes)}};
  Json st;
  st["cells"] = static_cast<int>(d.cells.size());
  st["chains"] = static_cast<int>(d.chains.size());
  int dangling = 0, holes = 0;
  for (const Cell& c : d.cells) {
    dangling += static_cast<int>(c.dangling.size());
    holes += static_cast<int>(c.holes.size());
  }
  st["dangling_chains"] = dangling;
  st["holes"] = holes;
  st["pinches"] = d.pinches_resolved;
  extra["stats"] = st;
  std::string out = dump_canonical(cells_to_json(d, extra));
  if (!o.debug_png.empty()) draw_cells_png(d, o.debug_png);
  write_file_atomic(o.output, out);
}

}  // namespace crackkit
