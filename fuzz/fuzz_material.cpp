// crackkit.material reader (crackgrow --material FILE): crackkit::load_material.
#include "crackkit/grow.hpp"
#include "fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string path = fuzz::put("material.json", data, size);
  fuzz::expected([&] { crackkit::load_material(path); });
  return 0;
}
