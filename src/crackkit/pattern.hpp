// Crack patterns and the crack library in memory: what crackmesh writes and
// fracture / crackview read (docs/formats.md, docs/format-cells.md).
// Implemented in src/cells/ (the component that writes them).
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "crackkit/mesh.hpp"
#include "crackkit/vec.hpp"

namespace crackkit {

// One closed crack volume in pattern space (impact at the origin, surface at
// z = 0, depth along -z; one unit = the grid's width).
struct PatternVolume {
  int id = 0;
  Mesh mesh;  // closed, outward-oriented triangles (positions only)
  double volume = 0;
  Vec3 centroid;
  std::vector<int> neighbours;
  int first_triangle = 0;  // its range in the OBJ's face order (PATTERN.json "triangles")
  int triangle_count = 0;
  bool outside = false;    // touches the uncracked rest of the object (the enclosure's boundary)
};

struct Pattern {
  std::string path;      // PATTERN.json as given
  std::string texture;   // texture name (file stem), e.g. "fig35"
  std::string material;  // material name, e.g. "glass"
  Vec2 impact_uv;        // impact in texture (u, v), [0,1]^2
  double depth = 0;      // slab depth (pattern units)
  std::vector<double> layer_depths;
  // z of each ring level the walls were lofted through, surface first (PATTERN.json
  // levels_z; empty when not given). Rough walls have vertices between levels:
  // fracture's lift of the top band takes the band from here.
  std::vector<double> levels_z;
  Bounds extent;         // pattern-space bounding box of all volumes
  std::vector<PatternVolume> volumes;
  std::string obj;             // the OBJ, resolved against PATTERN.json's folder
  std::string texture_sha256;  // of the strength texture the pattern grew on
  int grid_w = 0, grid_h = 0;  // the grid it grew on (one pattern unit = grid_w - 1 node steps)
  std::string mode;            // crackenclose mode: clockwise, rect or extend
  long long wall_triangles = -1;  // stats.wall_triangles (wall faces in the OBJ); -1 when not given
};

// Reads PATTERN.json and the OBJ it names; checks format/version and that
// every volume's triangle range is inside the OBJ. Throws Error(BadInput).
Pattern read_pattern(const std::string& pattern_json);

// A volume's mesh: triangles [first, first + count) of a shared vertex list,
// its own vertices numbered in order of first use (as read_pattern builds it
// from the OBJ, and a pattern made in memory from its lofted walls).
Mesh volume_mesh(const std::vector<Vec3>& vertices, const std::vector<std::array<uint32_t, 3>>& triangles, size_t first,
                 size_t count);
// The box around every volume's vertices (Pattern::extent).
Bounds volumes_extent(const std::vector<PatternVolume>& volumes);

struct LibraryEntry {
  std::string texture, material;
  Vec2 impact;          // (u, v)
  std::string pattern;  // path to PATTERN.json, resolved against library.json's folder
};

struct Library {
  std::string path;
  std::vector<LibraryEntry> entries;
};

// Reads library.json (crackkit.library); resolves entry paths. Throws Error(BadInput).
Library read_library(const std::string& path);

}  // namespace crackkit
