// Mesh formats read through the Assimp importer (FBX, COLLADA, DirectX .x,
// 3DS): files made at test time by Assimp's own exporter (assimp-utils'
// `assimp export`) from an OBJ crackkit wrote, read back and compared with
// the OBJ: triangles, closed, volume, UVs, normals, materials, node
// transforms, and the refusals.
#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <thread>
#include <vector>

#include "crackkit/error.hpp"
#include "crackkit/mesh.hpp"
#include "crackkit/module.hpp"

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

// Shortest round-trip decimal (the .x below holds the box's exact values).
std::string fmt(double v) {
  std::ostringstream o;
  o.precision(17);
  o << v;
  return o.str();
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

// A DirectX file as DirectX writes it, not through Assimp's exporter: left-
// handed (z of positions and normals negated), clockwise seen from outside,
// v-down UVs, a named material with a texture, the mesh in a Frame whose
// matrix (row vectors, translation last) scales by 2 and moves by (1, 2, -3)
// in its left-handed axes. Read back: the box scaled by 2 about the origin,
// moved by (1, 2, 3), outward, closed, volume 8 times the box's.
TEST(MeshAssimp, DirectXLeftHandedFrameAndMaterial) {
  const Mesh box = read_mesh(data("box.obj"));
  std::ostringstream x;
  auto list = [&](size_t n, auto&& item) {
    for (size_t i = 0; i < n; ++i) x << item(i) << (i + 1 < n ? ",\n" : ";\n");
  };
  auto vec = [](Vec3 v) { return fmt(v.x) + ";" + fmt(v.y) + ";" + fmt(-v.z) + ";"; };
  auto face = [&](size_t t) {
    const auto& f = box.triangles[t];
    return "3;" + std::to_string(f[0]) + "," + std::to_string(f[2]) + "," + std::to_string(f[1]) + ";";
  };
  x << "xof 0303txt 0032\n"
    << "Material wood {\n 0.55;0.37;0.2;1.0;;\n 1.0;\n 0.0;0.0;0.0;;\n 0.0;0.0;0.0;;\n"
    << " TextureFilename { \"wood.png\"; }\n}\n"
    << "Frame box {\n FrameTransformMatrix {\n  2.0,0.0,0.0,0.0, 0.0,2.0,0.0,0.0, 0.0,0.0,2.0,0.0, 1.0,2.0,-3.0,1.0;;\n }\n"
    << " Mesh box_mesh {\n" << box.positions.size() << ";\n";
  list(box.positions.size(), [&](size_t i) { return vec(box.positions[i]); });
  x << box.triangles.size() << ";\n";
  list(box.triangles.size(), face);
  x << "  MeshNormals {\n" << box.normals.size() << ";\n";
  list(box.normals.size(), [&](size_t i) { return vec(box.normals[i]); });
  x << box.triangles.size() << ";\n";
  list(box.triangles.size(), face);
  x << "  }\n  MeshTextureCoords {\n" << box.uvs.size() << ";\n";
  list(box.uvs.size(), [&](size_t i) { return fmt(box.uvs[i].x) + ";" + fmt(box.uvs[i].y) + ";"; });
  x << "  }\n  MeshMaterialList {\n   1;\n" << box.triangles.size() << ";\n";
  list(box.triangles.size(), [](size_t) { return std::string("0"); });
  x << "   { wood }\n  }\n }\n}\n";
  fs::path file = scratch("lh.x");
  spit(file, x.str());

  const Mesh m = read_mesh(file.string());
  ASSERT_EQ(m.triangles.size(), box.triangles.size());
  EXPECT_TRUE(is_closed_manifold(m)) << check_manifold(m).summary();
  EXPECT_NEAR(signed_volume(m) / (8 * signed_volume(box)), 1.0, 1e-6);
  ASSERT_TRUE(m.has_normals() && m.has_uvs());
  for (size_t i = 0; i < box.positions.size(); ++i) {
    bool found = false;
    for (size_t j = 0; j < m.positions.size() && !found; ++j)
      found = length(m.positions[j] - (box.positions[i] * 2.0 + Vec3{1, 2, 3})) < 1e-6 &&
              length(m.normals[j] - box.normals[i]) < 1e-6 && length(m.uvs[j] - box.uvs[i]) < 1e-6;
    EXPECT_TRUE(found) << "box vertex " << i;
  }
  ASSERT_EQ(m.materials.size(), 1u);
  EXPECT_EQ(m.materials[0].name, "wood");
  EXPECT_NEAR(m.materials[0].base_color[0], 0.55, 1e-6);
  EXPECT_NEAR(m.materials[0].base_color[2], 0.2, 1e-6);
  EXPECT_EQ(m.materials[0].base_color_texture, "wood.png");
}

// A COLLADA node matrix (row-major, column vectors) that mirrors x and moves
// by (5, 0, 0), and a texture that clamps u and mirrors v: the box comes back
// mirrored, still outward (winding flipped), normals mirrored; the wraps kept.
TEST(MeshAssimp, ColladaNodeMirrorAndWrap) {
  const std::string file = assimp_export(source_obj(), "xf.dae", "collada");
  std::string dae = slurp(file);
  const std::string id = "<node id=\"box\" name=\"box\" type=\"NODE\">\n        <matrix sid=\"matrix\">1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1";
  size_t at = dae.find(id);
  ASSERT_NE(at, std::string::npos) << "assimp's COLLADA layout changed";
  dae.replace(at, id.size(), "<node id=\"box\" name=\"box\" type=\"NODE\">\n        <matrix sid=\"matrix\">-1 0 0 5 0 1 0 0 0 0 1 0 0 0 0 1");
  // The wrap as Maya writes it (Assimp reads no sampler2D wrap_s/wrap_t).
  const std::string tex = "<texture texture=\"glass-diffuse-sampler\" texcoord=\"CHANNEL0\" />";
  at = dae.find(tex);
  ASSERT_NE(at, std::string::npos);
  dae.replace(at, tex.size(),
              "<texture texture=\"glass-diffuse-sampler\" texcoord=\"CHANNEL0\"><extra><technique profile=\"MAYA\">"
              "<wrapU>0</wrapU><wrapV>1</wrapV><mirrorV>1</mirrorV></technique></extra></texture>");
  spit(file, dae);

  const auto want = read_mesh_parts(source_obj().string());
  const auto got = read_mesh_parts(file);
  ASSERT_EQ(got.size(), 2u);
  const Mesh &a = got[0].mesh, &b = want[0].mesh;
  EXPECT_TRUE(is_closed_manifold(a)) << check_manifold(a).summary();
  EXPECT_NEAR(signed_volume(a) / signed_volume(b), 1.0, 1e-6);
  for (size_t i = 0; i < b.positions.size(); ++i) {
    const Vec3 p{5 - b.positions[i].x, b.positions[i].y, b.positions[i].z}, n{-b.normals[i].x, b.normals[i].y, b.normals[i].z};
    bool found = false;
    for (size_t j = 0; j < a.positions.size() && !found; ++j)
      found = length(a.positions[j] - p) < 1e-6 && length(a.normals[j] - n) < 1e-6;
    EXPECT_TRUE(found) << "box vertex " << i;
  }
  const Material& glass = material_of(got[1].mesh, 0);
  EXPECT_EQ(glass.base_color_texture, "glass.png");
  EXPECT_EQ(glass.wrap_u, UvWrap::ClampToEdge);
  EXPECT_EQ(glass.wrap_v, UvWrap::MirroredRepeat);
}

// Refusals: one line naming the file, exit 1 (Exit::BadInput).
TEST(MeshAssimp, Refusals) {
  // An FBX cut short (Assimp's exporter's ASCII FBX, its second half gone).
  std::string fbx = slurp(assimp_export(source_obj(), "cut.fbx", "fbxa"));
  spit(scratch("cut.fbx"), fbx.substr(0, fbx.size() / 2));
  const std::string cut = read_error(scratch("cut.fbx").string());
  EXPECT_EQ(cut.rfind("cut.fbx: not a readable fbx file (Assimp: ", 0), 0u) << cut;
  EXPECT_EQ(cut.find('\n'), std::string::npos);
  spit(scratch("junk.fbx"), "Kaydara FBX Binary  \x00\x1a\x00 nonsense");
  EXPECT_EQ(read_error(scratch("junk.fbx").string()).rfind("junk.fbx: not a readable fbx file (Assimp: ", 0), 0u);
  spit(scratch("empty.dae"), "");
  EXPECT_EQ(read_error(scratch("empty.dae").string()).rfind("empty.dae: not a readable dae file (Assimp: ", 0), 0u);
  // A valid COLLADA file whose scene holds no geometry.
  std::string dae = slurp(assimp_export(source_obj(), "nogeo.dae", "collada"));
  size_t a = dae.find("<instance_geometry"), b = dae.rfind("</instance_geometry>");
  ASSERT_TRUE(a != std::string::npos && b != std::string::npos);
  while ((a = dae.find("<instance_geometry")) != std::string::npos) {
    size_t e = dae.find("</instance_geometry>", a);
    dae.erase(a, e + 20 - a);
  }
  spit(scratch("nogeo.dae"), dae);
  const std::string none = read_error(scratch("nogeo.dae").string());
  EXPECT_TRUE(none == "nogeo.dae: empty mesh: no triangles" ||
              none.rfind("nogeo.dae: not a readable dae file (Assimp: ", 0) == 0)
      << none;
  EXPECT_EQ(read_error(scratch("missing.x").string()), "missing.x: cannot open: No such file or directory");
}

// The importer is a process spawned fresh for each file: reading from a
// program whose other threads allocate all the while (an engine; the fracture
// tool hashes its target on another core) gives the same mesh every time. (A
// fork() of the caller, as crackkit did first, deadlocked under ASan when a
// thread held the allocator's lock at the fork.)
TEST(MeshAssimp, ImportWhileOtherThreadsAllocate) {
  const std::string fbx = assimp_export(source_obj(), "busy.fbx", "fbxa");
  const Mesh first = read_mesh(fbx);
  std::atomic<bool> stop{false};
  std::vector<std::thread> churn;
  for (int t = 0; t < 3; ++t)
    churn.emplace_back([&stop] {
      while (!stop.load()) {
        std::vector<std::unique_ptr<std::string>> v;
        for (int i = 0; i < 64; ++i) v.push_back(std::make_unique<std::string>(100 + i, 'x'));
      }
    });
  for (int k = 0; k < 12; ++k) {
    const Mesh m = read_mesh(fbx);
    EXPECT_EQ(m.positions, first.positions);
    EXPECT_EQ(m.triangles, first.triangles);
  }
  stop = true;
  for (std::thread& t : churn) t.join();
}

// The importer program missing, or some other program in its place.
TEST(MeshAssimp, ImporterMissingOrForeign) {
  const std::string fbx = assimp_export(source_obj(), "who.fbx", "fbxa");
  struct Restore {
    ~Restore() { set_module_path("crackkit-assimp-import", ""); }
  } restore;
  set_module_path("crackkit-assimp-import", "/nonexistent/crackkit-assimp-import");
  EXPECT_EQ(read_error(fbx),
            "who.fbx: reading .fbx needs crackkit's Assimp importer, which cannot be found "
            "(/nonexistent/crackkit-assimp-import: not found; set CRACKKIT_ASSIMP_IMPORTER to its path)");
  set_module_path("crackkit-assimp-import", "/bin/true");  // exits 0, says nothing
  EXPECT_EQ(read_error(fbx),
            "who.fbx: not a readable fbx file (Assimp: the importer sent a malformed scene "
            "(is /bin/true of this crackkit version?))");
  set_module_path("crackkit-assimp-import", "/bin/false");
  EXPECT_EQ(read_error(fbx), "who.fbx: not a readable fbx file (Assimp: the importer crashed (exit status 1))");
  set_module_path("crackkit-assimp-import", "");
  EXPECT_EQ(read_mesh(fbx).triangles.size(), read_mesh(source_obj().string()).triangles.size());
}
