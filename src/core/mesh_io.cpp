// Mesh IO entry points: format dispatch by extension, validation, merging.
// The formats themselves: mesh_obj.cpp, mesh_openmesh.cpp, mesh_gltf.cpp,
// mesh_assimp.cpp (FBX, COLLADA, DirectX .x, 3DS through the Assimp importer).
#include <cmath>
#include <filesystem>
#include <map>
#include <optional>

#include "crackkit/error.hpp"
#include "crackkit/files.hpp"
#include "crackkit/mesh.hpp"
#include "mesh_detail.hpp"

namespace crackkit {

namespace detail {

uint32_t CornerMesh::vertex(const Corner& c) {
  auto key = std::make_tuple(c.p, c.t, c.n);
  auto it = index_.find(key);
  if (it != index_.end()) return it->second;
  uint32_t id = static_cast<uint32_t>(verts_.size());
  verts_.push_back(c);
  if (c.t >= 0) any_uv_ = true;
  if (c.n < 0) all_n_ = false;
  index_.emplace(key, id);
  return id;
}

void CornerMesh::add_triangle(const Corner& a, const Corner& b, const Corner& c, int material) {
  tris_.push_back({vertex(a), vertex(b), vertex(c)});
  mats_.push_back(material);
}

Mesh CornerMesh::build(std::vector<Material> materials) const {
  Mesh m;
  m.positions.reserve(verts_.size());
  for (const Corner& c : verts_) m.positions.push_back((*pos_)[static_cast<size_t>(c.p)]);
  if (any_uv_) {
    for (const Corner& c : verts_) m.uvs.push_back(c.t >= 0 ? (*uv_)[static_cast<size_t>(c.t)] : Vec2{});
  }
  if (all_n_ && !verts_.empty()) {
    for (const Corner& c : verts_) m.normals.push_back((*nrm_)[static_cast<size_t>(c.n)]);
  }
  m.triangles = tris_;
  m.tri_material = mats_;
  m.materials = std::move(materials);
  return m;
}

}  // namespace detail

namespace {

bool finite(Vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

}  // namespace

const std::vector<std::string>& mesh_read_formats() {
  static const std::vector<std::string> f = {"obj", "off", "ply", "stl", "gltf", "glb", "fbx", "dae", "x", "3ds"};
  return f;
}

void validate_mesh(const Mesh& m, const std::string& file) {
  if (m.triangles.empty() || m.positions.empty()) fail_input(file, "empty mesh: no triangles");
  const size_t n = m.positions.size();
  for (size_t i = 0; i < n; ++i)
    if (!finite(m.positions[i])) fail_input(file, "vertex " + std::to_string(i) + ": non-finite coordinate");
  if (!m.normals.empty() && m.normals.size() != n)
    fail_input(file, std::to_string(m.normals.size()) + " normals for " + std::to_string(n) + " vertices");
  if (!m.uvs.empty() && m.uvs.size() != n)
    fail_input(file, std::to_string(m.uvs.size()) + " uvs for " + std::to_string(n) + " vertices");
  for (size_t i = 0; i < m.normals.size(); ++i)
    if (!finite(m.normals[i])) fail_input(file, "vertex " + std::to_string(i) + ": non-finite normal");
  for (size_t i = 0; i < m.uvs.size(); ++i)
    if (!std::isfinite(m.uvs[i].x) || !std::isfinite(m.uvs[i].y))
      fail_input(file, "vertex " + std::to_string(i) + ": non-finite uv");
  for (size_t t = 0; t < m.triangles.size(); ++t)
    for (uint32_t v : m.triangles[t])
      if (v >= n)
        fail_input(file, "triangle " + std::to_string(t) + ": index " + std::to_string(v) +
                             " out of range (mesh has " + std::to_string(n) + " vertices)");
  if (m.materials.empty()) fail_input(file, "mesh has no material");
  if (m.tri_material.size() != m.triangles.size())
    fail_input(file, std::to_string(m.tri_material.size()) + " triangle materials for " +
                         std::to_string(m.triangles.size()) + " triangles");
  for (size_t t = 0; t < m.tri_material.size(); ++t)
    if (m.tri_material[t] < 0 || static_cast<size_t>(m.tri_material[t]) >= m.materials.size())
      fail_input(file, "triangle " + std::to_string(t) + ": material " + std::to_string(m.tri_material[t]) +
                           " out of range (" + std::to_string(m.materials.size()) + " materials)");
}

namespace {

// read_mesh_parts, from `given` bytes or (null) the file.
std::vector<NamedMesh> read_parts(const std::string& path, const std::string_view* given) {
  const std::string shown = display_name(path);
  // stdin has no extension: it is read as OBJ, the one text format.
  const std::string ext = path == "-" ? std::string("obj") : extension_lower(path);
  bool known = false;
  for (const auto& f : mesh_read_formats()) known = known || f == ext;
  if (!known) {
    std::string list;
    for (const auto& f : mesh_read_formats()) list += (list.empty() ? "." : " .") + f;
    fail_input(shown, ext.empty() ? std::string("unknown mesh format (no extension; known: ") + list + ")"
                                  : "unknown mesh format '." + ext + "' (known: " + list + ")");
  }
  // Read first (also for OpenMesh and Assimp): the plain "cannot open"
  // message, and no module load for a missing file.
  std::optional<MappedFile> file;
  if (!given) file.emplace(path);
  const std::string_view bytes = given ? *given : file->bytes();
  // OBJ is parsed where the bytes are; the other readers take a copy.
  std::vector<NamedMesh> parts;
  if (ext == "obj") {
    parts = detail::read_obj(shown, bytes);
  } else if (ext == "gltf" || ext == "glb") {
    parts = detail::read_gltf(path, std::string(bytes), ext == "glb");
  } else if (ext == "off" || ext == "ply" || ext == "stl") {
    parts = detail::read_openmesh(path, std::string(bytes));
  } else {
    parts = detail::read_assimp(path, std::string(bytes));
  }
  if (parts.empty()) fail_input(shown, "empty mesh: no triangles");
  for (auto& p : parts) {
    for (Material& mat : p.mesh.materials)
      for (double c : mat.base_color)
        if (!std::isfinite(c)) fail_input(shown, "material " + mat.name + ": non-finite colour");
    validate_mesh(p.mesh, shown);
  }
  return parts;
}

}  // namespace

std::vector<NamedMesh> read_mesh_parts(const std::string& path) { return read_parts(path, nullptr); }
std::vector<NamedMesh> read_mesh_parts(const std::string& path, std::string_view bytes) {
  return read_parts(path, &bytes);
}

Mesh merge_parts(const std::vector<NamedMesh>& parts) {
  Mesh out;
  bool uvs = false, normals = !parts.empty();
  for (const auto& p : parts) {
    uvs = uvs || p.mesh.has_uvs();
    normals = normals && p.mesh.has_normals();
  }
  std::map<std::tuple<std::string, std::array<double, 4>, std::string>, int> mat_index;
  for (const auto& p : parts) {
    const Mesh& m = p.mesh;
    uint32_t base = static_cast<uint32_t>(out.positions.size());
    for (const Vec3& v : m.positions) out.positions.push_back(v + p.translation);
    if (uvs)
      for (size_t i = 0; i < m.positions.size(); ++i) out.uvs.push_back(m.has_uvs() ? m.uvs[i] : Vec2{});
    if (normals) out.normals.insert(out.normals.end(), m.normals.begin(), m.normals.end());
    std::vector<int> remap(m.materials.size());
    for (size_t i = 0; i < m.materials.size(); ++i) {
      const Material& mat = m.materials[i];
      auto key = std::make_tuple(mat.name, mat.base_color, mat.base_color_texture);
      auto it = mat_index.find(key);
      if (it == mat_index.end()) {
        it = mat_index.emplace(key, static_cast<int>(out.materials.size())).first;
        out.materials.push_back(mat);
      }
      remap[i] = it->second;
    }
    for (size_t t = 0; t < m.triangles.size(); ++t) {
      const auto& tri = m.triangles[t];
      out.triangles.push_back({tri[0] + base, tri[1] + base, tri[2] + base});
      int mi = t < m.tri_material.size() ? m.tri_material[t] : -1;
      if (mi >= 0 && static_cast<size_t>(mi) < remap.size()) {
        out.tri_material.push_back(remap[static_cast<size_t>(mi)]);
      } else {
        out.tri_material.push_back(-1);  // fixed below: parts written without materials
      }
    }
  }
  bool any_missing = false;
  for (int mi : out.tri_material) any_missing = any_missing || mi < 0;
  if (any_missing) {
    int def = static_cast<int>(out.materials.size());
    out.materials.push_back(Material{});
    for (int& mi : out.tri_material)
      if (mi < 0) mi = def;
  }
  return out;
}

Mesh read_mesh(const std::string& path) { return merge_parts(read_mesh_parts(path)); }
Mesh read_mesh(const std::string& path, std::string_view bytes) { return merge_parts(read_mesh_parts(path, bytes)); }

void write_meshes(const std::string& path, const std::vector<NamedMesh>& parts,
                  const std::vector<std::string>& header_comments) {
  write_meshes(path, parts, MeshWriteOptions{header_comments, {}});
}

void write_meshes(const std::string& path, const std::vector<NamedMesh>& parts, const MeshWriteOptions& options) {
  const std::string ext = extension_lower(path);
  if (ext != "obj" && ext != "gltf" && ext != "glb" && path != "-")
    fail_usage(path + ": cannot write meshes as '." + ext + "' (use .obj, .gltf or .glb)");
  if (parts.empty()) fail_input(display_name(path), "nothing to write: no mesh parts");
  for (const auto& p : parts) {
    const Mesh& m = p.mesh;
    const std::string what = "part '" + p.name + "'";
    if (m.triangles.empty()) fail_input(display_name(path), what + ": no triangles to write");
    if (!m.normals.empty() && m.normals.size() != m.positions.size())
      fail_input(display_name(path), what + ": normals and positions differ in count");
    if (!m.uvs.empty() && m.uvs.size() != m.positions.size())
      fail_input(display_name(path), what + ": uvs and positions differ in count");
    if (!m.tri_material.empty() && m.tri_material.size() != m.triangles.size())
      fail_input(display_name(path), what + ": tri_material and triangles differ in count");
    for (int mi : m.tri_material)
      if (mi < 0 || static_cast<size_t>(mi) >= m.materials.size())
        fail_input(display_name(path), what + ": material index out of range");
    for (const auto& t : m.triangles)
      for (uint32_t v : t)
        if (v >= m.positions.size()) fail_input(display_name(path), what + ": triangle index out of range");
    for (const Vec3& v : m.positions)
      if (!finite(v + p.translation)) fail_input(display_name(path), what + ": non-finite coordinate");
  }
  // The texture copies this write makes are its outputs too: gone again if
  // it fails, and told to a caller that may remove its outputs later.
  std::vector<std::string> created;
  MeshWriteOptions opts = options;
  opts.created = &created;
  try {
    if (ext == "gltf" || ext == "glb") {
      detail::write_gltf(path, parts, opts, ext == "glb");
    } else {
      detail::write_obj(path, parts, opts);  // "-" writes OBJ to stdout
    }
  } catch (...) {
    std::error_code ec;
    for (const std::string& f : created) std::filesystem::remove(f, ec);
    throw;
  }
  if (options.created) options.created->insert(options.created->end(), created.begin(), created.end());
}

}  // namespace crackkit
