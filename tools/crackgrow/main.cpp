// crackgrow: grows a crack pattern over a strength texture (docs/crackgrow.md).
#include "crackkit/cli.hpp"
#include "crackkit/error.hpp"
#include "crackkit/grow.hpp"

int main(int argc, char** argv) {
  crackkit::Tool tool("crackgrow",
                      "Grows cracks from an impact over a strength texture (white = weak) and writes GROW.json.");
  auto& app = tool.app();
  crackkit::GrowOptions o;
  std::string grid = "257x257", impact, impact_px;
  app.add_option("TEXTURE", o.texture, "Strength texture (any image OpenImageIO reads); required");
  app.add_option("-o,--output", o.output, "GROW.json to write ('-' = stdout); required");
  app.add_option("--grid", grid, "Grid of nodes WxH, 3x3 to 4097x4097")->capture_default_str();
  auto* imp = app.add_option("--impact", impact, "Impact U,V in [0,1]^2 (0,0 = top-left); default 0.5,0.5");
  auto* imppx = app.add_option("--impact-px", impact_px, "Impact X,Y in texture pixels (0,0 = top-left pixel)");
  imp->excludes(imppx);
  app.add_option("--impact-radius", o.impact_radius,
                 "Crushed disc radius, as a fraction of the grid's width (0 = point impact)")
      ->check(CLI::Range(0.0, 0.25))
      ->capture_default_str();
  app.add_option("--force", o.force,
                 "Impact force (> 0; 1 = the reference hit): sets the radial count (~ sqrt(force) x the "
                 "material's brittleness), reach, branching and concentric rings")
      ->capture_default_str();
  app.add_option("--material", o.material, "glass, ceramic, stone, wood, or a crackkit.material JSON file")
      ->capture_default_str();
  app.add_option("--roots", o.roots,
                 "Override the model's radial count (1-8; up to 64 with --impact-radius); default: from --force")
      ->check(CLI::Range(1, 64));
  app.add_option("--seed", o.seed, "Seed of the meander and branching")->capture_default_str();
  app.add_option("--channel", o.channel, "Strength channel: auto (alpha if any, else luma), alpha, luma, or an index")
      ->capture_default_str();
  app.add_flag("--invert", o.invert, "Use 1 - strength (black = weak)");
  app.add_option("--debug-png", o.debug_png, "Also draw the cracks over the texture into this PNG");
  return tool.run(argc, argv, [&] {
    // Checked here rather than by CLI11 so that --print-config works alone.
    if (o.texture.empty()) crackkit::fail_usage("TEXTURE is required (see crackgrow --help)");
    if (o.output.empty()) crackkit::fail_usage("-o/--output is required (see crackgrow --help)");
    crackkit::parse_grid(grid, o.grid_w, o.grid_h);
    if (!impact.empty()) {
      auto v = crackkit::parse_number_list(impact, 2, "--impact");
      o.impact_u = v[0];
      o.impact_v = v[1];
    }
    if (!impact_px.empty()) {
      auto v = crackkit::parse_number_list(impact_px, 2, "--impact-px");
      o.impact_given_px = true;
      o.impact_px = v[0];
      o.impact_py = v[1];
    }
    crackkit::run_crackgrow(o);
  });
}
