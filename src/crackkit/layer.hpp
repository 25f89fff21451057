// cracklayer: the crack pattern through depth (report §3.3.1, §3.4.1; docs/cracklayer.md).
//
// Layer 0 is the grown pattern. Layer k re-routes every crack edge between two
// topology nodes (a crack's ends, and every node where another crack starts or
// ends on it) along the least-resistance path on mip level k of the texture,
// with the layer's other edges as obstacles, so each layer is planar and has
// the same graph, hence the same cells. Format: docs/format-grow.md.
#pragma once
#include <string>
#include <vector>

#include "crackkit/grow.hpp"

namespace crackkit {

struct Layer {
  int index = 0;
  double depth = 0;  // below the surface, pattern units (grid widths)
  int mip = 0;       // mip level of the texture it was routed on
  std::vector<Crack> cracks;
  int segments = 0, rerouted = 0;  // edges between topology nodes, and how many moved
};

// A topology node of consecutive layers: the same grid node, on crack `crack`
// at path index node_a in layer `layer` and node_b in layer `layer + 1`.
struct Link {
  int layer = 0;
  GridPt point;
  int crack = 0;
  int node_a = 0, node_b = 0;
  std::string kind;  // "impact", "start", "branch", "junction", "edge", "tip"
};

struct LayerParams {
  int layers = 4;
  double depth = 0.1;  // pattern units (grid widths) between the surface and the last layer
  int corridor = 6;    // nodes an edge may move from the layer above
};

struct LayerResult {
  std::vector<Layer> layers;
  std::vector<Link> links;
};

// Topology node indices of every crack's path (sorted, with 0 and the last).
std::vector<std::vector<int>> topology_indices(const std::vector<Crack>& cracks, int w, int h);

// The whole computation on grids already sampled from the mip levels
// (grids[k] for layer k, grids.size() == params.layers).
LayerResult build_layers(const GrowDoc& doc, const std::vector<StrengthGrid>& grids, const std::vector<int>& mips,
                         const LayerParams& params);

struct LayerOptions {
  std::string grow;
  std::string output;
  std::string texture;  // overrides the texture GROW.json names
  std::string debug_png;
  LayerParams params;
};

// The stage: read GROW.json and its texture (sha256 checked), build, write
// LAYERS.json (and the debug PNG). Throws crackkit::Error.
void run_cracklayer(const LayerOptions& o);

Json layers_to_json(const LayerResult& r, const GrowDoc& doc, const LayerOptions& o, const std::string& grow_sha256);

}  // namespace crackkit
