// crackvolumize: the cells of each layer's PSLG (docs/crackvolumize.md).
#include "crackkit/cli.hpp"
#include "crackkit/volumize.hpp"

int main(int argc, char** argv) {
  crackkit::Tool tool("crackvolumize",
                      "Finds every cell (bounded face) of each layer of PSLG.json with an exact CGAL arrangement "
                      "and writes CELLS.json, the same cell ids in every layer.");
  auto& app = tool.app();
  crackkit::VolumizeOptions o;
  app.add_option("PSLG", o.input, "crackkit.pslg file ('-' = stdin)")->required();
  app.add_option("-o,--output", o.output, "CELLS.json to write ('-' = stdout)")->required();
  app.add_option("--debug-png", o.debug_png, "Also draw the cells of every layer into this PNG");
  return tool.run(argc, argv, [&] { crackkit::run_crackvolumize(o); });
}
