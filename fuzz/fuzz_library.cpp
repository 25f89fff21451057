// library.json reader (fracture --library): crackkit::read_library.
#include "crackkit/pattern.hpp"
#include "fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string path = fuzz::put("library.json", data, size);
  fuzz::expected([&] { crackkit::read_library(path); });
  return 0;
}
