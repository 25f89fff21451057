// crackenclose's input (crackkit.layers), the stage itself, and its picture.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>
#include <unordered_set>

#include "crackkit/enclose.hpp"
#include "crackkit/error.hpp"
#include "crackkit/files.hpp"
#include "crackkit/image.hpp"

namespace fs = std::filesystem;

namespace crackkit {

namespace {
EncloseNode node_from(const Json& a, const std::string& file, const std::string& w) {
  if (!a.is_array() || a.size() != 2) fail_input(file, w + ": expected [i, j]");
  return {static_cast<int>(as_int(a[0], file, w + "[0]")), static_cast<int>(as_int(a[1], file, w + "[1]"))};
}
}  // namespace

LayersInput layers_input_from_json(const Json& j, const std::string& file) {
  LayersInput in;
  const Json& g = need_array(j, "grid", file);
  if (g.size() != 2) fail_input(file, "grid: expected [W, H]");
  in.w = static_cast<int>(as_int(g[0], file, "grid[0]"));
  in.h = static_cast<int>(as_int(g[1], file, "grid[1]"));
  if (in.w < 3 || in.h < 3 || in.w > 65536 || in.h > 65536) fail_input(file, "grid: W and H must be 3 to 65536");
  in.impact = node_from(need(j, "impact", file), file, "impact");
  if (in.impact.i < 0 || in.impact.j < 0 || in.impact.i >= in.w || in.impact.j >= in.h)
    fail_input(file, "impact: node [" + std::to_string(in.impact.i) + "," + std::to_string(in.impact.j) +
                         "] is outside the " + std::to_string(in.w) + "x" + std::to_string(in.h) + " grid");
  if (j.contains("impact_uv") && j["impact_uv"].is_array() && j["impact_uv"].size() == 2) {
    in.has_uv = true;
    in.impact_uv = {as_number(j["impact_uv"][0], file, "impact_uv[0]"), as_number(j["impact_uv"][1], file, "impact_uv[1]")};
  }
  if (j.contains("crush") && !j["crush"].is_null()) {
    const Json& c = need_object(j, "crush", file);
    const Json& ce = need_array(c, "centre", file, "crush");
    if (ce.size() != 2) fail_input(file, "crush.centre: expected [i, j]");
    in.crush = true;
    in.crush_ci = as_number(ce[0], file, "crush.centre[0]");
    in.crush_cj = as_number(ce[1], file, "crush.centre[1]");
    in.crush_radius = need_number(c, "radius", file, "crush");
    if (!(in.crush_radius > 0)) fail_input(file, "crush.radius: must be positive");
  }
  if (j.contains("texture")) {
    const Json& t = j["texture"];
    if (t.is_string()) {
      in.texture_path = t.get<std::string>();
    } else if (t.is_object()) {
      if (t.contains("path")) in.texture_path = need_string(t, "path", file, "texture");
      if (t.contains("sha256")) in.texture_sha256 = need_string(t, "sha256", file, "texture");
    }
  }
  in.texture_name = in.texture_path.empty() ? std::string("unknown") : fs::path(in.texture_path).stem().string();
  if (j.contains("material")) {
    const Json& m = j["material"];
    if (m.is_string()) in.material = m.get<std::string>();
    else if (m.is_object() && m.contains("name")) in.material = need_string(m, "name", file, "material");
  }
  if (in.material.empty()) in.material = "unknown";

  const Json& layers = need_array(j, "layers", file);
  if (layers.empty()) fail_input(file, "layers: empty (at least one layer)");
  for (size_t k = 0; k < layers.size(); ++k) {
    const std::string w = "layers[" + std::to_string(k) + "]";
    const Json& lj = layers[k];
    EncloseLayer L;
    L.index = lj.contains("index") ? static_cast<int>(need_int(lj, "index", file, w)) : static_cast<int>(k);
    L.depth = need_number(lj, "depth", file, w);
    if (L.depth < 0) fail_input(file, w + ".depth: must not be negative");
    if (k > 0 && !(L.depth > in.layers.back().depth))
      fail_input(file, w + ".depth: layers must go deeper in order");
    if (lj.contains("mip")) L.mip = static_cast<int>(need_int(lj, "mip", file, w));
    const Json& cracks = need_array(lj, "cracks", file, w);
    for (size_t c = 0; c < cracks.size(); ++c) {
      const std::string wc = w + ".cracks[" + std::to_string(c) + "]";
      const Json& cj = cracks[c];
      EncloseCrack cr;
      cr.id = static_cast<int>(need_int(cj, "id", file, wc));
      if (cr.id != static_cast<int>(c)) fail_input(file, wc + ".id: expected " + std::to_string(c) + " (ids in order)");
      std::string kind = cj.contains("kind") ? need_string(cj, "kind", file, wc) : std::string("root");
      if (kind != "root" && kind != "branch") fail_input(file, wc + ".kind: expected \"root\" or \"branch\"");
      cr.branch = kind == "branch";
      if (cj.contains("parent") && !cj["parent"].is_null()) cr.parent = static_cast<int>(need_int(cj, "parent", file, wc));
      const Json& path = need_array(cj, "path", file, wc);
      if (path.size() < 2) fail_input(file, wc + ".path: a crack needs at least two nodes");
      std::unordered_set<long long> seen;
      for (size_t i = 0; i < path.size(); ++i) {
        const std::string wp = wc + ".path[" + std::to_string(i) + "]";
        EncloseNode n = node_from(path[i], file, wp);
        if (n.i < 0 || n.j < 0 || n.i >= in.w || n.j >= in.h)
          fail_input(file, wp + ": node [" + std::to_string(n.i) + "," + std::to_string(n.j) + "] is outside the " +
                               std::to_string(in.w) + "x" + std::to_string(in.h) + " grid");
        if (i > 0) {
          EncloseNode p = cr.path.back();
          if (std::abs(n.i - p.i) > 1 || std::abs(n.j - p.j) > 1 || n == p)
            fail_input(file, wp + ": not an 8-connected step from the node before");
        }
        if (!seen.insert((static_cast<long long>(n.j) << 32) ^ static_cast<unsigned>(n.i)).second)
          fail_input(file, wp + ": the crack visits this node twice");
        cr.path.push_back(n);
      }
      if (cj.contains("start")) {
        EncloseNode s = node_from(cj["start"], file, wc + ".start");
        if (s != cr.path.front()) fail_input(file, wc + ".start: is not the path's first node");
      }
      cr.end = cj.contains("end") ? need_string(cj, "end", file, wc) : std::string("exhausted");
      if (cr.end != "edge" && cr.end != "collision" && cr.end != "exhausted")
        fail_input(file, wc + ".end: expected edge, collision or exhausted");
      if (cj.contains("junction") && !cj["junction"].is_null()) {
        const Json& jn = need_object(cj, "junction", file, wc);
        cr.junction_crack = static_cast<int>(need_int(jn, "crack", file, wc + ".junction"));
        cr.junction_node = static_cast<int>(need_int(jn, "node", file, wc + ".junction"));
      }
      L.cracks.push_back(std::move(cr));
    }
    for (const EncloseCrack& cr : L.cracks) {
      const std::string wc = w + ".cracks[" + std::to_string(cr.id) + "]";
      if (cr.parent >= static_cast<int>(L.cracks.size())) fail_input(file, wc + ".parent: no such crack");
      if (cr.junction_crack >= 0) {
        if (cr.junction_crack >= static_cast<int>(L.cracks.size())) fail_input(file, wc + ".junction.crack: no such crack");
        const auto& t = L.cracks[cr.junction_crack].path;
        if (cr.junction_node < 0 || cr.junction_node >= static_cast<int>(t.size()) || t[cr.junction_node] != cr.path.back())
          fail_input(file, wc + ".junction: node " + std::to_string(cr.junction_node) + " of crack " +
                               std::to_string(cr.junction_crack) + " is not where this crack ends");
      }
    }
    in.layers.push_back(std::move(L));
  }
  // The slab's depth: top-level, or the layering parameters, or the deepest layer.
  if (j.contains("depth")) {
    in.depth = need_number(j, "depth", file);
    if (!(in.depth > 0)) fail_input(file, "depth: must be positive");
  } else if (j.contains("parameters") && j["parameters"].is_object() && j["parameters"].contains("depth")) {
    in.depth = need_number(j["parameters"], "depth", file, "parameters");
    if (!(in.depth > 0)) fail_input(file, "parameters.depth: must be positive");
  } else {
    in.depth = in.layers.back().depth > 0 ? in.layers.back().depth : 0.1;
  }
  // A deepest layer at the slab's depth up to rounding (0.1 * 3/3) is at it.
  if (in.depth < in.layers.back().depth && in.layers.back().depth - in.depth <= 1e-9 * in.depth)
    in.depth = in.layers.back().depth;
  if (in.depth < in.layers.back().depth) fail_input(file, "depth: the slab ends above its deepest layer");
  return in;
}

LayersInput read_layers_input(const std::string& path) {
  const std::string file = display_name(path);
  return layers_input_from_json(read_json_file(path, "crackkit.layers", 1), file);
}

void draw_pslg_png(const Pslg& p, const std::string& path, const std::string& texture_path) {
  const int W = p.has_grid ? p.grid_w : 0, H = p.has_grid ? p.grid_h : 0;
  double x0 = 0, y0 = 0, x1 = W > 0 ? W - 1.0 : 1.0, y1 = H > 0 ? H - 1.0 : 1.0;
  for (const PslgLayer& L : p.layers)
    for (const Vec2& q : L.vertices) x0 = std::min(x0, q.x), y0 = std::min(y0, q.y), x1 = std::max(x1, q.x), y1 = std::max(y1, q.y);
  const int panel = 512, pad = 8;
  const double sc = (panel - 2 * pad) / std::max({x1 - x0, y1 - y0, 1e-9});
  const int n = static_cast<int>(p.layers.size());
  Canvas cv(panel * n, panel, {0.05f, 0.05f, 0.05f});
  bool have_tex = false;
  StrengthTexture tex;
  if (!texture_path.empty()) {
    try {
      tex = read_strength_texture(texture_path);
      have_tex = true;
    } catch (const Error&) {
    }
  }
  for (int k = 0; k < n; ++k) {
    const PslgLayer& L = p.layers[k];
    auto px = [&](Vec2 q) { return std::array<double, 2>{k * panel + pad + (q.x - x0) * sc, pad + (q.y - y0) * sc}; };
    if (have_tex && W > 0) {
      // The texture under the grid (node [i,j] at pixel-centre coordinates of the image).
      int gx0 = static_cast<int>(px({0, 0})[0]), gy0 = static_cast<int>(px({0, 0})[1]);
      int gx1 = static_cast<int>(px({W - 1.0, H - 1.0})[0]), gy1 = static_cast<int>(px({W - 1.0, H - 1.0})[1]);
      for (int y = gy0; y <= gy1; ++y)
        for (int x = gx0; x <= gx1; ++x) {
          double u = (x - gx0) / std::max(1.0, double(gx1 - gx0)), v = (y - gy0) / std::max(1.0, double(gy1 - gy0));
          float s = tex.image.bilinear(u * (tex.image.width - 1), v * (tex.image.height - 1)) * 0.45f;
          cv.pixel(x, y, {s, s, s});
        }
    }
    std::vector<int> deg(L.vertices.size(), 0);
    for (const PslgEdge& e : L.edges) {
      ++deg[e.a], ++deg[e.b];
      std::string kind = "unknown";
      for (const PslgChain& c : p.chains)
        if (c.id == e.chain) kind = c.kind;
      std::array<float, 3> col{1, 1, 1};
      if (kind == "crack") col = {1.0f, 0.35f, 0.2f};
      else if (kind == "join") col = {0.2f, 0.85f, 1.0f};
      else if (kind == "border") col = {0.6f, 0.6f, 0.6f};
      else if (kind == "extension") col = {0.3f, 1.0f, 0.3f};
      else if (kind == "disc") col = {1.0f, 0.3f, 1.0f};
      auto a = px(L.vertices[e.a]), b = px(L.vertices[e.b]);
      cv.line(a[0], a[1], b[0], b[1], col, 1.5);
    }
    for (size_t v = 0; v < L.vertices.size(); ++v) {
      auto q = px(L.vertices[v]);
      if (deg[v] == 1) cv.circle(q[0], q[1], 4, {1, 1, 0});      // dangling tip
      else if (deg[v] > 2) cv.disc(q[0], q[1], 2.0, {1, 1, 1});  // junction
    }
    auto im = px(p.impact);
    cv.circle(im[0], im[1], 6, {1, 1, 1});
  }
  cv.save_png(path);
}

// Never fail on a valid pattern by default: when clockwise cannot enclose
// (a join boxed in by cracks and other joins, the cracks in separate groups;
// never bad input such as crossing cracks, which every mode refuses),
// the fallback mode (extend unless told otherwise) is used with a warning;
// should that fail too, rect, which encloses any planar set of cracks.
Pslg enclose_with_fallback(const LayersInput& in, EncloseMode mode, const std::string& fallback,
                           const std::string& file, EncloseStats* stats, EncloseMode* used, std::string* reason,
                           const WarningSink& warn) {
  std::vector<EncloseMode> order;
  if (mode == EncloseMode::Clockwise && fallback != "none" && !fallback.empty()) {
    order.push_back(parse_enclose_mode(fallback));
    if (order.back() != EncloseMode::Rect) order.push_back(EncloseMode::Rect);
  }
  if (reason) reason->clear();
  for (size_t attempt = 0;; ++attempt) {
    try {
      if (stats) *stats = EncloseStats{};
      Pslg p = enclose(in, mode, file, stats);
      if (used) *used = mode;
      return p;
    } catch (const CannotEnclose& e) {
      if (attempt >= order.size()) throw;
      EncloseMode fb = order[attempt];
      if (warn) warn(e.message() + "; enclosing in mode " + enclose_mode_name(fb) + " instead");
      if (reason && reason->empty()) *reason = e.what();
      mode = fb;
    }
  }
}

void run_crackenclose(const EncloseOptions& o, const WarningSink& warn) {
  EncloseMode mode = parse_enclose_mode(o.mode);
  check_not_same_file(o.input, o.output);
  const std::string file = display_name(o.input);
  std::string bytes = read_file(o.input);
  Json j = parse_json(bytes, file);
  check_header(j, "crackkit.layers", 1, file);
  LayersInput in = layers_input_from_json(j, file);
  // cracklayer names its GROW.json; the texture and the impact's (u, v) are
  // recorded there. Follow it when it is at hand (a foreign LAYERS.json may
  // carry "texture": {"path"} itself).
  if (in.texture_path.empty() && o.input != "-" && j.contains("grow") && j["grow"].is_object() &&
      j["grow"].contains("path") && j["grow"]["path"].is_string()) {
    fs::path gp = (fs::path(o.input).parent_path() / j["grow"]["path"].get<std::string>()).lexically_normal();
    std::error_code ec;
    if (fs::is_regular_file(gp, ec)) {
      try {
        Json g = parse_json(read_file(gp.string()), gp.string());
        if (g.contains("texture") && g["texture"].is_object() && g["texture"].contains("path") &&
            g["texture"]["path"].is_string()) {
          fs::path t(g["texture"]["path"].get<std::string>());
          // Relative to the LAYERS.json's folder from here on.
          fs::path rel = t.is_absolute() ? t : (gp.parent_path() / t).lexically_normal();
          fs::path base = fs::path(o.input).parent_path();
          in.texture_path = t.is_absolute() ? t.string() : rel.lexically_proximate(base.empty() ? "." : base).generic_string();
          in.texture_name = t.stem().string();
          if (in.texture_sha256.empty() && g["texture"].contains("sha256") && g["texture"]["sha256"].is_string())
            in.texture_sha256 = g["texture"]["sha256"].get<std::string>();
        }
        if (!in.has_uv && g.contains("impact_uv") && g["impact_uv"].is_array() && g["impact_uv"].size() == 2) {
          in.has_uv = true;
          in.impact_uv = {as_number(g["impact_uv"][0], gp.string(), "impact_uv[0]"),
                          as_number(g["impact_uv"][1], gp.string(), "impact_uv[1]")};
        }
      } catch (const Error&) {
        // Only a description is lost; the geometry is all in LAYERS.json.
      }
    }
  }
  EncloseStats st;
  Pslg p;
  std::string fell_back;
  p = enclose_with_fallback(in, mode, o.fallback, file, &st, &mode, &fell_back, warn);
  // The texture as seen from the output (paths in outputs are relative to the file that holds them).
  std::string tex_from_input;
  if (!in.texture_path.empty() && o.input != "-") {
    fs::path t(in.texture_path);
    tex_from_input = t.is_absolute() ? t.string() : (fs::path(o.input).parent_path() / t).lexically_normal().string();
    if (o.output != "-") {
      fs::path base = fs::absolute(o.output).lexically_normal().parent_path();
      p.info["texture_path"] = fs::absolute(tex_from_input).lexically_normal().lexically_proximate(base).generic_string();
    }
  }
  Json extra;
  std::string src = o.input;
  if (o.input != "-" && o.output != "-")
    src = fs::absolute(o.input).lexically_normal().lexically_proximate(fs::absolute(o.output).lexically_normal().parent_path()).generic_string();
  else if (o.input != "-")
    src = fs::path(o.input).filename().string();
  extra["source"] = {{"layers", src}, {"sha256", sha256_hex(bytes)}};
  extra["parameters"] = {{"mode", o.mode}, {"fallback", o.fallback.empty() || o.fallback == "none" ? Json(nullptr) : Json(o.fallback)}};
  if (!fell_back.empty()) extra["fallback_reason"] = fell_back;
  Json sj;
  sj["tips"] = st.tips;
  sj["joins_straight"] = st.joins_straight;
  sj["joins_routed"] = st.joins_routed;
  sj["joins_shared"] = st.joins_shared;
  sj["merged_steps"] = st.merged_steps;
  sj["tips_dangling"] = st.tips_dangling;
  size_t edges = 0;
  for (const PslgLayer& L : p.layers) edges += L.edges.size();
  sj["edges"] = static_cast<long long>(edges);
  sj["chains"] = static_cast<long long>(p.chains.size());
  extra["stats"] = sj;
  std::string out = dump_canonical(pslg_to_json(p, "crackenclose", extra));
  if (!o.debug_png.empty()) draw_pslg_png(p, o.debug_png, tex_from_input);
  write_file_atomic(o.output, out);
}

}  // namespace crackkit
