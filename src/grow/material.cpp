// Materials: how texture strength becomes force spent, meander and branching.
// The bundled data/materials/*.json hold exactly these values (tests/unit/grow
// keeps them identical), so the tools need no data folder at run time.
#include <algorithm>
#include <cmath>
#include <set>

#include "crackkit/error.hpp"
#include "crackkit/files.hpp"
#include "crackkit/grow.hpp"

namespace crackkit {

namespace {

std::vector<CrackMaterial> builtins() {
  std::vector<CrackMaterial> v;
  {
    // Glass: cheap to crack, long straight runs, many branches (report §5.2).
    CrackMaterial m;
    m.name = "glass";
    m.description = "brittle and uniform: long, fairly straight cracks that branch often";
    m.cost = 0.7;
    m.floor = 0.08;
    m.meander = 0.12;
    m.steer = 0.25;
    m.launch = 0.06;
    m.launch_steer = 4.0;
    m.lookahead = 0.5;
    m.farsight = 0.6;
    m.farsight_distance = 0.03;
    m.repel = 0.3;
    m.branch_rate = 6.0;
    m.branch_weak = 0.55;
    m.branch_tie = 0.06;
    m.branch_tie_rate = 3.0;
    m.branch_share = 0.45;
    m.branch_min_force = 0.12;
    m.branch_spacing = 0.025;
    m.branch_angle = 45.0;
    m.branch_depth = 5;
    // The most brittle: the most radials, and a spider web of rings.
    m.brittleness = 1.0;
    m.branch_force = 0.25;
    m.ring_first = 0.045;
    m.ring_ratio = 1.6;
    m.ring_reach = 0.16;
    m.ring_steer = 1.2;
    v.push_back(m);
  }
  {
    CrackMaterial m;
    m.name = "ceramic";
    m.description = "brittle, a little tougher than glass: medium runs, moderate branching";
    m.cost = 1.1;
    m.floor = 0.12;
    m.meander = 0.18;
    m.steer = 0.3;
    m.launch = 0.05;
    m.launch_steer = 4.0;
    m.lookahead = 0.5;
    m.farsight = 0.7;
    m.farsight_distance = 0.03;
    m.repel = 0.3;
    m.branch_rate = 3.5;
    m.branch_weak = 0.6;
    m.branch_tie = 0.04;
    m.branch_tie_rate = 1.5;
    m.branch_share = 0.4;
    m.branch_min_force = 0.18;
    m.branch_spacing = 0.04;
    m.branch_angle = 50.0;
    m.branch_depth = 4;
    m.brittleness = 0.8;
    m.branch_force = 0.2;
    m.ring_first = 0.06;
    m.ring_ratio = 1.8;
    m.ring_reach = 0.16;
    m.ring_steer = 1.0;
    v.push_back(m);
  }
  {
    // Stone: tough and grainy: short, rough cracks that rarely split.
    CrackMaterial m;
    m.name = "stone";
    m.description = "tough and grainy: short, rough cracks that seldom branch";
    m.cost = 2.0;
    m.floor = 0.2;
    m.meander = 0.3;
    m.steer = 0.3;
    m.launch = 0.03;
    m.launch_steer = 3.0;
    m.lookahead = 0.6;
    m.farsight = 0.8;
    m.farsight_distance = 0.03;
    m.repel = 0.3;
    m.branch_rate = 1.2;
    m.branch_weak = 0.7;
    m.branch_tie = 0.02;
    m.branch_tie_rate = 0.5;
    m.branch_share = 0.35;
    m.branch_min_force = 0.3;
    m.branch_spacing = 0.08;
    m.branch_angle = 55.0;
    m.branch_depth = 2;
    m.brittleness = 0.5;  // quasi-brittle: few radials, no rings
    m.branch_force = 0.1;
    v.push_back(m);
  }
  {
    // Wood: splits along the grain; crossing it costs 2x, so cracks set off across
    // the grain zig-zag along it and cross only slowly.
    CrackMaterial m;
    m.name = "wood";
    m.description = "fibrous: cracks run along the grain (rows of the texture), crossing it costs 2x";
    m.cost = 1.2;
    m.floor = 0.1;
    m.meander = 0.15;
    m.steer = 0.6;
    m.launch = 0.03;
    m.launch_steer = 2.0;
    m.lookahead = 0.5;
    m.farsight = 0.3;
    m.farsight_distance = 0.03;
    m.repel = 0.3;
    m.branch_rate = 2.0;
    m.branch_weak = 0.6;
    m.branch_tie = 0.03;
    m.branch_tie_rate = 1.0;
    m.branch_share = 0.4;
    m.branch_min_force = 0.2;
    m.branch_spacing = 0.05;
    m.branch_angle = 35.0;
    m.branch_depth = 3;
    m.grain_angle = 0.0;
    m.grain_anisotropy = 1.0;
    m.brittleness = 0.4;  // fibrous: splits rather than shatters
    m.branch_force = 0.1;
    v.push_back(m);
  }
  return v;
}

struct Field {
  const char* key;
  double CrackMaterial::*value;
  double lo, hi;
  bool lo_open;
};

const Field kFields[] = {
    {"cost", &CrackMaterial::cost, 0, 1000, true},
    {"floor", &CrackMaterial::floor, 0, 1, false},
    {"meander", &CrackMaterial::meander, 0, 10, false},
    {"steer", &CrackMaterial::steer, 0, 10, false},
    {"launch", &CrackMaterial::launch, 0, 10, false},
    {"launch_steer", &CrackMaterial::launch_steer, 0, 100, false},
    {"lookahead", &CrackMaterial::lookahead, 0, 10, false},
    {"farsight", &CrackMaterial::farsight, 0, 10, false},
    {"farsight_distance", &CrackMaterial::farsight_distance, 0, 1, false},
    {"repel", &CrackMaterial::repel, 0, 10, false},
    {"branch_rate", &CrackMaterial::branch_rate, 0, 1000, false},
    {"branch_weak", &CrackMaterial::branch_weak, 0, 1, false},
    {"branch_tie", &CrackMaterial::branch_tie, 0, 10, false},
    {"branch_tie_rate", &CrackMaterial::branch_tie_rate, 0, 1000, false},
    {"branch_share", &CrackMaterial::branch_share, 0, 0.95, true},
    {"branch_min_force", &CrackMaterial::branch_min_force, 0, 1000, false},
    {"branch_spacing", &CrackMaterial::branch_spacing, 0, 10, false},
    {"branch_angle", &CrackMaterial::branch_angle, 0, 90, true},
    {"grain_angle", &CrackMaterial::grain_angle, -360, 360, false},
    {"grain_anisotropy", &CrackMaterial::grain_anisotropy, 0, 100, false},
};

// The impact model's fields (impact_model.cpp): optional in a file, so a
// material written before them still loads (with CrackMaterial's defaults:
// brittleness 0.5, no rings, branching independent of force).
const Field kModelFields[] = {
    {"brittleness", &CrackMaterial::brittleness, 0, 10, true},
    {"branch_force", &CrackMaterial::branch_force, 0, 2, false},
    {"ring_first", &CrackMaterial::ring_first, 0, 1, false},
    {"ring_ratio", &CrackMaterial::ring_ratio, 1, 10, true},
    {"ring_reach", &CrackMaterial::ring_reach, 0, 10, false},
    {"ring_steer", &CrackMaterial::ring_steer, 0, 10, false},
};

std::string num(double d) {
  Json j = d;
  std::string s = dump_canonical(j);
  while (!s.empty() && s.back() == '\n') s.pop_back();
  return s;
}

}  // namespace

std::vector<std::string> builtin_material_names() {
  std::vector<std::string> n;
  for (const auto& m : builtins()) n.push_back(m.name);
  return n;
}

Json material_to_json(const CrackMaterial& m) {
  Json j = make_header("crackkit.material", 1, "crackkit");
  j["name"] = m.name;
  j["description"] = m.description;
  for (const Field& f : kFields) j[f.key] = m.*(f.value);
  for (const Field& f : kModelFields) j[f.key] = m.*(f.value);
  j["branch_depth"] = m.branch_depth;
  return j;
}

CrackMaterial material_from_json(const Json& j, const std::string& file) {
  // A material file is written by hand, so it carries no generator: check the
  // header here rather than with check_header.
  if (!j.is_object()) fail_input(file, "expected a JSON object (crackkit.material)");
  if (!j.contains("format") || !j["format"].is_string() || j["format"] != "crackkit.material")
    fail_input(file, "not a crackkit.material file (format is " +
                         (j.contains("format") ? j["format"].dump() : std::string("missing")) + ")");
  long long version = need_int(j, "version", file);
  if (version > 1) fail_input(file, "crackkit.material version " + std::to_string(version) + " is newer than 1");
  if (version < 1) fail_input(file, "version: must be 1");
  std::set<std::string> known = {"format", "version", "generator", "name", "description", "branch_depth"};
  for (const Field& f : kFields) known.insert(f.key);
  for (const Field& f : kModelFields) known.insert(f.key);
  for (auto it = j.begin(); it != j.end(); ++it)
    if (!known.count(it.key())) fail_input(file, "unknown field \"" + it.key() + "\"");
  CrackMaterial m;
  m.name = need_string(j, "name", file);
  if (m.name.empty()) fail_input(file, "name: must not be empty");
  if (j.contains("description")) m.description = need_string(j, "description", file);
  auto take = [&](const Field& f) {
    double d = need_number(j, f.key, file);
    bool low = f.lo_open ? d <= f.lo : d < f.lo;
    if (low || d > f.hi)
      fail_input(file, std::string(f.key) + ": " + num(d) + " is outside " + (f.lo_open ? "(" : "[") + num(f.lo) +
                           ", " + num(f.hi) + "]");
    m.*(f.value) = d;
  };
  for (const Field& f : kFields) take(f);
  for (const Field& f : kModelFields)
    if (j.contains(f.key)) take(f);
  long long depth = need_int(j, "branch_depth", file);
  if (depth < 0 || depth > 16) fail_input(file, "branch_depth: " + std::to_string(depth) + " is outside [0, 16]");
  m.branch_depth = static_cast<int>(depth);
  return m;
}

CrackMaterial load_material(const std::string& arg) {
  bool is_file = arg.find('/') != std::string::npos || extension_lower(arg) == "json" || arg == "-";
  if (!is_file) {
    for (const auto& m : builtins())
      if (m.name == arg) return m;
    std::string names;
    for (const auto& n : builtin_material_names()) names += (names.empty() ? "" : ", ") + n;
    fail_usage("--material: unknown material '" + arg + "' (built in: " + names + "; or give a .json file)");
  }
  Json j = parse_json(read_file(arg), display_name(arg));
  return material_from_json(j, display_name(arg));
}

}  // namespace crackkit
