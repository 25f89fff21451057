// crackenclose: each layer's cracks as a closed planar straight-line graph (docs/crackenclose.md).
#include "crackkit/cli.hpp"
#include "crackkit/enclose.hpp"

int main(int argc, char** argv) {
  crackkit::Tool tool("crackenclose",
                      "Turns each layer of LAYERS.json into a planar straight-line graph that encloses the "
                      "cracked zone, with provenance on every edge, and writes PSLG.json.");
  auto& app = tool.app();
  crackkit::EncloseOptions o;
  app.add_option("LAYERS", o.input, "crackkit.layers file ('-' = stdin)")->required();
  app.add_option("-o,--output", o.output, "PSLG.json to write ('-' = stdout)")->required();
  app.add_option("--mode", o.mode,
                 "clockwise: join the crack tips around the pattern, never across a crack (report 4.3.3.1); "
                 "rect: the grid's boundary encloses all; extend: rect, with dangling tips extended to the "
                 "next crack or the boundary")
      ->check(CLI::IsMember({"clockwise", "rect", "extend"}))
      ->capture_default_str();
  app.add_option("--fallback", o.fallback,
                 "With clockwise: the mode to use, with a warning, when clockwise cannot enclose (rect or "
                 "extend; rect again if extend fails too; none = fail)")
      ->check(CLI::IsMember({"none", "rect", "extend"}))
      ->capture_default_str();
  app.add_option("--debug-png", o.debug_png, "Also draw every layer's graph (over the texture) into this PNG");
  return tool.run(argc, argv, [&] {
    crackkit::run_crackenclose(o, [&](const std::string& w) { tool.warn(w); });
  });
}
