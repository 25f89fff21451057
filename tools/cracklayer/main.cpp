// cracklayer: the crack pattern through depth, one layer per mip level (docs/cracklayer.md).
#include "crackkit/cli.hpp"
#include "crackkit/error.hpp"
#include "crackkit/layer.hpp"

int main(int argc, char** argv) {
  crackkit::Tool tool("cracklayer",
                      "Re-routes a grown pattern through depth on the texture's mip levels and writes LAYERS.json.");
  auto& app = tool.app();
  crackkit::LayerOptions o;
  app.add_option("GROW", o.grow, "GROW.json written by crackgrow ('-' = stdin); required");
  app.add_option("-o,--output", o.output, "LAYERS.json to write ('-' = stdout); required");
  app.add_option("--layers", o.params.layers, "Number of layers, 1-16 (layer k uses mip level k)")
      ->check(CLI::Range(1, 16))
      ->capture_default_str();
  app.add_option("--depth", o.params.depth, "Depth of the last layer below the surface, in grid widths (> 0)")
      ->check(CLI::Range(1e-6, 100.0))
      ->capture_default_str();
  app.add_option("--corridor", o.params.corridor, "Nodes an edge may move from one layer to the next, 1-64")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  app.add_option("--texture", o.texture, "Texture to use instead of the one GROW.json names (same sha256)");
  app.add_option("--debug-png", o.debug_png, "Also draw every layer over its mip level into this PNG");
  return tool.run(argc, argv, [&] {
    // Checked here rather than by CLI11 so that --print-config works alone.
    if (o.grow.empty()) crackkit::fail_usage("GROW is required (see cracklayer --help)");
    if (o.output.empty()) crackkit::fail_usage("-o/--output is required (see cracklayer --help)");
    crackkit::run_cracklayer(o);
  });
}
