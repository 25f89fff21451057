// Scene loading by file kind and the live Crack (view_scene.hpp).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>

#include "crackkit/error.hpp"
#include "crackkit/files.hpp"
#include "crackkit/image.hpp"
#include "crackkit/json.hpp"
#include "crackkit/manifold.hpp"
#include "crackkit/parallel.hpp"
#include "crackkit/repair.hpp"
#include "crackkit/rng.hpp"
#include "crackkit/view_scene.hpp"

namespace fs = std::filesystem;

namespace crackkit::view {

const char* kind_name(SceneKind k) {
  switch (k) {
    case SceneKind::Target: return "target";
    case SceneKind::Pattern: return "pattern";
    case SceneKind::Pieces: return "pieces";
    case SceneKind::Flat: return "flat";
  }
  return "?";
}

Bounds SceneObject::bounds() const {
  Bounds b;
  for (const auto& part : parts)
    for (const Vec3& p : part.mesh.positions) b.add(p);
  for (const auto& l : lines) b.add(l.a), b.add(l.b);
  return b;
}

size_t SceneObject::triangle_count() const {
  size_t n = 0;
  for (const auto& p : parts) n += p.mesh.triangles.size();
  return n;
}

namespace {

std::string stem(const std::string& path) { return fs::path(path).filename().string(); }

bool is_mesh_extension(const std::string& ext) {
  const auto& known = mesh_read_formats();  // the core readers' and the Assimp importer's
  return std::find(known.begin(), known.end(), ext) != known.end();
}

std::optional<Vec3> vec3_of(const Json& j) {
  if (!j.is_array() || j.size() != 3) return std::nullopt;
  for (const auto& x : j)
    if (!x.is_number()) return std::nullopt;
  return Vec3{j[0].get<double>(), j[1].get<double>(), j[2].get<double>()};
}

SceneObject load_mesh_file(const std::string& path) {
  std::vector<NamedMesh> parts = read_mesh_parts(path);
  SceneObject o;
  o.path = path;
  o.name = stem(path);
  // fracture's output: several parts whose extras carry an initial velocity.
  size_t with_velocity = 0;
  for (const auto& p : parts)
    if (p.extras.is_object() && p.extras.contains("velocity") && vec3_of(p.extras["velocity"])) ++with_velocity;
  if (parts.size() > 1 && with_velocity == parts.size()) {
    o.kind = SceneKind::Pieces;
    for (auto& p : parts) {
      ScenePart sp;
      sp.name = p.name;
      sp.mesh = std::move(p.mesh);
      if (!(p.translation == Vec3{}))
        for (Vec3& v : sp.mesh.positions) v += p.translation;
      sp.velocity = *vec3_of(p.extras["velocity"]);
      sp.dynamic = true;
      sp.rest = p.extras.contains("source_volume") && p.extras["source_volume"].is_number_integer() &&
                p.extras["source_volume"].get<long long>() < 0;
      o.parts.push_back(std::move(sp));
    }
    o.summary = o.name + ": " + std::to_string(o.parts.size()) + " pieces, " + std::to_string(o.triangle_count()) +
                " triangles";
    return o;
  }
  o.kind = SceneKind::Target;
  ScenePart sp;
  sp.name = o.name;
  sp.mesh = merge_parts(parts);
  o.parts.push_back(std::move(sp));
  o.summary = o.name + ": " + std::to_string(o.triangle_count()) + " triangles";
  return o;
}

SceneObject load_pattern_file(const std::string& path) {
  Pattern pat = read_pattern(path);
  SceneObject o;
  o.path = path;
  o.name = stem(path);
  o.kind = SceneKind::Pattern;
  for (auto& v : pat.volumes) {
    ScenePart sp;
    sp.name = "volume_" + std::to_string(v.id);
    sp.mesh = std::move(v.mesh);
    sp.colour_index = v.id;
    o.parts.push_back(std::move(sp));
  }
  o.summary = o.name + ": pattern " + pat.texture + "/" + pat.material + ", " + std::to_string(o.parts.size()) +
              " volumes";
  return o;
}

// Grid space (x = column, y = row down) to the drawing plane (y up).
Vec3 flat_point(const Json& p, double z) {
  return {p[0].get<double>(), -p[1].get<double>(), z};
}

bool is_point2(const Json& p) { return p.is_array() && p.size() == 2 && p[0].is_number() && p[1].is_number(); }

// Every array of 2D points anywhere in the document is a polyline (crack
// paths, cell outlines); "edges" index pairs into a sibling "vertices" list
// (the PSLG). Layers (an array of objects with "cracks") step back in depth.
void collect_lines(const Json& j, double z, int colour, std::vector<SceneLine>& out, int depth = 0) {
  if (depth > 12) return;
  if (j.is_object()) {
    if (j.contains("vertices") && j.contains("edges") && j["vertices"].is_array() && j["edges"].is_array()) {
      const Json& vs = j["vertices"];
      for (const Json& e : j["edges"]) {
        if (!e.is_array() || e.size() < 2 || !e[0].is_number_integer() || !e[1].is_number_integer()) continue;
        size_t a = e[0].get<size_t>(), b = e[1].get<size_t>();
        if (a < vs.size() && b < vs.size() && is_point2(vs[a]) && is_point2(vs[b]))
          out.push_back({flat_point(vs[a], z), flat_point(vs[b], z), palette(colour)});
      }
    }
    int k = 0;
    for (auto it = j.begin(); it != j.end(); ++it, ++k) {
      if (it.key() == "vertices" || it.key() == "edges") continue;
      if (it.key() == "layers" && it->is_array()) {
        int layer = 0;
        for (const Json& l : *it) collect_lines(l, z - 8.0 * layer++, colour, out, depth + 1);
        continue;
      }
      collect_lines(*it, z, colour + k, out, depth + 1);
    }
    return;
  }
  if (!j.is_array()) return;
  bool polyline = j.size() >= 2;
  for (const Json& p : j)
    if (!is_point2(p)) {
      polyline = false;
      break;
    }
  if (polyline) {
    for (size_t i = 0; i + 1 < j.size(); ++i) out.push_back({flat_point(j[i], z), flat_point(j[i + 1], z), palette(colour)});
    return;
  }
  int k = 0;
  for (const Json& x : j) collect_lines(x, z, colour + k++, out, depth + 1);
}

}  // namespace

SceneObject load_scene_object(const std::string& path) {
  std::string ext = extension_lower(path);
  if (is_mesh_extension(ext)) return load_mesh_file(path);
  if (ext != "json") fail_input(path, "not a file crackview can show (mesh .obj/.off/.ply/.stl/.gltf/.glb or a crackkit .json)");
  Json doc = parse_json(read_file(path), path);
  if (!doc.is_object() || !doc.contains("format") || !doc["format"].is_string())
    fail_input(path, "JSON without a \"format\" field: not a crackkit file");
  std::string format = doc["format"].get<std::string>();
  if (format == "crackkit.pattern") return load_pattern_file(path);
  if (format == "crackkit.pieces") {
    fs::path dir = fs::path(path).parent_path();
    std::vector<std::string> candidates;
    for (const char* key : {"output", "pieces_file", "mesh"})
      if (doc.contains(key) && doc[key].is_string()) candidates.push_back((dir / doc[key].get<std::string>()).string());
    fs::path s = fs::path(path);
    for (const char* e : {".glb", ".gltf", ".obj"}) candidates.push_back((s.parent_path() / (s.stem().string() + e)).string());
    for (const auto& c : candidates)
      if (fs::exists(c)) {
        SceneObject o = load_mesh_file(c);
        o.path = path;
        o.name = stem(path);
        return o;
      }
    fail_input(path, "the pieces file this manifest describes was not found (tried " + candidates.front() + ")");
  }
  if (format == "crackkit.grow" || format == "crackkit.layers" || format == "crackkit.pslg" ||
      format == "crackkit.cells") {
    SceneObject o;
    o.path = path;
    o.name = stem(path);
    o.kind = SceneKind::Flat;
    collect_lines(doc, 0.0, 0, o.lines);
    if (o.lines.empty()) fail_input(path, format + " file with nothing to draw");
    // The grid's outline, for where the cracks sit on the texture.
    if (doc.contains("grid") && doc["grid"].is_array() && doc["grid"].size() == 2 && doc["grid"][0].is_number() &&
        doc["grid"][1].is_number()) {
      double w = doc["grid"][0].get<double>() - 1, h = doc["grid"][1].get<double>() - 1;
      const std::array<float, 3> grey{0.45f, 0.47f, 0.5f};
      Vec3 c[4] = {{0, 0, 0}, {w, 0, 0}, {w, -h, 0}, {0, -h, 0}};
      for (int k = 0; k < 4; ++k) o.lines.push_back({c[k], c[(k + 1) % 4], grey});
    }
    o.summary = o.name + ": " + format + ", " + std::to_string(o.lines.size()) + " segments";
    return o;
  }
  fail_input(path, "format \"" + format + "\" is not one crackview can show");
}

SceneObject demo_slab(int n) {
  // A 1 x 0.05 x 0.7 slab resting on y = 0: n x n quads on top and bottom,
  // single quads on the sides (a closed, consistently oriented box).
  Mesh m;
  const double sx = 1.0, sy = 0.05, sz = 0.7;
  auto top_or_bottom = [&](double y, bool up) {
    uint32_t base = static_cast<uint32_t>(m.positions.size());
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) m.positions.push_back({sx * (double(i) / n - 0.5), y, sz * (double(j) / n - 0.5)});
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        uint32_t a = base + j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
        if (up) {
          m.triangles.push_back({a, c, b});
          m.triangles.push_back({b, c, d});
        } else {
          m.triangles.push_back({a, b, c});
          m.triangles.push_back({b, d, c});
        }
      }
  };
  top_or_bottom(sy, true);
  top_or_bottom(0, false);
  // Sides join the border rings of the two grids.
  auto idx = [&](bool top, int i, int j) { return static_cast<uint32_t>((top ? 0 : (n + 1) * (n + 1)) + j * (n + 1) + i); };
  for (int k = 0; k < n; ++k) {
    auto quad = [&](uint32_t t0, uint32_t t1, uint32_t b0, uint32_t b1) {
      m.triangles.push_back({t0, b0, t1});
      m.triangles.push_back({t1, b0, b1});
    };
    quad(idx(true, k + 1, 0), idx(true, k, 0), idx(false, k + 1, 0), idx(false, k, 0));    // z = -sz/2
    quad(idx(true, k, n), idx(true, k + 1, n), idx(false, k, n), idx(false, k + 1, n));    // z = +sz/2
    quad(idx(true, 0, k), idx(true, 0, k + 1), idx(false, 0, k), idx(false, 0, k + 1));    // x = -sx/2
    quad(idx(true, n, k + 1), idx(true, n, k), idx(false, n, k + 1), idx(false, n, k));    // x = +sx/2
  }
  m.tri_material.assign(m.triangles.size(), 0);
  m.materials.push_back({"slab", {0.75, 0.78, 0.82, 1.0}, ""});
  SceneObject o;
  o.name = "generated slab";
  o.kind = SceneKind::Target;
  ScenePart sp;
  sp.name = "slab";
  sp.mesh = std::move(m);
  o.parts.push_back(std::move(sp));
  o.summary = o.name + ": " + std::to_string(o.triangle_count()) + " triangles";
  return o;
}

SceneObject pieces_object(const FractureResult& r, const std::string& name) {
  SceneObject o;
  o.name = name;
  o.kind = SceneKind::Pieces;
  for (const Piece& p : r.pieces) {
    ScenePart sp;
    sp.name = "piece_" + std::to_string(p.id);
    sp.mesh = p.mesh;
    sp.velocity = p.velocity;
    sp.dynamic = true;
    sp.rest = p.source_volume < 0;
    o.parts.push_back(std::move(sp));
  }
  o.summary = name + ": " + std::to_string(o.parts.size()) + " pieces, " + std::to_string(o.triangle_count()) +
              " triangles";
  return o;
}

double ground_height(const Bounds& b, double drop) {
  if (b.empty()) return 0;
  Vec3 d = b.hi - b.lo;
  return b.lo.y - drop * std::max({d.x, d.y, d.z});
}

std::vector<BodyInit> make_bodies(const SceneObject& obj, const SimSetup& setup) {
  // Each independent: on every core, in part order.
  std::vector<BodyInit> bodies(obj.parts.size());
  parallel_for(obj.parts.size(), 0, [&](size_t i, unsigned) {
    const ScenePart& p = obj.parts[i];
    BodyInit& body = bodies[i];
    body = body_from_mesh(p.mesh, setup.material.density);
    body.friction = setup.material.friction;
    body.restitution = setup.material.restitution;
    body.rolling_friction = setup.material.rolling_friction;
    body.fixed = !p.dynamic || (p.rest && setup.anchor_rest);
    body.velocity = p.velocity;
    body.angular_velocity = p.angular_velocity;
    if (!body.fixed && length(p.angular_velocity) == 0 && setup.impact && length(p.velocity) > 0) {
      // The extreme point towards the impact (mesh vertices: the hull's are among them).
      const Vec3 toward = *setup.impact - body.centre;
      Vec3 r;
      double best = -1e300;
      for (const Vec3& v : p.mesh.positions)
        if (double d = dot(v - body.centre, toward); d > best) best = d, r = v - body.centre;
      // I^-1 L in the principal frame, L = r x m v.
      const Vec3 l = rotate(conjugate(body.principal), cross(r, p.velocity * body.mass));
      body.angular_velocity =
          rotate(body.principal, {l.x / body.inertia.x, l.y / body.inertia.y, l.z / body.inertia.z});
    }
  });
  return bodies;
}

std::vector<int> fill_simulation(Simulation& sim, const std::vector<BodyInit>& bodies, double ground_y) {
  sim.clear();
  sim.params().ground_y = ground_y;
  std::vector<int> ids;
  for (const BodyInit& b : bodies) ids.push_back(sim.add_body(b));
  return ids;
}

std::vector<int> fill_simulation(Simulation& sim, const SceneObject& obj, const SimSetup& setup) {
  return fill_simulation(sim, make_bodies(obj, setup), setup.ground_y);
}

void write_simulated_scene(const std::string& path, const Simulation& sim, const SceneObject& obj) {
  std::vector<NamedMesh> nodes;
  for (size_t i = 0; i < sim.size() && i < obj.parts.size(); ++i) {
    const BodyInit& b = sim.body(i);
    const BodyState& s = sim.state(i);
    NamedMesh n;
    n.name = obj.parts[i].name;
    n.mesh = obj.parts[i].mesh;
    for (Vec3& p : n.mesh.positions) p = p - b.centre;
    n.translation = s.x;
    n.rotation = {s.q.x, s.q.y, s.q.z, s.q.w};
    n.extras = Json{{"body", i}, {"shape", shape_name(b.shape)}, {"fixed", b.fixed}, {"asleep", s.asleep}};
    nodes.push_back(std::move(n));
  }
  MeshWriteOptions o;
  o.header_comments = {"crackview simulated scene: " + std::to_string(nodes.size()) + " bodies at t = " +
                       std::to_string(sim.time()) + " s"};
  o.scene_extras = Json{{"ground_y", sim.params().ground_y}, {"time", sim.time()}};
  write_meshes(path, nodes, o);
}

CrackSession::CrackSession(const SceneObject& target) {
  if (target.parts.size() == 1) {
    mesh_ = target.parts[0].mesh;
  } else {
    std::vector<NamedMesh> parts;
    for (const auto& p : target.parts) parts.push_back({p.name, p.mesh, Json::object(), {}});
    mesh_ = merge_parts(parts);
  }
  // As the fracture tool does: the target repaired first (repairs() says how).
  repair_mesh(mesh_, RepairOptions{}, repairs_);
  queries_ = std::make_unique<TargetQueries>(mesh_);
  // Fracture's per-target data, once: a crack then costs only the cut. A
  // target fracture refuses (non-manifold, inside out) is still shown; the
  // error comes with the first crack.
  try {
    prepared_ = std::make_unique<FractureTarget>(mesh_, true);
  } catch (const Error&) {
    prepare_error_ = std::current_exception();
  }
}

// As fracture --ray finds its hit (its outward normal included).
std::optional<SurfaceHit> CrackSession::pick(const Ray& ray) const { return ray_hit(*queries_, ray.origin, ray.dir); }

SurfaceHit CrackSession::snap(Vec3 p) const {
  const Bounds& b = queries_->bounds();
  return snap_to_surface(*queries_, p, 0.1 * length(b.hi - b.lo));
}

CrackSession::Preview CrackSession::preview(const Library& lib, const SurfaceHit& hit, const FractureOptions& opt) {
  const ResolvedImpact impact = resolve_impact(*queries_, hit, &lib, "", patterns_, true, std::nullopt, opt);
  Preview pv = finish_preview(impact, opt);
  pv.entry = *impact.entry;
  pv.material = lib.entries[pv.entry].material;
  pv.source = lib.entries[pv.entry].texture + "/" + pv.material;
  return pv;
}

CrackSession::Preview CrackSession::preview(const PatternGrower& grower, const SurfaceHit& hit,
                                            const GrowPatternOptions& grow, const FractureOptions& opt) {
  // The pattern grown for this hit replaces the last one grown (one key).
  patterns_.put("grown", grower.grow(surface_uv(*queries_, hit), grow), true);
  const ResolvedImpact impact = resolve_impact(*queries_, hit, nullptr, "grown", patterns_, true, std::nullopt, opt);
  Preview pv = finish_preview(impact, opt);
  pv.material = grow.material;
  pv.source = "grown on " + grower.texture_name() + "/" + grow.material;
  return pv;
}

CrackSession::Preview CrackSession::finish_preview(const ResolvedImpact& impact, const FractureOptions& opt) {
  Preview pv;
  pv.hit = impact.hit;
  pv.pattern = impact.pattern->pattern.get();
  pv.prepared = impact.pattern->prepared.get();
  pv.refused = impact.pattern->refused;
  pv.placement = impact.placement;
  try {
    pv.result = std::make_shared<const FractureResult>(crack(pv, opt));
  } catch (const Error&) {
    return pv;  // nothing to draw; Crack reports why
  }
  // The caps: each piece's triangles of the interior material. Their
  // boundary within a piece (an edge one cap triangle has, its corners welded
  // by position) is where the cut meets the surface.
  for (const Piece& piece : pv.result->pieces) {
    const Mesh& m = piece.mesh;
    int interior = -1;
    for (size_t k = 0; k < m.materials.size(); ++k)
      if (m.materials[k].name == opt.interior_material) interior = static_cast<int>(k);
    if (interior < 0) continue;
    std::vector<uint32_t> remap;
    std::vector<Vec3> unique;
    weld_by_position(m.positions, remap, unique);
    std::map<std::pair<uint32_t, uint32_t>, int> edges;
    for (size_t t = 0; t < m.triangles.size(); ++t) {
      if (m.tri_material[t] != interior) continue;
      const uint32_t base = static_cast<uint32_t>(pv.cut.positions.size());
      for (int k = 0; k < 3; ++k) {
        pv.cut.positions.push_back(m.positions[m.triangles[t][k]]);
        const uint32_t a = remap[m.triangles[t][k]], b = remap[m.triangles[t][(k + 1) % 3]];
        ++edges[{std::min(a, b), std::max(a, b)}];
      }
      pv.cut.triangles.push_back({base, base + 1, base + 2});
      pv.cut_of.push_back(piece.id);
    }
    for (const auto& [e, n] : edges)
      if (n == 1) pv.cut_lines.push_back({unique[e.first], unique[e.second], {1.0f, 0.85f, 0.2f}});
  }
  pv.cut.tri_material.assign(pv.cut.triangles.size(), 0);
  pv.cut.materials.push_back({"cut", {1, 1, 1, 1}, ""});
  return pv;
}

FractureResult CrackSession::crack(const Preview& p, const FractureOptions& opt) const {
  if (!prepared_) std::rethrow_exception(prepare_error_);
  if (!p.prepared && p.refused) std::rethrow_exception(p.refused);
  return p.prepared ? fracture(*prepared_, *p.prepared, p.placement, opt)
                    : fracture(*prepared_, *p.pattern, p.placement, opt);
}

}  // namespace crackkit::view
