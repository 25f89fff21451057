// The bundled meshes (data/meshes, made by `crackdata meshes`): each reads,
// has the shape contract of data/README.md (closed with positive volume, or
// open and consistently oriented; centred; unit scale; UVs), and survives a
// round trip through every format the writers produce.
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <map>

#include "crackkit/mesh.hpp"

using namespace crackkit;
namespace fs = std::filesystem;

namespace {
struct Expect {
  const char* file;
  bool closed;
  long euler;  // V - E + F: 2 for a sphere, 0 for the cup's torus, 1 for a disc
};
const Expect kMeshes[] = {{"plate.obj", true, 2},  {"bowl.obj", true, 2},  {"cup.obj", true, 0},
                          {"icosphere.obj", true, 2}, {"box.obj", true, 2}, {"heart.obj", true, 2},
                          {"open_bowl.obj", false, 1}};

std::string data(const std::string& f) { return std::string(CRACKKIT_SOURCE_DIR) + "/data/meshes/" + f; }
fs::path scratch(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("crackkit_mesh_bundled_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d / name;
}
}  // namespace

// Every file is there and nothing unexpected is (each OBJ with its .mtl).
TEST(MeshBundled, SetIsComplete) {
  size_t obj = 0;
  for (const auto& e : fs::directory_iterator(std::string(CRACKKIT_SOURCE_DIR) + "/data/meshes"))
    if (e.path().extension() == ".obj") {
      ++obj;
      EXPECT_TRUE(fs::exists(fs::path(e.path()).replace_extension(".mtl"))) << e.path();
    }
  EXPECT_EQ(obj, std::size(kMeshes));
}

// Shape contract: closed ones are closed 2-manifolds with positive volume
// and the expected topology; the open bowl is a consistently oriented disc
// whose only boundary is its rim; all centred, 1-2 units, with UVs/normals.
TEST(MeshBundled, ShapeContract) {
  for (const Expect& e : kMeshes) {
    SCOPED_TRACE(e.file);
    Mesh m = read_mesh(data(e.file));
    ManifoldReport r = check_manifold(m);
    EXPECT_EQ(r.closed_manifold(), e.closed) << r.summary();
    EXPECT_EQ(r.misoriented_edges, 0u);
    EXPECT_EQ(r.nonmanifold_edges, 0u);
    EXPECT_EQ(r.degenerate_triangles, 0u);
    EXPECT_EQ(euler_characteristic(m), e.euler);
    if (e.closed) EXPECT_GT(signed_volume(m), 0.0);
    Bounds b = bounds(m);
    double largest = 0;
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(b.lo[k] + b.hi[k], 0.0, 1e-6) << "axis " << k;
      largest = std::max(largest, b.hi[k] - b.lo[k]);
    }
    EXPECT_GE(largest, 1.0);
    EXPECT_LE(largest, 2.0);
    EXPECT_TRUE(m.has_uvs());
    EXPECT_TRUE(m.has_normals());
    // The icosphere's seam triangles wrap past u = 1 (repeat); all else in [0,1].
    const double umax = std::string(e.file) == "icosphere.obj" ? 1.2 : 1.0;
    for (const Vec2& t : m.uvs) {
      EXPECT_GE(t.x, 0.0);
      EXPECT_LE(t.x, umax);
      EXPECT_GE(t.y, 0.0);
      EXPECT_LE(t.y, 1.0);
    }
    // Vertex normals agree with the winding (outward) on every triangle.
    size_t against = 0;
    for (const auto& t : m.triangles) {
      Vec3 g = cross(m.positions[t[1]] - m.positions[t[0]], m.positions[t[2]] - m.positions[t[0]]);
      if (dot(g, m.normals[t[0]] + m.normals[t[1]] + m.normals[t[2]]) <= 0) ++against;
    }
    EXPECT_EQ(against, 0u);
    EXPECT_EQ(m.materials.size(), 1u);
  }
}

// Specific shapes: the heart is about 1.8k triangles, the sphere's volume
// is just under the true ball's, the box's exact, the cup's handle makes it
// genus 1 (checked above), the open bowl's rim is one loop of 64 edges, and
// the plate is thin (height well under a tenth of its width... plus rim).
TEST(MeshBundled, KnownMeasures) {
  Mesh heart = read_mesh(data("heart.obj"));
  EXPECT_GE(heart.triangles.size(), 1700u);
  EXPECT_LE(heart.triangles.size(), 1900u);
  Mesh sphere = read_mesh(data("icosphere.obj"));
  double ball = 4.0 / 3.0 * M_PI * 0.8 * 0.8 * 0.8;
  EXPECT_LT(signed_volume(sphere), ball);
  EXPECT_GT(signed_volume(sphere), 0.98 * ball);
  EXPECT_NEAR(surface_area(sphere), 4 * M_PI * 0.64, 0.02 * 4 * M_PI * 0.64);
  Mesh box = read_mesh(data("box.obj"));
  EXPECT_NEAR(signed_volume(box), 1.2 * 0.8 * 1.0, 1e-9);
  EXPECT_NEAR(surface_area(box), 2 * (1.2 * 0.8 + 1.2 * 1.0 + 0.8 * 1.0), 1e-9);
  Mesh open = read_mesh(data("open_bowl.obj"));
  EXPECT_EQ(check_manifold(open).boundary_edges, 64u);
  Mesh plate = read_mesh(data("plate.obj"));
  Bounds pb = bounds(plate);
  EXPECT_LT(pb.hi.y - pb.lo.y, 0.25 * (pb.hi.x - pb.lo.x));
  Mesh cup = read_mesh(data("cup.obj"));
  Bounds cb = bounds(cup);
  EXPECT_GT(cb.hi.x - cb.lo.x, 1.05 * (cb.hi.z - cb.lo.z));  // the handle sticks out along +x
}

// Round trips: OBJ -> GLB -> read, OBJ -> glTF -> read, OBJ -> OBJ -> read.
// glTF stores floats: volumes agree to float precision and closedness
// survives (equal doubles give equal floats).
TEST(MeshBundled, RoundTripEveryWriterFormat) {
  for (const Expect& e : kMeshes) {
    Mesh m = read_mesh(data(e.file));
    for (std::string ext : {"glb", "gltf", "obj"}) {
      SCOPED_TRACE(std::string(e.file) + " -> " + ext);
      std::string p = scratch(fs::path(e.file).stem().string() + "." + ext).string();
      write_meshes(p, {NamedMesh{"m", m, Json::object(), {}}});
      Mesh r = read_mesh(p);
      EXPECT_EQ(r.triangles.size(), m.triangles.size());
      EXPECT_EQ(r.positions.size(), m.positions.size());
      EXPECT_EQ(is_closed_manifold(r), e.closed);
      double v = signed_volume(m), w = signed_volume(r);
      EXPECT_NEAR(w, v, 1e-5 * std::max(1.0, std::fabs(v)));
      EXPECT_NEAR(surface_area(r), surface_area(m), 1e-5 * surface_area(m));
      EXPECT_EQ(r.has_uvs(), m.has_uvs());
      EXPECT_EQ(r.materials[0].name, m.materials[0].name);
    }
  }
}

// The formats only OpenMesh writes: each bundled mesh, welded, written by
// OpenMesh as OFF, ASCII and binary PLY and binary STL, reads back through
// read_mesh with the same triangles, volume and closedness (float precision).
TEST(MeshBundled, RoundTripThroughOpenMeshFormats) {
  for (const Expect& e : kMeshes) {
    Mesh m = read_mesh(data(e.file));
    OpenMesh::TriMesh_ArrayKernelT<> om;
    std::map<std::array<double, 3>, OpenMesh::VertexHandle> ids;
    std::vector<OpenMesh::VertexHandle> vh;
    for (const Vec3& p : m.positions) {
      auto [it, fresh] = ids.emplace(std::array<double, 3>{p.x, p.y, p.z}, OpenMesh::VertexHandle());
      if (fresh) it->second = om.add_vertex(OpenMesh::Vec3f(float(p.x), float(p.y), float(p.z)));
      vh.push_back(it->second);
    }
    for (const auto& t : m.triangles) ASSERT_TRUE(om.add_face(vh[t[0]], vh[t[1]], vh[t[2]]).is_valid()) << e.file;
    for (std::string ext : {"off", "ply", "binply", "stl"}) {
      SCOPED_TRACE(std::string(e.file) + " -> " + ext);
      OpenMesh::IO::Options opt;
      std::string name = fs::path(e.file).stem().string() + "." + ext;
      if (ext == "binply") {
        opt += OpenMesh::IO::Options::Binary;
        name = fs::path(e.file).stem().string() + "_bin.ply";
      }
      if (ext == "stl") opt += OpenMesh::IO::Options::Binary;
      std::string p = scratch(name).string();
      ASSERT_TRUE(OpenMesh::IO::write_mesh(om, p, opt));
      Mesh r = read_mesh(p);
      EXPECT_EQ(r.triangles.size(), m.triangles.size());
      EXPECT_EQ(is_closed_manifold(r), e.closed);
      EXPECT_NEAR(signed_volume(r), signed_volume(m), 1e-5 * std::max(1.0, std::fabs(signed_volume(m))));
    }
  }
}
