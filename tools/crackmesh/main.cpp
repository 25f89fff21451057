// crackmesh: cells lofted into closed crack volumes, and the crack library (docs/crackmesh.md).
#include "crackkit/cli.hpp"
#include "crackkit/crackmesh.hpp"

int main(int argc, char** argv) {
  crackkit::Tool tool("crackmesh",
                      "Lofts every cell of CELLS.json through its layers into one closed volume and writes the "
                      "pattern OBJ (one 'o volume_<id>' each) and PATTERN.json; with --library, gathers "
                      "PATTERN.json files into library.json.");
  auto& app = tool.app();
  crackkit::MeshOptions o;
  app.add_option("INPUT", o.inputs, "CELLS.json; with --library: PATTERN.json files")->required();
  app.add_option("-o,--output", o.output, "PATTERN.obj to write (with --library: library.json)")->required();
  app.add_option("--json", o.json, "PATTERN.json side file (default: the OBJ's name with .json)");
  app.add_option("--walls", o.walls,
                 "loft: walls run through every layer's cells; straight: layer 0's cells extruded through the slab "
                 "(prisms, never self-intersecting); auto: loft, and where two walls of a volume cross between two layers "
                 "the chains that made them keep the route of the layer above; where that cannot help, loft fewer "
                 "layers or straight (with a warning)")
      ->check(CLI::IsMember({"auto", "loft", "straight"}))
      ->capture_default_str();
  app.add_option("--simplify", o.simplify,
                 "Chain simplification tolerance in grid units: crack, join and border polylines are simplified "
                 "(Douglas-Peucker, topology-preserving, ends fixed) before walls are built; 0 = keep every grid step")
      ->check(CLI::Range(0.0, 1e6))
      ->capture_default_str();
  app.add_option("--wall-budget", o.wall_budget,
                 "Most distinct wall triangles a pattern may have (a wall two volumes share counts once): over it, tolerances up to 4x --simplify are tried and the "
                 "first pattern within budget is written; 0 = no budget")
      ->capture_default_str();
  app.add_option("--roughness", o.roughness.amplitude,
                 "Relief of the crack walls two volumes share: the largest displacement off the wall, in pattern "
                 "units (1 = the grid's width), within the wall budget and never making a volume cross itself; "
                 "0 = flat walls")
      ->check(CLI::Range(0.0, 1e6))
      ->capture_default_str();
  app.add_option("--roughness-scale", o.roughness.scale,
                 "Wavelength of the relief's coarsest octave, pattern units (walls are refined down to half of it "
                 "where the budget allows)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--roughness-seed", o.roughness.seed, "Seed of the relief's noise")->capture_default_str();
  app.add_flag("--library", o.library, "Write library.json (crackkit.library) over the PATTERN.json files given");
  app.add_option("--debug-png", o.debug_png, "Also draw an exploded view of the volumes into this PNG");
  return tool.run(argc, argv, [&] {
    crackkit::run_crackmesh(o, [&](const std::string& w) { tool.warn(w); });
  });
}
