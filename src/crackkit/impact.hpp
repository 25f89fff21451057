// What an impact breaks with, resolved one way for every caller (report
// §4.4): the fracture tool and crackview both call resolve_impact. From a
// surface hit (snap_to_surface, ray_hit: fracture.hpp) to the UV the texture
// sees there, the library entry nearest it (or the one pattern given), that
// pattern (read once per path and kept) and its placement.
#pragma once
#include <exception>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "crackkit/fracture.hpp"
#include "crackkit/pattern.hpp"

namespace crackkit {

// Patterns by path, each read once (and prepared for fracture once, when
// asked); kept for the caller's session. Addresses stay valid as it grows.
class PatternCache {
 public:
  struct Item {
    std::string path;
    std::unique_ptr<Pattern> pattern;
    std::unique_ptr<FracturePattern> prepared;  // when asked; null when fracture refuses the pattern
    std::exception_ptr refused;                 // why (rethrown by the fracture that needs it)
  };
  // Reads PATTERN.json (throws Error(BadInput) as read_pattern does);
  // `prepare`: also its FracturePattern, once.
  const Item& get(const std::string& path, bool prepare);
  // A pattern made in memory (one grown for an impact: crackkit/grown.hpp),
  // kept under `key` as if read from there (a later put with the key replaces it).
  const Item& put(const std::string& key, Pattern pattern, bool prepare);

 private:
  std::vector<std::unique_ptr<Item>> items_;
};

struct ResolvedImpact {
  SurfaceHit hit;
  Vec2 uv;                      // surface_uv: as the hit's texture samples it
  std::optional<size_t> entry;  // the library entry chosen (none: one pattern was given)
  const PatternCache::Item* pattern = nullptr;
  Placement placement;
};

// `library`: the entry is chosen by opt.texture / opt.material and the UV
// (choose_library_entry); null: `pattern_path` is the pattern. `direction`
// and `reference_bounds` as place_pattern takes them. Throws Error.
ResolvedImpact resolve_impact(const TargetQueries& q, const SurfaceHit& hit, const Library* library,
                              const std::string& pattern_path, PatternCache& patterns, bool prepare,
                              std::optional<Vec3> direction, const FractureOptions& opt,
                              const Bounds* reference_bounds = nullptr);

}  // namespace crackkit
