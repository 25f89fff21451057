// One impact resolution for the fracture tool and crackview (impact.hpp).
#include "crackkit/impact.hpp"

#include <algorithm>

#include "crackkit/error.hpp"

namespace crackkit {

const PatternCache::Item& PatternCache::get(const std::string& path, bool prepare) {
  Item* item = nullptr;
  for (const auto& i : items_)
    if (i->path == path) item = i.get();
  if (!item) {
    auto fresh = std::make_unique<Item>();
    fresh->path = path;
    fresh->pattern = std::make_unique<Pattern>(read_pattern(path));
    items_.push_back(std::move(fresh));
    item = items_.back().get();
  }
  if (prepare && !item->prepared && !item->refused) {
    try {
      item->prepared = std::make_unique<FracturePattern>(*item->pattern);
    } catch (const Error&) {
      item->refused = std::current_exception();
    }
  }
  return *item;
}

const PatternCache::Item& PatternCache::put(const std::string& key, Pattern pattern, bool prepare) {
  items_.erase(std::remove_if(items_.begin(), items_.end(), [&](const auto& i) { return i->path == key; }), items_.end());
  auto item = std::make_unique<Item>();
  item->path = key;
  item->pattern = std::make_unique<Pattern>(std::move(pattern));
  items_.push_back(std::move(item));
  return get(key, prepare);
}

ResolvedImpact resolve_impact(const TargetQueries& q, const SurfaceHit& hit, const Library* library,
                              const std::string& pattern_path, PatternCache& patterns, bool prepare,
                              std::optional<Vec3> direction, const FractureOptions& opt,
                              const Bounds* reference_bounds) {
  ResolvedImpact r;
  r.hit = hit;
  r.uv = surface_uv(q, hit);
  std::string path = pattern_path;
  if (library) {
    r.entry = choose_library_entry(*library, opt.texture, opt.material, r.uv);
    path = library->entries[*r.entry].pattern;
  }
  r.pattern = &patterns.get(path, prepare);
  r.placement = place_pattern(q, *r.pattern->pattern, hit, direction, opt, reference_bounds);
  return r;
}

}  // namespace crackkit
