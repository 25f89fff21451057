// read_pattern / read_library on a tiny hand-written pattern: two unit boxes
// side by side sharing their wall (the smallest pattern with a neighbour).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "crackkit/crackmesh.hpp"
#include "crackkit/error.hpp"
#include "crackkit/files.hpp"
#include "crackkit/json.hpp"
#include "crackkit/pattern.hpp"

using namespace crackkit;
namespace fs = std::filesystem;

namespace {
fs::path scratch_dir(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("crackkit_cells_pio_" + std::to_string(::getpid())) / name;
  fs::create_directories(d);
  return d;
}
void put(const fs::path& p, const std::string& s) {
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << s;
}
std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), Exit::BadInput);
    return e.message();
  }
  return "(no error)";
}

// 12 vertices: x in {0,1,2}, y in {0,1}, z in {0,-1}; index = 1 + x + 3y + 6(z<0).
int vid(int x, int y, int z) { return 1 + x + 3 * y + 6 * (z < 0 ? 1 : 0); }
// Outward triangles of the box [x0,x0+1] x [0,1] x [-1,0].
std::string box_faces(int x0) {
  int a = x0, b = x0 + 1;
  auto q = [&](int p0, int p1, int p2, int p3) {
    return "f " + std::to_string(p0) + " " + std::to_string(p1) + " " + std::to_string(p2) + "\nf " +
           std::to_string(p0) + " " + std::to_string(p2) + " " + std::to_string(p3) + "\n";
  };
  std::string s;
  s += q(vid(a, 0, 0), vid(b, 0, 0), vid(b, 1, 0), vid(a, 1, 0));      // top z=0, +z
  s += q(vid(a, 0, -1), vid(a, 1, -1), vid(b, 1, -1), vid(b, 0, -1));  // bottom, -z
  s += q(vid(a, 0, 0), vid(a, 0, -1), vid(b, 0, -1), vid(b, 0, 0));    // y=0, -y
  s += q(vid(a, 1, 0), vid(b, 1, 0), vid(b, 1, -1), vid(a, 1, -1));    // y=1, +y
  s += q(vid(a, 0, 0), vid(a, 1, 0), vid(a, 1, -1), vid(a, 0, -1));    // x=a, -x
  s += q(vid(b, 0, 0), vid(b, 0, -1), vid(b, 1, -1), vid(b, 1, 0));    // x=b, +x
  return s;
}
std::string two_boxes_obj() {
  std::string s = "# crackkit pattern (hand-written test)\n";
  for (int z : {0, -1})
    for (int y = 0; y < 2; ++y)
      for (int x = 0; x < 3; ++x) s += "v " + std::to_string(x) + " " + std::to_string(y) + " " + std::to_string(z) + "\n";
  s += "o volume_0\n" + box_faces(0) + "o volume_1\n" + box_faces(1);
  return s;
}
std::string two_boxes_json(const std::string& ranges_b = "[12,12]") {
  return R"({"format": "crackkit.pattern", "version": 1, "generator": "hand 1",
  "texture": "flat2", "material": "glass", "impact_uv": [0.5, 0.5], "depth": 1.0,
  "layer_depths": [0.0, 1.0], "obj": "p.obj", "grid": [3, 2], "mode": "rect",
  "volumes": [
    {"id": 0, "triangles": [0, 12], "volume": 1.0, "centroid": [0.5, 0.5, -0.5], "neighbours": [1], "outside": true},
    {"id": 1, "triangles": )" + ranges_b + R"(, "volume": 1.0, "centroid": [1.5, 0.5, -0.5], "neighbours": [0]}]})";
}
}  // namespace

// Both volumes come back as their own meshes, closed and outward (volume +1),
// with the ranges, neighbours and extent of the file.
TEST(PatternIo, ReadsTwoBoxes) {
  fs::path d = scratch_dir("two");
  put(d / "p.obj", two_boxes_obj());
  put(d / "pattern.json", two_boxes_json());
  Pattern p = read_pattern((d / "pattern.json").string());
  ASSERT_EQ(p.volumes.size(), 2u);
  EXPECT_EQ(p.texture, "flat2");
  EXPECT_EQ(p.material, "glass");
  EXPECT_EQ(p.mode, "rect");
  EXPECT_EQ(p.grid_w, 3);
  EXPECT_EQ(p.obj, (d / "p.obj").lexically_normal().string());
  for (const PatternVolume& v : p.volumes) {
    EXPECT_EQ(v.mesh.positions.size(), 8u);
    EXPECT_EQ(v.mesh.triangles.size(), 12u);
    // Signed volume by the divergence theorem, computed here so the test does
    // not depend on another component.
    double vol = 0;
    for (auto t : v.mesh.triangles) {
      Vec3 a = v.mesh.positions[t[0]], b = v.mesh.positions[t[1]], c = v.mesh.positions[t[2]];
      vol += dot(a, cross(b, c)) / 6.0;
    }
    EXPECT_NEAR(vol, 1.0, 1e-12);
  }
  EXPECT_EQ(p.volumes[1].first_triangle, 12);
  EXPECT_EQ(p.volumes[0].neighbours, std::vector<int>{1});
  EXPECT_TRUE(p.volumes[0].outside);
  EXPECT_FALSE(p.volumes[1].outside);
  EXPECT_EQ(p.extent.lo.x, 0.0);
  EXPECT_EQ(p.extent.hi.x, 2.0);
  EXPECT_EQ(p.extent.lo.z, -1.0);
}

// A range that disagrees with the OBJ's objects, or falls outside it, is refused naming both.
TEST(PatternIo, RefusesBadRanges) {
  fs::path d = scratch_dir("bad");
  put(d / "p.obj", two_boxes_obj());
  put(d / "a.json", two_boxes_json("[10,12]"));
  EXPECT_EQ(error_of([&] { read_pattern((d / "a.json").string()); }),
            (d / "a.json").string() + ": volumes[1].triangles: [10, 12] does not match object volume_1 in " +
                (d / "p.obj").string() + " ([12, 12])");
  put(d / "b.json", two_boxes_json("[20,12]"));
  EXPECT_EQ(error_of([&] { read_pattern((d / "b.json").string()); }),
            (d / "b.json").string() + ": volumes[1].triangles: range [20, 12] is not inside " + (d / "p.obj").string() +
                " (24 triangles; a closed volume has at least 4)");
  put(d / "c.json", R"({"format": "crackkit.cells", "version": 1, "generator": "x"})");
  EXPECT_EQ(error_of([&] { read_pattern((d / "c.json").string()); }),
            (d / "c.json").string() + ": format is \"crackkit.cells\", expected \"crackkit.pattern\"");
  put(d / "q.obj", "v 0 0 nan\n");
  put(d / "d.json", std::string(two_boxes_json()).replace(two_boxes_json().find("p.obj"), 5, "q.obj"));
  EXPECT_EQ(error_of([&] { read_pattern((d / "d.json").string()); }),
            (d / "q.obj").string() + ": line 1: non-finite coordinate");
}

// Library entries resolve against library.json's folder; the pattern they name loads.
TEST(PatternIo, ReadsLibraryWithRelativePaths) {
  fs::path d = scratch_dir("lib");
  put(d / "fig35" / "c" / "p.obj", two_boxes_obj());
  put(d / "fig35" / "c" / "pattern.json", two_boxes_json());
  put(d / "library.json", R"({"format": "crackkit.library", "version": 1, "generator": "hand 1",
    "entries": [{"texture": "fig35", "material": "glass", "impact": [0.5, 0.5], "pattern": "fig35/c/pattern.json"}]})");
  Library lib = read_library((d / "library.json").string());
  ASSERT_EQ(lib.entries.size(), 1u);
  EXPECT_EQ(lib.entries[0].pattern, (d / "fig35/c/pattern.json").string());
  EXPECT_EQ(lib.entries[0].impact.x, 0.5);
  EXPECT_EQ(read_pattern(lib.entries[0].pattern).volumes.size(), 2u);
  put(d / "bad.json", R"({"format": "crackkit.library", "version": 2, "generator": "hand 1", "entries": []})");
  EXPECT_EQ(error_of([&] { read_library((d / "bad.json").string()); }),
            (d / "bad.json").string() + ": crackkit.library version 2 is newer than this tool reads (1)");
  put(d / "empty.json", R"({"format": "crackkit.library", "version": 1, "generator": "hand 1", "entries": []})");
  EXPECT_EQ(error_of([&] { read_library((d / "empty.json").string()); }),
            (d / "empty.json").string() + ": entries: empty (a library needs at least one pattern)");
}

// A pattern made in memory (pattern_of) is the pattern crackmesh's files give
// back: the same volumes, the same bits, on the golden pipeline's cells.
TEST(PatternIo, InMemoryPatternIsWhatTheFilesGive) {
  const std::string dir = ::testing::TempDir() + "pattern_of_" + std::to_string(::getpid());
  std::filesystem::create_directories(dir);
  for (const char* name : {"fig35_0.3_0.6", "plate_0.5_0.5"}) {
    SCOPED_TRACE(name);
    const std::string cells = std::string(CRACKKIT_SOURCE_DIR) + "/tests/golden/ref/lib/" + name + ".cells.json";
    MeshOptions o;
    o.inputs = {cells};
    o.output = dir + "/" + name + ".obj";
    run_crackmesh(o, {});
    const Pattern read = read_pattern(dir + "/" + name + ".json");
    const CellsDoc d = cells_from_json(parse_json(read_file(cells), cells), cells);
    const Pattern mem = pattern_of(mesh_pattern(d, cells, MeshParams{}), d);
    EXPECT_EQ(mem.texture, read.texture);
    EXPECT_EQ(mem.material, read.material);
    EXPECT_EQ(mem.mode, read.mode);
    EXPECT_EQ(mem.texture_sha256, read.texture_sha256);
    EXPECT_EQ(mem.impact_uv.x, read.impact_uv.x);
    EXPECT_EQ(mem.impact_uv.y, read.impact_uv.y);
    EXPECT_EQ(mem.depth, read.depth);
    EXPECT_EQ(mem.layer_depths, read.layer_depths);
    EXPECT_EQ(mem.grid_w, read.grid_w);
    EXPECT_EQ(mem.wall_triangles, read.wall_triangles);
    for (int c = 0; c < 3; ++c) {
      EXPECT_EQ(mem.extent.lo[c], read.extent.lo[c]);
      EXPECT_EQ(mem.extent.hi[c], read.extent.hi[c]);
    }
    ASSERT_EQ(mem.volumes.size(), read.volumes.size());
    for (size_t k = 0; k < mem.volumes.size(); ++k) {
      const PatternVolume &a = mem.volumes[k], &b = read.volumes[k];
      EXPECT_EQ(a.id, b.id);
      EXPECT_EQ(a.first_triangle, b.first_triangle);
      EXPECT_EQ(a.triangle_count, b.triangle_count);
      EXPECT_EQ(a.neighbours, b.neighbours);
      EXPECT_EQ(a.outside, b.outside);
      ASSERT_EQ(a.mesh.positions.size(), b.mesh.positions.size());
      for (size_t i = 0; i < a.mesh.positions.size(); ++i)
        for (int c = 0; c < 3; ++c) ASSERT_EQ(a.mesh.positions[i][c], b.mesh.positions[i][c]) << "volume " << a.id;
      EXPECT_EQ(a.mesh.triangles, b.mesh.triangles);
      EXPECT_NEAR(a.volume, b.volume, 1e-12 * std::abs(b.volume));  // PATTERN.json rounds it
    }
  }
  std::filesystem::remove_all(dir);
}
