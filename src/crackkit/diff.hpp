// Comparing two files of the same crackkit format within a tolerance (what
// crackdiff does; docs/crackdiff.md). Byte equality is the wrong test across
// compilers and libm versions: this compares structure exactly and numbers
// within tolerance.
//
//   crackkit JSON (any crackkit.<stage>): a structural walk — the same keys,
//     the same array lengths, equal strings/booleans/nulls, numbers within
//     tolerance; "generator" (and --ignore keys) skipped at any depth. String
//     fields that name a file beside the JSON (PATTERN.json's "obj", a
//     library's "pattern" entries, a manifest's mesh) are followed and that
//     pair compared too.
//   meshes (.obj .off .ply .stl .gltf .glb, through read_mesh_parts): parts
//     (names, count), vertex and triangle counts, positions/normals/uvs within
//     tolerance, triangle indices exactly, materials, glTF node extras; the
//     summary adds volume, area and bounds of the whole and of the first
//     differing part.
//
// Tolerance: two numbers a, b are the same when |a - b| <= tol * max(1, |a|, |b|)
// (absolute near zero, relative for large values).
#pragma once
#include <string>
#include <vector>

#include "crackkit/json.hpp"
#include "crackkit/mesh.hpp"

namespace crackkit {

struct DiffOptions {
  double tol = 1e-6;
  bool follow = true;                              // compare files a JSON names, too
  std::vector<std::string> ignore = {"generator"};  // object keys skipped at any depth
};

// |a - b| <= tol * max(1, |a|, |b|)
bool numbers_close(double a, double b, double tol);

struct DiffReport {
  std::string a, b;             // the two files as named to the user
  std::string kind;             // "crackkit.grow", "mesh"
  size_t differences = 0;       // differing leaves (values, keys, lengths) in this pair
  std::vector<std::string> counts;   // "cracks: 12 vs 13" (entity lists / mesh counts)
  std::vector<std::string> details;  // extra lines (mesh volume/area/bounds)
  std::string first;            // the first difference, described
  std::string first_path;       // its JSON path ("cracks[4].path[3][0]") or mesh path
  std::string first_entity;     // "crack 4", "layer 1, crack 2", "part volume_3"; may be empty
  // The largest numeric difference over every pair of numbers compared
  // (within tolerance or not); max_path empty when no numbers were compared.
  double max_abs = 0, max_a = 0, max_b = 0;
  std::string max_path;
  std::vector<DiffReport> referenced;  // pairs of files named by this JSON

  bool same() const;
  // The summary crackdiff prints (empty lines none): one header line, counts,
  // first difference, largest numeric difference, then referenced files.
  std::string text(double tol) const;
};

// Compares two parsed JSON documents (no file following).
DiffReport diff_json(const Json& a, const Json& b, const DiffOptions& opt = {});

// Compares two meshes given as their parts.
DiffReport diff_mesh_parts(const std::vector<NamedMesh>& a, const std::vector<NamedMesh>& b,
                           const DiffOptions& opt = {});

// Reads and compares two files. Throws Error(BadInput) naming the file when one
// cannot be read or parsed, Error(Usage) when the two are not of the same
// crackkit format (or not crackkit files at all). crackdiff maps both to exit 2.
DiffReport diff_files(const std::string& a, const std::string& b, const DiffOptions& opt = {});

}  // namespace crackkit
