// Mesh IO: readers (OBJ, OFF/PLY/STL through OpenMesh, glTF/GLB through
// tinygltf), writers (OBJ + MTL, glTF, GLB), their error texts, round trips
// and byte determinism.
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <gtest/gtest.h>
#include <tiny_gltf.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include "crackkit/error.hpp"
#include "crackkit/files.hpp"
#include "crackkit/mesh.hpp"
#include "core/mesh_detail.hpp"

using namespace crackkit;
namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("crackkit_mesh_io_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d / name;
}

std::string write_text(const std::string& name, const std::string& text) {
  fs::path p = scratch(name);
  std::ofstream(p, std::ios::binary) << text;
  return p.string();
}

std::string error_text(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.message();
  }
  return "(no error)";
}

// Error text without the scratch directory, so tests pin only what matters.
std::string read_error(const std::string& path) {
  std::string e = error_text([&] { read_mesh(path); });
  std::string dir = scratch("").string();
  if (e.rfind(dir, 0) == 0) e = e.substr(dir.size());
  return e;
}

// A 1x1 RGB PNG.
const std::string kTinyPng(
    "\x89\x50\x4e\x47\x0d\x0a\x1a\x0a\x00\x00\x00\x0d\x49\x48\x44\x52\x00\x00\x00\x01\x00\x00\x00\x01\x08\x02"
    "\x00\x00\x00\x90\x77\x53\xde\x00\x00\x00\x0c\x49\x44\x41\x54\x78\x9c\x63\xf8\xdf\xc0\x00\x00\x04\x01\x01"
    "\x80\xc5\x2a\x18\x5d\x00\x00\x00\x00\x49\x45\x4e\x44\xae\x42\x60\x82",
    69);

// A unit cube [0,1]^3 with per-face normals and UVs (24 vertices) and two
// materials (the top face is "lid", the rest "body"), outward CCW. The lid's
// texture lid.png is in the scratch folder, where the meshes are written (a
// material made in code has its texture looked for beside the output).
Mesh cube() {
  if (!fs::exists(scratch("lid.png"))) write_text("lid.png", kTinyPng);
  Mesh m;
  m.materials = {Material{"body", {0.8, 0.2, 0.1, 1.0}, ""}, Material{"lid", {0.1, 0.3, 0.9, 0.5}, "lid.png"}};
  struct Face {
    Vec3 n, o, u, v;
  };
  const Face faces[6] = {
      {{0, 0, -1}, {1, 0, 0}, {-1, 0, 0}, {0, 1, 0}}, {{0, 0, 1}, {0, 0, 1}, {1, 0, 0}, {0, 1, 0}},
      {{-1, 0, 0}, {0, 0, 0}, {0, 0, 1}, {0, 1, 0}},  {{1, 0, 0}, {1, 0, 1}, {0, 0, -1}, {0, 1, 0}},
      {{0, -1, 0}, {0, 0, 0}, {1, 0, 0}, {0, 0, 1}},  {{0, 1, 0}, {0, 1, 1}, {1, 0, 0}, {0, 0, -1}},
  };
  for (int f = 0; f < 6; ++f) {
    uint32_t b = static_cast<uint32_t>(m.positions.size());
    const Face& F = faces[f];
    const double c[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    for (auto& k : c) {
      m.positions.push_back(F.o + F.u * k[0] + F.v * k[1]);
      m.normals.push_back(F.n);
      m.uvs.push_back({0.25 * k[0] + 0.1 * f, 0.3 * k[1]});
    }
    m.triangles.push_back({b, b + 1, b + 2});
    m.triangles.push_back({b, b + 2, b + 3});
    m.tri_material.push_back(f == 5 ? 1 : 0);
    m.tri_material.push_back(f == 5 ? 1 : 0);
  }
  return m;
}

void expect_near_mesh(const Mesh& a, const Mesh& b, double tol) {
  ASSERT_EQ(a.positions.size(), b.positions.size());
  ASSERT_EQ(a.triangles.size(), b.triangles.size());
  ASSERT_EQ(a.has_uvs(), b.has_uvs());
  ASSERT_EQ(a.has_normals(), b.has_normals());
  for (size_t i = 0; i < a.positions.size(); ++i)
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(a.positions[i][k], b.positions[i][k], tol) << "vertex " << i;
  for (size_t i = 0; i < a.uvs.size(); ++i) {
    EXPECT_NEAR(a.uvs[i].x, b.uvs[i].x, tol);
    EXPECT_NEAR(a.uvs[i].y, b.uvs[i].y, tol);
  }
  for (size_t i = 0; i < a.normals.size(); ++i)
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(a.normals[i][k], b.normals[i][k], tol);
  EXPECT_EQ(a.triangles, b.triangles);
  ASSERT_EQ(a.tri_material.size(), b.tri_material.size());
  for (size_t t = 0; t < a.tri_material.size(); ++t) {
    const Material& ma = a.materials[a.tri_material[t]];
    const Material& mb = b.materials[b.tri_material[t]];
    EXPECT_EQ(ma.name, mb.name);
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(ma.base_color[k], mb.base_color[k], 1e-7);
    EXPECT_EQ(ma.base_color_texture, mb.base_color_texture);
  }
}

}  // namespace

// OBJ with vt/vn per corner, a quad (fan-triangulated), negative indices,
// two objects and materials from the .mtl beside it; UVs arrive v-down.
TEST(MeshObj, ReadsObjectsMaterialsAndCornerAttributes) {
  write_text("two.mtl", "newmtl red\nKd 1 0 0\nd 0.5\nnewmtl blue\nKd 0 0 1\nmap_Kd tex/blue.png\n");
  std::string p = write_text("two.obj",
                             "# test\nmtllib two.mtl\no first\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
                             "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 0 0 1\nvn 0 0 -1\n"
                             "usemtl red\nf 1/1/1 2/2/1 3/3/1 4/4/1\n"
                             "o second\nusemtl blue\nf -4/1/2 -2/3/2 -3/2/2\n");
  auto parts = read_mesh_parts(p);
  ASSERT_EQ(parts.size(), 2u);
  EXPECT_EQ(parts[0].name, "first");
  EXPECT_EQ(parts[1].name, "second");
  const Mesh& a = parts[0].mesh;
  EXPECT_EQ(a.positions.size(), 4u);
  EXPECT_EQ(a.triangles.size(), 2u);
  ASSERT_TRUE(a.has_uvs());
  ASSERT_TRUE(a.has_normals());
  EXPECT_DOUBLE_EQ(a.uvs[0].y, 1.0);  // vt 0 0 is the image's bottom-left: v-down 1
  EXPECT_DOUBLE_EQ(a.uvs[2].y, 0.0);
  ASSERT_EQ(a.materials.size(), 1u);
  EXPECT_EQ(a.materials[0].name, "red");
  EXPECT_DOUBLE_EQ(a.materials[0].base_color[0], 1.0);
  EXPECT_DOUBLE_EQ(a.materials[0].base_color[3], 0.5);
  const Mesh& b = parts[1].mesh;
  EXPECT_EQ(b.triangles.size(), 1u);
  EXPECT_EQ(b.materials[0].name, "blue");
  EXPECT_EQ(b.materials[0].base_color_texture, "tex/blue.png");
  EXPECT_DOUBLE_EQ(b.normals[0].z, -1.0);
  // read_mesh merges the parts: 4 + 3 vertices (the second object's corners
  // carry other normals, so they are split), both materials.
  Mesh all = read_mesh(p);
  EXPECT_EQ(all.positions.size(), 7u);
  EXPECT_EQ(all.triangles.size(), 3u);
  EXPECT_EQ(all.materials.size(), 2u);
}

// OBJ is read in chunks over threads, replayed in file order: any chunking
// gives the same parts, bit for bit, and the same first error. The text mixes
// every kind of line the fast reading takes or leaves (objects, materials,
// negative and forward indices, polygons, a vertex with w and colours, vt
// with one or three numbers, CRLF, backslash continuations, comments).
TEST(MeshObj, ChunkedReadingIsTheSame) {
  std::string text = "mtllib none.mtl\n";
  for (int k = 0; k < 40; ++k) {
    const std::string n = std::to_string(k);
    text += "o part" + n + "\r\nv 0 0 " + n + "\nv 1 0 " + n + " 1.0 0.5 0.5 0.5\nv 1 1 " + n + "\nv 0 \\\n 1 " + n +
            "\n# a comment\nvt 0\nvt 1 0 0\nvt 1 1\nvt 0 1\nvn 0 0 1\nusemtl m" + std::to_string(k % 3) +
            "\nf -4/-4/-1 -3/-3/-1 -2/-2/-1 -1/-1/-1\n\ng group\ns 1\nf -4 -2 -1\n";
  }
  auto same = [](const std::vector<NamedMesh>& a, const std::vector<NamedMesh>& b) {
    if (a.size() != b.size()) return false;
    for (size_t i = 0; i < a.size(); ++i) {
      const Mesh &x = a[i].mesh, &y = b[i].mesh;
      if (a[i].name != b[i].name || x.triangles != y.triangles || x.tri_material != y.tri_material ||
          x.positions.size() != y.positions.size() || x.uvs.size() != y.uvs.size() ||
          x.normals.size() != y.normals.size() || x.materials.size() != y.materials.size())
        return false;
      for (size_t v = 0; v < x.positions.size(); ++v)
        if (!(x.positions[v] == y.positions[v])) return false;
      for (size_t v = 0; v < x.uvs.size(); ++v)
        if (x.uvs[v].x != y.uvs[v].x || x.uvs[v].y != y.uvs[v].y) return false;
      for (size_t m = 0; m < x.materials.size(); ++m)
        if (x.materials[m].name != y.materials[m].name) return false;
    }
    return true;
  };
  const auto whole = detail::read_obj("t.obj", text, text.size() + 1);
  ASSERT_EQ(whole.size(), 40u);
  EXPECT_EQ(whole[3].mesh.triangles.size(), 3u);
  for (size_t chunk : {size_t{1}, size_t{7}, size_t{64}, size_t{1000}})
    EXPECT_TRUE(same(detail::read_obj("t.obj", text, chunk), whole)) << "chunks of " << chunk << " bytes";
  // An error in the middle: the same line reported however it is cut.
  const size_t mid = text.find('\n', text.size() / 2) + 1;
  std::string bad = text.substr(0, mid) + "v 1 two 3\n" + text.substr(mid);
  std::string first;
  for (size_t chunk : {bad.size() + 1, size_t{1}, size_t{13}, size_t{500}}) {
    std::string e = error_text([&] { detail::read_obj("bad.obj", bad, chunk); });
    if (first.empty()) first = e;
    EXPECT_EQ(e, first) << "chunks of " << chunk << " bytes";
  }
  EXPECT_NE(first.find("cannot parse 'two' as a number"), std::string::npos) << first;
}

// A vertex used with two different UVs becomes two vertices (glTF-style
// split); used twice with the same attributes it stays one.
TEST(MeshObj, SplitsVerticesWhereAttributesDiffer) {
  std::string p = write_text("seam.obj",
                             "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvt 0 0\nvt 0.5 0\nvt 1 1\n"
                             "f 1/1 2/2 3/3\nf 2/1 4/3 3/3\n");
  Mesh m = read_mesh(p);
  EXPECT_EQ(m.positions.size(), 5u);  // vertex 2 with vt 2 and vt 1
  EXPECT_EQ(m.triangles.size(), 2u);
  EXPECT_EQ(m.materials.size(), 1u);
  EXPECT_EQ(m.materials[0].name, "default");
  EXPECT_FALSE(m.has_normals());
}

// Double coordinates survive an OBJ write/read bit for bit (shortest
// round-trip formatting), and a missing .mtl only costs the colours.
TEST(MeshObj, RoundTripKeepsDoublesExactly) {
  Mesh m = cube();
  m.positions[0] = {0.1 + 1e-12, 1.0 / 3.0, -2.5e-300};
  std::string p = scratch("exact.obj").string();
  write_meshes(p, {NamedMesh{"cube", m, Json::object(), {}}});
  Mesh r = read_mesh(p);
  ASSERT_EQ(r.positions.size(), m.positions.size());
  for (size_t i = 0; i < m.positions.size(); ++i) EXPECT_TRUE(r.positions[i] == m.positions[i]) << i;
  expect_near_mesh(m, r, 1e-15);
  fs::remove(scratch("exact.mtl"));
  Mesh r2 = read_mesh(p);
  EXPECT_EQ(r2.materials.size(), 2u);
  EXPECT_EQ(r2.materials[1].name, "lid");
  EXPECT_DOUBLE_EQ(r2.materials[1].base_color[0], 0.8);  // default colour
}

// The OBJ text itself: header comments, mtllib, o per part, translation
// applied, usemtl on material change, v/vt/vn indices.
TEST(MeshObj, WrittenLayout) {
  Mesh tri;
  tri.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  tri.triangles = {{0, 1, 2}};
  NamedMesh a{"a", tri, Json::object(), {10, 0, -0.5}};
  std::string p = scratch("layout.obj").string();
  write_meshes(p, {a, NamedMesh{"", tri, Json::object(), {}}}, {"crackkit test", "second line"});
  EXPECT_EQ(read_file(p),
            "# crackkit test\n# second line\no a\nv 10 0 -0.5\nv 11 0 -0.5\nv 10 1 -0.5\nf 1 2 3\n"
            "o part_1\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 4 5 6\n");
  EXPECT_FALSE(fs::exists(scratch("layout.mtl")));  // no materials, no .mtl
  Mesh c = cube();
  std::string q = scratch("cube.obj").string();
  write_meshes(q, {NamedMesh{"cube", c, Json::object(), {}}}, {"h"});
  std::string text = read_file(q);
  EXPECT_EQ(text.substr(0, 24), "# h\nmtllib cube.mtl\no cu");
  EXPECT_NE(text.find("usemtl body\nf 1/1/1 2/2/2 3/3/3\n"), std::string::npos);
  EXPECT_NE(text.find("usemtl lid\nf 21/21/21 22/22/22 23/23/23\n"), std::string::npos);
  EXPECT_EQ(read_file(scratch("cube.mtl").string()),
            "# h\nnewmtl body\nKd 0.8 0.2 0.1\nd 1\nnewmtl lid\nKd 0.1 0.3 0.9\nd 0.5\nmap_Kd lid.png\n");
}

// Every refusal names the file and says what is wrong in one line.
TEST(MeshErrors, ObjErrorTextsArePinned) {
  EXPECT_EQ(read_error(scratch("missing.obj").string()), "missing.obj: cannot open: No such file or directory");
  EXPECT_EQ(read_error(write_text("m.xyz", "")), "m.xyz: unknown mesh format '.xyz' (known: .obj .off .ply .stl .gltf .glb .fbx .dae .x .3ds)");
  EXPECT_EQ(read_error(write_text("noext", "")), "noext: unknown mesh format (no extension; known: .obj .off .ply .stl .gltf .glb .fbx .dae .x .3ds)");
  EXPECT_EQ(read_error(write_text("empty.obj", "# nothing\nv 0 0 0\n")), "empty.obj: empty mesh: no triangles");
  EXPECT_EQ(read_error(write_text("range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 5\n")),
            "range.obj: line 4: vertex index 5 out of range (file has 3 vertices)");
  EXPECT_EQ(read_error(write_text("neg.obj", "v 0 0 0\nf -1 -2 -3\n")),
            "neg.obj: line 2: vertex index -2 out of range (file has 1 vertices)");
  EXPECT_EQ(read_error(write_text("vt.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/2 3/1\n")),
            "vt.obj: line 5: texture coordinate index 2 out of range (file has 1 texture coordinates)");
  EXPECT_EQ(read_error(write_text("nan.obj", "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n")),
            "nan.obj: line 2: non-finite vertex coordinate");
  EXPECT_EQ(read_error(write_text("inf.obj", "v 0 0 1e999\n")), "inf.obj: line 1: cannot parse '1e999' as a number");
  EXPECT_EQ(read_error(write_text("word.obj", "v 0 abc 0\n")), "word.obj: line 1: cannot parse 'abc' as a number");
  EXPECT_EQ(read_error(write_text("short.obj", "v 0 0\n")), "short.obj: line 1: expected 3 numbers after 'v'");
  EXPECT_EQ(read_error(write_text("two.obj", "v 0 0 0\nv 1 0 0\nf 1 2\n")),
            "two.obj: line 3: face with fewer than 3 vertices");
  EXPECT_EQ(read_error(write_text("zero.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n")),
            "zero.obj: line 4: bad face vertex '0'");
  EXPECT_EQ(read_error(write_text("lines.obj", "v 0 0 0\nv 1 0 0\nl 1 2\n")), "lines.obj: empty mesh: no triangles");
}

// OFF, PLY and STL (ASCII and binary) as OpenMesh itself writes them come
// back with the same geometry through our reader.
TEST(MeshOpenMesh, ReadsOffPlyStlWrittenByOpenMesh) {
  Mesh c = cube();
  OpenMesh::TriMesh_ArrayKernelT<> om;
  std::vector<OpenMesh::VertexHandle> vh;
  // Welded cube: OpenMesh's half-edge mesh wants one vertex per corner point.
  std::map<std::array<double, 3>, OpenMesh::VertexHandle> ids;
  for (const Vec3& p : c.positions) {
    auto [it, fresh] = ids.emplace(std::array<double, 3>{p.x, p.y, p.z}, OpenMesh::VertexHandle());
    if (fresh) it->second = om.add_vertex(OpenMesh::Vec3f(float(p.x), float(p.y), float(p.z)));
    vh.push_back(it->second);
  }
  for (const auto& t : c.triangles) om.add_face(vh[t[0]], vh[t[1]], vh[t[2]]);
  for (std::string name : {"c.off", "c.ply", "c.stl", "cb.ply", "cb.stl"}) {
    std::string real = name;
    OpenMesh::IO::Options opt;
    if (name[1] == 'b') {
      opt += OpenMesh::IO::Options::Binary;
      real = "c_bin" + name.substr(2);
    }
    std::string p = scratch(real).string();
    ASSERT_TRUE(OpenMesh::IO::write_mesh(om, p, opt)) << p;
    Mesh r = read_mesh(p);
    EXPECT_EQ(r.triangles.size(), 12u) << p;
    EXPECT_NEAR(signed_volume(r), 1.0, 1e-6) << p;
    EXPECT_NEAR(surface_area(r), 6.0, 1e-6) << p;
    EXPECT_TRUE(is_closed_manifold(r)) << p;
    EXPECT_EQ(r.materials.size(), 1u);
  }
}

// OpenMesh-format refusals name the file too.
TEST(MeshErrors, OffErrorTextsArePinned) {
  EXPECT_EQ(read_error(write_text("range.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n")),
            "range.off: index 7 out of range (file has 3 vertices)");
  EXPECT_EQ(read_error(write_text("nan.off", "OFF\n3 1 0\n0 0 0\n1 0 0\nnan 1 0\n3 0 1 2\n")),
            "nan.off: line 5: 'nan' is not a finite number");
  EXPECT_EQ(read_error(write_text("word.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                                              "property float y\nproperty float z\nelement face 1\n"
                                              "property list uchar int vertex_indices\nend_header\n"
                                              "0 0 0\n1 0 0\n0 x 0\n3 0 1 2\n")),
            "word.ply: line 12: 'x' is not a finite number");
  EXPECT_EQ(read_error(write_text("inf.stl", "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n"
                                             "vertex 1 0 inf\nvertex 0 1 0\nendloop\nendfacet\nendsolid t\n")),
            "inf.stl: line 5: 'inf' is not a finite number");
  {
    // Binary STL carries IEEE floats: a NaN arrives as a value.
    std::string stl(80, ' ');
    uint32_t n = 1;
    stl.append(reinterpret_cast<const char*>(&n), 4);
    float v[12] = {0, 0, 1, 0, 0, 0, 1, 0, 0, std::nanf(""), 1, 0};
    stl.append(reinterpret_cast<const char*>(v), 48);
    stl.append(2, '\0');
    EXPECT_EQ(read_error(write_text("nan.stl", stl)), "nan.stl: triangle 0: non-finite coordinate");
  }
  EXPECT_EQ(read_error(write_text("cut.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n")),
            "cut.off: truncated: the header promises 3 vertices and 1 faces");
  EXPECT_EQ(read_error(write_text("points.off", "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n")),
            "points.off: empty mesh: no triangles");
  EXPECT_EQ(read_error(write_text("garbage.ply", "this is not a ply file\n")),
            "garbage.ply: not a PLY file (no 'ply' line first)");
  // Header checks made before OpenMesh sees the file (FINDINGS F17, F18).
  EXPECT_EQ(read_error(write_text("kw.ply", "ply\nformat ascii 1.0\nprt vertex 8\nend_header\n")),
            "kw.ply: line 3: unknown PLY header keyword 'prt'");
  EXPECT_EQ(read_error(write_text("count.ply", "ply\nformat ascii 1.0\nelement vertex 99999999\nend_header\n")),
            "count.ply: line 3: element count 99999999 cannot fit in a 56-byte file");
  EXPECT_EQ(read_error(write_text("kw.off", "OFF\xa2\xa2\n3 1 0\n")), "kw.off: not an OFF file (bad keyword line)");
  EXPECT_EQ(read_error(write_text("corners.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n54888888881 0 1 2\n")),
            "corners.off: line 6: a face with 54888888881 corners on a line of 3 indices");
}

// GLB and glTF round trips: float precision, same triangles, attributes,
// materials; part names, translation and extras come back.
TEST(MeshGltf, RoundTripGlbAndGltf) {
  Mesh c = cube();
  Json extras = {{"volume", 1.0}, {"id", 7}, {"tags", {"a", "b"}}};
  for (std::string ext : {"glb", "gltf"}) {
    std::string p = scratch("cube." + ext).string();
    write_meshes(p, {NamedMesh{"cube", c, extras, {0, 2, 0}}, NamedMesh{"other", c, Json::object(), {}}}, {"x"});
    auto parts = read_mesh_parts(p);
    ASSERT_EQ(parts.size(), 2u);
    EXPECT_EQ(parts[0].name, "cube");
    EXPECT_EQ(parts[0].extras, extras);
    EXPECT_EQ(parts[1].name, "other");
    // The translation is applied on reading (world positions).
    Mesh moved = c;
    for (Vec3& v : moved.positions) v.y += 2;
    expect_near_mesh(moved, parts[0].mesh, 1e-6);
    expect_near_mesh(c, parts[1].mesh, 1e-6);
  }
}

// Written bytes are identical run to run, and a GLB read back and written
// again gives the same bytes (positions are floats in both).
TEST(MeshGltf, DeterministicBytes) {
  Mesh c = cube();
  for (std::string ext : {"glb", "gltf", "obj"}) {
    std::string a = scratch("d." + ext).string();
    write_meshes(a, {NamedMesh{"c", c, Json{{"k", 1}}, {1, 2, 3}}}, {"hdr"});
    std::string first = read_file(a);
    write_meshes(a, {NamedMesh{"c", c, Json{{"k", 1}}, {1, 2, 3}}}, {"hdr"});
    EXPECT_EQ(first, read_file(a)) << ext;
  }
  std::string a = scratch("again1.glb").string(), b = scratch("again2.glb").string();
  write_meshes(a, {NamedMesh{"c", c, Json::object(), {}}});
  auto parts = read_mesh_parts(a);
  write_meshes(b, parts);
  EXPECT_EQ(read_file(a), read_file(b));
}

// The GLB container: magic, version, total length, 4-byte aligned chunks,
// and the JSON the validator cares about (POSITION min/max, no byteStride on
// index views, buffer length a multiple of 4).
TEST(MeshGltf, GlbLayoutIsValid) {
  Mesh c = cube();
  std::string p = scratch("layout.glb").string();
  write_meshes(p, {NamedMesh{"c", c, Json::object(), {}}}, {"comment"});
  std::string bytes = read_file(p);
  ASSERT_GE(bytes.size(), 28u);
  auto u32 = [&](size_t off) {
    uint32_t v;
    std::memcpy(&v, bytes.data() + off, 4);
    return v;
  };
  EXPECT_EQ(bytes.substr(0, 4), "glTF");
  EXPECT_EQ(u32(4), 2u);
  EXPECT_EQ(u32(8), bytes.size());
  uint32_t json_len = u32(12);
  EXPECT_EQ(u32(16), 0x4E4F534Au);  // "JSON"
  EXPECT_EQ(json_len % 4, 0u);
  uint32_t bin_len = u32(20 + json_len);
  EXPECT_EQ(u32(24 + json_len), 0x004E4942u);  // "BIN\0"
  EXPECT_EQ(bin_len % 4, 0u);
  EXPECT_EQ(28 + json_len + bin_len, bytes.size());
  Json j = Json::parse(bytes.substr(20, json_len));
  EXPECT_EQ(j["asset"]["version"], "2.0");
  EXPECT_EQ(j["asset"]["extras"]["comments"][0], "comment");
  EXPECT_EQ(j["buffers"][0]["byteLength"].get<size_t>(), bin_len);
  EXPECT_FALSE(j["buffers"][0].contains("uri"));
  const Json& prim = j["meshes"][0]["primitives"][0];
  const Json& pos = j["accessors"][prim["attributes"]["POSITION"].get<int>()];
  EXPECT_EQ(pos["min"], Json::array({0.0, 0.0, 0.0}));
  EXPECT_EQ(pos["max"], Json::array({1.0, 1.0, 1.0}));
  for (const Json& v : j["bufferViews"]) {
    EXPECT_FALSE(v.contains("byteStride"));
    EXPECT_EQ(v.value("byteOffset", 0) % 4, 0);
  }
  EXPECT_EQ(j["meshes"][0]["primitives"].size(), 2u);  // one per material
  EXPECT_EQ(j["materials"][1]["name"], "lid");
  EXPECT_EQ(j["scene"], 0);
}

namespace {
// A hand-built glTF through tinygltf itself, to test what our writer never
// produces: rotation/scale transforms, a mirroring node, line primitives,
// bad indices, NaN positions.
struct GltfBuilder {
  tinygltf::Model model;
  std::vector<unsigned char> buf;
  GltfBuilder() {
    model.asset.version = "2.0";
    model.scenes.resize(1);
    model.defaultScene = 0;
  }
  int floats(const std::vector<float>& v, int type, int count) {
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = buf.size();
    view.byteLength = v.size() * 4;
    const unsigned char* p = reinterpret_cast<const unsigned char*>(v.data());
    buf.insert(buf.end(), p, p + v.size() * 4);
    model.bufferViews.push_back(view);
    tinygltf::Accessor a;
    a.bufferView = int(model.bufferViews.size()) - 1;
    a.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
    a.type = type;
    a.count = count;
    model.accessors.push_back(a);
    return int(model.accessors.size()) - 1;
  }
  int indices(const std::vector<uint16_t>& v) {
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = buf.size();
    view.byteLength = v.size() * 2;
    const unsigned char* p = reinterpret_cast<const unsigned char*>(v.data());
    buf.insert(buf.end(), p, p + v.size() * 2);
    while (buf.size() % 4) buf.push_back(0);
    model.bufferViews.push_back(view);
    tinygltf::Accessor a;
    a.bufferView = int(model.bufferViews.size()) - 1;
    a.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
    a.type = TINYGLTF_TYPE_SCALAR;
    a.count = v.size();
    model.accessors.push_back(a);
    return int(model.accessors.size()) - 1;
  }
  // A tetrahedron (outward CCW) with normals, as mesh 0.
  int tetra(int mode = TINYGLTF_MODE_TRIANGLES, float nan_at = 0) {
    std::vector<float> p = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
    if (nan_at) p[1] = std::nanf("");
    std::vector<float> n = {-1, -1, -1, 1, 0, 0, 0, 1, 0, 0, 0, 1};
    tinygltf::Primitive prim;
    prim.mode = mode;
    prim.attributes["POSITION"] = floats(p, TINYGLTF_TYPE_VEC3, 4);
    prim.attributes["NORMAL"] = floats(n, TINYGLTF_TYPE_VEC3, 4);
    prim.indices = indices({0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3});
    tinygltf::Mesh m;
    m.primitives.push_back(prim);
    model.meshes.push_back(m);
    return int(model.meshes.size()) - 1;
  }
  void node(int mesh, std::vector<double> t, std::vector<double> r, std::vector<double> s) {
    tinygltf::Node n;
    n.mesh = mesh;
    n.name = "n" + std::to_string(model.nodes.size());
    n.translation = t;
    n.rotation = r;
    n.scale = s;
    model.nodes.push_back(n);
    model.scenes[0].nodes.push_back(int(model.nodes.size()) - 1);
  }
  std::string save(const std::string& name) {
    tinygltf::Buffer b;
    b.data = buf;
    model.buffers.clear();
    if (!buf.empty()) model.buffers = {b};
    std::ostringstream out;
    tinygltf::TinyGLTF w;
    w.WriteGltfSceneToStream(&model, out, false, name.size() > 4 && name.substr(name.size() - 4) == ".glb");
    return write_text(name, out.str());
  }
};
}  // namespace

// Node transforms: rotation + scale + translation move the points; a
// mirroring scale keeps the surface outward (positive volume) and the
// normals follow the inverse-transpose.
TEST(MeshGltf, NodeTransformsAndMirroring) {
  GltfBuilder g;
  int mesh = g.tetra();
  const double s = std::sqrt(0.5);
  g.node(mesh, {5, 0, 0}, {0, 0, s, s}, {2, 2, 2});  // 90 degrees about z, x2, +5 x
  g.node(mesh, {}, {}, {-1, 1, 1});                  // mirror in x
  std::string p = g.save("xf.gltf");
  auto parts = read_mesh_parts(p);
  ASSERT_EQ(parts.size(), 2u);
  const Mesh& a = parts[0].mesh;
  EXPECT_NEAR(a.positions[1].x, 5.0, 1e-12);  // (1,0,0) -> rot (0,1,0) -> x2 -> +5
  EXPECT_NEAR(a.positions[1].y, 2.0, 1e-12);
  EXPECT_NEAR(signed_volume(a), 8.0 / 6.0, 1e-9);
  EXPECT_NEAR(a.normals[1].y, 1.0, 1e-9);  // normal (1,0,0) rotated to +y
  const Mesh& b = parts[1].mesh;
  EXPECT_NEAR(signed_volume(b), 1.0 / 6.0, 1e-9);  // winding flipped back to outward
  EXPECT_TRUE(is_closed_manifold(b));
  EXPECT_NEAR(b.normals[1].x, -1.0, 1e-9);
  EXPECT_NEAR(b.normals[0].x, 1.0 / std::sqrt(3.0), 1e-9);
}

// glTF refusals, each pinned.
TEST(MeshErrors, GltfErrorTextsArePinned) {
  {
    GltfBuilder g;
    g.node(g.tetra(TINYGLTF_MODE_LINE), {}, {}, {});
    EXPECT_EQ(read_error(g.save("lines.glb")), "lines.glb: no triangle primitives (only points or lines)");
  }
  {
    GltfBuilder g;
    int m = g.tetra();
    g.model.accessors[g.model.meshes[m].primitives[0].indices].count = 12;
    g.buf[g.model.bufferViews[2].byteOffset] = 9;  // first index -> 9
    g.node(m, {}, {}, {});
    EXPECT_EQ(read_error(g.save("index.gltf")), "index.gltf: mesh 0 primitive 0: index 9 out of range (4 vertices)");
  }
  {
    GltfBuilder g;
    g.node(g.tetra(TINYGLTF_MODE_TRIANGLES, 1), {}, {}, {});
    EXPECT_EQ(read_error(g.save("nan.glb")), "nan.glb: vertex 0: non-finite coordinate");
  }
  {
    GltfBuilder g;
    int m = g.tetra();
    g.model.accessors[0].count = 40;  // reaches past its view
    g.node(m, {}, {}, {});
    EXPECT_EQ(read_error(g.save("past.gltf")),
              "past.gltf: mesh 0 primitive 0 POSITION: accessor reaches past the end of its buffer");
  }
  {
    GltfBuilder g;
    g.node(-1, {}, {}, {});
    EXPECT_EQ(read_error(g.save("nomesh.glb")), "nomesh.glb: empty mesh: no triangles");
  }
  {
    GltfBuilder g;
    g.node(g.tetra(), {}, {}, {});
    g.model.extensionsRequired = {"KHR_draco_mesh_compression"};
    g.model.extensionsUsed = {"KHR_draco_mesh_compression"};
    EXPECT_EQ(read_error(g.save("draco.gltf")),
              "draco.gltf: requires extension KHR_draco_mesh_compression, which crackkit does not read (decompress it first)");
  }
  EXPECT_EQ(read_error(write_text("bad.gltf", "{ not json")).substr(0, 41), "bad.gltf: not a readable gltf file (tinyg");
  EXPECT_EQ(read_error(write_text("bad.glb", "glTF....")).substr(0, 39), "bad.glb: not a readable glb file (tinyg");
}

// The writer refuses what it cannot write faithfully, and leaves no file.
TEST(MeshErrors, WriterRefusals) {
  Mesh empty;
  std::string p = scratch("never.glb").string();
  EXPECT_EQ(error_text([&] { write_meshes(p, {NamedMesh{"e", empty, Json::object(), {}}}); }),
            p + ": part 'e': no triangles to write");
  EXPECT_EQ(error_text([&] { write_meshes(p, {}); }), p + ": nothing to write: no mesh parts");
  Mesh c = cube();
  c.positions[3].x = std::nan("");
  EXPECT_EQ(error_text([&] { write_meshes(p, {NamedMesh{"c", c, Json::object(), {}}}); }),
            p + ": part 'c': non-finite coordinate");
  EXPECT_FALSE(fs::exists(p));
  EXPECT_EQ(error_text([&] { write_meshes(scratch("x.stl").string(), {NamedMesh{"c", cube(), Json::object(), {}}}); }),
            scratch("x.stl").string() + ": cannot write meshes as '.stl' (use .obj, .gltf or .glb)");
  std::string nodir = error_text([&] { write_meshes(scratch("no/such/x.obj").string(), {NamedMesh{"c", cube(), Json::object(), {}}}); });
  EXPECT_NE(nodir.find("directory does not exist"), std::string::npos) << nodir;
  for (const auto& e : fs::directory_iterator(scratch("")))
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
}
