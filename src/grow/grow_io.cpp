// crackgrow's files: GROW.json out and in (docs/format-grow.md), the debug
// picture, and the stage as one call for the thin main.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>

#include "crackkit/error.hpp"
#include "crackkit/files.hpp"
#include "crackkit/grow.hpp"
#include "crackkit/version.hpp"

namespace fs = std::filesystem;

namespace crackkit {

namespace {

Json pt(GridPt p) { return Json::array({p.i, p.j}); }

std::string fmt(double d) {
  std::string s = dump_canonical(Json(d));
  while (!s.empty() && s.back() == '\n') s.pop_back();
  return s;
}

GridPt read_pt(const Json& v, int w, int h, const std::string& file, const std::string& where) {
  if (!v.is_array() || v.size() != 2) fail_input(file, where + ": expected a node [i, j]");
  long long i = as_int(v[0], file, where + "[0]"), j = as_int(v[1], file, where + "[1]");
  if (i < 0 || j < 0 || i >= w || j >= h)
    fail_input(file, where + ": node [" + std::to_string(i) + "," + std::to_string(j) + "] is outside the " +
                         std::to_string(w) + "x" + std::to_string(h) + " grid");
  return {static_cast<int>(i), static_cast<int>(j)};
}

}  // namespace

void parse_grid(const std::string& text, int& w, int& h) {
  size_t x = text.find_first_of("xX");
  auto bad = [&] { fail_usage("--grid: '" + text + "' is not WxH (e.g. 257x257)"); };
  if (x == std::string::npos || x == 0 || x + 1 >= text.size()) bad();
  std::string a = text.substr(0, x), b = text.substr(x + 1);
  for (const std::string* s : {&a, &b})
    if (s->size() > 9 || s->find_first_not_of("0123456789") != std::string::npos) bad();
  long long ww = std::stoll(a), hh = std::stoll(b);
  if (ww < kMinGridSide || hh < kMinGridSide)
    fail_usage("--grid: " + text + " is smaller than the smallest grid, 3x3");
  if (ww > kMaxGridSide || hh > kMaxGridSide)
    fail_usage("--grid: " + text + " would exceed the memory limit: at most " + std::to_string(kMaxGridSide) + "x" +
               std::to_string(kMaxGridSide) + " nodes");
  w = static_cast<int>(ww);
  h = static_cast<int>(hh);
}

Json cracks_to_json(const std::vector<Crack>& cracks) {
  Json arr = Json::array();
  for (const Crack& c : cracks) {
    Json j;
    j["id"] = c.id;
    j["kind"] = c.branch ? "branch" : "root";
    j["parent"] = c.parent >= 0 ? Json(c.parent) : Json(nullptr);
    j["start"] = pt(c.path.front());
    Json path = Json::array();
    for (GridPt p : c.path) path.push_back(pt(p));
    j["path"] = std::move(path);
    j["end"] = end_name(c.end);
    if (c.end == End::Collision)
      j["junction"] = Json{{"crack", c.junction_crack}, {"node", c.junction_node}};
    else
      j["junction"] = nullptr;
    j["force"] = c.force;
    if (c.ring) j["ring"] = true;
    arr.push_back(std::move(j));
  }
  return arr;
}

std::vector<Crack> cracks_from_json(const Json& arr, int w, int h, const std::string& file, const std::string& where) {
  if (!arr.is_array()) fail_input(file, where + ": expected an array");
  std::vector<Crack> out;
  for (size_t k = 0; k < arr.size(); ++k) {
    std::string at = where + "[" + std::to_string(k) + "]";
    const Json& o = arr[k];
    if (!o.is_object()) fail_input(file, at + ": expected an object");
    Crack c;
    long long id = need_int(o, "id", file, at);
    if (id != static_cast<long long>(k)) fail_input(file, at + ".id: expected " + std::to_string(k) + " (ids count up from 0)");
    c.id = static_cast<int>(id);
    std::string kind = need_string(o, "kind", file, at);
    if (kind != "root" && kind != "branch") fail_input(file, at + ".kind: expected \"root\" or \"branch\", got \"" + kind + "\"");
    c.branch = kind == "branch";
    const Json& par = need(o, "parent", file, at);
    if (c.branch) {
      long long p = as_int(par, file, at + ".parent");
      if (p < 0 || p >= static_cast<long long>(arr.size()) || p == id)
        fail_input(file, at + ".parent: " + std::to_string(p) + " is not another crack");
      c.parent = static_cast<int>(p);
    } else if (!par.is_null()) {
      fail_input(file, at + ".parent: a root has parent null");
    }
    GridPt start = read_pt(need(o, "start", file, at), w, h, file, at + ".start");
    const Json& path = need_array(o, "path", file, at);
    if (path.size() < 2) fail_input(file, at + ".path: needs at least 2 nodes");
    for (size_t n = 0; n < path.size(); ++n)
      c.path.push_back(read_pt(path[n], w, h, file, at + ".path[" + std::to_string(n) + "]"));
    if (c.path.front() != start) fail_input(file, at + ".start: is not the first node of its path");
    std::string end = need_string(o, "end", file, at);
    if (end == "edge") c.end = End::Edge;
    else if (end == "collision") c.end = End::Collision;
    else if (end == "exhausted") c.end = End::Exhausted;
    else fail_input(file, at + ".end: expected edge, collision or exhausted, got \"" + end + "\"");
    const Json& jn = need(o, "junction", file, at);
    if (c.end == End::Collision) {
      if (!jn.is_object()) fail_input(file, at + ".junction: a collision needs {crack, node}");
      long long jc = need_int(jn, "crack", file, at + ".junction");
      if (jc < 0 || jc >= static_cast<long long>(arr.size()))
        fail_input(file, at + ".junction.crack: " + std::to_string(jc) + " is not a crack");
      c.junction_crack = static_cast<int>(jc);
      c.junction_node = static_cast<int>(need_int(jn, "node", file, at + ".junction"));
    } else if (!jn.is_null()) {
      fail_input(file, at + ".junction: only a collision has a junction");
    }
    if (o.contains("force")) c.force = need_number(o, "force", file, at);
    if (o.contains("ring")) {
      if (!o["ring"].is_boolean()) fail_input(file, at + ".ring: expected true or false");
      c.ring = o["ring"].get<bool>();
      if (c.ring && !c.branch) fail_input(file, at + ".ring: a concentric crack is a branch of the radial it left");
    }
    out.push_back(std::move(c));
  }
  // Cross-references, now that every path is known.
  for (const Crack& c : out) {
    std::string at = where + "[" + std::to_string(c.id) + "]";
    if (c.branch) {
      const auto& pp = out[c.parent].path;
      if (std::find(pp.begin(), pp.end(), c.path.front()) == pp.end())
        fail_input(file, at + ".start: is not on the path of its parent crack " + std::to_string(c.parent));
    }
    if (c.end == End::Collision) {
      const auto& tp = out[c.junction_crack].path;
      if (c.junction_node < 0 || c.junction_node >= static_cast<int>(tp.size()))
        fail_input(file, at + ".junction.node: " + std::to_string(c.junction_node) + " is not a node of crack " +
                             std::to_string(c.junction_crack));
      if (tp[c.junction_node] != c.path.back())
        fail_input(file, at + ".junction: node " + std::to_string(c.junction_node) + " of crack " +
                             std::to_string(c.junction_crack) + " is not where this crack ends");
    }
  }
  std::string problem = check_cracks(out, w, h);
  if (!problem.empty()) fail_input(file, where + ": " + problem);
  return out;
}

Json grow_to_json(const GrowResult& r, const GrowOptions& o, const CrackMaterial& m, const StrengthTexture& tex,
                  const std::string& texture_ref) {
  Json j = make_header("crackkit.grow", 1, "crackgrow");
  Json p;
  p["grid"] = Json::array({o.grid_w, o.grid_h});
  p["impact"] = Json::array({o.impact_u, o.impact_v});
  p["impact_px"] = o.impact_given_px ? Json::array({o.impact_px, o.impact_py}) : Json(nullptr);
  p["impact_radius"] = o.impact_radius;
  p["force"] = o.force;
  p["material"] = o.material;
  p["roots"] = o.roots > 0 ? Json(o.roots) : Json(nullptr);
  p["seed"] = o.seed;
  p["channel"] = o.channel;
  p["invert"] = o.invert;
  j["parameters"] = p;
  Json mj = material_to_json(m);
  mj.erase("format");
  mj.erase("version");
  mj.erase("generator");
  j["material"] = mj;
  j["texture"] = Json{{"path", texture_ref},
                      {"sha256", tex.sha256},
                      {"size", Json::array({tex.image.width, tex.image.height})},
                      {"channel", tex.channel_used},
                      {"invert", o.invert}};
  j["grid"] = Json::array({r.w, r.h});
  j["impact"] = pt(r.impact);
  j["impact_uv"] = Json::array({o.impact_u, o.impact_v});
  if (r.crush.on)
    j["crush"] = Json{{"centre", Json::array({r.crush.ci, r.crush.cj})}, {"radius", r.crush.radius}};
  else
    j["crush"] = nullptr;
  j["rotation"] = r.rotation;
  Json model;
  model["radials_from"] = r.plan.from_force ? "force" : "roots";
  model["radials_wanted"] = r.plan.radials_wanted;
  model["radials"] = r.plan.radials;
  model["crush_auto"] = r.plan.crush_auto;
  model["branch_scale"] = r.plan.branch_scale;
  model["rings"] = r.plan.rings;
  model["limit"] = r.plan.limit.empty() ? Json(nullptr) : Json(r.plan.limit);
  j["model"] = model;
  j["cracks"] = cracks_to_json(r.cracks);
  Json st;
  std::map<std::string, int> ends = {{"edge", 0}, {"collision", 0}, {"exhausted", 0}};
  int branches = 0, rings = 0;
  long nodes = 0;
  double length = 0;
  for (const Crack& c : r.cracks) {
    ++ends[end_name(c.end)];
    branches += c.branch && !c.ring;
    rings += c.ring;
    nodes += static_cast<long>(c.path.size());
    for (size_t k = 1; k < c.path.size(); ++k)
      length += std::hypot(c.path[k].i - c.path[k - 1].i, c.path[k].j - c.path[k - 1].j);
  }
  st["cracks"] = static_cast<int>(r.cracks.size());
  st["branches"] = branches;
  st["rings"] = rings;
  st["nodes"] = nodes;
  st["length"] = length;  // grid units (node steps)
  st["ends"] = ends;
  j["stats"] = st;
  return j;
}

GrowDoc read_grow(const std::string& path) { return parse_grow(read_file(path), display_name(path)); }

GrowDoc parse_grow(const std::string& bytes, const std::string& file) {
  Json j = parse_json(bytes, file);
  check_header(j, "crackkit.grow", 1, file);
  GrowDoc d;
  const Json& g = need_array(j, "grid", file);
  if (g.size() != 2) fail_input(file, "grid: expected [W, H]");
  long long w = as_int(g[0], file, "grid[0]"), h = as_int(g[1], file, "grid[1]");
  if (w < kMinGridSide || h < kMinGridSide || w > kMaxGridSide || h > kMaxGridSide)
    fail_input(file, "grid: " + std::to_string(w) + "x" + std::to_string(h) + " is outside 3x3.." +
                         std::to_string(kMaxGridSide) + "x" + std::to_string(kMaxGridSide));
  d.w = static_cast<int>(w);
  d.h = static_cast<int>(h);
  d.impact = read_pt(need(j, "impact", file), d.w, d.h, file, "impact");
  const Json& cr = need(j, "crush", file);
  if (!cr.is_null()) {
    const Json& c = need_array(cr, "centre", file, "crush");
    if (c.size() != 2) fail_input(file, "crush.centre: expected [i, j]");
    d.crush = {true, as_number(c[0], file, "crush.centre[0]"), as_number(c[1], file, "crush.centre[1]"),
               need_number(cr, "radius", file, "crush")};
    if (d.crush.radius <= 0) fail_input(file, "crush.radius: must be > 0");
  }
  Json mj = need_object(j, "material", file);
  mj["format"] = "crackkit.material";
  mj["version"] = 1;
  d.material = material_from_json(mj, file + " (material)");
  const Json& t = need_object(j, "texture", file);
  d.texture_path = need_string(t, "path", file, "texture");
  d.texture_sha256 = need_string(t, "sha256", file, "texture");
  d.parameters = need_object(j, "parameters", file);
  d.channel = need_string(d.parameters, "channel", file, "parameters");
  const Json& inv = need(t, "invert", file, "texture");
  if (!inv.is_boolean()) fail_input(file, "texture.invert: expected true or false");
  d.invert = inv.get<bool>();
  d.cracks = cracks_from_json(need_array(j, "cracks", file), d.w, d.h, file, "cracks");
  return d;
}

Canvas grow_canvas(const Grey& tex, int w, int h) {
  int scale = std::max(1, 1024 / std::max(w, h));
  Canvas c(w * scale, h * scale);
  for (int y = 0; y < c.height(); ++y)
    for (int x = 0; x < c.width(); ++x) {
      double ni = (x + 0.5) / scale - 0.5, nj = (y + 0.5) / scale - 0.5;
      double tx = ni * (tex.width - 1) / (w - 1), ty = nj * (tex.height - 1) / (h - 1);
      float v = 0.15f + 0.6f * tex.bilinear(tx, ty);
      c.pixel(x, y, {v, v, v});
    }
  return c;
}

void draw_cracks(Canvas& cv, const std::vector<Crack>& cracks, int w, int h, GridPt impact, const Crush& crush,
                 bool markers, float fade) {
  double scale = static_cast<double>(cv.width()) / w;
  (void)h;
  auto X = [&](double i) { return (i + 0.5) * scale - 0.5; };
  auto mix = [&](std::array<float, 3> c) {
    for (auto& v : c) v = v * fade + 0.45f * (1 - fade);
    return c;
  };
  const std::array<float, 3> root = mix({1.0f, 0.25f, 0.1f}), branch = mix({0.1f, 0.85f, 1.0f}),
                             ring = mix({0.75f, 0.4f, 1.0f});
  double thick = scale >= 3 ? 2.0 : 1.0;
  if (crush.on) {
    cv.circle(X(crush.ci), X(crush.cj), crush.radius * scale, mix({1.0f, 0.9f, 0.2f}));
  }
  for (const Crack& c : cracks)
    for (size_t k = 1; k < c.path.size(); ++k)
      cv.line(X(c.path[k - 1].i), X(c.path[k - 1].j), X(c.path[k].i), X(c.path[k].j), c.ring ? ring : (c.branch ? branch : root), thick);
  if (!markers) return;
  double rm = std::max(2.0, scale * 1.2);
  for (const Crack& c : cracks) {
    GridPt e = c.path.back();
    if (c.end == End::Collision) cv.disc(X(e.i), X(e.j), rm, {1.0f, 0.2f, 1.0f});
    else if (c.end == End::Exhausted) cv.disc(X(e.i), X(e.j), rm, {1.0f, 1.0f, 1.0f});
    if (c.branch && !c.ring) cv.disc(X(c.path.front().i), X(c.path.front().j), rm * 0.8, {0.2f, 1.0f, 0.3f});
  }
  cv.disc(X(impact.i), X(impact.j), rm * 2, {1.0f, 0.9f, 0.1f});
}

namespace {

// The texture as recorded in GROW.json: relative to the output's folder, so the
// pair can be moved together (docs/formats.md: no absolute paths).
std::string texture_reference(const std::string& texture, const std::string& output) {
  std::error_code ec;
  fs::path tex = fs::weakly_canonical(fs::absolute(texture, ec), ec);
  fs::path dir = output == "-" ? fs::current_path(ec) : fs::weakly_canonical(fs::absolute(output, ec), ec).parent_path();
  fs::path rel = tex.lexically_relative(dir);
  if (rel.empty()) return fs::path(texture).filename().string();
  return rel.generic_string();
}

}  // namespace

void run_crackgrow(const GrowOptions& in) {
  GrowOptions o = in;
  if (!o.impact_given_px && (o.impact_u < 0 || o.impact_u > 1 || o.impact_v < 0 || o.impact_v > 1))
    fail_usage("--impact: " + fmt(o.impact_u) + "," + fmt(o.impact_v) + " is outside [0,1]x[0,1]");
  if (!std::isfinite(o.force)) fail_usage("--force: must be a finite number greater than 0");
  if (!(o.force > 0)) fail_usage("--force: " + fmt(o.force) + " must be greater than 0");
  if (o.channel != "auto" && o.channel != "alpha" && o.channel != "luma" &&
      (o.channel.empty() || o.channel.size() > 3 || o.channel.find_first_not_of("0123456789") != std::string::npos))
    fail_usage("--channel: '" + o.channel + "' is not auto, alpha, luma or a channel index");
  if (o.impact_radius < 0) fail_usage("--impact-radius: " + fmt(o.impact_radius) + " must not be negative");
  check_not_same_file(o.texture, o.output);
  if (!o.debug_png.empty()) check_not_same_file(o.texture, o.debug_png);
  CrackMaterial m = load_material(o.material);
  StrengthTexture tex = read_strength_texture(o.texture, o.channel, o.invert);
  if (o.impact_given_px) {
    int tw = tex.image.width, th = tex.image.height;
    if (o.impact_px < 0 || o.impact_py < 0 || o.impact_px > tw - 1 || o.impact_py > th - 1)
      fail_usage("--impact-px: " + fmt(o.impact_px) + "," + fmt(o.impact_py) + " is outside the " + std::to_string(tw) +
                 "x" + std::to_string(th) + " image (pixels 0.." + std::to_string(tw - 1) + ", 0.." +
                 std::to_string(th - 1) + ")");
    o.impact_u = o.impact_px / (tw - 1);
    o.impact_v = o.impact_py / (th - 1);
  }
  StrengthGrid g = sample_grid(tex.image, o.grid_w, o.grid_h);
  GrowSetup s;
  // The impact node keeps one node inside the border so every root has room.
  s.impact.i = std::clamp(static_cast<int>(std::lround(o.impact_u * (o.grid_w - 1))), 1, o.grid_w - 2);
  s.impact.j = std::clamp(static_cast<int>(std::lround(o.impact_v * (o.grid_h - 1))), 1, o.grid_h - 2);
  s.radius = o.impact_radius * (o.grid_w - 1);
  s.force = o.force;
  s.roots = o.roots;
  s.seed = o.seed;
  Grower grower;
  GrowResult r = grower.grow(g, m, s);
  std::string problem = check_cracks(r.cracks, r.w, r.h);
  if (!problem.empty()) throw Error(Exit::BadInput, "", "internal error: grown cracks are invalid: " + problem);
  Json j = grow_to_json(r, o, m, tex, texture_reference(o.texture, o.output));
  if (!o.debug_png.empty()) {
    Canvas c = grow_canvas(tex.image, r.w, r.h);
    draw_cracks(c, r.cracks, r.w, r.h, r.impact, r.crush);
    c.save_png(o.debug_png);
  }
  write_file_atomic(o.output, dump_canonical(j));
}

}  // namespace crackkit
