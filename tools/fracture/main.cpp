// fracture: breaks a mesh into sealed pieces at an impact point with a crack
// pattern from the library (docs/fracture.md). All logic: src/fracture/.
#include <memory>
#include <optional>

#include "crackkit/cli.hpp"
#include "crackkit/error.hpp"
#include "crackkit/fracture.hpp"
#include "crackkit/grown.hpp"

int main(int argc, char** argv) {
  crackkit::Tool tool("fracture",
                      "Breaks TARGET into sealed, watertight pieces with a crack pattern placed at an impact point; "
                      "writes the pieces (glTF/GLB/OBJ, one node per piece) and a manifest.");
  auto& app = tool.app();
  crackkit::FractureJob job;
  crackkit::FractureOptions& o = job.options;
  std::vector<std::string> impacts;
  std::string ray, direction, spin;
  std::vector<double> forces;
  double break_force = -1;
  app.add_option("TARGET", job.target, "Mesh to break: OBJ, OFF, PLY, STL, glTF or GLB (repaired first: --no-repair)")->required();
  auto* lib = app.add_option("--library", job.library, "crackkit.library JSON: the pattern is chosen per impact");
  auto* pat = app.add_option("--pattern", job.pattern, "crackkit.pattern JSON: use this pattern");
  auto* grow = app.add_option("--grow", job.grow,
                              "Strength texture: grow each impact's pattern in process, for the point it hits, the "
                              "--force and the --material (default glass), instead of a library's");
  lib->excludes(pat);
  grow->excludes(lib)->excludes(pat);
  crackkit::GrowPatternOptions grow_opt;
  app.add_option("--grow-grid", grow_opt.grid, "--grow: nodes per side of the growth grid (the library's: 257)")
      ->check(CLI::Range(crackkit::kMinGridSide, 1025))
      ->capture_default_str();
  app.add_option("--grow-layers", grow_opt.layers, "--grow: layers through the depth (the library's: 4)")
      ->check(CLI::Range(1, 8))
      ->capture_default_str();
  app.add_option("--impact", impacts, "Impact X,Y,Z, snapped to the nearest surface point (repeatable: applied in turn)");
  app.add_option("--ray", ray, "OX,OY,OZ,DX,DY,DZ: the impact is the ray's first hit (applied before the --impacts)");
  app.add_option("--impact-radius", job.impact_radius,
                 "--grow: an area impact of this radius (world units), grown as a crushed zone (crackgrow's "
                 "--impact-radius; at most a quarter of the pattern's width)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--direction", direction, "DX,DY,DZ impact direction (default: the inward surface normal at the hit)");
  auto* fo = app.add_option("--force", forces,
                            "Force relative to the target: 1 sizes the pattern to the target; width ~ sqrt(F), "
                            "depth and piece speed ~ F (default 1; repeatable: one per impact, in order, the --ray first)")
                 ->check(CLI::Range(1e-3, 1e3));
  app.add_option("--break-force", break_force,
                 "A hit under this force cracks the target and leaves its pieces bonded, at rest (default: the "
                 "pattern material's, data/materials/physics.json; 0: every hit breaks)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--texture", o.texture, "Library texture to use (default: the target material's texture, else any)");
  app.add_option("--material", o.material, "Library material to use (default: any); with --grow the crack material (default glass)");
  app.add_option("--spin", spin, "Pattern spin about the direction, degrees, -360 to 360 (default: drawn from --seed)");
  app.add_option("--seed", o.seed, "Seed of the spin (and nothing else)")->capture_default_str();
  app.add_option("--density", o.density, "Mass per unit volume (mass = density x volume)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--interior-material", o.interior_material, "Material name of the cap (interior) faces")
      ->capture_default_str();
  app.add_option("--min-piece-volume", o.min_piece_volume,
                 "Pieces smaller than this merge into the neighbour they share the most interface with")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--threads", o.threads, "Worker threads for the cut (0: one per hardware thread); the output is the same for any count")
      ->check(CLI::Range(0u, 256u))
      ->capture_default_str();
  app.add_option("-o,--output", job.output, "Pieces file: .glb, .gltf or .obj (+ .mtl)")->required();
  app.add_option("--manifest", job.manifest, "Also write the crackkit.pieces JSON manifest here");
  app.add_option("--debug-png", job.debug_png, "Also draw the pieces (exploded view) into this PNG");
  app.add_flag("--overwrite", job.overwrite, "Allow the output to replace the input file");
  bool no_repair = false;
  app.add_flag("--no-repair", no_repair,
               "Do not repair the target (weld seams, drop collapsed and repeated triangles, orient faces): refuse "
               "what needs it");
  app.add_option("--weld-tolerance", job.repair_options.weld_tolerance,
                 "Repair: border vertices this close to another (fraction of the bounding box's diagonal) are welded")
      ->check(CLI::Range(0.0, 0.01))
      ->capture_default_str();
  (void)fo;
  return tool.run(argc, argv, [&] {
    if (forces.empty()) forces = {1.0};
    const double force = forces[0];
    job.repair = !no_repair;
    o.force = force;
    if (forces.size() > 1) job.forces = forces;
    if (app.count("--break-force")) job.break_force = break_force;
    if (!spin.empty()) {
      double d = crackkit::parse_number_list(spin, 1, "--spin")[0];
      if (!(d >= -360 && d <= 360)) crackkit::fail_usage("--spin: " + spin + " is not in -360 to 360");
      o.spin_deg = d;
    }
    for (const std::string& s : impacts) {
      auto v = crackkit::parse_number_list(s, 3, "--impact");
      job.impacts.push_back({v[0], v[1], v[2]});
    }
    if (!ray.empty()) {
      auto v = crackkit::parse_number_list(ray, 6, "--ray");
      job.ray = std::array<double, 6>{v[0], v[1], v[2], v[3], v[4], v[5]};
    }
    if (!direction.empty()) {
      auto v = crackkit::parse_number_list(direction, 3, "--direction");
      job.direction = crackkit::Vec3{v[0], v[1], v[2]};
    }
    if (!job.grow.empty()) {
      // Read once the command line is known sound (run_fracture checks it first).
      grow_opt.material = o.material.empty() ? "glass" : o.material;
      grow_opt.force = force;
      auto grower = std::make_shared<std::optional<crackkit::PatternGrower>>();
      job.grow_pattern = [grower, grow_opt, forces, seed = o.seed, path = job.grow](crackkit::Vec2 uv, size_t impact,
                                                                                    double impact_radius) {
        if (!*grower) grower->emplace(path);
        crackkit::GrowPatternOptions g = grow_opt;
        g.impact_radius = impact_radius;
        g.seed = seed + impact;
        if (forces.size() > 1 && impact < forces.size()) g.force = forces[impact];
        return (*grower)->grow(uv, g);
      };
      job.grow_parameters = {{"grid", grow_opt.grid}, {"layers", grow_opt.layers}, {"material", grow_opt.material},
                             {"force", force}};
    }
    job.command_line = tool.command_line();
    crackkit::run_fracture(job, [&](const std::string& w) { tool.warn(w); });
  });
}
