// PSLG.json reader (crackvolumize's input): crackkit::pslg_from_json.
#include <string>

#include "crackkit/json.hpp"
#include "crackkit/pslg.hpp"
#include "fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string bytes(reinterpret_cast<const char*>(data), size);
  fuzz::expected([&] { crackkit::pslg_from_json(crackkit::parse_json(bytes, "pslg.json"), "pslg.json"); });
  return 0;
}
