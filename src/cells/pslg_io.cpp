// crackkit.pslg in and out (docs/format-cells.md).
#include <cmath>
#include <map>

#include "crackkit/error.hpp"
#include "crackkit/files.hpp"
#include "crackkit/pslg.hpp"

namespace crackkit {

Json pslg_to_json(const Pslg& p, const std::string& tool, const Json& extra) {
  Json j = make_header("crackkit.pslg", 1, tool);
  for (auto it = extra.begin(); it != extra.end(); ++it) j[it.key()] = it.value();
  j["pattern"] = p.info;
  if (p.has_grid) j["grid"] = Json::array({p.grid_w, p.grid_h});
  j["impact"] = Json::array({p.impact.x, p.impact.y});
  if (p.depth > 0) j["depth"] = p.depth;
  Json chains = Json::array();
  for (const PslgChain& c : p.chains) {
    Json cj = {{"id", c.id}, {"kind", c.kind}};
    if (c.crack >= 0) cj["crack"] = c.crack;
    if (c.piece >= 0) cj["piece"] = c.piece;
    if (c.sub >= 0) cj["sub"] = c.sub;
    chains.push_back(cj);
  }
  j["chains"] = chains;
  Json layers = Json::array();
  for (const PslgLayer& L : p.layers) {
    Json lj;
    lj["index"] = L.index;
    lj["depth"] = L.depth;
    if (L.mip >= 0) lj["mip"] = L.mip;
    Json v = Json::array();
    for (const Vec2& q : L.vertices) v.push_back(Json::array({q.x, q.y}));
    lj["vertices"] = v;
    Json e = Json::array();
    for (const PslgEdge& ed : L.edges) {
      Json ej = Json::array({ed.a, ed.b});
      if (ed.chain >= 0) {
        ej.push_back(ed.chain);
        if (ed.s0 >= 0) {
          ej.push_back(ed.s0);
          ej.push_back(ed.s1);
        }
      }
      e.push_back(ej);
    }
    lj["edges"] = e;
    layers.push_back(lj);
  }
  j["layers"] = layers;
  return j;
}

Pslg pslg_from_json(const Json& j, const std::string& file) {
  Pslg p;
  if (j.contains("pattern")) p.info = need_object(j, "pattern", file);
  if (j.contains("grid")) {
    const Json& g = need_array(j, "grid", file);
    if (g.size() != 2) fail_input(file, "grid: expected [W, H]");
    p.grid_w = static_cast<int>(as_int(g[0], file, "grid[0]"));
    p.grid_h = static_cast<int>(as_int(g[1], file, "grid[1]"));
    if (p.grid_w < 2 || p.grid_h < 2 || p.grid_w > 65536 || p.grid_h > 65536)
      fail_input(file, "grid: W and H must be 2 to 65536");
    p.has_grid = true;
  }
  if (j.contains("impact")) {
    const Json& a = need_array(j, "impact", file);
    if (a.size() != 2) fail_input(file, "impact: expected [x, y]");
    p.impact = {as_number(a[0], file, "impact[0]"), as_number(a[1], file, "impact[1]")};
  }
  if (j.contains("depth")) {
    p.depth = need_number(j, "depth", file);
    if (!(p.depth > 0)) fail_input(file, "depth: must be positive");
  }
  std::map<int, int> chain_at;
  if (j.contains("chains")) {
    const Json& cs = need_array(j, "chains", file);
    for (size_t k = 0; k < cs.size(); ++k) {
      const std::string w = "chains[" + std::to_string(k) + "]";
      PslgChain c;
      c.id = static_cast<int>(need_int(cs[k], "id", file, w));
      if (c.id < 0) fail_input(file, w + ".id: must not be negative");
      c.kind = cs[k].contains("kind") ? need_string(cs[k], "kind", file, w) : std::string("unknown");
      if (cs[k].contains("crack")) c.crack = static_cast<int>(need_int(cs[k], "crack", file, w));
      if (cs[k].contains("piece")) c.piece = static_cast<int>(need_int(cs[k], "piece", file, w));
      if (cs[k].contains("sub")) c.sub = static_cast<int>(need_int(cs[k], "sub", file, w));
      if (!chain_at.emplace(c.id, static_cast<int>(k)).second)
        fail_input(file, w + ".id: chain " + std::to_string(c.id) + " appears twice");
      p.chains.push_back(c);
    }
  }
  const Json& layers = need_array(j, "layers", file);
  if (layers.empty()) fail_input(file, "layers: empty (a PSLG needs at least one layer)");
  for (size_t k = 0; k < layers.size(); ++k) {
    const std::string w = "layers[" + std::to_string(k) + "]";
    const Json& lj = layers[k];
    PslgLayer L;
    L.index = lj.contains("index") ? static_cast<int>(need_int(lj, "index", file, w)) : static_cast<int>(k);
    if (lj.contains("depth")) {
      L.depth = need_number(lj, "depth", file, w);
      if (L.depth < 0) fail_input(file, w + ".depth: must not be negative");
    } else {
      L.depth = -1;  // filled below
    }
    if (lj.contains("mip")) L.mip = static_cast<int>(need_int(lj, "mip", file, w));
    const Json& vs = need_array(lj, "vertices", file, w);
    for (size_t i = 0; i < vs.size(); ++i) {
      const std::string wv = w + ".vertices[" + std::to_string(i) + "]";
      if (!vs[i].is_array() || vs[i].size() != 2) fail_input(file, wv + ": expected [x, y]");
      L.vertices.push_back({as_number(vs[i][0], file, wv + "[0]"), as_number(vs[i][1], file, wv + "[1]")});
    }
    const Json& es = need_array(lj, "edges", file, w);
    const long long nv = static_cast<long long>(L.vertices.size());
    for (size_t i = 0; i < es.size(); ++i) {
      const std::string we = w + ".edges[" + std::to_string(i) + "]";
      const Json& e = es[i];
      if (!e.is_array() || (e.size() != 2 && e.size() != 3 && e.size() != 5))
        fail_input(file, we + ": expected [a, b], [a, b, chain] or [a, b, chain, s0, s1]");
      PslgEdge ed;
      long long a = as_int(e[0], file, we + "[0]"), b = as_int(e[1], file, we + "[1]");
      if (a < 0 || a >= nv || b < 0 || b >= nv)
        fail_input(file, we + ": vertex index out of range (" + std::to_string(nv) + " vertices)");
      ed.a = static_cast<int>(a);
      ed.b = static_cast<int>(b);
      if (L.vertices[a].x == L.vertices[b].x && L.vertices[a].y == L.vertices[b].y)
        fail_input(file, we + ": zero-length edge (" +
                             (a == b ? "from vertex " + std::to_string(a) + " to itself"
                                     : "vertices " + std::to_string(a) + " and " + std::to_string(b) + " are at the same point") +
                             ")");
      if (e.size() >= 3) {
        ed.chain = static_cast<int>(as_int(e[2], file, we + "[2]"));
        if (!chain_at.count(ed.chain))
          fail_input(file, we + "[2]: chain " + std::to_string(ed.chain) + " is not in \"chains\"");
      }
      if (e.size() == 5) {
        ed.s0 = static_cast<int>(as_int(e[3], file, we + "[3]"));
        ed.s1 = static_cast<int>(as_int(e[4], file, we + "[4]"));
      }
      L.edges.push_back(ed);
    }
    if (L.edges.empty()) fail_input(file, w + ".edges: empty (a layer with no edges encloses nothing)");
    p.layers.push_back(std::move(L));
  }
  // Default depths: layers spread evenly over the slab, the first at the surface.
  const size_t n = p.layers.size();
  double slab = p.depth > 0 ? p.depth : 0.1;
  for (size_t k = 0; k < n; ++k)
    if (p.layers[k].depth < 0) p.layers[k].depth = n > 1 ? slab * static_cast<double>(k) / static_cast<double>(n - 1) : 0.0;
  for (size_t k = 1; k < n; ++k)
    if (!(p.layers[k].depth > p.layers[k - 1].depth))
      fail_input(file, "layers[" + std::to_string(k) + "].depth: layers must go deeper in order (" +
                           std::to_string(p.layers[k].depth) + " after " + std::to_string(p.layers[k - 1].depth) + ")");
  if (p.depth <= 0) p.depth = p.layers.back().depth > 0 ? p.layers.back().depth : slab;
  if (p.depth < p.layers.back().depth)
    fail_input(file, "depth: the slab (" + std::to_string(p.depth) + ") ends above its deepest layer (" +
                         std::to_string(p.layers.back().depth) + ")");
  return p;
}

Pslg read_pslg(const std::string& path) {
  const std::string file = display_name(path);
  Json j = read_json_file(path, "crackkit.pslg", 1);
  return pslg_from_json(j, file);
}

}  // namespace crackkit
