// crackenclose: each layer's crack paths as a planar straight-line graph that
// encloses the cracked zone (report §4.3.3.1, made correct), with provenance
// on every edge. Formats: crackkit.layers in (docs/format-grow.md), crackkit.pslg
// out (docs/format-cells.md).
#pragma once
#include <string>
#include <vector>

#include "crackkit/error.hpp"
#include "crackkit/json.hpp"
#include "crackkit/pslg.hpp"
#include "crackkit/vec.hpp"

namespace crackkit {

struct EncloseNode {
  int i = 0, j = 0;
  friend bool operator==(EncloseNode a, EncloseNode b) { return a.i == b.i && a.j == b.j; }
  friend bool operator!=(EncloseNode a, EncloseNode b) { return !(a == b); }
};

// A crack as LAYERS.json holds it (the grow.json form).
struct EncloseCrack {
  int id = 0;
  bool branch = false;
  int parent = -1;
  std::vector<EncloseNode> path;  // path[0] = start
  std::string end;                // edge, collision, exhausted
  int junction_crack = -1, junction_node = -1;
};

struct EncloseLayer {
  int index = 0;
  double depth = 0;
  int mip = -1;
  std::vector<EncloseCrack> cracks;
};

// What crackenclose reads of LAYERS.json (docs/formats.md "Contracts").
struct LayersInput {
  int w = 0, h = 0;
  EncloseNode impact;
  bool has_uv = false;
  Vec2 impact_uv;
  bool crush = false;
  double crush_ci = 0, crush_cj = 0, crush_radius = 0;  // grid units
  double depth = 0;                                     // slab depth, pattern units
  std::string texture_path, texture_sha256, texture_name, material;
  std::vector<EncloseLayer> layers;
};

// Reads and checks LAYERS.json: format, every path 8-connected inside the
// grid, starts, junctions. Throws Error(BadInput).
LayersInput read_layers_input(const std::string& path);
LayersInput layers_input_from_json(const Json& j, const std::string& file);

// What clockwise throws when it cannot enclose a valid set of cracks (none at
// all, cracks in separate groups, a join boxed in by cracks and other joins):
// the cases crackenclose's fallback takes over (exit 1 with --fallback none).
// Bad input (crossing cracks, layers of different topology) stays an Error.
struct CannotEnclose : Error {
  CannotEnclose(const std::string& file, const std::string& what) : Error(Exit::BadInput, file, what) {}
};

enum class EncloseMode { Clockwise, Rect, Extend };
EncloseMode parse_enclose_mode(const std::string& s);  // Error(Usage) otherwise
const char* enclose_mode_name(EncloseMode m);

struct EncloseStats {
  int tips = 0;            // crack tips joined (clockwise) or extended (extend)
  int joins_straight = 0;  // joins that are one straight segment
  int joins_routed = 0;    // joins routed around cracks (report figure 4.4's flaw, avoided)
  int joins_shared = 0;    // joins with the same geometry in every layer (of straight + routed)
  int merged_steps = 0;    // grid steps merged into longer collinear segments
  int tips_dangling = 0;   // extend: tips left dangling, their runs meeting different things in different layers
};

// The PSLG of every layer; the same chains (hence cells) in every layer.
// Throws Error(BadInput, file, ...) when the cracks cannot be enclosed (no
// cracks in clockwise mode, crossing cracks, layers of different topology).
Pslg enclose(const LayersInput& in, EncloseMode mode, const std::string& file, EncloseStats* stats = nullptr);

struct EncloseOptions {
  std::string input, output, mode = "clockwise", debug_png;
  // When clockwise cannot enclose (a join boxed in by the cracks and the
  // other joins), use this mode instead, with a warning, and rect should that
  // fail too ("none" = fail); the PSLG records the fallback, its reason and
  // the mode used.
  std::string fallback = "extend";
};
void run_crackenclose(const EncloseOptions& o, const WarningSink& warn);

// crackenclose's enclosing with its fallbacks: `mode`; when that is clockwise
// and cannot enclose (CannotEnclose), `fallback` (rect or extend), then rect ("none" or "": no
// fallback). `used` gets the mode that enclosed, `reason` the first failure
// ("" when none); `warn` prints each fallback on stderr. Throws what the last
// mode tried throws.
Pslg enclose_with_fallback(const LayersInput& in, EncloseMode mode, const std::string& fallback,
                           const std::string& file, EncloseStats* stats = nullptr, EncloseMode* used = nullptr,
                           std::string* reason = nullptr, const WarningSink& warn = {});

// --debug-png: each layer's PSLG, edges coloured by kind (crack, join, border,
// extension, disc), tips marked; over the texture when it can be read.
void draw_pslg_png(const Pslg& p, const std::string& path, const std::string& texture_path);

}  // namespace crackkit
