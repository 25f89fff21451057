// crackkit-assimp-import: the program crackkit's core runs to read a mesh
// file through Assimp (src/core/mesh_assimp.cpp). The file's bytes come on
// stdin, argv[1] names the file (the format hint); the scene goes to stdout
// in the wire format of crackkit/assimp_module.h. A process of its own, so a
// file that crashes an importer (Assimp 5.2.5 frees twice, and aborts, on its
// own ASCII FBX export of a mesh with an embedded image) is an unreadable
// file for the caller, not a crashed tool; and spawned fresh rather than
// forked, because a fork of a multi-threaded caller (an engine, or a tool
// hashing a file on another core) may only run async-signal-safe code, which
// Assimp is not: a lock another thread held at the fork stays held.
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>

#include "crackkit/assimp_module.h"

namespace {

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

std::string wire_scene(const char* path, const std::string& bytes) {
  Wire w;
  w.u64(CRACKKIT_ASSIMP_WIRE);
  crackkit_assimp_scene s;
  char err[512] = "";
  if (crackkit_assimp_read(path, bytes.data(), bytes.size(), &s, err, sizeof err) != CRACKKIT_ASSIMP_OK) {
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
  crackkit_assimp_free(&s);
  return w.out;
}

}  // namespace

// Exit 0 with a message (a scene or Assimp's refusal) on stdout; anything
// else is a crash for the caller (2: run wrongly, 3: stdin or stdout failed).
int main(int argc, char** argv) {
  if (argc != 2) return 2;
  std::string bytes;
  char buf[1 << 16];
  for (;;) {
    const ssize_t n = ::read(STDIN_FILENO, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return 3;
    if (n == 0) break;
    bytes.append(buf, static_cast<size_t>(n));
  }
  const std::string msg = wire_scene(argv[1], bytes);
  for (size_t at = 0; at < msg.size();) {
    const ssize_t n = ::write(STDOUT_FILENO, msg.data() + at, msg.size() - at);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return 3;
    at += static_cast<size_t>(n);
  }
  return 0;
}
