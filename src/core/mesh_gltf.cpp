// glTF 2.0 (.gltf with embedded or external buffers, .glb) through tinygltf.
//
// Reading: every triangle primitive (TRIANGLES, TRIANGLE_STRIP, TRIANGLE_FAN)
// of the default scene (or of every root node when the file has no scene),
// node transforms applied, normals by the inverse-transpose, winding flipped
// under mirroring transforms; TEXCOORD_0, NORMAL and the material of each
// primitive kept. Accessors are bounds-checked here (tinygltf does not check
// accessor ranges against their buffer views). Base colour images are not
// decoded: an external one is named by its URI (and the file it resolves to
// from the file's folder), an embedded one (bufferView, data: URI) is kept
// as its bytes in Material::base_color_image; the sampler's wrap is kept.
//
// Writing: docs/format-mesh.md. One buffer; one bufferView per accessor
// (tightly packed, so no byteStride); POSITION with min/max; UNSIGNED_INT
// indices; one node per part with translation and extras; textures as
// mesh.hpp's write_meshes says (GLB: image bufferViews after the geometry's,
// .gltf: URIs relative to the output; a sampler only for a non-repeat wrap);
// byte-stable JSON
// (tinygltf serialises through nlohmann::json, whose objects keep sorted keys).
#include <tiny_gltf.h>  // TinyGLTF::TinyGLTF is a shared library: no TINYGLTF_IMPLEMENTATION

#include <cmath>
#include <cstring>
#include <filesystem>
#include <functional>
#include <map>
#include <set>
#include <sstream>

#include "crackkit/error.hpp"
#include "crackkit/files.hpp"
#include "crackkit/version.hpp"
#include "mesh_detail.hpp"

namespace fs = std::filesystem;

namespace crackkit::detail {

namespace {

// Images are not decoded. A data: URI's bytes (tinygltf decodes the base64
// and hands them here) are kept by image index; bufferView images are read
// from the model afterwards (bounds-checked there); external files are left
// where they are (the material names the file).
bool keep_image(tinygltf::Image* image, const int index, std::string*, std::string*, int, int,
                const unsigned char* bytes, int size, void* user) {
  if (image->bufferView < 0 && image->uri.empty() && bytes && size > 0)
    (*static_cast<std::map<int, std::string>*>(user))[index] = std::string(reinterpret_cast<const char*>(bytes),
                                                                          static_cast<size_t>(size));
  return true;
}

Json to_json(const tinygltf::Value& v) {
  if (v.IsBool()) return v.Get<bool>();
  if (v.IsInt()) return v.Get<int>();
  if (v.IsReal()) return v.Get<double>();
  if (v.IsString()) return v.Get<std::string>();
  if (v.IsArray()) {
    Json a = Json::array();
    for (size_t i = 0; i < v.ArrayLen(); ++i) a.push_back(to_json(v.Get(static_cast<int>(i))));
    return a;
  }
  if (v.IsObject()) {
    Json o = Json::object();
    for (const auto& k : v.Keys()) o[k] = to_json(v.Get(k));
    return o;
  }
  return nullptr;
}

tinygltf::Value to_value(const Json& j) {
  if (j.is_boolean()) return tinygltf::Value(j.get<bool>());
  if (j.is_number_integer()) {
    long long i = j.get<long long>();
    if (i >= INT32_MIN && i <= INT32_MAX) return tinygltf::Value(static_cast<int>(i));
    return tinygltf::Value(static_cast<double>(i));
  }
  if (j.is_number()) return tinygltf::Value(j.get<double>());
  if (j.is_string()) return tinygltf::Value(j.get<std::string>());
  if (j.is_array()) {
    tinygltf::Value::Array a;
    for (const auto& e : j) a.push_back(to_value(e));
    return tinygltf::Value(std::move(a));
  }
  if (j.is_object()) {
    tinygltf::Value::Object o;
    for (auto it = j.begin(); it != j.end(); ++it) o[it.key()] = to_value(it.value());
    return tinygltf::Value(std::move(o));
  }
  return tinygltf::Value();
}

// Column-major 4x4, as glTF stores node.matrix.
using Mat4 = std::array<double, 16>;
Mat4 identity() { return {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}; }
Mat4 mul(const Mat4& a, const Mat4& b) {
  Mat4 r{};
  for (int c = 0; c < 4; ++c)
    for (int rr = 0; rr < 4; ++rr) {
      double s = 0;
      for (int k = 0; k < 4; ++k) s += a[k * 4 + rr] * b[c * 4 + k];
      r[c * 4 + rr] = s;
    }
  return r;
}
Mat4 node_matrix(const tinygltf::Node& n) {
  if (n.matrix.size() == 16) {
    Mat4 m;
    for (int i = 0; i < 16; ++i) m[i] = n.matrix[i];
    return m;
  }
  Mat4 t = identity(), r = identity(), s = identity();
  if (n.translation.size() == 3) {
    t[12] = n.translation[0];
    t[13] = n.translation[1];
    t[14] = n.translation[2];
  }
  if (n.rotation.size() == 4) {
    double x = n.rotation[0], y = n.rotation[1], z = n.rotation[2], w = n.rotation[3];
    r = {1 - 2 * (y * y + z * z), 2 * (x * y + z * w), 2 * (x * z - y * w), 0,
         2 * (x * y - z * w), 1 - 2 * (x * x + z * z), 2 * (y * z + x * w), 0,
         2 * (x * z + y * w), 2 * (y * z - x * w), 1 - 2 * (x * x + y * y), 0,
         0, 0, 0, 1};
  }
  if (n.scale.size() == 3) {
    s[0] = n.scale[0];
    s[5] = n.scale[1];
    s[10] = n.scale[2];
  }
  return mul(t, mul(r, s));
}
Vec3 apply_point(const Mat4& m, Vec3 p) {
  return {m[0] * p.x + m[4] * p.y + m[8] * p.z + m[12], m[1] * p.x + m[5] * p.y + m[9] * p.z + m[13],
          m[2] * p.x + m[6] * p.y + m[10] * p.z + m[14]};
}
// Inverse-transpose of the upper 3x3 (the cofactor matrix, up to the
// determinant's scale, which normalising removes; its sign is kept).
struct NormalXform {
  std::array<double, 9> c;  // row-major cofactors
  double det;
};
NormalXform normal_xform(const Mat4& m) {
  auto a = [&](int r, int c) { return m[c * 4 + r]; };
  NormalXform n;
  n.c = {a(1, 1) * a(2, 2) - a(1, 2) * a(2, 1), a(1, 2) * a(2, 0) - a(1, 0) * a(2, 2), a(1, 0) * a(2, 1) - a(1, 1) * a(2, 0),
         a(0, 2) * a(2, 1) - a(0, 1) * a(2, 2), a(0, 0) * a(2, 2) - a(0, 2) * a(2, 0), a(0, 1) * a(2, 0) - a(0, 0) * a(2, 1),
         a(0, 1) * a(1, 2) - a(0, 2) * a(1, 1), a(0, 2) * a(1, 0) - a(0, 0) * a(1, 2), a(0, 0) * a(1, 1) - a(0, 1) * a(1, 0)};
  n.det = a(0, 0) * n.c[0] + a(0, 1) * n.c[1] + a(0, 2) * n.c[2];
  return n;
}
Vec3 apply_normal(const NormalXform& x, Vec3 n) {
  // With C the cofactor matrix, (M^-1)^T = C / det.
  Vec3 r{x.c[0] * n.x + x.c[1] * n.y + x.c[2] * n.z, x.c[3] * n.x + x.c[4] * n.y + x.c[5] * n.z,
         x.c[6] * n.x + x.c[7] * n.y + x.c[8] * n.z};
  if (x.det < 0) r = -r;
  return normalized(r);
}

class Reader {
 public:
  Reader(const tinygltf::Model& m, std::string file) : model_(m), file_(std::move(file)) {}

  // Float (or normalised integer) vectors of N components.
  template <int N>
  std::vector<std::array<double, N>> floats(int accessor, const std::string& what, bool allow_normalized) const {
    const auto& acc = access(accessor, what);
    int want = N == 2 ? TINYGLTF_TYPE_VEC2 : TINYGLTF_TYPE_VEC3;
    if (acc.type != want) fail(what + ": accessor " + std::to_string(accessor) + " is not VEC" + std::to_string(N));
    int ct = acc.componentType;
    bool ok = ct == TINYGLTF_COMPONENT_TYPE_FLOAT ||
              (allow_normalized && acc.normalized &&
               (ct == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE || ct == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT));
    if (!ok) fail(what + ": accessor " + std::to_string(accessor) + " has an unsupported component type");
    size_t csize = ct == TINYGLTF_COMPONENT_TYPE_FLOAT ? 4 : (ct == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ? 2 : 1);
    std::vector<std::array<double, N>> out(acc.count);
    if (acc.bufferView < 0) return out;  // all zeros by the spec
    const unsigned char* base;
    size_t stride;
    locate(acc, csize * N, what, base, stride);
    for (size_t i = 0; i < acc.count; ++i) {
      const unsigned char* p = base + i * stride;
      for (int k = 0; k < N; ++k) {
        double v;
        if (csize == 4) {
          float f;
          std::memcpy(&f, p + 4 * k, 4);
          v = f;
        } else if (csize == 2) {
          uint16_t u;
          std::memcpy(&u, p + 2 * k, 2);
          v = u / 65535.0;
        } else {
          v = p[k] / 255.0;
        }
        out[i][k] = v;
      }
    }
    return out;
  }

  std::vector<uint32_t> indices(int accessor, const std::string& what) const {
    const auto& acc = access(accessor, what);
    if (acc.type != TINYGLTF_TYPE_SCALAR) fail(what + ": index accessor is not SCALAR");
    size_t csize;
    switch (acc.componentType) {
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: csize = 1; break;
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: csize = 2; break;
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: csize = 4; break;
      default: fail(what + ": index accessor has an unsupported component type");
    }
    std::vector<uint32_t> out(acc.count, 0);
    if (acc.bufferView < 0) return out;
    const unsigned char* base;
    size_t stride;
    locate(acc, csize, what, base, stride);
    for (size_t i = 0; i < acc.count; ++i) {
      const unsigned char* p = base + i * stride;
      if (csize == 1) out[i] = p[0];
      else if (csize == 2) {
        uint16_t u;
        std::memcpy(&u, p, 2);
        out[i] = u;
      } else {
        std::memcpy(&out[i], p, 4);
      }
    }
    return out;
  }

  [[noreturn]] void fail(const std::string& what) const { fail_input(file_, what); }

 private:
  const tinygltf::Accessor& access(int i, const std::string& what) const {
    if (i < 0 || static_cast<size_t>(i) >= model_.accessors.size())
      fail(what + ": accessor " + std::to_string(i) + " does not exist");
    const auto& acc = model_.accessors[static_cast<size_t>(i)];
    if (acc.sparse.isSparse) fail(what + ": sparse accessors are not supported");
    return acc;
  }
  void locate(const tinygltf::Accessor& acc, size_t elem, const std::string& what, const unsigned char*& base,
              size_t& stride) const {
    if (static_cast<size_t>(acc.bufferView) >= model_.bufferViews.size())
      fail(what + ": bufferView " + std::to_string(acc.bufferView) + " does not exist");
    const auto& view = model_.bufferViews[static_cast<size_t>(acc.bufferView)];
    if (view.buffer < 0 || static_cast<size_t>(view.buffer) >= model_.buffers.size())
      fail(what + ": buffer " + std::to_string(view.buffer) + " does not exist");
    const auto& buf = model_.buffers[static_cast<size_t>(view.buffer)];
    stride = view.byteStride ? view.byteStride : elem;
    if (stride < elem) fail(what + ": byteStride " + std::to_string(stride) + " is smaller than an element");
    size_t need = acc.count == 0 ? 0 : acc.byteOffset + stride * (acc.count - 1) + elem;
    if (view.byteOffset + view.byteLength > buf.data.size() || need > view.byteLength)
      fail(what + ": accessor reaches past the end of its buffer");
    base = buf.data.data() + view.byteOffset + acc.byteOffset;
  }

  const tinygltf::Model& model_;
  std::string file_;
};

// What read_material needs to give a material its image: the file's folder
// (external URIs), its stem (names for unnamed embedded images), the data:
// URI bytes, and one TextureImage per embedded image (shared by materials).
struct Images {
  std::string base_dir, stem;
  std::map<int, std::string> data_uri;
  std::map<int, std::shared_ptr<const TextureImage>> embedded;
};

// The embedded image `src` (a bufferView or a data: URI), null when it has
// none or its bufferView lies outside its buffer (then the material keeps
// only its colour).
std::shared_ptr<const TextureImage> embedded_image(const tinygltf::Model& model, int src, Images& images) {
  auto it = images.embedded.find(src);
  if (it != images.embedded.end()) return it->second;
  const auto& img = model.images[static_cast<size_t>(src)];
  std::shared_ptr<const TextureImage> out;
  std::string bytes;
  bool have = false;
  if (img.bufferView >= 0) {
    if (static_cast<size_t>(img.bufferView) < model.bufferViews.size()) {
      const auto& view = model.bufferViews[static_cast<size_t>(img.bufferView)];
      if (view.buffer >= 0 && static_cast<size_t>(view.buffer) < model.buffers.size()) {
        const auto& buf = model.buffers[static_cast<size_t>(view.buffer)].data;
        if (view.byteLength > 0 && view.byteOffset <= buf.size() && view.byteLength <= buf.size() - view.byteOffset) {
          bytes.assign(reinterpret_cast<const char*>(buf.data() + view.byteOffset), view.byteLength);
          have = true;
        }
      }
    }
  } else {
    auto d = images.data_uri.find(src);
    if (d != images.data_uri.end()) {
      bytes = d->second;
      have = true;
    }
  }
  if (have) {
    std::string mime = image_mime(bytes);
    if (mime.empty()) mime = img.mimeType;
    out = std::make_shared<const TextureImage>(TextureImage{mime, std::move(bytes)});
  }
  images.embedded.emplace(src, out);
  return out;
}

Material read_material(const tinygltf::Model& model, int index, Images& images) {
  Material m;
  if (index < 0 || static_cast<size_t>(index) >= model.materials.size()) return m;
  const auto& g = model.materials[static_cast<size_t>(index)];
  m.name = g.name.empty() ? "material_" + std::to_string(index) : g.name;
  const auto& f = g.pbrMetallicRoughness.baseColorFactor;
  if (f.size() == 4) m.base_color = {f[0], f[1], f[2], f[3]};
  int tex = g.pbrMetallicRoughness.baseColorTexture.index;
  if (tex >= 0 && static_cast<size_t>(tex) < model.textures.size()) {
    int sampler = model.textures[static_cast<size_t>(tex)].sampler;
    if (sampler >= 0 && static_cast<size_t>(sampler) < model.samplers.size()) {
      auto wrap = [](int mode) {
        return mode == TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE     ? UvWrap::ClampToEdge
               : mode == TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT ? UvWrap::MirroredRepeat
                                                               : UvWrap::Repeat;
      };
      const auto& smp = model.samplers[static_cast<size_t>(sampler)];
      m.wrap_u = wrap(smp.wrapS);
      m.wrap_v = wrap(smp.wrapT);
    }
    int src = model.textures[static_cast<size_t>(tex)].source;
    if (src >= 0 && static_cast<size_t>(src) < model.images.size()) {
      const auto& img = model.images[static_cast<size_t>(src)];
      if (!img.uri.empty() && img.uri.rfind("data:", 0) != 0) {
        m.base_color_texture = img.uri;
        m.base_color_texture_file = (fs::path(images.base_dir) / percent_decode(img.uri)).lexically_normal().string();
      } else if (auto e = embedded_image(model, src, images)) {
        m.base_color_image = e;
        m.base_color_texture =
            !img.name.empty() ? img.name
                              : images.stem + "_image" + std::to_string(src) +
                                    (e->mime_type == "image/jpeg" ? ".jpg" : e->mime_type == "image/png" ? ".png" : "");
      }
    }
  }
  return m;
}

}  // namespace

std::vector<NamedMesh> read_gltf(const std::string& path, const std::string& bytes, bool binary) {
  const std::string file = display_name(path);
  tinygltf::TinyGLTF loader;
  Images images;
  loader.SetImageLoader(keep_image, &images.data_uri);
  tinygltf::Model model;
  std::string err, warn;
  std::string base_dir = path == "-" ? std::string(".") : fs::path(path).parent_path().string();
  if (base_dir.empty()) base_dir = ".";
  images.base_dir = base_dir;
  images.stem = path == "-" ? std::string("stdin") : fs::path(path).stem().string();
  bool ok;
  if (bytes.size() > 0xffffffffu) fail_input(file, "file too large for glTF");
  if (binary) {
    ok = loader.LoadBinaryFromMemory(&model, &err, &warn, reinterpret_cast<const unsigned char*>(bytes.data()),
                                     static_cast<unsigned int>(bytes.size()), base_dir);
  } else {
    ok = loader.LoadASCIIFromString(&model, &err, &warn, bytes.data(), static_cast<unsigned int>(bytes.size()),
                                    base_dir);
  }
  if (!ok) {
    std::string first = err.substr(0, err.find('\n'));
    while (!first.empty() && (first.back() == ' ' || first.back() == '\r')) first.pop_back();
    fail_input(file, std::string("not a readable ") + (binary ? "glb" : "gltf") + " file (tinygltf: " +
                         (first.empty() ? "parse failed" : first) + ")");
  }

  // Compressed geometry would come back as empty or zero accessors: refuse.
  for (const auto& ext : model.extensionsRequired)
    if (ext == "KHR_draco_mesh_compression" || ext == "EXT_meshopt_compression" || ext == "KHR_mesh_quantization")
      fail_input(file, "requires extension " + ext + ", which crackkit does not read (decompress it first)");

  // The nodes to walk: the default scene's, the first scene's, or every root.
  std::vector<int> roots;
  int scene = model.defaultScene >= 0 ? model.defaultScene : (model.scenes.empty() ? -1 : 0);
  if (scene >= 0) {
    if (static_cast<size_t>(scene) >= model.scenes.size()) fail_input(file, "default scene " + std::to_string(scene) + " does not exist");
    roots = model.scenes[static_cast<size_t>(scene)].nodes;
  } else {
    std::set<int> children;
    for (const auto& n : model.nodes)
      for (int c : n.children) children.insert(c);
    for (size_t i = 0; i < model.nodes.size(); ++i)
      if (!children.count(static_cast<int>(i))) roots.push_back(static_cast<int>(i));
  }

  Reader rd(model, file);
  std::vector<NamedMesh> parts;
  size_t non_triangle = 0, primitives = 0;
  std::set<int> on_path;
  std::function<void(int, const Mat4&)> walk = [&](int ni, const Mat4& parent) {
    if (ni < 0 || static_cast<size_t>(ni) >= model.nodes.size()) rd.fail("node " + std::to_string(ni) + " does not exist");
    if (on_path.count(ni)) rd.fail("node " + std::to_string(ni) + " is its own ancestor");
    on_path.insert(ni);
    const auto& node = model.nodes[static_cast<size_t>(ni)];
    Mat4 world = mul(parent, node_matrix(node));
    if (node.mesh >= 0) {
      if (static_cast<size_t>(node.mesh) >= model.meshes.size()) rd.fail("mesh " + std::to_string(node.mesh) + " does not exist");
      const auto& gm = model.meshes[static_cast<size_t>(node.mesh)];
      NormalXform nx = normal_xform(world);
      NamedMesh part;
      part.name = !node.name.empty() ? node.name : (!gm.name.empty() ? gm.name : "node_" + std::to_string(ni));
      part.extras = to_json(node.extras);
      if (!part.extras.is_object()) part.extras = part.extras.is_null() ? Json::object() : Json{{"value", part.extras}};
      Mesh& m = part.mesh;
      std::map<int, int> mat_local;
      // Vertex blocks: primitives that name the same attribute accessors
      // (the usual way to split one vertex set by material) share one block.
      struct Block {
        std::vector<std::array<double, 3>> p, n;
        std::vector<std::array<double, 2>> t;
        uint32_t base = 0;
      };
      struct Tris {
        size_t block;
        std::vector<uint32_t> idx;
        int mat;
      };
      std::vector<Block> blocks;
      std::map<std::tuple<int, int, int>, size_t> block_of;
      std::vector<Tris> tri_lists;
      for (size_t pi = 0; pi < gm.primitives.size(); ++pi) {
        const auto& prim = gm.primitives[pi];
        ++primitives;
        std::string what = "mesh " + std::to_string(node.mesh) + " primitive " + std::to_string(pi);
        if (prim.mode != TINYGLTF_MODE_TRIANGLES && prim.mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
            prim.mode != TINYGLTF_MODE_TRIANGLE_FAN) {
          ++non_triangle;
          continue;
        }
        auto attr = [&](const char* name) {
          auto it = prim.attributes.find(name);
          return it == prim.attributes.end() ? -1 : it->second;
        };
        int pa = attr("POSITION"), na = attr("NORMAL"), ta = attr("TEXCOORD_0");
        if (pa < 0) rd.fail(what + ": no POSITION attribute");
        auto key = std::make_tuple(pa, na, ta);
        auto bit = block_of.find(key);
        if (bit == block_of.end()) {
          Block B;
          B.p = rd.floats<3>(pa, what + " POSITION", false);
          if (na >= 0) B.n = rd.floats<3>(na, what + " NORMAL", false);
          if (ta >= 0) B.t = rd.floats<2>(ta, what + " TEXCOORD_0", true);
          if (!B.n.empty() && B.n.size() != B.p.size()) rd.fail(what + ": NORMAL and POSITION differ in count");
          if (!B.t.empty() && B.t.size() != B.p.size()) rd.fail(what + ": TEXCOORD_0 and POSITION differ in count");
          bit = block_of.emplace(key, blocks.size()).first;
          blocks.push_back(std::move(B));
        }
        const Block& B = blocks[bit->second];
        std::vector<uint32_t> idx;
        if (prim.indices >= 0) {
          idx = rd.indices(prim.indices, what + " indices");
        } else {
          idx.resize(B.p.size());
          for (size_t i = 0; i < idx.size(); ++i) idx[i] = static_cast<uint32_t>(i);
        }
        for (uint32_t i : idx)
          if (i >= B.p.size())
            rd.fail(what + ": index " + std::to_string(i) + " out of range (" + std::to_string(B.p.size()) +
                    " vertices)");
        Tris T{bit->second, {}, 0};
        if (prim.mode == TINYGLTF_MODE_TRIANGLES) {
          if (idx.size() % 3 != 0) rd.fail(what + ": " + std::to_string(idx.size()) + " indices is not a multiple of 3");
          T.idx = std::move(idx);
        } else {
          for (size_t i = 2; i < idx.size(); ++i) {
            uint32_t a, b, c;
            if (prim.mode == TINYGLTF_MODE_TRIANGLE_FAN) {
              a = idx[0], b = idx[i - 1], c = idx[i];
            } else if (i % 2 == 0) {
              a = idx[i - 2], b = idx[i - 1], c = idx[i];
            } else {
              a = idx[i - 1], b = idx[i - 2], c = idx[i];
            }
            if (a == b || b == c || a == c) continue;  // strip restarts / degenerate joins
            T.idx.insert(T.idx.end(), {a, b, c});
          }
        }
        auto [it, fresh] = mat_local.emplace(prim.material, static_cast<int>(m.materials.size()));
        if (fresh) m.materials.push_back(read_material(model, prim.material, images));
        T.mat = it->second;
        tri_lists.push_back(std::move(T));
      }
      bool all_normals = !blocks.empty(), any_uv = false;
      for (const Block& B : blocks) {
        all_normals = all_normals && !B.n.empty();
        any_uv = any_uv || !B.t.empty();
      }
      for (Block& B : blocks) {
        B.base = static_cast<uint32_t>(m.positions.size());
        for (size_t i = 0; i < B.p.size(); ++i) {
          m.positions.push_back(apply_point(world, {B.p[i][0], B.p[i][1], B.p[i][2]}));
          if (all_normals) m.normals.push_back(apply_normal(nx, {B.n[i][0], B.n[i][1], B.n[i][2]}));
          if (any_uv) m.uvs.push_back(B.t.empty() ? Vec2{} : Vec2{B.t[i][0], B.t[i][1]});
        }
      }
      for (const Tris& T : tri_lists) {
        uint32_t base = blocks[T.block].base;
        for (size_t i = 0; i + 2 < T.idx.size(); i += 3) {
          std::array<uint32_t, 3> t{T.idx[i] + base, T.idx[i + 1] + base, T.idx[i + 2] + base};
          if (nx.det < 0) std::swap(t[1], t[2]);  // a mirroring transform turns the winding inside out
          m.triangles.push_back(t);
          m.tri_material.push_back(T.mat);
        }
      }
      if (!m.triangles.empty()) parts.push_back(std::move(part));
    }
    for (int c : node.children) walk(c, world);
    on_path.erase(ni);
  };
  for (int r : roots) walk(r, identity());
  if (parts.empty() && non_triangle > 0 && non_triangle == primitives)
    fail_input(file, "no triangle primitives (only points or lines)");
  return parts;
}

namespace {

size_t append(std::vector<unsigned char>& buf, const void* data, size_t n) {
  while (buf.size() % 4) buf.push_back(0);  // every bufferView starts 4-byte aligned
  size_t off = buf.size();
  const unsigned char* p = static_cast<const unsigned char*>(data);
  buf.insert(buf.end(), p, p + n);
  return off;
}

int add_view(tinygltf::Model& model, std::vector<unsigned char>& buf, const void* data, size_t n, int target) {
  tinygltf::BufferView v;
  v.buffer = 0;
  v.byteOffset = append(buf, data, n);
  v.byteLength = n;
  v.target = target;
  model.bufferViews.push_back(v);
  return static_cast<int>(model.bufferViews.size()) - 1;
}

int add_accessor(tinygltf::Model& model, int view, int component, int type, size_t count,
                 std::vector<double> min = {}, std::vector<double> max = {}) {
  tinygltf::Accessor a;
  a.bufferView = view;
  a.byteOffset = 0;
  a.componentType = component;
  a.type = type;
  a.count = count;
  a.minValues = std::move(min);
  a.maxValues = std::move(max);
  model.accessors.push_back(a);
  return static_cast<int>(model.accessors.size()) - 1;
}

}  // namespace

void write_gltf(const std::string& path, const std::vector<NamedMesh>& parts, const MeshWriteOptions& options,
                bool binary) {
  const auto& header_comments = options.header_comments;
  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = std::string("crackkit ") + kVersion;
  if (!header_comments.empty()) {
    tinygltf::Value::Array lines;
    for (const auto& c : header_comments) lines.emplace_back(c);
    tinygltf::Value::Object o;
    o["comments"] = tinygltf::Value(std::move(lines));
    model.asset.extras = tinygltf::Value(std::move(o));
  }
  std::vector<unsigned char> buf;

  // Textures: a GLB embeds the images (their bufferViews after the
  // geometry's), a .gltf references them relative to itself (mesh_texture.cpp).
  OutputTextures textures(path, options, /*gltf=*/true);
  std::map<std::string, int> image_index;                 // by source (embedded bytes or URI)
  std::vector<std::shared_ptr<const TextureImage>> embedded;  // per image, GLB only
  std::map<std::pair<int, int>, int> sampler_index;        // by (wrapS, wrapT)
  std::map<std::pair<int, int>, int> texture_index;        // by (image, sampler)
  auto gl_wrap = [](UvWrap w) {
    return w == UvWrap::ClampToEdge      ? TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE
           : w == UvWrap::MirroredRepeat ? TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT
                                         : TINYGLTF_TEXTURE_WRAP_REPEAT;
  };
  // The texture index for a material, -1 for none (or one that cannot be carried).
  auto texture_of = [&](const Material& m) {
    if (m.base_color_texture.empty() && !m.base_color_image) return -1;
    std::string key;
    std::shared_ptr<const TextureImage> bytes;
    if (binary) {
      bytes = textures.embed(m);
      if (!bytes) return -1;
      key = "embedded:" + std::to_string(reinterpret_cast<uintptr_t>(bytes.get()));
    } else {
      key = textures.reference(m);
      if (key.empty()) return -1;
    }
    auto im = image_index.find(key);
    if (im == image_index.end()) {
      tinygltf::Image img;
      if (binary) {
        img.mimeType = image_mime(bytes->bytes);
        img.name = fs::path(m.base_color_texture).filename().string();  // read back as the texture's name
        embedded.push_back(bytes);
      } else {
        img.uri = key;
      }
      model.images.push_back(img);
      im = image_index.emplace(key, static_cast<int>(model.images.size()) - 1).first;
    }
    int sampler = -1;
    if (m.wrap_u != UvWrap::Repeat || m.wrap_v != UvWrap::Repeat) {
      auto w = std::make_pair(gl_wrap(m.wrap_u), gl_wrap(m.wrap_v));
      auto sm = sampler_index.find(w);
      if (sm == sampler_index.end()) {
        tinygltf::Sampler smp;
        smp.wrapS = w.first;
        smp.wrapT = w.second;
        model.samplers.push_back(smp);
        sm = sampler_index.emplace(w, static_cast<int>(model.samplers.size()) - 1).first;
      }
      sampler = sm->second;
    }
    auto tx = texture_index.find({im->second, sampler});
    if (tx == texture_index.end()) {
      tinygltf::Texture tex;
      tex.source = im->second;
      tex.sampler = sampler;
      model.textures.push_back(tex);
      tx = texture_index.emplace(std::make_pair(im->second, sampler), static_cast<int>(model.textures.size()) - 1).first;
    }
    return tx->second;
  };

  // Materials shared by all parts, unique by content, in order of first use.
  std::map<std::tuple<std::string, std::array<double, 4>, std::string, int, int, const void*, std::string>, int>
      mat_index;
  auto material_of = [&](const Material& m) {
    auto key = std::make_tuple(m.name, m.base_color, m.base_color_texture, static_cast<int>(m.wrap_u),
                               static_cast<int>(m.wrap_v), static_cast<const void*>(m.base_color_image.get()),
                               m.base_color_texture_file);
    auto it = mat_index.find(key);
    if (it != mat_index.end()) return it->second;
    tinygltf::Material g;
    g.name = m.name;
    g.pbrMetallicRoughness.baseColorFactor = {m.base_color[0], m.base_color[1], m.base_color[2], m.base_color[3]};
    g.pbrMetallicRoughness.metallicFactor = 0.0;  // ceramics, glass, stone, wood: dielectrics
    g.pbrMetallicRoughness.roughnessFactor = 0.8;
    if (m.base_color[3] < 1.0) g.alphaMode = "BLEND";
    int tex = texture_of(m);
    if (tex >= 0) g.pbrMetallicRoughness.baseColorTexture.index = tex;
    model.materials.push_back(g);
    int id = static_cast<int>(model.materials.size()) - 1;
    mat_index.emplace(key, id);
    return id;
  };

  tinygltf::Scene scene;
  for (size_t pi = 0; pi < parts.size(); ++pi) {
    const NamedMesh& part = parts[pi];
    const Mesh& m = part.mesh;
    std::string name = part.name.empty() ? "part_" + std::to_string(pi) : part.name;
    const size_t n = m.positions.size();

    std::vector<float> p(n * 3);
    std::vector<double> lo(3, 0), hi(3, 0);
    for (size_t i = 0; i < n; ++i)
      for (int k = 0; k < 3; ++k) {
        float f = static_cast<float>(m.positions[i][k]);
        p[i * 3 + k] = f;
        // min/max must be the stored float values exactly.
        if (i == 0 || f < lo[k]) lo[k] = f;
        if (i == 0 || f > hi[k]) hi[k] = f;
      }
    tinygltf::Primitive proto;
    proto.mode = TINYGLTF_MODE_TRIANGLES;
    int pv = add_view(model, buf, p.data(), p.size() * 4, TINYGLTF_TARGET_ARRAY_BUFFER);
    proto.attributes["POSITION"] =
        add_accessor(model, pv, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, n, lo, hi);
    if (m.has_normals()) {
      std::vector<float> v(n * 3);
      for (size_t i = 0; i < n; ++i) {
        Vec3 u = normalized(m.normals[i]);
        if (length(u) == 0) u = {0, 0, 1};  // glTF wants unit normals
        v[i * 3] = static_cast<float>(u.x);
        v[i * 3 + 1] = static_cast<float>(u.y);
        v[i * 3 + 2] = static_cast<float>(u.z);
      }
      int nv = add_view(model, buf, v.data(), v.size() * 4, TINYGLTF_TARGET_ARRAY_BUFFER);
      proto.attributes["NORMAL"] = add_accessor(model, nv, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, n);
    }
    if (m.has_uvs()) {
      std::vector<float> v(n * 2);
      for (size_t i = 0; i < n; ++i) {
        v[i * 2] = static_cast<float>(m.uvs[i].x);
        v[i * 2 + 1] = static_cast<float>(m.uvs[i].y);
      }
      int tv = add_view(model, buf, v.data(), v.size() * 4, TINYGLTF_TARGET_ARRAY_BUFFER);
      proto.attributes["TEXCOORD_0"] = add_accessor(model, tv, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC2, n);
    }
    // One primitive per material, in order of first use; triangles keep their
    // relative order within it.
    std::vector<int> order;
    std::map<int, std::vector<uint32_t>> groups;
    for (size_t t = 0; t < m.triangles.size(); ++t) {
      int mi = m.tri_material.empty() ? -1 : m.tri_material[t];
      if (!groups.count(mi)) order.push_back(mi);
      auto& g = groups[mi];
      g.insert(g.end(), m.triangles[t].begin(), m.triangles[t].end());
    }
    tinygltf::Mesh gm;
    gm.name = name;
    for (int mi : order) {
      const auto& idx = groups[mi];
      tinygltf::Primitive prim = proto;
      int iv = add_view(model, buf, idx.data(), idx.size() * 4, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
      prim.indices = add_accessor(model, iv, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR, idx.size());
      if (mi >= 0) prim.material = material_of(m.materials[static_cast<size_t>(mi)]);
      gm.primitives.push_back(prim);
    }
    model.meshes.push_back(gm);
    tinygltf::Node node;
    node.name = name;
    node.mesh = static_cast<int>(model.meshes.size()) - 1;
    const Vec3& tr = part.translation;
    if (tr.x != 0 || tr.y != 0 || tr.z != 0) node.translation = {tr.x, tr.y, tr.z};
    if (part.rotation != std::array<double, 4>{0, 0, 0, 1})
      node.rotation = {part.rotation[0], part.rotation[1], part.rotation[2], part.rotation[3]};
    if (part.extras.is_object() && !part.extras.empty()) node.extras = to_value(part.extras);
    model.nodes.push_back(node);
    scene.nodes.push_back(static_cast<int>(model.nodes.size()) - 1);
  }
  for (size_t i = 0; i < embedded.size(); ++i)  // images last, in image order (no target: not vertex data)
    model.images[i].bufferView = add_view(model, buf, embedded[i]->bytes.data(), embedded[i]->bytes.size(), 0);
  while (buf.size() % 4) buf.push_back(0);
  tinygltf::Buffer b;
  b.data = std::move(buf);
  model.buffers.push_back(std::move(b));
  if (options.scene_extras.is_object() && !options.scene_extras.empty()) scene.extras = to_value(options.scene_extras);
  model.scenes.push_back(scene);
  model.defaultScene = 0;

  tinygltf::TinyGLTF writer;
  writer.SetImageWriter(nullptr, nullptr);  // images are written as they are (no re-encoding, no data: URIs)
  std::ostringstream out;
  if (!writer.WriteGltfSceneToStream(&model, out, /*pretty=*/!binary, binary))
    fail_write(path, "tinygltf could not serialise the scene");
  std::string bytes = out.str();
  if (!binary && (bytes.empty() || bytes.back() != '\n')) bytes.push_back('\n');
  write_file_atomic(path, bytes);
}

}  // namespace crackkit::detail
