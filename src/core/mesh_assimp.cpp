// Mesh formats read through Assimp (FBX, COLLADA, DirectX .x, 3DS): the core
// side of the Assimp module (src/assimp/, libcrackkit_assimp.so), loaded with
// dlopen() on the first such file so that no tool links Assimp (its ~200
// importers would cost every start). The module flattens the node tree into
// parts with world transforms applied; here they become crackkit meshes.
#include <dlfcn.h>

#include <filesystem>
#include <map>
#include <memory>
#include <mutex>

#include "crackkit/assimp_module.h"
#include "crackkit/error.hpp"
#include "crackkit/files.hpp"
#include "crackkit/module.hpp"
#include "mesh_detail.hpp"

#ifdef CRACKKIT_ASSIMP_LINKED
// Sanitized builds link the module (src/CMakeLists.txt): this reference keeps
// it (and Assimp) loaded from the start; assimp_module() still dlopen()s it.
extern "C" {
__attribute__((used)) int (*const crackkit_assimp_linked)(void) = &crackkit_assimp_abi;
}
#endif

namespace crackkit::detail {

namespace {

struct AssimpModule {
  decltype(&crackkit_assimp_read) read = nullptr;
  decltype(&crackkit_assimp_free) free = nullptr;
  std::string error;  // why it could not be loaded ("" when loaded)
};

const AssimpModule& assimp_module() {
  static AssimpModule m;
  static std::once_flag once;
  std::call_once(once, [] {
    open_module("libcrackkit_assimp.so", "CRACKKIT_ASSIMP_MODULE", "Assimp", [](void* h) {
      auto abi = reinterpret_cast<decltype(&crackkit_assimp_abi)>(::dlsym(h, "crackkit_assimp_abi"));
      m.read = reinterpret_cast<decltype(m.read)>(::dlsym(h, "crackkit_assimp_read"));
      m.free = reinterpret_cast<decltype(m.free)>(::dlsym(h, "crackkit_assimp_free"));
      if (abi && abi() == CRACKKIT_ASSIMP_ABI && m.read && m.free) return true;
      m.read = nullptr;
      return false;
    }, m.error);
  });
  return m;
}

UvWrap wrap_of(int w) {
  return w == CRACKKIT_ASSIMP_MIRRORED_REPEAT ? UvWrap::MirroredRepeat
         : w == CRACKKIT_ASSIMP_CLAMP         ? UvWrap::ClampToEdge
                                              : UvWrap::Repeat;
}

}  // namespace

std::vector<NamedMesh> read_assimp(const std::string& path, const std::string& bytes) {
  const std::string shown = display_name(path);
  const std::string ext = extension_lower(path);
  const AssimpModule& mod = assimp_module();
  if (!mod.read)
    fail_input(shown, "reading ." + ext + " needs crackkit's Assimp module, which cannot be loaded (" + mod.error +
                          "; set CRACKKIT_ASSIMP_MODULE to its path)");
  crackkit_assimp_scene s;
  char err[512] = "";
  if (mod.read(path.c_str(), bytes.data(), bytes.size(), &s, err, sizeof err) != CRACKKIT_ASSIMP_OK) {
    std::string e = err;
    for (char& c : e)
      if (c == '\n' || c == '\r') c = ' ';  // one line
    while (!e.empty() && e.back() == ' ') e.pop_back();
    fail_input(shown, "not a readable " + ext + " file (Assimp: " + e + ")");
  }
  std::unique_ptr<crackkit_assimp_scene, decltype(mod.free)> owned(&s, mod.free);

  std::vector<Material> materials;
  // One TextureImage per distinct embedded image, shared by its materials.
  std::map<std::string, std::shared_ptr<const TextureImage>> images;
  const std::string stem = path == "-" ? std::string("stdin") : std::filesystem::path(path).stem().string();
  for (size_t i = 0; i < s.nmaterials; ++i) {
    const crackkit_assimp_material& a = s.materials[i];
    Material m;  // Assimp's invented default material (name "") stays crackkit's default
    if (*a.name) {
      m.name = a.name;
      for (int c = 0; c < 4; ++c) m.base_color[c] = a.base_color[c];
      m.base_color_texture = a.texture;
      std::string mime;
      if (a.image_size > 0) {
        std::string image(reinterpret_cast<const char*>(a.image), a.image_size);
        mime = image_mime(image);
        // An embedded PNG or JPEG travels with the material (written into a
        // GLB, beside a .gltf or .obj); another format keeps only the colour.
        if (!mime.empty()) {
          auto& shared = images[image];
          if (!shared) shared = std::make_shared<const TextureImage>(TextureImage{mime, std::move(image)});
          m.base_color_image = shared;
        }
      }
      if (m.base_color_image) {
        // Named as the file names it, else "<input stem>_image<N>.png|jpg".
        std::string name = m.base_color_texture;
        if (name.empty() || name[0] == '*')
          name = stem + "_image" + (name.empty() ? std::to_string(i) : name.substr(1)) +
                 (mime == "image/jpeg" ? ".jpg" : ".png");
        m.base_color_texture = std::filesystem::path(name).filename().string();
      } else if (!m.base_color_texture.empty() && m.base_color_texture[0] == '*') {
        m.base_color_texture.clear();  // embedded in a form not kept: the colour stays
      } else if (!m.base_color_texture.empty()) {
        const std::filesystem::path dir = path == "-" ? std::filesystem::path(".") : std::filesystem::path(path).parent_path();
        m.base_color_texture_file = (dir / m.base_color_texture).lexically_normal().string();
      }
      m.wrap_u = wrap_of(a.wrap_u);
      m.wrap_v = wrap_of(a.wrap_v);
    }
    materials.push_back(m);
  }
  if (materials.empty()) materials.push_back(Material{});

  std::vector<NamedMesh> parts;
  for (size_t k = 0; k < s.nparts; ++k) {
    const crackkit_assimp_part& p = s.parts[k];
    NamedMesh nm;
    nm.name = p.name;
    Mesh& m = nm.mesh;
    for (size_t i = 0; i < p.nvertices; ++i) {
      m.positions.push_back({p.positions[3 * i], p.positions[3 * i + 1], p.positions[3 * i + 2]});
      if (p.normals) m.normals.push_back({p.normals[3 * i], p.normals[3 * i + 1], p.normals[3 * i + 2]});
      // Assimp's UVs are v-up (OpenGL, as OBJ's vt); crackkit's follow glTF.
      if (p.uvs) m.uvs.push_back({p.uvs[2 * i], 1.0 - p.uvs[2 * i + 1]});
    }
    // A part holds the materials it uses, in order of first use (as glTF parts).
    std::map<int, int> local;
    for (size_t t = 0; t < p.ntriangles; ++t) {
      m.triangles.push_back({p.triangles[3 * t], p.triangles[3 * t + 1], p.triangles[3 * t + 2]});
      const int g = p.tri_material[t];
      if (g < 0 || static_cast<size_t>(g) >= materials.size())
        fail_input(shown, "material index " + std::to_string(g) + " out of range");
      auto [it, fresh] = local.emplace(g, static_cast<int>(m.materials.size()));
      if (fresh) m.materials.push_back(materials[static_cast<size_t>(g)]);
      m.tri_material.push_back(it->second);
    }
    parts.push_back(std::move(nm));
  }
  return parts;
}

}  // namespace crackkit::detail
