// Textures through the mesh writers and readers (src/core/mesh_texture.cpp,
// docs/formats.md "Textures in mesh outputs"): GLB embedding and reading
// back, .gltf/.mtl references and copies, samplers, warnings.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "crackkit/error.hpp"
#include "crackkit/files.hpp"
#include "crackkit/mesh.hpp"

using namespace crackkit;
namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("crackkit_mesh_texture_" + std::to_string(::getpid()));
  fs::create_directories(d / "in");
  fs::create_directories(d / "out");
  return d / name;
}

// A 1x1 RGB PNG (the bytes matter, not the picture).
const std::string kPng(
    "\x89\x50\x4e\x47\x0d\x0a\x1a\x0a\x00\x00\x00\x0d\x49\x48\x44\x52\x00\x00\x00\x01\x00\x00\x00\x01\x08\x02"
    "\x00\x00\x00\x90\x77\x53\xde\x00\x00\x00\x0c\x49\x44\x41\x54\x78\x9c\x63\xf8\xdf\xc0\x00\x00\x04\x01\x01"
    "\x80\xc5\x2a\x18\x5d\x00\x00\x00\x00\x49\x45\x4e\x44\xae\x42\x60\x82",
    69);

// One textured triangle; its texture file at `file` (resolved as a reader would).
Mesh textured(const std::string& texture, const std::string& file) {
  Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  m.uvs = {{0, 0}, {1, 0}, {0, 1}};
  m.triangles = {{0, 1, 2}};
  m.tri_material = {0};
  Material mat;
  mat.name = "tex";
  mat.base_color_texture = texture;
  mat.base_color_texture_file = file;
  m.materials = {mat};
  return m;
}

struct Warnings {
  std::vector<std::string> list;
  MeshWriteOptions options() {
    MeshWriteOptions o;
    o.warn = [this](const std::string& w) { list.push_back(w); };
    return o;
  }
};

}  // namespace

// GLB: the image is embedded (read back as bytes, named after the file), the
// wrap survives as a sampler, and writing the read mesh again gives the same
// bytes; a .gltf of the read GLB writes the image beside itself.
TEST(MeshTexture, GlbEmbedsAndReadsBack) {
  std::ofstream(scratch("in/wood.png"), std::ios::binary) << kPng;
  Mesh m = textured("wood.png", scratch("in/wood.png").string());
  m.materials[0].wrap_u = UvWrap::ClampToEdge;
  m.materials[0].wrap_v = UvWrap::MirroredRepeat;
  Warnings w;
  std::string glb = scratch("out/a.glb").string();
  write_meshes(glb, {NamedMesh{"t", m, Json::object(), {}}}, w.options());
  EXPECT_TRUE(w.list.empty());
  EXPECT_EQ(read_file(glb).find("\"uri\""), std::string::npos);  // nothing outside the GLB
  EXPECT_FALSE(fs::exists(scratch("out/wood.png")));
  auto parts = read_mesh_parts(glb);
  const Material& r = parts.at(0).mesh.materials.at(0);
  ASSERT_TRUE(r.base_color_image);
  EXPECT_EQ(r.base_color_image->bytes, kPng);
  EXPECT_EQ(r.base_color_image->mime_type, "image/png");
  EXPECT_EQ(r.base_color_texture, "wood.png");
  EXPECT_TRUE(r.base_color_texture_file.empty());
  EXPECT_EQ(r.wrap_u, UvWrap::ClampToEdge);
  EXPECT_EQ(r.wrap_v, UvWrap::MirroredRepeat);
  std::string again = scratch("out/b.glb").string();
  write_meshes(again, parts, w.options());
  EXPECT_EQ(read_file(glb), read_file(again));
  std::string gltf = scratch("out/c.gltf").string();
  write_meshes(gltf, parts, w.options());
  EXPECT_EQ(read_file(scratch("out/wood.png").string()), kPng);
  EXPECT_NE(read_file(gltf).find("\"uri\": \"wood.png\""), std::string::npos);
  EXPECT_TRUE(w.list.empty());
}

// .gltf and OBJ outside the texture's folder: copied in; beside it: referenced
// where it is; a different file of that name is kept, with a warning.
TEST(MeshTexture, ReferencesAndCopies) {
  std::ofstream(scratch("in/stone.png"), std::ios::binary) << kPng;
  Mesh m = textured("stone.png", scratch("in/stone.png").string());
  Warnings w;
  write_meshes(scratch("in/beside.obj").string(), {NamedMesh{"t", m, Json::object(), {}}}, w.options());
  EXPECT_NE(read_file(scratch("in/beside.mtl").string()).find("map_Kd stone.png\n"), std::string::npos);
  std::ofstream(scratch("out/stone.png"), std::ios::binary) << "another picture";
  write_meshes(scratch("out/p.obj").string(), {NamedMesh{"t", m, Json::object(), {}}}, w.options());
  EXPECT_EQ(read_file(scratch("out/stone.png").string()), "another picture");
  EXPECT_EQ(read_file(scratch("out/stone-2.png").string()), kPng);
  EXPECT_NE(read_file(scratch("out/p.mtl").string()).find("map_Kd stone-2.png\n"), std::string::npos);
  ASSERT_EQ(w.list.size(), 1u);
  EXPECT_NE(w.list[0].find("not overwritten"), std::string::npos) << w.list[0];
  // Read back, the OBJ's texture resolves to the copy.
  Mesh r = read_mesh(scratch("out/p.obj").string());
  EXPECT_EQ(read_file(r.materials.at(0).base_color_texture_file), kPng);
}

// A texture that cannot be read: one warning naming it, the material written
// without it (colour kept); an image neither PNG nor JPEG that cannot be
// decoded either is dropped from glTF only.
TEST(MeshTexture, MissingAndUnsupportedAreWarnings) {
  Mesh m = textured("gone.png", scratch("in/gone.png").string());
  m.materials[0].base_color = {0.1, 0.2, 0.3, 1};
  Warnings w;
  std::string glb = scratch("out/m.glb").string();
  write_meshes(glb, {NamedMesh{"t", m, Json::object(), {}}, NamedMesh{"u", m, Json::object(), {}}}, w.options());
  ASSERT_EQ(w.list.size(), 1u);
  EXPECT_NE(w.list[0].find(scratch("in/gone.png").string()), std::string::npos) << w.list[0];
  Mesh r = read_mesh(glb);
  EXPECT_TRUE(r.materials.at(0).base_color_texture.empty());
  EXPECT_DOUBLE_EQ(r.materials.at(0).base_color[2], 0.3);

  std::ofstream(scratch("in/pic.bmp"), std::ios::binary) << "BM not really";
  Mesh b = textured("pic.bmp", scratch("in/pic.bmp").string());
  w.list.clear();
  write_meshes(scratch("out/b.gltf").string(), {NamedMesh{"t", b, Json::object(), {}}}, w.options());
  ASSERT_EQ(w.list.size(), 1u);
  EXPECT_NE(w.list[0].find("neither PNG nor JPEG"), std::string::npos);
  EXPECT_EQ(read_file(scratch("out/b.gltf").string()).find("\"images\""), std::string::npos);
  w.list.clear();
  write_meshes(scratch("out/b.obj").string(), {NamedMesh{"t", b, Json::object(), {}}}, w.options());
  EXPECT_TRUE(w.list.empty());
  EXPECT_NE(read_file(scratch("out/b.mtl").string()).find("map_Kd pic.bmp\n"), std::string::npos);
}

// A write that fails after it copied a texture (the .gltf's own path is a
// directory) leaves no copy behind; one that succeeds tells the caller which
// files it created beside the output.
TEST(MeshTexture, FailedWriteLeavesNoCopies) {
  std::ofstream(scratch("in/wall.png"), std::ios::binary) << kPng;
  Mesh m = textured("wall.png", scratch("in/wall.png").string());
  fs::create_directories(scratch("out/fails/p.gltf"));
  Warnings w;
  EXPECT_THROW(write_meshes(scratch("out/fails/p.gltf").string(), {NamedMesh{"t", m, Json::object(), {}}}, w.options()),
               Error);
  EXPECT_FALSE(fs::exists(scratch("out/fails/wall.png")));
  std::vector<std::string> created;
  MeshWriteOptions o = w.options();
  o.created = &created;
  write_meshes(scratch("out/fails/q.gltf").string(), {NamedMesh{"t", m, Json::object(), {}}}, o);
  EXPECT_EQ(created, std::vector<std::string>{scratch("out/fails/wall.png").string()});
}

// An untextured mesh has no images, textures or samplers.
TEST(MeshTexture, UntexturedWritesNoImages) {
  Mesh m = textured("", "");
  write_meshes(scratch("out/plain.gltf").string(), {NamedMesh{"t", m, Json::object(), {}}});
  std::string t = read_file(scratch("out/plain.gltf").string());
  EXPECT_EQ(t.find("\"images\""), std::string::npos);
  EXPECT_EQ(t.find("\"textures\""), std::string::npos);
  EXPECT_EQ(t.find("\"samplers\""), std::string::npos);
}
