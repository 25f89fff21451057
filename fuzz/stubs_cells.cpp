// Link seams for the cells readers' fuzzers: enclose_io.cpp and
// volumize_io.cpp also hold run_crackenclose/run_crackvolumize and the debug
// drawing, which call the CGAL stage code in enclose.cpp/volumize.cpp. The
// readers (layers_input_from_json, cells_from_json) never do, so these stand
// in for them and abort if ever reached, instead of building CGAL files with
// clang + ASan here.
#include <cstdio>
#include <cstdlib>

#include "crackkit/enclose.hpp"
#include "crackkit/volumize.hpp"

namespace {
[[noreturn]] void unreachable(const char* what) {
  std::fprintf(stderr, "fuzz stub %s called: a reader reached stage code\n", what);
  std::abort();
}
}  // namespace

namespace crackkit {
EncloseMode parse_enclose_mode(const std::string&) { unreachable("parse_enclose_mode"); }
const char* enclose_mode_name(EncloseMode) { unreachable("enclose_mode_name"); }
Pslg enclose(const LayersInput&, EncloseMode, const std::string&, EncloseStats*) { unreachable("enclose"); }
std::vector<Vec2> ring_points(const CellsLayer&, const CellRing&) { unreachable("ring_points"); }
CellsDoc volumize(const Pslg&, const std::string&) { unreachable("volumize"); }
}  // namespace crackkit
