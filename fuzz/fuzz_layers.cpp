// LAYERS.json reader (crackenclose's input): crackkit::layers_input_from_json.
#include <string>

#include "crackkit/enclose.hpp"
#include "crackkit/json.hpp"
#include "fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string bytes(reinterpret_cast<const char*>(data), size);
  fuzz::expected([&] { crackkit::layers_input_from_json(crackkit::parse_json(bytes, "layers.json"), "layers.json"); });
  return 0;
}
