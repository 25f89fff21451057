// Mesh formats read through Assimp (FBX, COLLADA, DirectX .x, 3DS): the core
// side of the Assimp module (src/assimp/, libcrackkit_assimp.so), loaded with
// dlopen() on the first such file so that no tool links Assimp (its ~200
// importers would cost every start). The module flattens the node tree into
// parts with world transforms applied; here they become crackkit meshes.
#include <dlfcn.h>
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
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

// Assimp runs in a child process. Its importers are not hardened against
// every file (Assimp 5.2.5 frees twice, and aborts, on its own ASCII FBX
// export of a mesh with an embedded image), and a crash there must not take
// the tool with it: the child imports and sends the scene back through a
// pipe; a child that dies is a file that cannot be read.
//
// The scene as the child writes it: a status byte (0: a scene, 1: Assimp's
// error text), then counts as uint64, strings as a count and their bytes,
// arrays as a present flag and their bytes.
struct Wire {
  std::string out;
  void put(const void* p, size_t n) { out.append(static_cast<const char*>(p), n); }
  void u64(uint64_t v) { put(&v, sizeof v); }
  void str(const char* s, size_t n) { u64(n), put(s, n); }
  void str(const char* s) { str(s, std::strlen(s)); }
  template <class T>
  void array(const T* p, size_t n) {
    u64(p ? 1 : 0);
    if (p) put(p, n * sizeof(T));
  }
};

struct Truncated {};

class Unwire {
 public:
  explicit Unwire(const std::string& in) : in_(in) {}
  void get(void* p, size_t n) {
    if (n > in_.size() - at_) throw Truncated{};
    std::memcpy(p, in_.data() + at_, n);
    at_ += n;
  }
  uint64_t u64() {
    uint64_t v;
    get(&v, sizeof v);
    return v;
  }
  std::string str() {
    const uint64_t n = u64();
    if (n > in_.size() - at_) throw Truncated{};
    std::string s = in_.substr(at_, n);
    at_ += n;
    return s;
  }
  template <class T>
  std::vector<T> array(uint64_t n) {  // empty when absent
    std::vector<T> v;
    if (u64() == 0) return v;
    if (n > (in_.size() - at_) / sizeof(T)) throw Truncated{};
    v.resize(n);
    get(v.data(), n * sizeof(T));
    return v;
  }
  bool done() const { return at_ == in_.size(); }

 private:
  const std::string& in_;
  size_t at_ = 0;
};

// The scene on this side of the pipe; view() lays it out as the module's C
// structs, pointing into these vectors.
struct ImportedScene {
  struct Mat {
    std::string name, texture, image_format, image;
    double colour[4] = {0, 0, 0, 1};
    int wrap_u = 0, wrap_v = 0;
  };
  struct Part {
    std::string name;
    uint64_t nvertices = 0, ntriangles = 0;
    std::vector<double> positions, normals, uvs;
    std::vector<uint32_t> triangles;
    std::vector<int> tri_material;
  };
  std::vector<Mat> mats;
  std::vector<Part> parts;
  std::vector<crackkit_assimp_material> cmats;
  std::vector<crackkit_assimp_part> cparts;
  crackkit_assimp_scene view() {
    cmats.clear(), cparts.clear();
    for (const Mat& m : mats) {
      crackkit_assimp_material c{};
      c.name = m.name.c_str(), c.texture = m.texture.c_str(), c.image_format = m.image_format.c_str();
      for (int k = 0; k < 4; ++k) c.base_color[k] = m.colour[k];
      c.wrap_u = m.wrap_u, c.wrap_v = m.wrap_v;
      c.image = reinterpret_cast<const unsigned char*>(m.image.data()), c.image_size = m.image.size();
      cmats.push_back(c);
    }
    for (const Part& p : parts) {
      crackkit_assimp_part c{};
      c.name = p.name.c_str(), c.nvertices = p.nvertices, c.ntriangles = p.ntriangles;
      c.positions = p.positions.data();
      c.normals = p.normals.empty() ? nullptr : p.normals.data();
      c.uvs = p.uvs.empty() ? nullptr : p.uvs.data();
      c.triangles = p.triangles.data(), c.tri_material = p.tri_material.data();
      cparts.push_back(c);
    }
    return crackkit_assimp_scene{cparts.size(), cparts.data(), cmats.size(), cmats.data(), nullptr};
  }
};

// The child's side: the module's scene, or its error, on the wire.
std::string wire_scene(const AssimpModule& mod, const std::string& path, const std::string& bytes) {
  Wire w;
  crackkit_assimp_scene s;
  char err[512] = "";
  if (mod.read(path.c_str(), bytes.data(), bytes.size(), &s, err, sizeof err) != CRACKKIT_ASSIMP_OK) {
    w.put("\1", 1);
    w.str(err);
    return w.out;
  }
  w.put("\0", 1);
  w.u64(s.nmaterials);
  for (size_t i = 0; i < s.nmaterials; ++i) {
    const crackkit_assimp_material& m = s.materials[i];
    w.str(m.name), w.str(m.texture), w.str(m.image_format);
    w.str(reinterpret_cast<const char*>(m.image), m.image ? m.image_size : 0);
    w.put(m.base_color, sizeof m.base_color);
    w.u64(static_cast<uint64_t>(m.wrap_u)), w.u64(static_cast<uint64_t>(m.wrap_v));
  }
  w.u64(s.nparts);
  for (size_t i = 0; i < s.nparts; ++i) {
    const crackkit_assimp_part& p = s.parts[i];
    w.str(p.name), w.u64(p.nvertices), w.u64(p.ntriangles);
    w.array(p.positions, 3 * p.nvertices), w.array(p.normals, 3 * p.nvertices), w.array(p.uvs, 2 * p.nvertices);
    w.array(p.triangles, 3 * p.ntriangles), w.array(p.tri_material, p.ntriangles);
  }
  mod.free(&s);
  return w.out;
}

// The parent's side; throws Truncated on a short or malformed message.
ImportedScene unwire_scene(const std::string& in, std::string& error) {
  Unwire r(in);
  ImportedScene sc;
  char status = 0;
  r.get(&status, 1);
  if (status != 0) {
    error = r.str();
    return sc;
  }
  const uint64_t nm = r.u64();
  if (nm > in.size()) throw Truncated{};
  sc.mats.resize(nm);
  for (ImportedScene::Mat& m : sc.mats) {
    m.name = r.str(), m.texture = r.str(), m.image_format = r.str(), m.image = r.str();
    r.get(m.colour, sizeof m.colour);
    m.wrap_u = static_cast<int>(r.u64()), m.wrap_v = static_cast<int>(r.u64());
  }
  const uint64_t np = r.u64();
  if (np > in.size()) throw Truncated{};
  sc.parts.resize(np);
  for (ImportedScene::Part& p : sc.parts) {
    p.name = r.str(), p.nvertices = r.u64(), p.ntriangles = r.u64();
    p.positions = r.array<double>(3 * p.nvertices), p.normals = r.array<double>(3 * p.nvertices);
    p.uvs = r.array<double>(2 * p.nvertices);
    p.triangles = r.array<uint32_t>(3 * p.ntriangles), p.tri_material = r.array<int>(p.ntriangles);
    if (p.positions.size() != 3 * p.nvertices || p.triangles.size() != 3 * p.ntriangles ||
        p.tri_material.size() != p.ntriangles)
      throw Truncated{};
  }
  if (!r.done()) throw Truncated{};
  return sc;
}

// Imports in a forked child; `error` is set (and the scene empty) when
// Assimp refuses the file or the child dies.
ImportedScene import_isolated(const AssimpModule& mod, const std::string& path, const std::string& bytes,
                              std::string& error) {
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) fail_input(display_name(path), std::string("cannot import: pipe: ") + std::strerror(errno));
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]), ::close(fds[1]);
    fail_input(display_name(path), std::string("cannot import: fork: ") + std::strerror(errno));
  }
  if (pid == 0) {  // the child: import, write, leave without running the parent's exit handlers
    ::close(fds[0]);
    // Nothing of the child on the tool's stderr (an abort's own message):
    // the parent says what happened, in one line.
    const int quiet = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
    if (quiet >= 0) ::dup2(quiet, STDERR_FILENO);
    std::string msg;
    try {
      msg = wire_scene(mod, path, bytes);
    } catch (...) {
      ::_exit(3);
    }
    for (size_t at = 0; at < msg.size();) {
      const ssize_t n = ::write(fds[1], msg.data() + at, msg.size() - at);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) ::_exit(4);
      at += static_cast<size_t>(n);
    }
    ::_exit(0);
  }
  ::close(fds[1]);
  std::string in;
  char buf[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fds[0], buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    in.append(buf, static_cast<size_t>(n));
  }
  ::close(fds[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  // (A sanitizer that catches the importer's fault ends the child with an
  // exit status rather than a signal: the same crash.)
  if (WIFSIGNALED(status)) {
    error = std::string("the importer crashed (") + ::strsignal(WTERMSIG(status)) + ")";
    return {};
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    error = "the importer crashed (exit status " + std::to_string(WEXITSTATUS(status)) + ")";
    return {};
  }
  try {
    return unwire_scene(in, error);
  } catch (const Truncated&) {
    error = "the importer sent a malformed scene";
    return {};
  }
}

}  // namespace

std::vector<NamedMesh> read_assimp(const std::string& path, const std::string& bytes) {
  const std::string shown = display_name(path);
  const std::string ext = extension_lower(path);
  const AssimpModule& mod = assimp_module();
  if (!mod.read)
    fail_input(shown, "reading ." + ext + " needs crackkit's Assimp module, which cannot be loaded (" + mod.error +
                          "; set CRACKKIT_ASSIMP_MODULE to its path)");
  std::string error;
  ImportedScene imported = import_isolated(mod, path, bytes, error);
  if (!error.empty()) {
    for (char& c : error)
      if (c == '\n' || c == '\r') c = ' ';  // one line
    while (!error.empty() && error.back() == ' ') error.pop_back();
    fail_input(shown, "not a readable " + ext + " file (Assimp: " + error + ")");
  }
  const crackkit_assimp_scene s = imported.view();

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
