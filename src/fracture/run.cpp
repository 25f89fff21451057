// The `fracture` tool as one library call: read the target and the library or
// pattern, place every impact, fracture, write pieces + manifest + picture.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <future>
#include <map>

#include "crackkit/error.hpp"
#include "crackkit/files.hpp"
#include "crackkit/fracture.hpp"
#include "crackkit/hold.hpp"
#include "crackkit/impact.hpp"
#include "crackkit/image.hpp"
#include "crackkit/physical_material.hpp"
#include "crackkit/version.hpp"

namespace fs = std::filesystem;

namespace crackkit {
namespace {

Json vec(Vec3 v) { return Json::array({v.x + 0.0, v.y + 0.0, v.z + 0.0}); }  // + 0.0: no -0 in files

// A file reference as the manifest stores it: relative to the manifest's folder.
std::string relative_to(const std::string& file, const std::string& holder) {
  if (file == "-") return "<stdin>";
  std::error_code ec;
  fs::path base = fs::absolute(fs::path(holder).parent_path(), ec);
  fs::path rel = fs::proximate(fs::absolute(file, ec), base, ec);
  if (ec || rel.is_absolute()) return fs::path(file).filename().string();
  return rel.generic_string();
}

Mesh combine(const std::vector<Piece>& pieces) {
  Mesh m;
  for (const Piece& p : pieces) {
    auto off = static_cast<uint32_t>(m.positions.size());
    m.positions.insert(m.positions.end(), p.mesh.positions.begin(), p.mesh.positions.end());
    m.normals.insert(m.normals.end(), p.mesh.normals.begin(), p.mesh.normals.end());
    m.uvs.insert(m.uvs.end(), p.mesh.uvs.begin(), p.mesh.uvs.end());
    for (auto t : p.mesh.triangles) m.triangles.push_back({t[0] + off, t[1] + off, t[2] + off});
  }
  if (m.normals.size() != m.positions.size()) m.normals.clear();
  if (m.uvs.size() != m.positions.size()) m.uvs.clear();
  m.tri_material.assign(m.triangles.size(), 0);
  m.materials.push_back({});
  return m;
}

// Orthographic, exploded view of the pieces from outside the first impact,
// painter-sorted, Lambert shaded; surface in the piece's palette colour, caps
// in a lighter tint of it.
void draw_pieces(const FractureResult& r, const Placement& pl, const std::string& interior, const std::string& path) {
  const int W = 900, H = 900;
  Canvas cv(W, H, {0.12f, 0.12f, 0.14f});
  Vec3 c0{};
  double total = 0;
  Bounds b;
  for (const Piece& p : r.pieces) {
    double w = std::max(std::abs(p.volume), p.area);
    c0 += p.centroid * w;
    total += w;
    for (Vec3 q : p.mesh.positions)
      for (int k = 0; k < 3; ++k) b.lo[k] = std::min(b.lo[k], q[k]), b.hi[k] = std::max(b.hi[k], q[k]);
  }
  if (total > 0) c0 = c0 / total;
  Vec3 eye = normalized(-pl.direction + pl.axis_x * 0.45 + pl.axis_y * 0.55);  // towards the viewer
  Vec3 right = normalized(cross(pl.axis_y, eye));
  if (!(length(right) > 0)) right = pl.axis_x;
  Vec3 up = cross(eye, right);
  Vec3 light = normalized(eye + up * 0.6 + right * 0.3);
  double D = length(b.hi - b.lo);
  double scale = 0.8 * W / std::max(D * 1.4, 1e-12);
  // A small z-buffered rasterizer (painter's order fails on large rest triangles).
  std::vector<float> zbuf(static_cast<size_t>(W) * H, -1e30f);
  std::vector<std::array<float, 3>> img(static_cast<size_t>(W) * H, {0.12f, 0.12f, 0.14f});
  for (const Piece& p : r.pieces) {
    // Exploded: cracked pieces spread sideways from the impact and pop out towards the viewer.
    Vec3 rel = p.centroid - pl.origin;
    Vec3 lateral = rel - pl.direction * dot(rel, pl.direction);
    Vec3 off = p.source_volume < 0 ? Vec3{} : lateral * 0.6 - pl.direction * (0.25 * pl.scale_xy);
    auto base = palette(p.id);
    for (size_t i = 0; i < p.mesh.triangles.size(); ++i) {
      const auto& t = p.mesh.triangles[i];
      Vec3 q3[3];
      for (int k = 0; k < 3; ++k) q3[k] = p.mesh.positions[t[k]] + off;
      Vec3 n = normalized(cross(q3[1] - q3[0], q3[2] - q3[0]));
      if (r.closed_target && dot(n, eye) <= 0) continue;  // back faces of closed pieces
      double lum = 0.3 + 0.7 * std::abs(dot(n, light));
      bool cap = p.mesh.materials[p.mesh.tri_material[i]].name == interior;
      std::array<float, 3> col = base;
      if (cap)
        for (auto& ch : col) ch = 0.5f * ch + 0.5f;
      for (auto& ch : col) ch = static_cast<float>(std::min(1.0, ch * lum));
      double sx[3], sy[3], sz[3];
      for (int k = 0; k < 3; ++k) {
        Vec3 d = q3[k] - c0;
        sx[k] = W / 2 + dot(d, right) * scale;
        sy[k] = H / 2 - dot(d, up) * scale;
        sz[k] = dot(d, eye);
      }
      int x0 = std::max(0, static_cast<int>(std::floor(std::min({sx[0], sx[1], sx[2]}))));
      int x1 = std::min(W - 1, static_cast<int>(std::ceil(std::max({sx[0], sx[1], sx[2]}))));
      int y0 = std::max(0, static_cast<int>(std::floor(std::min({sy[0], sy[1], sy[2]}))));
      int y1 = std::min(H - 1, static_cast<int>(std::ceil(std::max({sy[0], sy[1], sy[2]}))));
      double area = (sx[1] - sx[0]) * (sy[2] - sy[0]) - (sx[2] - sx[0]) * (sy[1] - sy[0]);
      if (std::abs(area) < 1e-12) continue;
      for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) {
          double px = x + 0.5, py = y + 0.5;
          double w0 = ((sx[1] - px) * (sy[2] - py) - (sx[2] - px) * (sy[1] - py)) / area;
          double w1 = ((sx[2] - px) * (sy[0] - py) - (sx[0] - px) * (sy[2] - py)) / area;
          double w2 = 1 - w0 - w1;
          if (w0 < 0 || w1 < 0 || w2 < 0) continue;
          float z = static_cast<float>(w0 * sz[0] + w1 * sz[1] + w2 * sz[2]);
          size_t at = static_cast<size_t>(y) * W + x;
          if (z > zbuf[at]) zbuf[at] = z, img[at] = col;
        }
    }
  }
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) cv.pixel(x, y, img[static_cast<size_t>(y) * W + x]);
  // The impact point.
  Vec3 d = pl.origin - c0;
  cv.circle(W / 2 + dot(d, right) * scale, H / 2 - dot(d, up) * scale, 6, {1, 1, 0.2f});
  cv.save_png(path);
}

}  // namespace

std::vector<NamedMesh> pieces_to_named_meshes(const FractureResult& r) {
  std::vector<NamedMesh> out;
  for (const Piece& p : r.pieces) {
    NamedMesh nm;
    nm.name = "piece_" + std::to_string(p.id);
    nm.mesh = p.mesh;
    for (Vec3& q : nm.mesh.positions) q = q - p.centroid;
    nm.translation = p.centroid;
    nm.extras = Json{{"id", p.id},         {"source_volume", p.source_volume}, {"impact", p.impact},
                     {"volume", p.volume}, {"mass", p.mass},                   {"velocity", vec(p.velocity)},
                     {"interior_area", p.interior_area}};
    out.push_back(std::move(nm));
  }
  return out;
}

Json pieces_manifest(const FractureResult& r, const Json& parameters) {
  Json j = make_header("crackkit.pieces", 1, "fracture");
  j["parameters"] = parameters;
  Json pieces = Json::array();
  double vsum = 0, asum = 0;
  for (const Piece& p : r.pieces) {
    pieces.push_back(Json{{"id", p.id},
                          {"name", "piece_" + std::to_string(p.id)},
                          {"source_volume", p.source_volume},
                          {"impact", p.impact},
                          {"centroid", vec(p.centroid)},
                          {"volume", p.volume},
                          {"mass", p.mass},
                          {"area", p.area},
                          {"interior_area", p.interior_area},
                          {"velocity", vec(p.velocity)},
                          {"triangles", p.mesh.triangles.size()},
                          {"closed", p.closed}});
    vsum += p.volume;
    asum += p.area;
  }
  j["pieces"] = pieces;
  Json adj = Json::array();
  for (const Adjacency& a : r.adjacency)
    adj.push_back(Json{{"a", a.a}, {"b", a.b}, {"area", a.area}, {"bonded", a.bonded}});
  j["adjacency"] = adj;
  j["held"] = r.held;
  j["totals"] = Json{{"pieces", r.pieces.size()}, {"volume", vsum}, {"area", asum}, {"closed_target", r.closed_target}};
  return j;
}

void run_fracture(const FractureJob& job, const std::function<void(const std::string&)>& warn) {
  // Usage checks first: nothing is read or written before the command line is sound.
  if (!job.library.empty() + !job.pattern.empty() + !job.grow.empty() != 1)
    fail_usage("give exactly one of --library, --pattern and --grow");
  if (!job.grow.empty() && !job.grow_pattern) fail_usage("--grow: no pattern grower");
  if (job.impacts.empty() && !job.ray) fail_usage("give at least one --impact X,Y,Z or a --ray");
  const size_t n_impacts = job.impacts.size() + (job.ray ? 1 : 0);
  if (job.forces.size() > 1 && job.forces.size() != n_impacts)
    fail_usage("--force: give one force for every impact or one per impact (" + std::to_string(n_impacts) +
               " impacts, " + std::to_string(job.forces.size()) + " forces)");
  if (job.break_force && !(*job.break_force >= 0)) fail_usage("--break-force: must be a number >= 0");
  if (!(job.impact_radius >= 0) || !std::isfinite(job.impact_radius))
    fail_usage("--impact-radius: must be a number >= 0");
  if (job.impact_radius > 0 && job.grow.empty())
    fail_usage("--impact-radius needs --grow: the library's patterns are grown for a point impact, an area "
               "impact's crushed zone is grown for the hit");
  std::string ext = extension_lower(job.output);
  if (ext != "glb" && ext != "gltf" && ext != "obj")
    fail_usage("-o " + job.output + ": the pieces file must end in .glb, .gltf or .obj");
  if (!job.manifest.empty() && extension_lower(job.manifest) != "json")
    fail_usage("--manifest " + job.manifest + ": must end in .json");
  if (!job.debug_png.empty() && extension_lower(job.debug_png) != "png")
    fail_usage("--debug-png " + job.debug_png + ": must end in .png");
  if (job.direction && !(length(*job.direction) > 0)) fail_usage("--direction: the impact direction is a zero vector");
  if (job.ray && !(length(Vec3{(*job.ray)[3], (*job.ray)[4], (*job.ray)[5]}) > 0))
    fail_usage("--ray: the ray direction is a zero vector");
  // No output may replace an input (the pieces may replace the target with --overwrite)
  // or another output.
  {
    std::vector<std::string> inputs{job.target};
    if (!job.library.empty()) inputs.push_back(job.library);
    if (!job.pattern.empty()) inputs.push_back(job.pattern);
    if (!job.grow.empty()) inputs.push_back(job.grow);
    std::vector<std::string> outputs{job.output};
    if (!job.manifest.empty()) outputs.push_back(job.manifest);
    if (!job.debug_png.empty()) outputs.push_back(job.debug_png);
    for (const std::string& out : outputs)
      for (const std::string& in : inputs)
        if (!(job.overwrite && out == job.output && in == job.target)) check_not_same_file(in, out);
    for (size_t i = 0; i < outputs.size(); ++i)
      for (size_t k = i + 1; k < outputs.size(); ++k) check_not_same_file(outputs[i], outputs[k]);
    if (ext == "obj") {  // the .mtl beside an OBJ is an output too
      std::string mtl = fs::path(job.output).replace_extension(".mtl").string();
      for (const std::string& in : inputs)
        if (!(job.overwrite && in == job.target)) check_not_same_file(in, mtl);
    }
  }

  const MappedFile target_file(job.target);
  const std::string_view target_bytes = target_file.bytes();
  // The target's digest (for the manifest) on another core while the rest works.
  std::future<std::string> target_sha256 =
      std::async(std::launch::async, [target_bytes] { return sha256_hex(target_bytes); });
  Mesh target = read_mesh(job.target, target_bytes);
  Library lib;
  const std::string lib_file = !job.library.empty() ? job.library : !job.pattern.empty() ? job.pattern : job.grow;
  std::string lib_bytes = read_file(lib_file);
  if (!job.library.empty()) lib = read_library(job.library);
  Bounds ref = bounds(target);
  double diag = length(ref.hi - ref.lo);
  if (!(diag < 1e100))
    fail_input(job.target, "the coordinates are too large (extent above 1e100): areas and volumes would overflow");
  RepairReport repairs;
  if (job.repair) {
    repair_mesh(target, job.repair_options, repairs);
    for (const RepairFix& f : repairs.fixes) warn(job.target + ": repaired: " + f.what);
    if (repairs.changed()) ref = bounds(target);
  }

  std::string tex = job.options.texture;
  if (tex.empty() && !job.library.empty()) tex = target_texture_in_library(target, lib);

  FractureResult result;
  Json impacts = Json::array();
  Placement first_pl;
  PatternCache patterns;
  std::vector<std::pair<bool, Vec3>> asked;  // (is ray, point)
  if (job.ray) asked.push_back({true, {}});
  for (Vec3 p : job.impacts) asked.push_back({false, p});
  for (size_t i = 0; i < asked.size(); ++i) {
    // Later impacts hit the pieces as they lie (the report's multiple impacts).
    Mesh surface = i == 0 ? target : combine(result.pieces);
    TargetQueries queries(surface);  // BVH for the snap and the thickness ray
    SurfaceHit hit;
    Json req;
    if (asked[i].first) {
      const auto& ry = *job.ray;
      Vec3 o{ry[0], ry[1], ry[2]}, d{ry[3], ry[4], ry[5]};
      auto h = ray_hit(queries, o, d);
      if (!h) fail_input(job.target, "the --ray misses the target");
      hit = *h;
      req = Json{{"ray", Json::array({ry[0], ry[1], ry[2], ry[3], ry[4], ry[5]})}};
    } else {
      try {
        hit = snap_to_surface(queries, asked[i].second, 0.1 * diag);
      } catch (const Error& e) {
        fail_input(job.target, e.what());
      }
      req = Json{{"point", vec(asked[i].second)}};
    }
    FractureOptions opt = job.options;
    if (!job.forces.empty()) opt.force = job.forces.size() == 1 ? job.forces[0] : job.forces[i];
    opt.texture = tex;
    opt.resolve_self_intersections = opt.resolve_self_intersections && job.repair;
    opt.keep_broken_components = opt.keep_broken_components && job.repair;
    if (!opt.spin_deg) opt.seed = job.options.seed + i;  // each impact its own spin, still seeded
    std::string pattern_key = job.pattern;
    if (job.grow_pattern) {
      // Grown for this impact: where it lands on the strength texture, with the job's force.
      pattern_key = "grown for impact " + std::to_string(i);
      const double radius = job.impact_radius / pattern_width(ref, opt.force);  // of the pattern's width
      patterns.put(pattern_key, job.grow_pattern(surface_uv(queries, hit), i, radius), false);
    }
    const ResolvedImpact impact = resolve_impact(queries, hit, job.library.empty() ? nullptr : &lib, pattern_key,
                                                 patterns, false, job.direction, opt, &ref);
    const Vec2 uv = impact.uv;
    const std::string& pattern_path = impact.pattern->path;
    const Pattern& pat = *impact.pattern->pattern;
    const Placement& pl = impact.placement;
    Json entry = nullptr;
    if (impact.entry) {
      const LibraryEntry& e = lib.entries[*impact.entry];
      entry = Json{{"index", *impact.entry},
                   {"texture", e.texture},
                   {"material", e.material},
                   {"impact_uv", Json::array({e.impact.x, e.impact.y})}};
    }
    const bool held_before = result.held;
    if (i == 0) {
      first_pl = pl;
      try {
        result = fracture(target, pat, pl, opt);
      } catch (const Error& e) {
        if (e.code() == Exit::BadInput && e.file().empty()) fail_input(job.target, e.what());
        throw;
      }
      if (result.resolved_self_intersections)
        repairs.fixes.push_back({"self_intersections", 1,
                                 "resolved its self-intersections (CGAL's autorefinement): fractured as the solid it bounds"});
    } else {
      try {
        result = fracture_again(result, pat, pl, opt, static_cast<int>(i));
      } catch (const Error& e) {
        if (e.code() == Exit::BadInput && e.file().empty()) fail_input(job.target, e.what());
        throw;
      }
    }
    // A hit under the material's breaking force cracks without breaking
    // apart; one at or over it breaks every bond a weaker hit left.
    const double break_force = job.break_force ? *job.break_force : physical_material(pat.material).break_force;
    const bool holds = hit_holds(opt.force, break_force);
    if (holds) hold_pieces(result);
    else if (held_before) release_pieces(result, pl);
    for (const std::string& w : result.warnings) warn(w);
    result.warnings.clear();
    Json imp{{"index", i},
             {"requested", req},
             {"point", vec(hit.point)},
             {"normal", vec(hit.normal)},
             {"direction", vec(pl.direction)},
             {"uv", Json::array({uv.x, uv.y})},
             {"entry", entry},
             {"pattern", job.grow_pattern ? Json(nullptr)
                                          : Json(relative_to(pattern_path, job.manifest.empty() ? job.output : job.manifest))},
             {"pattern_sha256", job.grow_pattern ? Json(nullptr) : Json(sha256_hex(read_file(pattern_path)))},
             {"spin_deg", pl.spin_deg},
             {"scale_xy", pl.scale_xy},
             {"scale_z", pl.scale_z},
             {"axis_x", vec(pl.axis_x)},
             {"axis_y", vec(pl.axis_y)},
             {"force", opt.force},
             {"break_force", break_force},
             {"held", holds},
             {"pieces_after", result.pieces.size()}};
    if (job.grow_pattern) {
      imp["grown"] = job.grow_parameters;
      imp["grown"]["volumes"] = pat.volumes.size();
      imp["grown"]["mode"] = pat.mode;
      imp["grown"]["impact_radius"] = job.impact_radius;
    }
    impacts.push_back(imp);
  }

  const std::string holder = job.manifest.empty() ? job.output : job.manifest;
  Json params{{"force", job.forces.empty() ? job.options.force : job.forces[0]},
              {"seed", job.options.seed},
              {"spin_deg", job.options.spin_deg ? Json(*job.options.spin_deg) : Json(nullptr)},
              {"density", job.options.density},
              {"interior_material", job.options.interior_material},
              {"min_piece_volume", job.options.min_piece_volume},
              {"texture", tex},
              {"material", job.options.material},
              {"direction", job.direction ? vec(*job.direction) : Json(nullptr)}};
  if (job.forces.size() > 1) params["forces"] = job.forces;
  if (job.break_force) params["break_force"] = *job.break_force;
  Json manifest = pieces_manifest(result, params);
  manifest["inputs"] = Json{{"target", Json{{"file", relative_to(job.target, holder)}, {"sha256", target_sha256.get()}}},
                            {!job.library.empty() ? "library" : !job.pattern.empty() ? "pattern" : "grow",
                             Json{{"file", relative_to(lib_file, holder)}, {"sha256", sha256_hex(lib_bytes)}}}};
  manifest["impacts"] = impacts;
  manifest["output"] = relative_to(job.output, holder);
  // A target cut as the solid its self-intersections bound has that solid's volume.
  double target_volume = result.closed_target ? signed_volume(target) : 0.0;
  if (result.resolved_self_intersections) target_volume = manifest["totals"]["volume"].get<double>();
  manifest["target"] = Json{{"triangles", target.triangles.size()},
                            {"volume", target_volume},
                            {"area", surface_area(target)},
                            {"closed", result.closed_target},
                            {"repairs", repairs.to_json()}};

  std::vector<std::string> header{"crackkit.pieces: " + std::to_string(result.pieces.size()) + " pieces of " +
                                      fs::path(job.target).filename().string(),
                                  std::string("generator: fracture ") + kVersion};
  if (!job.manifest.empty()) header.push_back("manifest: " + relative_to(job.manifest, job.output));
  std::string manifest_text = dump_canonical(manifest);
  // Outputs: pieces, then manifest, then picture; a later failure removes the earlier ones.
  std::vector<std::string> beside;  // texture copies the write made
  write_meshes(job.output, pieces_to_named_meshes(result), MeshWriteOptions{header, warn, &beside});  // texture warnings too
  // Only what this run wrote goes: a manifest path that failed (a directory
  // of that name, say) is the user's.
  bool manifest_written = false;
  try {
    if (!job.manifest.empty()) write_file_atomic(job.manifest, manifest_text), manifest_written = true;
    if (!job.debug_png.empty()) draw_pieces(result, first_pl, job.options.interior_material, job.debug_png);
  } catch (...) {
    std::error_code ec;
    fs::remove(job.output, ec);
    if (ext == "obj") fs::remove(fs::path(job.output).replace_extension(".mtl"), ec);
    if (manifest_written) fs::remove(job.manifest, ec);
    for (const std::string& f : beside) fs::remove(f, ec);
    throw;
  }
}

}  // namespace crackkit
