// GROW.json reader (cracklayer's input): crackkit::parse_grow.
#include <string>

#include "crackkit/grow.hpp"
#include "fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string bytes(reinterpret_cast<const char*>(data), size);
  fuzz::expected([&] { crackkit::parse_grow(bytes, "grow.json"); });
  return 0;
}
