// crackkit::parse_json + check_header (every crackkit format), and what every
// JSON writer relies on: the canonical dump round-trips (parse(dump(j)) dumps
// to the same bytes) and crackdiff finds a document equal to itself.
#include <string>

#include "crackkit/diff.hpp"
#include "crackkit/json.hpp"
#include "fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string bytes(reinterpret_cast<const char*>(data), size);
  crackkit::Json j;
  if (!fuzz::expected([&] { j = crackkit::parse_json(bytes, "fuzz.json"); })) return 0;
  for (const char* f : {"crackkit.grow", "crackkit.layers", "crackkit.pslg", "crackkit.cells", "crackkit.pattern",
                        "crackkit.library", "crackkit.pieces", "crackkit.material"})
    fuzz::expected([&] { crackkit::check_header(j, f, 1, "fuzz.json"); });
  std::string once;
  if (!fuzz::expected([&] { once = crackkit::dump_canonical(j); })) return 0;
  crackkit::Json back;
  if (!fuzz::expected([&] { back = crackkit::parse_json(once, "canonical"); }))
    fuzz::finding("dump_canonical wrote JSON that parse_json refuses");
  if (crackkit::dump_canonical(back) != once) fuzz::finding("canonical JSON does not round-trip");
  if (!crackkit::diff_json(j, back).same()) fuzz::finding("crackdiff: a document differs from its canonical copy");
  return 0;
}
