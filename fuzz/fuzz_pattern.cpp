// PATTERN.json reader (fracture, crackview): crackkit::read_pattern. A valid
// two-box OBJ lies beside the input as pattern.obj, so an input that names it
// gets past the header into the triangle ranges.
#include <fstream>

#include "crackkit/pattern.hpp"
#include "fuzz_common.hpp"

namespace {
void put_obj() {
  static bool done = false;
  if (done) return;
  done = true;
  std::ofstream o(fuzz::dir() / "pattern.obj");
  for (int b = 0; b < 2; ++b) {
    o << "o volume_" << b << "\n";
    for (int i = 0; i < 8; ++i) o << "v " << (i & 1) + 2 * b << " " << ((i >> 1) & 1) << " " << -((i >> 2) & 1) << "\n";
    const int f[12][3] = {{1, 3, 4}, {1, 4, 2}, {5, 6, 8}, {5, 8, 7}, {1, 2, 6}, {1, 6, 5},
                          {2, 4, 8}, {2, 8, 6}, {4, 3, 7}, {4, 7, 8}, {3, 1, 5}, {3, 5, 7}};
    for (const auto& t : f) o << "f " << t[0] + 8 * b << " " << t[1] + 8 * b << " " << t[2] + 8 * b << "\n";
  }
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  put_obj();
  std::string path = fuzz::put("pattern.json", data, size);
  fuzz::expected([&] { crackkit::read_pattern(path); });
  return 0;
}
