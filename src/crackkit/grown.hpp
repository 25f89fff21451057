// A pattern grown for the impact at hand, in process: the generator chain
// (crackgrow -> cracklayer -> crackenclose -> crackvolumize -> crackmesh, as
// the library's Makefile rules run the tools, without their files) for the
// point, force and material of one hit, on the target's strength texture.
// `fracture --grow` and crackview's `--grow` use it; the library (`make
// lib`) stays the offline path, precomputed at a finer grid.
#pragma once
#include <string>
#include <vector>

#include "crackkit/enclose.hpp"
#include "crackkit/grow.hpp"
#include "crackkit/image.hpp"
#include "crackkit/layer.hpp"
#include "crackkit/pattern.hpp"

namespace crackkit {

struct GrowPatternOptions {
  int grid = 129;                  // nodes per side: on-line, coarser than the library's 257
  int layers = 3;                  // mip levels through the depth (the library: 4)
  double depth = 0.1;              // slab depth, pattern units (as the library)
  std::string material = "glass";  // a bundled crack material (data/materials) or a material file
  double force = 1;
  double impact_radius = 0;        // fraction of the grid's width: a crushed zone (0: a point); at most
                                   // a quarter, and shrunk to end 3 nodes inside the grid
  uint64_t seed = 1;
};

// Grown cracks as crackenclose reads them (LAYERS.json's form).
std::vector<EncloseCrack> enclose_cracks(const std::vector<Crack>& cracks);
// cracklayer's result as crackenclose reads it from LAYERS.json (the grid
// nodes, cracks and layers of the one model, handed on in memory).
LayersInput layers_input(const LayerResult& layers, const GrowDoc& grow, double depth, const std::string& texture_name);

class PatternGrower {
 public:
  // Reads the strength texture (white = weak) and its mip chain once.
  // Throws Error(BadInput) as crackgrow does for a texture it cannot read.
  explicit PatternGrower(const std::string& texture_path);
  const std::string& texture_name() const { return name_; }
  // The pattern for an impact at `impact_uv` (texture space, [0,1]^2):
  // grown, layered, enclosed (clockwise, with crackenclose's fallbacks),
  // volumized, simplified and lofted. Its `texture` is the texture's stem,
  // `path` and `obj` empty. Throws Error.
  Pattern grow(Vec2 impact_uv, const GrowPatternOptions& o) const;

 private:
  std::string path_, name_;
  StrengthTexture texture_;
  std::vector<Grey> mips_;
};

}  // namespace crackkit
