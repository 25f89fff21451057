// fracture: not built yet. Its issue brings the real stage; until then it refuses
// to run (exit 2) instead of pretending to work.
#include "crackkit/cli.hpp"
#include "crackkit/error.hpp"

int main(int argc, char** argv) {
  crackkit::Tool tool("fracture", "fracture (stage not implemented yet: running it exits 2)");
  return tool.run(argc, argv, [] { crackkit::fail_usage("this stage is not implemented yet"); });
}
