// Private to src/core/mesh_*.cpp: the per-format readers/writers and the
// helpers they share. Public API: crackkit/mesh.hpp.
#pragma once
#include <charconv>
#include <map>
#include <unordered_map>
#include <string>
#include <string_view>
#include <tuple>
#include <vector>

#include "crackkit/mesh.hpp"

namespace crackkit::detail {

// Readers return the file's parts in file order (OBJ "o", glTF nodes with a
// mesh; one unnamed part for OFF/PLY/STL). Positions are final (transforms
// applied); the caller validates.
// OBJ is read in chunks of about chunk_bytes over threads (the result is the
// same for any chunking; the tests force small chunks).
std::vector<NamedMesh> read_obj(const std::string& path, std::string_view bytes, size_t chunk_bytes = size_t{1} << 20);
std::vector<NamedMesh> read_openmesh(const std::string& path, const std::string& bytes);  // off, ply, stl
std::vector<NamedMesh> read_gltf(const std::string& path, const std::string& bytes, bool binary);
std::vector<NamedMesh> read_assimp(const std::string& path, const std::string& bytes);  // fbx, dae, x, 3ds

void write_obj(const std::string& path, const std::vector<NamedMesh>& parts, const MeshWriteOptions& options);
void write_gltf(const std::string& path, const std::vector<NamedMesh>& parts, const MeshWriteOptions& options,
                bool binary);

// Textures on their way into an output (mesh_texture.cpp): where each
// material's base colour image comes from, what the output holds of it, and
// the copies written beside the output (docs/formats.md, "Textures in mesh
// outputs"). One per write; each texture is resolved, warned about and
// copied once.
class OutputTextures {
 public:
  // gltf: only PNG and JPEG images can be carried (a warning drops others).
  OutputTextures(const std::string& output_path, const MeshWriteOptions& options, bool gltf);
  // GLB: the image to embed, null when the material has none or it cannot
  // be carried (warned). The same source gives the same pointer.
  std::shared_ptr<const TextureImage> embed(const Material& m);
  // .gltf (a URI, percent-encoded) or .mtl (a path): the reference relative
  // to the output, copying the image into the output's folder when it is not
  // already in it; "" when there is none (warned).
  std::string reference(const Material& m);

 private:
  struct Source {
    std::shared_ptr<const TextureImage> image;  // null: not readable (warned)
    std::string file;                           // "" for an embedded image
    bool converted = false;                     // decoded and written as PNG (glTF cannot carry its format)
  };
  const Source& source(const Material& m);
  std::string place_copy(const std::string& name, const TextureImage& image, const std::string& from);
  void warn(const std::string& msg) const;
  std::string out_dir_;
  const MeshWriteOptions& options_;
  bool gltf_;
  std::map<std::string, Source> sources_;
  std::map<std::string, std::string> references_;
};

// "image/png" or "image/jpeg" by the bytes' signature, else "".
std::string image_mime(const std::string& bytes);
// RFC 3986 percent-decoding (what glTF URIs use); malformed escapes kept.
std::string percent_decode(const std::string& uri);

// Shortest round-trip decimal of a double ("-0" written as "0").
inline std::string fmt_double(double v) {
  if (v == 0) v = 0;  // folds -0.0
  char buf[32];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

// Builds one Mesh from corners that index shared attribute pools (OBJ style):
// a vertex is emitted once per distinct (position, uv, normal) index triple,
// in order of first use, so the output is deterministic.
class CornerMesh {
 public:
  // Pools the corners index (owned by the caller, must outlive add()).
  CornerMesh(const std::vector<Vec3>* pos, const std::vector<Vec2>* uv, const std::vector<Vec3>* nrm)
      : pos_(pos), uv_(uv), nrm_(nrm) {}
  struct Corner {
    long p = -1, t = -1, n = -1;  // 0-based pool indices, -1 = absent
  };
  void add_triangle(const Corner& a, const Corner& b, const Corner& c, int material);
  bool empty() const { return tris_.empty(); }
  // any_uv: some corner had a UV (missing ones become (0,0));
  // normals are kept only when every corner had one.
  Mesh build(std::vector<Material> materials) const;

 private:
  uint32_t vertex(const Corner& c);
  const std::vector<Vec3>* pos_;
  const std::vector<Vec2>* uv_;
  const std::vector<Vec3>* nrm_;
  struct CornerHash {
    size_t operator()(const std::tuple<long, long, long>& k) const {
      uint64_t h = static_cast<uint64_t>(std::get<0>(k)) * 0x9E3779B97F4A7C15ULL;
      h = (h ^ (h >> 29) ^ static_cast<uint64_t>(std::get<1>(k))) * 0xBF58476D1CE4E5B9ULL;
      h = (h ^ (h >> 32) ^ static_cast<uint64_t>(std::get<2>(k))) * 0x94D049BB133111EBULL;
      return static_cast<size_t>(h ^ (h >> 31));
    }
  };
  // Hashed: a corner per face vertex, hundreds of thousands per mesh; the
  // vertices are still numbered in order of first use.
  std::unordered_map<std::tuple<long, long, long>, uint32_t, CornerHash> index_;
  std::vector<Corner> verts_;
  std::vector<std::array<uint32_t, 3>> tris_;
  std::vector<int> mats_;
  bool any_uv_ = false, all_n_ = true;
};

}  // namespace crackkit::detail
