// crackdata: regenerates the bundled data (data/textures, data/meshes)
// deterministically, so the committed files can be checked and remade:
//   crackdata textures data/textures
//   crackdata meshes data/meshes
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <set>

#include "crackkit/cli.hpp"
#include "crackkit/error.hpp"
#include "crackkit/mesh.hpp"
#include "meshes.hpp"
#include "textures.hpp"

namespace fs = std::filesystem;

namespace {

template <class Items>
std::string list_items(const Items& items) {
  std::string s;
  for (const auto& t : items) {
    std::string f = t.file;
    s += "  " + f + std::string(f.size() < 15 ? 15 - f.size() : 1, ' ') + t.what + "\n";
  }
  return s;
}

std::string list_textures() { return list_items(crackdata::textures()); }
std::string list_meshes() { return list_items(crackdata::shapes::meshes()); }

void write_item(const crackdata::TextureSpec& t, const std::string& path) { crackdata::write_png(path, t.make()); }

// OBJ (+ .mtl beside it) with header lines saying what it is and how it was
// made; no version or date, so the bytes only change when the shape does.
void write_item(const crackdata::shapes::MeshSpec& s, const std::string& path) {
  crackkit::Mesh m = s.make();
  char vol[64];
  std::snprintf(vol, sizeof vol, "%.6g", crackkit::signed_volume(m));
  bool closed = crackkit::is_closed_manifold(m);
  std::string name = fs::path(s.file).stem().string();
  crackkit::write_meshes(path, {crackkit::NamedMesh{name, m, crackkit::Json::object(), {}}},
                         {std::string("crackkit bundled mesh: ") + s.what,
                          "generator: crackdata (regenerate: crackdata meshes data/meshes)",
                          std::to_string(m.triangles.size()) + " triangles, " + std::to_string(m.positions.size()) +
                              " vertices, " + (closed ? std::string("closed, volume ") + vol : "open")});
}

// Makes every item of `names` whose file is in `only` (all when empty) in dir.
template <class Items>
void make_all(const crackkit::Tool& tool, const Items& items, const std::string& dir,
              const std::vector<std::string>& only) {
  std::set<std::string> known, wanted(only.begin(), only.end());
  for (const auto& it : items) known.insert(it.file);
  for (const auto& w : wanted)
    if (!known.count(w)) crackkit::fail_usage("--only " + w + ": no such file (see crackdata list)");
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) crackkit::fail_write(dir, "output directory does not exist");
  for (const auto& it : items) {
    if (!wanted.empty() && !wanted.count(it.file)) continue;
    std::string path = (fs::path(dir) / it.file).string();
    write_item(it, path);
    tool.info("wrote " + path);
  }
}

}  // namespace

int main(int argc, char** argv) {
  crackkit::Tool tool("crackdata", "Regenerates crackkit's bundled data deterministically (same program, same bytes).");
  auto& app = tool.app();
  // At most one; "none" is refused in the body, so --print-config works alone.
  app.require_subcommand(0, 1);
  app.fallthrough();  // -v, -q after the subcommand too
  std::string tex_dir;
  std::vector<std::string> tex_only;
  auto* tex = app.add_subcommand("textures", "Write the strength textures (PNG, white = weak) into OUTDIR");
  tex->add_option("OUTDIR", tex_dir, "Existing directory to write into (the bundled set: data/textures)")->required();
  tex->add_option("--only", tex_only, "Write only these file names (repeatable)");
  std::string mesh_dir;
  std::vector<std::string> mesh_only;
  auto* msh = app.add_subcommand("meshes", "Write the test meshes (OBJ + MTL, +Y up, centred) into OUTDIR");
  msh->add_option("OUTDIR", mesh_dir, "Existing directory to write into (the bundled set: data/meshes)")->required();
  msh->add_option("--only", mesh_only, "Write only these file names (repeatable)");
  auto* list = app.add_subcommand("list", "List the files each subcommand writes, one per line with what it is");
  app.footer("\nTextures (crackdata textures OUTDIR):\n" + list_textures() +
             "\nMeshes (crackdata meshes OUTDIR; each OBJ with its .mtl):\n" + list_meshes() +
             "\nRegenerate the bundled set (identical bytes):\n"
             "  crackdata textures data/textures\n"
             "  crackdata meshes data/meshes\n" +
             "\nExit codes:\n  0  success\n  1  bad input data or geometry\n"
             "  2  usage error (bad option, out-of-range value)\n  4  cannot write output\n");
  return tool.run(argc, argv, [&] {
    if (tex->parsed()) {
      make_all(tool, crackdata::textures(), tex_dir, tex_only);
    } else if (msh->parsed()) {
      make_all(tool, crackdata::shapes::meshes(), mesh_dir, mesh_only);
    } else if (list->parsed()) {
      std::cout << "textures:\n" << list_textures() << "meshes:\n" << list_meshes();
    } else {
      crackkit::fail_usage("a subcommand is required: textures, meshes or list (see crackdata --help)");
    }
  });
}
