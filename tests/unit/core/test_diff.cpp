// crackdiff's library: the JSON walk, the mesh comparison, file dispatch and
// following the files a JSON names (docs/crackdiff.md).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "crackkit/diff.hpp"
#include "crackkit/error.hpp"
#include "crackkit/files.hpp"

using namespace crackkit;
namespace fs = std::filesystem;

namespace {
fs::path scratch_dir() {
  fs::path d = fs::temp_directory_path() / ("crackkit_diff_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}
std::string put(const std::string& name, const std::string& bytes) {
  fs::path p = scratch_dir() / name;
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << bytes;
  return p.string();
}
Json grow_doc() {
  Json j = make_header("crackkit.grow", 1, "crackgrow");
  j["grid"] = {16, 16};
  j["cracks"] = Json::array();
  j["cracks"].push_back({{"id", 0}, {"kind", "root"}, {"path", {{1, 1}, {2, 2}}}, {"force", 1.5}});
  j["cracks"].push_back({{"id", 7}, {"kind", "branch"}, {"path", {{2, 2}, {3, 2}}}, {"force", 0.25}});
  return j;
}
// A unit cube, outward triangles, optionally moved along x.
NamedMesh cube(const std::string& name, double dx = 0, double top = 1) {
  NamedMesh p;
  p.name = name;
  Mesh& m = p.mesh;
  for (int i = 0; i < 8; ++i)
    m.positions.push_back({(i & 1) + dx, double((i >> 1) & 1), (i >> 2) & 1 ? top : 0.0});
  m.triangles = {{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6}, {0, 1, 5}, {0, 5, 4},
                 {1, 3, 7}, {1, 7, 5}, {3, 2, 6}, {3, 6, 7}, {2, 0, 4}, {2, 4, 6}};
  m.tri_material.assign(12, 0);
  m.materials = {Material{}};
  return p;
}
int error_code(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return static_cast<int>(e.code());
  }
  return 0;
}
}  // namespace

// The tolerance is absolute near zero and relative for large values.
TEST(Diff, ToleranceIsAbsoluteNearZeroRelativeForLarge) {
  EXPECT_TRUE(numbers_close(0.0, 1e-7, 1e-6));
  EXPECT_FALSE(numbers_close(0.0, 2e-6, 1e-6));
  EXPECT_TRUE(numbers_close(1e6, 1e6 + 0.5, 1e-6));
  EXPECT_FALSE(numbers_close(1e6, 1e6 + 2, 1e-6));
  EXPECT_FALSE(numbers_close(1.0, std::nan(""), 1.0));
}

// Identical documents are the same, and the generator never counts.
TEST(Diff, JsonSameIgnoresGenerator) {
  Json a = grow_doc(), b = grow_doc();
  b["generator"] = "crackgrow 99.0.0";
  DiffReport r = diff_json(a, b);
  EXPECT_TRUE(r.same());
  EXPECT_EQ(r.text(1e-6), "");
  // The largest difference over all numbers compared is still tracked (0 here).
  EXPECT_FALSE(r.max_path.empty());
  EXPECT_EQ(r.max_abs, 0.0);
}

// A number just inside the tolerance passes, just outside fails, and the
// summary names the crack by id, the JSON path and the largest difference.
TEST(Diff, JsonNumberNamesEntityPathAndLargest) {
  Json a = grow_doc(), b = grow_doc();
  b["cracks"][1]["force"] = 0.25 + 5e-7;
  EXPECT_TRUE(diff_json(a, b).same());
  b["cracks"][1]["force"] = 0.25 + 5e-3;
  DiffReport r = diff_json(a, b);
  EXPECT_FALSE(r.same());
  EXPECT_EQ(r.differences, 1u);
  EXPECT_EQ(r.first_entity, "crack 7");
  EXPECT_EQ(r.first_path, "cracks[1].force");
  EXPECT_EQ(r.max_path, "cracks[1].force");
  EXPECT_NEAR(r.max_abs, 5e-3, 1e-12);
  std::string t = r.text(1e-6);
  EXPECT_NE(t.find("cracks: 2 vs 2"), std::string::npos) << t;
  EXPECT_NE(t.find("first difference: crack 7: cracks[1].force: 0.25 vs 0.255"), std::string::npos) << t;
}

// Integers (grid nodes, ids) must be equal exactly, whatever the tolerance.
TEST(Diff, JsonIntegersAreExact) {
  Json a = grow_doc(), b = grow_doc();
  b["cracks"][0]["path"][1][0] = 3;
  DiffOptions loose;
  loose.tol = 0.9;
  DiffReport r = diff_json(a, b, loose);
  EXPECT_FALSE(r.same());
  EXPECT_EQ(r.first_path, "cracks[0].path[1][0]");
  EXPECT_EQ(r.first, "2 vs 3");
}

// Missing keys, extra keys, type changes and array lengths are structural differences.
TEST(Diff, JsonStructure) {
  Json a = grow_doc();
  Json b = a;
  b["cracks"][0].erase("kind");
  b["cracks"][1]["extra"] = true;
  b["grid"] = "16x16";
  b["cracks"][1]["path"].push_back({4, 2});
  DiffReport r = diff_json(a, b);
  EXPECT_EQ(r.differences, 4u);
  EXPECT_EQ(r.first_path, "cracks[0].kind");
  EXPECT_EQ(r.first, "only in A (\"root\")");
  EXPECT_EQ(r.first_entity, "crack 0");
  Json c = a;
  c["cracks"].push_back(c["cracks"][0]);
  DiffReport rc = diff_json(a, c);
  EXPECT_EQ(rc.first_path, "cracks");
  EXPECT_EQ(rc.first, "array length 2 vs 3");
  EXPECT_EQ(rc.counts.front(), "cracks: 2 vs 3");
}

// Nested entity lists are named through their parents and counted in total.
TEST(Diff, JsonNestedEntitiesAndCounts) {
  Json a = make_header("crackkit.layers", 1, "cracklayer");
  a["layers"] = Json::array();
  for (int l = 0; l < 2; ++l) a["layers"].push_back({{"index", l}, {"depth", -0.1 * l}, {"cracks", grow_doc()["cracks"]}});
  Json b = a;
  b["layers"][1]["cracks"][0]["end"] = "edge";
  DiffReport r = diff_json(a, b);
  EXPECT_EQ(r.first_entity, "layer 1, crack 0");
  EXPECT_EQ(r.first_path, "layers[1].cracks[0].end");
  ASSERT_EQ(r.counts.size(), 2u);
  EXPECT_EQ(r.counts[0], "layers: 2 vs 2");
  EXPECT_EQ(r.counts[1], "layers[*].cracks: 4 vs 4");
}

// --ignore keys are skipped at any depth.
TEST(Diff, JsonIgnoreKeys) {
  Json a = grow_doc(), b = grow_doc();
  b["cracks"][0]["force"] = 9.0;
  DiffOptions opt;
  opt.ignore.push_back("force");
  EXPECT_TRUE(diff_json(a, b, opt).same());
}

// Meshes: same, moved (positions within/outside tolerance), and a missing part
// with counts, volume and area in the summary.
TEST(Diff, MeshParts) {
  std::vector<NamedMesh> a = {cube("volume_0"), cube("volume_1", 2)};
  EXPECT_TRUE(diff_mesh_parts(a, a).same());
  std::vector<NamedMesh> b = {cube("volume_0"), cube("volume_1", 2 + 1e-9)};
  EXPECT_TRUE(diff_mesh_parts(a, b).same());
  b = {cube("volume_0"), cube("volume_1", 2, 1.5)};
  DiffReport r = diff_mesh_parts(a, b);
  EXPECT_FALSE(r.same());
  EXPECT_EQ(r.first_entity, "part volume_1");
  EXPECT_EQ(r.first_path, "parts[1].positions[4][2]");
  EXPECT_DOUBLE_EQ(r.max_abs, 0.5);
  std::string t = r.text(1e-6);
  EXPECT_NE(t.find("volume: 2 vs 2.5"), std::string::npos) << t;
  EXPECT_NE(t.find("part volume_1: volume: 1 vs 1.5"), std::string::npos) << t;
  std::vector<NamedMesh> c = {cube("volume_0")};
  DiffReport rc = diff_mesh_parts(a, c);
  EXPECT_EQ(rc.first, "part count 2 vs 1");
  EXPECT_NE(rc.text(1e-6).find("triangles: 24 vs 12"), std::string::npos);
}

// Winding, material and extras differences are differences too.
TEST(Diff, MeshTrianglesMaterialsExtras) {
  std::vector<NamedMesh> a = {cube("p")};
  auto b = a;
  std::swap(b[0].mesh.triangles[3][1], b[0].mesh.triangles[3][2]);
  DiffReport r = diff_mesh_parts(a, b);
  EXPECT_EQ(r.first_path, "parts[0].triangles[3]");
  b = a;
  b[0].mesh.materials[0].name = "interior";
  EXPECT_EQ(diff_mesh_parts(a, b).first_path, "parts[0].triangles[0].material");
  b = a;
  b[0].extras["volume"] = 1.0;
  EXPECT_EQ(diff_mesh_parts(a, b).first_path, "parts[0].extras.volume");
}

// Files: a PATTERN.json pair is compared and the OBJ it names is followed; a
// difference only in the OBJ makes the pair differ. --no-follow stops there.
TEST(Diff, FilesFollowReferencedObj) {
  std::vector<NamedMesh> parts = {cube("volume_0")};
  fs::create_directories(scratch_dir() / "A");
  write_meshes((scratch_dir() / "A/pattern.obj").string(), parts);
  parts[0].mesh.positions[7].z = 1.25;
  fs::create_directories(scratch_dir() / "B");
  write_meshes((scratch_dir() / "B/pattern.obj").string(), parts);
  Json p = make_header("crackkit.pattern", 1, "crackmesh");
  p["obj"] = "pattern.obj";
  p["volumes"] = {{{"id", 0}, {"triangles", {0, 12}}, {"volume", 1.0}}};
  std::string a = put("A/pattern.json", dump_canonical(p)), b = put("B/pattern.json", dump_canonical(p));
  DiffReport r = diff_files(a, b);
  EXPECT_EQ(r.differences, 0u);
  ASSERT_EQ(r.referenced.size(), 1u);
  EXPECT_FALSE(r.same());
  EXPECT_EQ(r.referenced[0].kind, "mesh");
  std::string t = r.text(1e-6);
  EXPECT_NE(t.find("same (crackkit.pattern), but files it names differ"), std::string::npos) << t;
  EXPECT_NE(t.find("pattern.obj"), std::string::npos) << t;
  DiffOptions nf;
  nf.follow = false;
  EXPECT_TRUE(diff_files(a, b, nf).same());
}

// Unreadable files are BadInput, other formats and non-crackkit JSON Usage
// (crackdiff exits 2 for both).
TEST(Diff, FilesRefuseOtherFormats) {
  std::string g = put("g.json", dump_canonical(grow_doc()));
  Json cells = make_header("crackkit.cells", 1, "crackvolumize");
  std::string c = put("c.json", dump_canonical(cells));
  std::string pkg = put("package.json", "{\"name\": \"x\", \"version\": \"1.0.0\"}");
  std::string broken = put("broken.json", "{\"format\": \"crackkit.grow\", ");
  std::string png = put("t.png", "\x89PNG\r\n");
  EXPECT_EQ(error_code([&] { diff_files(g, c); }), 2);
  EXPECT_EQ(error_code([&] { diff_files(g, pkg); }), 2);
  EXPECT_EQ(error_code([&] { diff_files(g, png); }), 2);
  EXPECT_EQ(error_code([&] { diff_files(g, broken); }), 1);
  EXPECT_EQ(error_code([&] { diff_files(g, (scratch_dir() / "missing.json").string()); }), 1);
  EXPECT_EQ(error_code([&] { diff_files(g, g); }), 0);
}

// The same surface with vertices renumbered and triangles reordered (winding
// kept) is the same; a flipped triangle is not.
TEST(Diff, MeshOrderDoesNotMatterWindingDoes) {
  std::vector<NamedMesh> a = {cube("p")};
  auto b = a;
  Mesh& m = b[0].mesh;
  // Renumber vertex i as 7 - i and rotate/reorder the triangles.
  std::reverse(m.positions.begin(), m.positions.end());
  for (auto& t : m.triangles) {
    for (auto& v : t) v = 7 - v;
    std::rotate(t.begin(), t.begin() + 1, t.end());
  }
  std::reverse(m.triangles.begin(), m.triangles.end());
  DiffReport r = diff_mesh_parts(a, b);
  EXPECT_TRUE(r.same()) << r.text(1e-6);
  std::swap(m.triangles[0][0], m.triangles[0][1]);
  EXPECT_FALSE(diff_mesh_parts(a, b).same());
}
