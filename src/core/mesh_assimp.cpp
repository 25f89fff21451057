// Mesh formats read through Assimp (FBX, COLLADA, DirectX .x, 3DS): the core
// side of crackkit's Assimp importer (src/assimp/, the program
// crackkit-assimp-import), run for each such file so that no tool links
// Assimp (its ~200 importers would cost every start) and no importer's crash
// takes the tool with it. The importer flattens the node tree into parts with
// world transforms applied; here they become crackkit meshes.
#include <fcntl.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <map>
#include <memory>

#include "crackkit/assimp_module.h"
#include "crackkit/error.hpp"
#include "crackkit/files.hpp"
#include "crackkit/module.hpp"
#include "mesh_detail.hpp"

namespace crackkit::detail {

namespace {

UvWrap wrap_of(int w) {
  return w == CRACKKIT_ASSIMP_MIRRORED_REPEAT ? UvWrap::MirroredRepeat
         : w == CRACKKIT_ASSIMP_CLAMP         ? UvWrap::ClampToEdge
                                              : UvWrap::Repeat;
}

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

// The importer's message; throws Truncated on a short or malformed one.
ImportedScene unwire_scene(const std::string& in, std::string& error) {
  Unwire r(in);
  ImportedScene sc;
  if (r.u64() != CRACKKIT_ASSIMP_WIRE) throw Truncated{};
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

// Runs the importer on the file's bytes; `error` is set (and the scene empty)
// when Assimp refuses the file or the importer dies. The importer is spawned
// (posix_spawn: a fresh process, safe from any thread of the caller), its
// stdin and stdout one socket, so that writing to an importer that has died
// is an error (MSG_NOSIGNAL) rather than a SIGPIPE; its stderr (an abort's
// own message) goes nowhere: the caller says what happened, in one line.
ImportedScene import_in_helper(const std::string& program, const std::string& path, const std::string& bytes,
                                std::string& error) {
  const std::string shown = display_name(path);
  int fds[2];
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, fds) != 0)
    fail_input(shown, std::string("cannot run the Assimp importer: socketpair: ") + std::strerror(errno));
  posix_spawn_file_actions_t acts;
  posix_spawn_file_actions_init(&acts);
  posix_spawn_file_actions_adddup2(&acts, fds[1], STDIN_FILENO);
  posix_spawn_file_actions_adddup2(&acts, fds[1], STDOUT_FILENO);
  posix_spawn_file_actions_addopen(&acts, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  std::string name_arg = path;
  char* argv[] = {const_cast<char*>(program.c_str()), name_arg.data(), nullptr};
  pid_t pid = 0;
  const int spawned = ::posix_spawn(&pid, program.c_str(), &acts, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&acts);
  ::close(fds[1]);
  if (spawned != 0) {
    ::close(fds[0]);
    fail_input(shown, "cannot run the Assimp importer " + program + ": " + std::strerror(spawned));
  }
  // The importer reads all of its input before it writes: send, then read.
  for (size_t at = 0; at < bytes.size();) {
    const ssize_t n = ::send(fds[0], bytes.data() + at, bytes.size() - at, MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;  // it died; its exit status says how
    at += static_cast<size_t>(n);
  }
  ::shutdown(fds[0], SHUT_WR);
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
  // (A sanitizer that catches the importer's fault ends it with an exit
  // status rather than a signal: the same crash.)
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
    error = "the importer sent a malformed scene (is " + program + " of this crackkit version?)";
    return {};
  }
}

}  // namespace

std::vector<NamedMesh> read_assimp(const std::string& path, const std::string& bytes) {
  const std::string shown = display_name(path);
  const std::string ext = extension_lower(path);
  std::string error;
  // Looked up for each file (a few access() calls beside a process start).
  const std::string importer = find_module_program("crackkit-assimp-import", error);
  if (importer.empty())
    fail_input(shown, "reading ." + ext + " needs crackkit's Assimp importer, which cannot be found (" + error +
                          "; set CRACKKIT_ASSIMP_IMPORTER to its path)");
  ImportedScene imported = import_in_helper(importer, path, bytes, error);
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
