// crackgen: the classic pattern generators (Voronoi, clustered, radial, slice,
// cutout) writing crackmesh's pattern format (docs/crackgen.md).
#include "crackkit/cli.hpp"
#include "crackkit/gen.hpp"

int main(int argc, char** argv) {
  crackkit::Tool tool("crackgen",
                      "Generates a crack pattern (PATTERN.obj + PATTERN.json, as crackmesh writes them) without a "
                      "texture: voronoi (3D Voronoi cells in the pattern's box), clustered (Voronoi cells concentrated "
                      "around the impact), radial (glass: spokes and rings), slice (parallel or crossed cuts, with "
                      "noise) or cutout (the cells between a bitmap's lines).");
  auto& app = tool.app();
  crackkit::GenOptions o;
  std::string impact;
  app.add_option("MODE", o.mode, "voronoi, clustered, radial, slice or cutout")
      ->required()
      ->check(CLI::IsMember({"voronoi", "clustered", "radial", "slice", "cutout"}));
  app.add_option("-o,--output", o.output, "PATTERN.obj to write")->required();
  app.add_option("--json", o.json, "PATTERN.json side file (default: the OBJ's name with .json)");
  app.add_option("--cells", o.cells, "Number of cells (voronoi: 20, clustered: 30, slice: 6; 2 to 5000, slice 1024)");
  app.add_option("--seed", o.seed, "Seed of the pattern's randomness")->capture_default_str();
  app.add_option("--depth", o.depth, "Slab depth in pattern units (voronoi, clustered: 1; others: 0.1)");
  app.add_option("--impact", impact, "Impact U,V in [0,1]^2: where the pattern's origin lies in its box (0.5,0.5)");
  app.add_option("--name", o.name, "PATTERN.json's texture name (default: the mode; cutout: the image's stem)");
  app.add_option("--material", o.material, "PATTERN.json's material name")->capture_default_str();
  app.add_option("--layers", o.layers, "radial, slice: layers through the depth (radial: 3; slice: 3 with --noise, else 1)");
  app.add_option("--radius", o.radius, "clustered: radius of the cluster around the impact")->capture_default_str();
  app.add_option("--falloff", o.falloff, "clustered: distance = radius * t^falloff (larger: denser at the impact)")
      ->capture_default_str();
  app.add_option("--uniform", o.uniform, "clustered: share of the cells spread uniformly over the box")
      ->capture_default_str();
  app.add_option("--spokes", o.spokes, "radial: radial cracks (3 to 64)")->capture_default_str();
  app.add_option("--rings", o.rings, "radial: concentric cracks (0 to 32)")->capture_default_str();
  app.add_option("--ring-growth", o.ring_growth, "radial: each ring spacing is this times the previous one")
      ->capture_default_str();
  app.add_option("--jitter", o.jitter, "radial: randomness of spoke angles and ring radii (0 to 1)")
      ->capture_default_str();
  app.add_flag("--crossed", o.crossed, "slice: cut across too (a grid of about --cells cells)");
  app.add_option("--noise", o.noise, "slice: noise amplitude of the cuts, a fraction of their spacing (0 to 0.45)")
      ->capture_default_str();
  app.add_option("--frequency", o.frequency, "slice: noise waves per pattern unit")->capture_default_str();
  app.add_option("--image", o.image, "cutout: the bitmap whose dark lines are the cuts");
  app.add_flag("--invert", o.invert, "cutout: the light lines are the cuts");
  app.add_option("--threshold", o.threshold, "cutout: a pixel darker than this is a line pixel")->capture_default_str();
  app.add_option("--simplify", o.simplify, "cutout: simplification tolerance of the cell borders, pixels")
      ->capture_default_str();
  app.add_option("--min-cell", o.min_cell, "cutout: light regions smaller than this many pixels are line")
      ->capture_default_str();
  app.add_option("--debug-png", o.debug_png, "Also draw an exploded view of the volumes into this PNG");
  return tool.run(argc, argv, [&] {
    if (!impact.empty()) {
      auto uv = crackkit::parse_number_list(impact, 2, "--impact");
      o.impact = {uv[0], uv[1]};
    }
    std::vector<std::string> given;
    for (const CLI::Option* opt : app.get_options())
      if (opt->count() > 0 && !opt->get_lnames().empty()) given.push_back("--" + opt->get_lnames().front());
    crackkit::run_crackgen(o, given, [&](const std::string& w) { tool.warn(w); });
  });
}
