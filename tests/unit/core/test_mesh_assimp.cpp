// Mesh formats read through the Assimp module (FBX, COLLADA, DirectX .x,
// 3DS): files made at test time by Assimp's own exporter (assimp-utils'
// `assimp export`) from an OBJ crackkit wrote, read back and compared with
// the OBJ: triangles, closed, volume, UVs, normals, materials, node
// transforms, and the refusals.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "crackkit/error.hpp"
#include "crackkit/mesh.hpp"

using namespace crackkit;
namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("crackkit_mesh_assimp_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d / name;
}

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

void spit(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

std::string data(const std::string& f) { return std::string(CRACKKIT_SOURCE_DIR) + "/data/meshes/" + f; }

// Two closed objects in one OBJ: the bundled box, and the icosphere moved to
// x = 3 with a textured material whose map clamps in u and v (MTL "-clamp on").
const fs::path& source_obj() {
  static const fs::path p = [] {
    auto box = read_mesh_parts(data("box.obj"));
    auto ball = read_mesh_parts(data("icosphere.obj"));
    for (Vec3& v : ball[0].mesh.positions) v = v + Vec3{3, 0, 0};
    ball[0].mesh.materials[0].base_color_texture = "glass.png";
    std::vector<NamedMesh> parts = {box[0], ball[0]};
    fs::copy_file(std::string(CRACKKIT_SOURCE_DIR) + "/data/textures/glassy.png", scratch("glass.png"),
                  fs::copy_options::overwrite_existing);  // the OBJ writer keeps only a texture it can read
    fs::path obj = scratch("two.obj");
    write_meshes(obj.string(), parts);
    fs::path mtl = scratch("two.mtl");
    std::string m = slurp(mtl);
    size_t at = m.find("map_Kd glass.png");
    EXPECT_NE(at, std::string::npos) << m;
    m.replace(at, 16, "map_Kd -clamp on glass.png");
    spit(mtl, m);
    return obj;
  }();
  return p;
}

// `assimp export IN OUT -fFORMAT`; the file OUT.
std::string assimp_export(const fs::path& in, const std::string& out_name, const std::string& format) {
  fs::path out = scratch(out_name);
  std::string cmd = "assimp export '" + in.string() + "' '" + out.string() + "' -f" + format + " >/dev/null 2>&1";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd << " (assimp-utils installed? scripts/deps.sh)";
  return out.string();
}

std::string read_error(const std::string& path) {
  try {
    read_mesh(path);
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), Exit::BadInput);
    std::string s = e.message(), dir = scratch("").string();
    if (s.rfind(dir, 0) == 0) s = s.substr(dir.size());
    return s;
  }
  return "(no error)";
}

const Material& material_of(const Mesh& m, size_t t) { return m.materials[static_cast<size_t>(m.tri_material[t])]; }

struct Case {
  std::string format, ext;  // assimp's exporter id, the file's extension
  // What Assimp 5.2.5's exporter loses or changes, so the read cannot have it:
  bool names = true;            // .x: materials unnamed; .3ds: "wood" written "wood_1"
  bool colours = true;          // .x: colour written white
  bool textured_colour = true;  // .dae: a textured material's diffuse is the texture, not its colour
  double normal_sign = 1;       // .x: normals written negated (the box's x = -0.6 face gets (1,0,0));
                                // 0: .3ds has none (its importer makes them from smoothing groups)
  bool z_up = false;            // .3ds: turned (x, y, z) -> (x, z, -y) (3ds is Z-up), which its importer keeps
  // None writes a texture's wrap ("map_Kd -clamp on" in the MTL): it comes
  // back as repeat; tests below read hand-made wraps.
};

// What each format brings back, as the OBJ has it: every part's triangles,
// closed, its signed volume within 1e-6, UVs, normals, materials.
void expect_like_source(const Case& c) {
  SCOPED_TRACE(c.format);
  std::vector<NamedMesh> want = read_mesh_parts(source_obj().string());
  if (c.z_up)
    for (auto& p : want) {
      for (Vec3& v : p.mesh.positions) v = {v.x, v.z, -v.y};
      for (Vec3& n : p.mesh.normals) n = {n.x, n.z, -n.y};
    }
  const std::string file = assimp_export(source_obj(), "two_" + c.format + "." + c.ext, c.format);
  const std::vector<NamedMesh> got = read_mesh_parts(file);
  ASSERT_EQ(got.size(), want.size());
  for (size_t k = 0; k < want.size(); ++k) {
    SCOPED_TRACE(want[k].name);
    const Mesh &a = got[k].mesh, &b = want[k].mesh;
    EXPECT_EQ(a.triangles.size(), b.triangles.size());
    EXPECT_TRUE(is_closed_manifold(a)) << check_manifold(a).summary();
    EXPECT_GT(signed_volume(a), 0);
    EXPECT_NEAR(signed_volume(a) / signed_volume(b), 1.0, 1e-6);
    Bounds ba = bounds(a), bb = bounds(b);
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(ba.lo[i], bb.lo[i], 1e-6);
      EXPECT_NEAR(ba.hi[i], bb.hi[i], 1e-6);
    }
    ASSERT_TRUE(a.has_uvs());
    ASSERT_TRUE(a.has_normals());
    // Every 7th source vertex is there with its UV (v-down as crackkit's: the
    // box's UV squares tell v-up from v-down) and its normal.
    for (size_t i = 0; i < b.positions.size(); i += 7) {
      bool found = false;
      for (size_t j = 0; j < a.positions.size() && !found; ++j)
        found = length(a.positions[j] - b.positions[i]) < 1e-6 && std::abs(a.uvs[j].x - b.uvs[i].x) < 1e-6 &&
                std::abs(a.uvs[j].y - b.uvs[i].y) < 1e-6 &&
                (c.normal_sign == 0 || length(a.normals[j] - b.normals[i] * c.normal_sign) < 1e-6);
      EXPECT_TRUE(found) << "source vertex " << i << " (position, uv, normal) not in the read mesh";
    }
    const Material &ma = material_of(a, 0), &mb = material_of(b, 0);
    EXPECT_EQ(ma.base_color_texture, mb.base_color_texture);
    if (c.names) EXPECT_EQ(ma.name, mb.name);
    if (c.colours && (mb.base_color_texture.empty() || c.textured_colour))
      for (int i = 0; i < 4; ++i) EXPECT_NEAR(ma.base_color[i], mb.base_color[i], 1e-6) << "channel " << i;
  }
}

}  // namespace

TEST(MeshAssimp, DirectXText) { expect_like_source({"x", "x", false, false, true, -1.0}); }
TEST(MeshAssimp, Collada) { expect_like_source({"collada", "dae", true, true, false}); }
TEST(MeshAssimp, FbxAscii) { expect_like_source({"fbxa", "fbx"}); }
TEST(MeshAssimp, ThreeDS) { expect_like_source({"3ds", "3ds", false, true, true, 0.0, true}); }
