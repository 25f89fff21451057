// CELLS.json reader (crackmesh's input): crackkit::cells_from_json.
#include <string>

#include "crackkit/json.hpp"
#include "crackkit/volumize.hpp"
#include "fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string bytes(reinterpret_cast<const char*>(data), size);
  fuzz::expected([&] { crackkit::cells_from_json(crackkit::parse_json(bytes, "cells.json"), "cells.json"); });
  return 0;
}
