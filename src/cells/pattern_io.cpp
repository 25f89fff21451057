// Reading crack patterns (PATTERN.json + its OBJ) and the crack library
// (library.json): what fracture and crackview load. Formats:
// docs/format-cells.md (crackkit.pattern, crackkit.library).
//
// The OBJ is read here rather than through read_mesh(): a pattern needs the
// file's exact face order (PATTERN.json addresses each volume by its triangle
// range, the report's "index file") and the per-object split, and its OBJ is
// the small subset crackmesh writes (v, f, o). Faces may also use the v/t/n
// forms other tools write; polygons are fanned into triangles.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <map>
#include <unordered_map>

#include "crackkit/error.hpp"
#include "crackkit/files.hpp"
#include "crackkit/json.hpp"
#include "crackkit/pattern.hpp"

namespace fs = std::filesystem;

namespace crackkit {

namespace {

struct ObjObject {
  std::string name;
  size_t first = 0, count = 0;  // triangles
};

struct ObjData {
  std::vector<Vec3> v;
  std::vector<std::array<uint32_t, 3>> tris;
  std::vector<ObjObject> objects;
};

bool parse_double(std::string_view t, double& d) {
  if (!t.empty() && t.front() == '+') t.remove_prefix(1);
  auto r = std::from_chars(t.data(), t.data() + t.size(), d);
  return r.ec == std::errc() && r.ptr == t.data() + t.size();
}

std::vector<std::string_view> split_ws(std::string_view line) {
  std::vector<std::string_view> out;
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    size_t j = i;
    while (j < line.size() && line[j] != ' ' && line[j] != '\t') ++j;
    if (j > i) out.push_back(line.substr(i, j - i));
    i = j;
  }
  return out;
}

ObjData read_obj(const std::string& path) {
  const std::string name = display_name(path);
  std::string bytes = read_file(path);
  ObjData d;
  size_t pos = 0;
  long line_no = 0;
  while (pos < bytes.size()) {
    size_t end = bytes.find('\n', pos);
    if (end == std::string::npos) end = bytes.size();
    std::string_view line(bytes.data() + pos, end - pos);
    pos = end + 1;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    auto tok = split_ws(line);
    if (tok.empty() || tok[0].front() == '#') continue;
    auto where = [&] { return "line " + std::to_string(line_no); };
    if (tok[0] == "v") {
      if (tok.size() < 4) fail_input(name, where() + ": a vertex needs three coordinates");
      Vec3 p;
      for (int k = 0; k < 3; ++k) {
        double c;
        if (!parse_double(tok[1 + k], c)) fail_input(name, where() + ": bad coordinate \"" + std::string(tok[1 + k]) + "\"");
        if (!std::isfinite(c)) fail_input(name, where() + ": non-finite coordinate");
        p[k] = c;
      }
      d.v.push_back(p);
    } else if (tok[0] == "f") {
      if (tok.size() < 4) fail_input(name, where() + ": a face needs at least three vertices");
      std::vector<uint32_t> idx;
      for (size_t k = 1; k < tok.size(); ++k) {
        std::string_view t = tok[k].substr(0, tok[k].find('/'));
        long long i = 0;
        auto r = std::from_chars(t.data(), t.data() + t.size(), i);
        if (r.ec != std::errc() || r.ptr != t.data() + t.size() || i == 0)
          fail_input(name, where() + ": bad vertex index \"" + std::string(tok[k]) + "\"");
        long long n = static_cast<long long>(d.v.size());
        long long zero = i > 0 ? i - 1 : n + i;  // negative: relative to the last vertex
        if (zero < 0 || zero >= n)
          fail_input(name, where() + ": vertex index " + std::to_string(i) + " out of range (" + std::to_string(n) +
                               " vertices so far)");
        idx.push_back(static_cast<uint32_t>(zero));
      }
      for (size_t k = 1; k + 1 < idx.size(); ++k) d.tris.push_back({idx[0], idx[k], idx[k + 1]});
    } else if (tok[0] == "o") {
      if (!d.objects.empty()) d.objects.back().count = d.tris.size() - d.objects.back().first;
      ObjObject o;
      o.name = tok.size() > 1 ? std::string(tok[1]) : std::string();
      o.first = d.tris.size();
      d.objects.push_back(o);
    }
    // vn, vt, g, s, usemtl, mtllib, l: not part of a pattern; ignored.
  }
  if (!d.objects.empty()) d.objects.back().count = d.tris.size() - d.objects.back().first;
  if (d.tris.empty()) fail_input(name, "no faces");
  return d;
}

Vec3 need_vec3(const Json& obj, const char* key, const std::string& file, const std::string& where) {
  const Json& a = need_array(obj, key, file, where);
  std::string at = (where.empty() ? std::string() : where + ".") + key;
  if (a.size() != 3) fail_input(file, at + ": expected 3 numbers");
  return {as_number(a[0], file, at + "[0]"), as_number(a[1], file, at + "[1]"), as_number(a[2], file, at + "[2]")};
}

Vec2 need_vec2(const Json& obj, const char* key, const std::string& file, const std::string& where) {
  const Json& a = need_array(obj, key, file, where);
  std::string at = (where.empty() ? std::string() : where + ".") + key;
  if (a.size() != 2) fail_input(file, at + ": expected 2 numbers");
  return {as_number(a[0], file, at + "[0]"), as_number(a[1], file, at + "[1]")};
}

// `ref` relative to the folder of `holder` (absolute refs are kept as given).
std::string resolve_against(const std::string& holder, const std::string& ref) {
  fs::path r(ref);
  if (r.is_absolute() || holder == "-") return ref;
  fs::path base = fs::path(holder).parent_path();
  return (base / r).lexically_normal().string();
}

}  // namespace

Pattern read_pattern(const std::string& pattern_json) {
  const std::string file = display_name(pattern_json);
  Json j = read_json_file(pattern_json, "crackkit.pattern", 1);
  Pattern p;
  p.path = pattern_json;
  p.texture = need_string(j, "texture", file);
  p.material = need_string(j, "material", file);
  if (j.contains("texture_sha256")) p.texture_sha256 = need_string(j, "texture_sha256", file);
  if (j.contains("mode")) p.mode = need_string(j, "mode", file);
  p.impact_uv = need_vec2(j, "impact_uv", file, "");
  p.depth = need_number(j, "depth", file);
  if (!(p.depth > 0)) fail_input(file, "depth: must be positive");
  for (const Json& d : need_array(j, "layer_depths", file)) p.layer_depths.push_back(as_number(d, file, "layer_depths[]"));
  if (p.layer_depths.empty()) fail_input(file, "layer_depths: empty");
  if (j.contains("levels_z"))
    for (const Json& z : need_array(j, "levels_z", file)) p.levels_z.push_back(as_number(z, file, "levels_z[]"));
  if (j.contains("grid")) {
    const Json& g = need_array(j, "grid", file);
    if (g.size() != 2) fail_input(file, "grid: expected [W, H]");
    p.grid_w = static_cast<int>(as_int(g[0], file, "grid[0]"));
    p.grid_h = static_cast<int>(as_int(g[1], file, "grid[1]"));
  }
  if (j.contains("stats") && j["stats"].is_object() && j["stats"].contains("wall_triangles"))
    p.wall_triangles = as_int(j["stats"]["wall_triangles"], file, "stats.wall_triangles");
  std::string obj_ref = need_string(j, "obj", file);
  p.obj = resolve_against(pattern_json, obj_ref);

  const Json& vols = need_array(j, "volumes", file);
  if (vols.empty()) fail_input(file, "volumes: empty (a pattern needs at least one volume)");
  ObjData obj = read_obj(p.obj);
  const std::string obj_name = display_name(p.obj);

  std::map<std::string, const ObjObject*> by_name;
  for (const ObjObject& o : obj.objects) by_name[o.name] = &o;

  std::vector<std::pair<size_t, size_t>> ranges;
  std::map<int, int> seen_ids;
  for (size_t k = 0; k < vols.size(); ++k) {
    const std::string where = "volumes[" + std::to_string(k) + "]";
    const Json& vj = vols[k];
    PatternVolume v;
    v.id = static_cast<int>(need_int(vj, "id", file, where));
    if (!seen_ids.emplace(v.id, static_cast<int>(k)).second)
      fail_input(file, where + ".id: volume id " + std::to_string(v.id) + " appears twice");
    const Json& tr = need_array(vj, "triangles", file, where);
    if (tr.size() != 2) fail_input(file, where + ".triangles: expected [first, count]");
    long long first = as_int(tr[0], file, where + ".triangles[0]");
    long long count = as_int(tr[1], file, where + ".triangles[1]");
    if (first < 0 || count < 4 || static_cast<size_t>(first + count) > obj.tris.size())
      fail_input(file, where + ".triangles: range [" + std::to_string(first) + ", " + std::to_string(count) +
                           "] is not inside " + obj_name + " (" + std::to_string(obj.tris.size()) +
                           " triangles; a closed volume has at least 4)");
    v.first_triangle = static_cast<int>(first);
    v.triangle_count = static_cast<int>(count);
    if (!obj.objects.empty()) {
      auto it = by_name.find("volume_" + std::to_string(v.id));
      if (it == by_name.end())
        fail_input(file, where + ": " + obj_name + " has no object \"volume_" + std::to_string(v.id) + "\"");
      if (it->second->first != static_cast<size_t>(first) || it->second->count != static_cast<size_t>(count))
        fail_input(file, where + ".triangles: [" + std::to_string(first) + ", " + std::to_string(count) +
                             "] does not match object volume_" + std::to_string(v.id) + " in " + obj_name + " ([" +
                             std::to_string(it->second->first) + ", " + std::to_string(it->second->count) + "])");
    }
    ranges.push_back({static_cast<size_t>(first), static_cast<size_t>(count)});
    v.volume = need_number(vj, "volume", file, where);
    v.centroid = need_vec3(vj, "centroid", file, where);
    for (const Json& n : need_array(vj, "neighbours", file, where))
      v.neighbours.push_back(static_cast<int>(as_int(n, file, where + ".neighbours[]")));
    if (vj.contains("outside")) {
      const Json& o = vj["outside"];
      if (!o.is_boolean()) fail_input(file, where + ".outside: expected true or false");
      v.outside = o.get<bool>();
    }
    v.mesh = volume_mesh(obj.v, obj.tris, static_cast<size_t>(first), static_cast<size_t>(count));
    p.volumes.push_back(std::move(v));
  }
  std::sort(ranges.begin(), ranges.end());
  for (size_t k = 1; k < ranges.size(); ++k)
    if (ranges[k].first < ranges[k - 1].first + ranges[k - 1].second)
      fail_input(file, "volumes: triangle ranges overlap (at triangle " + std::to_string(ranges[k].first) + ")");
  p.extent = volumes_extent(p.volumes);
  return p;
}

Mesh volume_mesh(const std::vector<Vec3>& vertices, const std::vector<std::array<uint32_t, 3>>& triangles, size_t first,
                 size_t count) {
  // The volume's own vertices, numbered in order of first use.
  Mesh m;
  std::unordered_map<uint32_t, uint32_t> local;
  for (size_t t = first; t < first + count; ++t) {
    std::array<uint32_t, 3> tri{};
    for (int c = 0; c < 3; ++c) {
      uint32_t g = triangles[t][c];
      auto ins = local.emplace(g, static_cast<uint32_t>(m.positions.size()));
      if (ins.second) m.positions.push_back(vertices[g]);
      tri[c] = ins.first->second;
    }
    m.triangles.push_back(tri);
  }
  m.tri_material.assign(m.triangles.size(), 0);
  m.materials.push_back(Material{});
  m.materials.back().name = "volume";
  return m;
}

Bounds volumes_extent(const std::vector<PatternVolume>& volumes) {
  Bounds e;
  for (const PatternVolume& v : volumes)
    for (const Vec3& q : v.mesh.positions) e.add(q);
  return e;
}

Library read_library(const std::string& path) {
  const std::string file = display_name(path);
  Json j = read_json_file(path, "crackkit.library", 1);
  Library lib;
  lib.path = path;
  const Json& entries = need_array(j, "entries", file);
  if (entries.empty()) fail_input(file, "entries: empty (a library needs at least one pattern)");
  for (size_t k = 0; k < entries.size(); ++k) {
    const std::string where = "entries[" + std::to_string(k) + "]";
    const Json& e = entries[k];
    LibraryEntry le;
    le.texture = need_string(e, "texture", file, where);
    le.material = need_string(e, "material", file, where);
    le.impact = need_vec2(e, "impact", file, where);
    if (le.impact.x < 0 || le.impact.x > 1 || le.impact.y < 0 || le.impact.y > 1)
      fail_input(file, where + ".impact: (u, v) must lie in [0, 1]^2");
    std::string ref = need_string(e, "pattern", file, where);
    if (ref.empty()) fail_input(file, where + ".pattern: empty path");
    le.pattern = resolve_against(path, ref);
    lib.entries.push_back(std::move(le));
  }
  return lib;
}

}  // namespace crackkit
