// crackgrow: texture-guided crack growth on a node grid (report §3.2-3.4, §5.2;
// docs/formats.md, "Contracts between stages"). Formats: docs/format-grow.md.
//
// Grid node [i, j] is column i, row j; node [0,0] samples the texture's top-left
// pixel and [W-1,H-1] its bottom-right one. Texture value s in [0,1]: 1 (white)
// is weak, 0 (black) is strong.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "crackkit/image.hpp"
#include "crackkit/json.hpp"

namespace crackkit {

// Largest grid side crackgrow accepts: 4097 x 4097 nodes take about 220 MB of
// working arrays (13 bytes a node) plus the paths.
constexpr int kMaxGridSide = 4097;
constexpr int kMinGridSide = 3;

struct GridPt {
  int i = 0, j = 0;
  friend bool operator==(GridPt a, GridPt b) { return a.i == b.i && a.j == b.j; }
  friend bool operator!=(GridPt a, GridPt b) { return !(a == b); }
};

// How a material turns texture into crack behaviour (a crack material, not
// the surface material of a mesh: crackkit::Material in mesh.hpp). Every
// field is documented in docs/format-grow.md (crackkit.material).
struct CrackMaterial {
  std::string name;
  std::string description;
  double cost = 1.0;          // force spent per grid width of crack through black (s = 0)
  double floor = 0.1;         // fraction of `cost` still spent through white (s = 1)
  double meander = 0.15;      // amplitude of the seeded noise added to each step's choice
  double steer = 0.3;         // pull of a crack's general direction against the texture
  double launch = 0.06;       // grid widths a root runs from the impact with its steer raised ...
  double launch_steer = 4.0;  // ... by this factor (the stress near an impact is radial)
  double lookahead = 0.5;     // weight of the best second node in the two-node look-ahead
  double farsight = 0.5;      // weight of the texture a short way ahead along each candidate step
  double farsight_distance = 0.03;  // how far ahead, in grid widths
  double repel = 0.3;         // extra score of a step next to another crack (stress shadow)
  double branch_rate = 4.0;   // branch chances per grid width of crack on weak nodes
  double branch_weak = 0.6;   // a node is weak (may spawn branches) when s >= this
  double branch_tie = 0.05;   // a runner-up choice within this score of the best is a near tie
  double branch_tie_rate = 2.0;  // branch chances per grid width at near ties
  double branch_share = 0.4;     // fraction of the parent's remaining force a branch takes
  double branch_min_force = 0.15;  // a crack branches only while its force is at least this
  double branch_spacing = 0.03;    // grid widths of crack between two branches of one crack
  double branch_angle = 50.0;      // degrees between a branch's general direction and its parent's
  int branch_depth = 4;            // most generations of branches below a root
  double grain_angle = 0.0;        // degrees, direction of the grain (0 = along +i, 90 = along +j)
  double grain_anisotropy = 0.0;   // extra cost across the grain: x (1 + a sin^2)
  // The impact model (docs/crackgrow.md, "Force"): how force and material set
  // the pattern. Optional in a material file; these defaults are what a file
  // without them gets.
  double brittleness = 0.5;   // radial cracks = kRadialsAtUnitForce * brittleness * sqrt(force)
  double branch_force = 0.0;  // branch rates x force^branch_force (faster cracks branch more)
  double ring_first = 0.0;    // grid widths: radius of the innermost concentric crack (0 = none)
  double ring_ratio = 1.6;    // each ring's radius is this times the previous one's (> 1) ...
  double ring_reach = 0.0;    // ... up to ring_reach * sqrt(force) grid widths
  double ring_steer = 1.2;    // how hard a concentric crack holds to its circle against the texture
};

// Radial cracks of a material of brittleness 1 at force 1 (Vandenberghe,
// Vermorel, Villermaux 2013: the count grows as the square root of the impact
// speed and with brittleness; crackkit's --force stands for that speed).
constexpr double kRadialsAtUnitForce = 6.0;
// Most roots one node can send out (its 8 neighbours); more need a crushed disc.
constexpr int kMaxPointRoots = 8;

// The materials bundled in data/materials/*.json, compiled in so the tools work
// wherever they are installed (a unit test keeps the two identical).
std::vector<std::string> builtin_material_names();
// NAME (a built-in) or a crackkit.material JSON file (any argument with a '/' or
// ending in .json). Unknown name: Error(Usage); bad file: Error(BadInput).
CrackMaterial load_material(const std::string& name_or_file);
CrackMaterial material_from_json(const Json& j, const std::string& file);
Json material_to_json(const CrackMaterial& m);  // with the crackkit.material header

// Texture sampled at the grid nodes (bilinear), s in [0,1], 1 = weak.
struct StrengthGrid {
  int w = 0, h = 0;
  std::vector<float> s;
  float at(int i, int j) const { return s[static_cast<size_t>(j) * w + i]; }
};
StrengthGrid sample_grid(const Grey& img, int w, int h);

enum class End { Edge, Collision, Exhausted };
const char* end_name(End e);

struct Crack {
  int id = 0;
  bool branch = false;
  int parent = -1;           // -1 for roots
  std::vector<GridPt> path;  // path[0] is the start node
  End end = End::Exhausted;
  int junction_crack = -1;   // with End::Collision: the crack met ...
  int junction_node = -1;    // ... and the index of the meeting node in its path
  double force = 0;          // force the crack set out with
  bool ring = false;         // a concentric crack (a branch of the radial it left)
  GridPt start() const { return path.front(); }
};

// The crushed disc of an area impact (report spec 5), in grid units.
struct Crush {
  bool on = false;
  double ci = 0, cj = 0, radius = 0;
};

struct GrowSetup {
  GridPt impact;         // impact node
  double radius = 0;     // crushed disc radius, grid units (0 = point impact)
  double force = 1.0;    // impact force: each root sets out with it; the model sets counts by it
  int roots = 0;         // 0 = from the impact model (force, brittleness); else an explicit override
  uint64_t seed = 1;
};

// What the impact model made of force, material and setup (GROW.json "model").
struct ImpactPlan {
  bool from_force = true;     // radial count from the model (false: --roots)
  double radials_wanted = 0;  // the model's (unrounded) radial count
  int radials = 0;            // roots actually grown
  bool crush_auto = false;    // a crushed disc was made to seat more than 8 roots
  double crush_radius = 0;    // grid units (0 = point impact)
  double branch_scale = 1;    // factor on the material's branch rates
  std::vector<double> rings;  // radii of the concentric cracks, grid widths
  std::string limit;          // "" or why fewer radials than wanted were grown
};

// The impact model alone (src/grow/impact_model.cpp): counts and radii from
// force and material, the crushed disc a large count needs, fitted to the grid.
// Seeded: the radial count is rounded up or down at random in proportion, so
// its mean follows the law exactly.
ImpactPlan plan_impact(const CrackMaterial& m, const GrowSetup& s, int w, int h);
// Start nodes of `n` roots on the rim of a crushed disc of radius R around c0,
// turned by `rotation`; "" on success, else why they do not fit.
std::string rim_starts(GridPt c0, double R, int n, double rotation, std::vector<GridPt>& starts);

struct GrowResult {
  int w = 0, h = 0;
  GridPt impact;
  Crush crush;
  double rotation = 0;  // radians: the seeded turn of the roots' star
  ImpactPlan plan;
  std::vector<Crack> cracks;
  long steps = 0;
};

// The growth itself. Keeps its working arrays between calls so that growing
// again on a grid of the same size allocates nothing but the paths.
class Grower {
 public:
  GrowResult grow(const StrengthGrid& g, const CrackMaterial& m, const GrowSetup& setup);

 private:
  std::vector<int32_t> owner_, index_;  // first crack on a node and the node's index in it
  std::vector<uint8_t> edges_;          // bit d: an edge leaves the node in direction d
  std::vector<uint8_t> blocked_;        // crushed band around an area impact
};

// Planarity and shape of a set of cracks on a W x H grid: every path 8-connected
// and never revisiting a node, nodes inside the grid, no edge used twice, no two
// diagonal steps crossing, cracks meeting only at path nodes. Returns "" when
// valid, else the first problem found.
std::string check_cracks(const std::vector<Crack>& cracks, int w, int h);

// What crackgrow was asked (the CLI's options, resolved).
struct GrowOptions {
  std::string texture;
  std::string output;
  std::string debug_png;
  int grid_w = 257, grid_h = 257;
  bool impact_given_px = false;
  double impact_u = 0.5, impact_v = 0.5;  // with --impact (or computed from --impact-px)
  double impact_px = 0, impact_py = 0;
  double impact_radius = 0;  // fraction of the grid's width
  double force = 1.0;
  std::string material = "glass";
  int roots = 0;  // 0 = from the impact model
  uint64_t seed = 1;
  std::string channel = "auto";
  bool invert = false;
};

// Parses "WxH" (3..kMaxGridSide each); Error(Usage) naming the limit otherwise.
void parse_grid(const std::string& text, int& w, int& h);

// The whole stage: read texture and material, grow, write GROW.json (and the
// debug PNG). Throws crackkit::Error.
void run_crackgrow(const GrowOptions& o);

// A grow.json document in memory (what cracklayer reads).
struct GrowDoc {
  int w = 0, h = 0;
  GridPt impact;
  Crush crush;
  CrackMaterial material;
  std::string texture_path;  // as recorded: relative to the grow.json's folder
  std::string texture_sha256;
  std::string channel = "auto";
  bool invert = false;
  Json parameters;
  std::vector<Crack> cracks;
};

Json grow_to_json(const GrowResult& r, const GrowOptions& o, const CrackMaterial& m, const StrengthTexture& tex,
                  const std::string& texture_ref);
Json cracks_to_json(const std::vector<Crack>& cracks);
// Reads cracks in the grow.json form and checks them (ids in order, kinds,
// parents, starts, junctions, end reasons, check_cracks). Error(BadInput).
std::vector<Crack> cracks_from_json(const Json& arr, int w, int h, const std::string& file, const std::string& where);
GrowDoc read_grow(const std::string& path);
// The same from bytes already read (`file` names them in messages).
GrowDoc parse_grow(const std::string& bytes, const std::string& file);

// Draws cracks over the texture (roots and branches in different colours,
// impact, crushed disc, junctions, tips).
void draw_cracks(Canvas& c, const std::vector<Crack>& cracks, int w, int h, GridPt impact, const Crush& crush,
                 bool markers = true, float fade = 1.0f);
Canvas grow_canvas(const Grey& tex, int w, int h);

}  // namespace crackkit
