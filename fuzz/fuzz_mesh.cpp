// Mesh readers, one binary per format (FUZZ_MESH_EXT = obj, off, ply, stl,
// gltf, glb): crackkit::read_mesh_parts on the input saved as fuzz.<ext>.
// What a reader returns must be usable: the measures run, merge_parts keeps
// every triangle, and the glTF writer writes it and the reader reads the same
// part and triangle counts back.
#include <string>

#include "crackkit/mesh.hpp"
#include "fuzz_common.hpp"

#ifndef FUZZ_MESH_EXT
#error define FUZZ_MESH_EXT
#endif

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string path = fuzz::put(std::string("fuzz.") + FUZZ_MESH_EXT, data, size);
  std::vector<crackkit::NamedMesh> parts;
  if (!fuzz::expected([&] { parts = crackkit::read_mesh_parts(path); })) return 0;
  crackkit::Mesh m = crackkit::merge_parts(parts);
  size_t tris = 0;
  for (const auto& p : parts) tris += p.mesh.triangles.size();
  if (m.triangles.size() != tris) fuzz::finding("merge_parts lost triangles");
  (void)crackkit::signed_volume(m);
  (void)crackkit::surface_area(m);
  (void)crackkit::bounds(m);
  (void)crackkit::check_manifold(m);
  std::string out = (fuzz::dir() / "roundtrip.glb").string();
  if (!fuzz::expected([&] { crackkit::write_meshes(out, parts); }))
    fuzz::finding("write_meshes refused a mesh read_mesh_parts returned");
  std::vector<crackkit::NamedMesh> back;
  if (!fuzz::expected([&] { back = crackkit::read_mesh_parts(out); }))
    fuzz::finding("read_mesh_parts refused a GLB write_meshes wrote");
  if (back.size() != parts.size()) fuzz::finding("GLB round trip changed the part count");
  for (size_t i = 0; i < back.size(); ++i)
    if (back[i].mesh.triangles.size() != parts[i].mesh.triangles.size())
      fuzz::finding("GLB round trip changed a part's triangle count");
  return 0;
}
