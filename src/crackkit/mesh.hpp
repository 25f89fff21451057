// Triangle meshes as the toolchain passes them around, and their file IO.
// Readers: OBJ/OFF/PLY/STL through OpenMesh, glTF/GLB through tinygltf (all
// triangle primitives of the default scene, node transforms applied).
// Writers: OBJ (+ .mtl) and glTF/GLB.
#pragma once
#include <algorithm>
#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "crackkit/json.hpp"
#include "crackkit/vec.hpp"

namespace crackkit {

// How a texture coordinate outside [0, 1] samples the texture: glTF's
// sampler wrapS / wrapT (10497, 33648, 33071); what other formats say, else
// repeat (their common default).
enum class UvWrap { Repeat, MirroredRepeat, ClampToEdge };

// An image file's bytes as a material carries them (encoded, never decoded).
struct TextureImage {
  std::string mime_type;  // "image/png", "image/jpeg", ... ("" = unknown)
  std::string bytes;      // the encoded file
};

struct Material {
  std::string name = "default";
  std::array<double, 4> base_color{0.8, 0.8, 0.8, 1.0};  // linear RGBA
  std::string base_color_texture;                         // path/URI, may be empty
  UvWrap wrap_u = UvWrap::Repeat, wrap_v = UvWrap::Repeat;  // the base colour texture's sampler
  // Where the writers get the base colour texture's image (docs/formats.md,
  // "Textures in mesh outputs"). An image the input embedded (a GLB
  // bufferView, a data: URI) is carried here, its bytes shared by every copy
  // of the material; base_color_texture is then a file name for it (the
  // glTF image's name, else "<input stem>_image<N>.png|jpg").
  std::shared_ptr<const TextureImage> base_color_image{};
  // Otherwise the file base_color_texture names, as the reader resolved it
  // against the input's folder (a path as this process sees it). Both empty
  // (a material made in code): base_color_texture is looked for relative to
  // the output's folder.
  std::string base_color_texture_file{};
};

// A UV as the texture sees it: each coordinate folded into [0, 1] by its wrap.
Vec2 wrap_uv(Vec2 uv, UvWrap wrap_u, UvWrap wrap_v);

// Indexed triangles with per-vertex attributes (vertices are split where
// attributes differ, as glTF does). normals/uvs are either empty or the same
// size as positions. tri_material[i] indexes materials; materials is never
// empty once a reader returns. Triangles are counter-clockwise seen from
// outside. UVs follow glTF: (0,0) is the image's top-left corner, v grows
// downward (row = v * height); the OBJ reader/writer convert from/to OBJ's
// v-up "vt" (v_obj = 1 - v). Writers accept empty tri_material/materials
// (no material written).
struct Mesh {
  std::vector<Vec3> positions;
  std::vector<Vec3> normals;
  std::vector<Vec2> uvs;
  std::vector<std::array<uint32_t, 3>> triangles;
  std::vector<int> tri_material;
  std::vector<Material> materials;

  bool has_normals() const { return !normals.empty(); }
  bool has_uvs() const { return !uvs.empty(); }
};

// One named part of a multi-object file (OBJ "o name", glTF node).
struct NamedMesh {
  std::string name;
  Mesh mesh;
  Json extras = Json::object();  // written into glTF node extras
  Vec3 translation;              // glTF node translation (mesh is relative to it)
  std::array<double, 4> rotation{0, 0, 0, 1};  // glTF node rotation (x, y, z, w), applied before the translation
};

// Reads any supported format, chosen by extension. Throws Error(BadInput)
// naming the file: unreadable, unknown extension, empty mesh, no triangle
// primitives, index out of range, non-finite coordinates.
Mesh read_mesh(const std::string& path);
Mesh read_mesh(const std::string& path, std::string_view bytes);  // the bytes read already

// The parts of a file in file order: OBJ "o" objects (an unnamed first part
// for faces before any "o"), glTF nodes that hold a mesh (named after the
// node, else the mesh), one unnamed part for OFF/PLY/STL. Positions are in
// file/world space (node transforms applied, translation left at zero);
// glTF node extras are kept. Each part is validated as read_mesh's result.
std::vector<NamedMesh> read_mesh_parts(const std::string& path);
// The same, from the file's bytes read already (`path` names it and gives
// the format; a caller that hashes the input reads it once).
std::vector<NamedMesh> read_mesh_parts(const std::string& path, std::string_view bytes);

// All parts as one mesh (positions + translation), materials merged by
// identical (name, colour, texture). Triangle order = part order.
Mesh merge_parts(const std::vector<NamedMesh>& parts);

// The file extensions read_mesh understands, lower case, without dot.
const std::vector<std::string>& mesh_read_formats();

// Checks the invariants above; throws Error(BadInput, file, what).
void validate_mesh(const Mesh& m, const std::string& file);

// Writes one or several named meshes. Format by extension: .obj (+ .mtl
// beside it when there are materials), .gltf (embedded buffer), .glb.
// Atomic (files.hpp); deterministic bytes. `header_comments` go into OBJ "#"
// lines and glTF asset.extras.
//
// Textures (docs/formats.md, "Textures in mesh outputs"): a GLB embeds each
// material's base colour image (PNG or JPEG) in a bufferView; a .gltf and an
// OBJ's .mtl reference it relative to the output, copied into the output's
// folder unless it is already in that folder or below it (an existing file
// of the same name with other bytes is never overwritten: the copy takes the
// name "<stem>-2.<ext>", ..., with a warning). A texture that cannot be read
// (or, for glTF, is neither PNG nor JPEG) is a warning and the material is
// written without it, its colour kept. A non-repeat wrap becomes a glTF
// sampler.
void write_meshes(const std::string& path, const std::vector<NamedMesh>& parts,
                  const std::vector<std::string>& header_comments = {});

struct MeshWriteOptions {
  std::vector<std::string> header_comments;
  // Receives each warning (one line, no "warning:" prefix); null: they go to
  // stderr as "warning: ..." lines.
  std::function<void(const std::string&)> warn;
  // When set, receives the paths of the files the write created beside the
  // output (texture copies), so that a caller whose later step fails can
  // remove them with its output. (A failed write removes them itself.)
  std::vector<std::string>* created = nullptr;
  // glTF: the scene's extras (e.g. crackview's ground_y); ignored by OBJ.
  Json scene_extras = Json::object();
};
void write_meshes(const std::string& path, const std::vector<NamedMesh>& parts, const MeshWriteOptions& options);

// Geometry measures used by tests and tools (double precision).
double signed_volume(const Mesh& m);
double surface_area(const Mesh& m);
struct Bounds {
  Vec3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  bool empty() const { return lo.x > hi.x; }
  void add(Vec3 p) {
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], p[k]), hi[k] = std::max(hi[k], p[k]);
  }
};
Bounds bounds(const Mesh& m);

// Closed, consistently oriented 2-manifold after welding coincident positions
// (attribute seams do not count as boundary): every undirected edge is used
// by exactly two triangles, once in each direction, and no triangle is
// degenerate after welding (two corners at one position).
bool is_closed_manifold(const Mesh& m);

// The same check with the counts, for messages and tests.
struct ManifoldReport {
  size_t welded_vertices = 0;
  size_t edges = 0;                // undirected, after welding
  size_t boundary_edges = 0;       // used once
  size_t nonmanifold_edges = 0;    // used three or more times
  size_t misoriented_edges = 0;    // used twice in the same direction
  size_t degenerate_triangles = 0; // two corners welded together
  bool closed_manifold() const {
    return boundary_edges == 0 && nonmanifold_edges == 0 && misoriented_edges == 0 && degenerate_triangles == 0 &&
           edges > 0;
  }
  std::string summary() const;  // "12 edges, 0 boundary, ..." for messages
};
ManifoldReport check_manifold(const Mesh& m);

// Euler characteristic V - E + F of the welded mesh (2 - 2*genus for one
// closed orientable component).
long euler_characteristic(const Mesh& m);

}  // namespace crackkit
