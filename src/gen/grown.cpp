// A pattern grown for the impact at hand, in process (grown.hpp).
#include "crackkit/grown.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "crackkit/crackmesh.hpp"
#include "crackkit/error.hpp"
#include "crackkit/volumize.hpp"

namespace crackkit {

std::vector<EncloseCrack> enclose_cracks(const std::vector<Crack>& cracks) {
  std::vector<EncloseCrack> out;
  for (const Crack& c : cracks) {
    EncloseCrack ec;
    ec.id = c.id;
    ec.branch = c.branch;
    ec.parent = c.parent;
    for (const GridPt& p : c.path) ec.path.push_back({p.i, p.j});
    ec.end = end_name(c.end);
    ec.junction_crack = c.junction_crack;
    ec.junction_node = c.junction_node;
    out.push_back(std::move(ec));
  }
  return out;
}

LayersInput layers_input(const LayerResult& r, const GrowDoc& doc, double depth, const std::string& texture_name) {
  LayersInput in;
  in.w = doc.w;
  in.h = doc.h;
  in.impact = {doc.impact.i, doc.impact.j};
  in.depth = depth;
  in.material = doc.material.name;
  in.texture_name = texture_name;
  in.texture_path = doc.texture_path;
  in.texture_sha256 = doc.texture_sha256;
  if (doc.crush.on) {
    in.crush = true;
    in.crush_ci = doc.crush.ci;
    in.crush_cj = doc.crush.cj;
    in.crush_radius = doc.crush.radius;
  }
  for (const Layer& L : r.layers) {
    EncloseLayer el;
    el.index = L.index;
    el.depth = L.depth;
    el.mip = L.mip;
    el.cracks = enclose_cracks(L.cracks);
    in.layers.push_back(std::move(el));
  }
  if (!in.layers.empty() && in.layers.back().depth > in.depth) in.depth = in.layers.back().depth;
  return in;
}

PatternGrower::PatternGrower(const std::string& texture_path)
    : path_(texture_path),
      name_(std::filesystem::path(texture_path).stem().string()),
      texture_(read_strength_texture(texture_path, "auto", false)),
      mips_(mip_chain(texture_.image, 8)) {}

Pattern PatternGrower::grow(Vec2 uv, const GrowPatternOptions& o) const {
  if (o.grid < kMinGridSide || o.grid > kMaxGridSide)
    fail_usage("the grid must have " + std::to_string(kMinGridSide) + " to " + std::to_string(kMaxGridSide) +
               " nodes a side");
  if (o.layers < 1) fail_usage("a pattern needs at least one layer");
  if (!(o.force > 0) || !std::isfinite(o.force)) fail_usage("the force must be a positive number");
  const int n = o.grid;
  const CrackMaterial material = load_material(o.material);
  // crackgrow: the impact node one node inside the border (every root has room).
  GrowSetup s;
  s.impact.i = std::clamp(static_cast<int>(std::lround(std::clamp(uv.x, 0.0, 1.0) * (n - 1))), 1, n - 2);
  s.impact.j = std::clamp(static_cast<int>(std::lround(std::clamp(uv.y, 0.0, 1.0) * (n - 1))), 1, n - 2);
  if (!(o.impact_radius >= 0) || !std::isfinite(o.impact_radius))
    fail_usage("the impact radius must be a number >= 0 (a fraction of the grid's width)");
  // An area impact's crushed disc (crackgrow's --impact-radius) at most a
  // quarter of the grid, and shrunk to end 3 nodes inside it: crackgrow
  // refuses a disc that does not fit, but here the point is where a hit
  // landed, and the chain must not fail for it.
  const int room = std::min({s.impact.i, s.impact.j, n - 1 - s.impact.i, n - 1 - s.impact.j}) - 3;
  s.radius = std::clamp(o.impact_radius * (n - 1), 0.0, std::max(0.0, std::min(room * 1.0, 0.25 * (n - 1))));
  s.force = o.force;
  s.seed = o.seed;
  const StrengthGrid level0 = sample_grid(mips_[0], n, n);
  Grower grower;
  const GrowResult g = grower.grow(level0, material, s);
  GrowDoc doc;
  doc.w = g.w;
  doc.h = g.h;
  doc.impact = g.impact;
  doc.crush = g.crush;
  doc.material = material;
  doc.texture_path = path_;
  doc.texture_sha256 = texture_.sha256;
  doc.cracks = g.cracks;
  // cracklayer: layer k on mip level k (the last level the texture has, below).
  LayerParams lp;
  lp.layers = o.layers;
  lp.depth = o.depth;
  std::vector<StrengthGrid> grids;
  std::vector<int> levels;
  for (int k = 0; k < o.layers; ++k) {
    levels.push_back(std::min(k, static_cast<int>(mips_.size()) - 1));
    grids.push_back(k == 0 ? level0 : sample_grid(mips_[levels.back()], n, n));
  }
  const LayerResult layers = build_layers(doc, grids, levels, lp);
  // crackenclose (clockwise, falling back as the tool does), crackvolumize, crackmesh.
  LayersInput in = layers_input(layers, doc, o.depth, name_);
  in.has_uv = true;
  in.impact_uv = uv;
  const Pslg pslg = enclose_with_fallback(in, EncloseMode::Clockwise, "extend", name_);
  const CellsDoc cells = volumize(pslg, name_);
  return pattern_of(mesh_pattern(cells, name_, MeshParams{}), cells);
}

}  // namespace crackkit
