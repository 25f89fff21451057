// What crackview shows, loaded by file kind, with no window involved (so tests
// can load every kind): a target mesh, a crack pattern (volumes drawn in
// distinct colours), fractured pieces (animated), or the flat stage files
// (grow/layers/PSLG/cells: their lines drawn in the plane z = 0, layers
// stepped back in depth). Also the live Crack: pick, pattern preview, fracture
// in-process, pieces into the simulation.
#pragma once
#include <array>
#include <exception>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "crackkit/fracture.hpp"
#include "crackkit/grown.hpp"
#include "crackkit/impact.hpp"
#include "crackkit/mesh.hpp"
#include "crackkit/pattern.hpp"
#include "crackkit/repair.hpp"
#include "crackkit/bvh.hpp"
#include "crackkit/view_sim.hpp"

namespace crackkit::view {

enum class SceneKind { Target, Pattern, Pieces, Flat };
const char* kind_name(SceneKind k);

struct ScenePart {
  std::string name;
  Mesh mesh;                   // world coordinates
  Vec3 velocity, angular_velocity;
  int colour_index = -1;       // >= 0: drawn in palette(colour_index), else by material
  bool dynamic = false;        // moves in the simulation
  bool rest = false;           // the uncracked rest of a fractured target (source_volume -1)
};

struct SceneLine {
  Vec3 a, b;
  std::array<float, 3> colour;
};

struct SceneObject {
  std::string path, name;
  SceneKind kind = SceneKind::Target;
  std::vector<ScenePart> parts;
  std::vector<SceneLine> lines;
  std::string summary;  // one line for the panel and --verbose
  Bounds bounds() const;
  size_t triangle_count() const;
};

// Loads by extension and, for .json, by its "format" field:
//   .obj .off .ply .stl .gltf .glb   a target, one part; a file of several
//                                    parts whose glTF extras carry a velocity
//                                    (fracture's output) is pieces instead
//   crackkit.pattern                 pattern volumes, one colour each
//   crackkit.pieces                  the manifest: the pieces file beside it
//                                    (its "output" field, else same stem .glb/.gltf/.obj)
//   crackkit.grow / .layers / .pslg / .cells   flat lines
// Throws Error(BadInput, path, what) for anything it cannot read.
SceneObject load_scene_object(const std::string& path);

// A generated test slab (a flat box subdivided n x n on top), for running
// with no file and for tests that must not depend on bundled data.
SceneObject demo_slab(int n = 16);

// Pieces of a fracture as a scene object (the pieces' meshes and velocities).
SceneObject pieces_object(const FractureResult& r, const std::string& name);

// Where the ground is for an object: `drop` x its largest extent below its
// lowest point (0: it rests on the ground; the viewer's default 0.25 holds
// the object up so its pieces fall and scatter).
double ground_height(const Bounds& b, double drop);

// How the parts go into the simulation.
struct SimSetup {
  double ground_y = 0;
  bool anchor_rest = false;           // the uncracked rest stays where it is (a wall held by the building)
  std::optional<Vec3> impact;         // where the hit was: pieces spin from it
  PhysicalMaterial material;          // density, friction, restitution of every piece
};

// The bodies of the parts, one each (static parts and an anchored rest are
// fixed), built on every core. A piece flies off with its velocity v as if
// the blow's impulse m v had struck it where it is nearest the impact (its
// extreme point r towards the impact, from its centre of mass): angular
// velocity I^-1 (r x m v).
std::vector<BodyInit> make_bodies(const SceneObject& obj, const SimSetup& setup);
// A simulation of those bodies, the ground at `ground_y`; returns each body's index.
std::vector<int> fill_simulation(Simulation& sim, const std::vector<BodyInit>& bodies, double ground_y);
// Both at once.
std::vector<int> fill_simulation(Simulation& sim, const SceneObject& obj, const SimSetup& setup);

// The simulated scene (crackview --save-scene), a .glb or .gltf: one node
// per body in body order, named as its part, at its pose (the mesh about its
// centre of mass; the node's rotation and translation the body's), node
// extras {body, shape, fixed, asleep}; the scene's extras {ground_y (the
// ground plane's height, y up), time}. `obj` is what filled the simulation.
void write_simulated_scene(const std::string& path, const Simulation& sim, const SceneObject& obj);

// The live Crack on a target object: impact picking, the pattern the
// fracture would choose there (placed, for the preview), and the fracture.
class CrackSession {
 public:
  // `target` must be a Target object (its parts merged into one mesh).
  // The target is repaired first, as the fracture tool does (repair_mesh).
  explicit CrackSession(const SceneObject& target);
  // Not copied or moved: the queries refer to the session's own mesh.
  CrackSession(const CrackSession&) = delete;
  CrackSession& operator=(const CrackSession&) = delete;
  const Mesh& mesh() const { return mesh_; }
  // The target's BVH and bounds, built once: picking, snapping and the
  // placement's thickness ray all use it, crack after crack.
  const TargetQueries& queries() const { return *queries_; }
  const TriangleBvh& bvh() const { return queries_->bvh(); }
  // The nearest surface hit of a ray, as the fracture library wants it.
  std::optional<SurfaceHit> pick(const Ray& ray) const;
  // Snaps a point (--impact X,Y,Z) to the surface; throws like snap_to_surface.
  SurfaceHit snap(Vec3 p) const;
  // Chooses the library entry at the hit and places its pattern (patterns
  // are read and prepared for fracture once, and cached). Throws Error for
  // library problems.
  struct Preview {
    SurfaceHit hit;
    size_t entry = 0;         // the library entry (a library's preview)
    std::string material;     // the pattern's crack material
    std::string source;       // "texture/material" of the entry, or "grown on texture/material"
    const Pattern* pattern = nullptr;
    const FracturePattern* prepared = nullptr;  // null when fracture refuses the pattern (crack throws why)
    std::exception_ptr refused;                 // why
    Placement placement;
    // The fracture at this impact, made with the preview (what Crack shows
    // then; null when fracture refuses the target or the pattern: crack()
    // says why), and what the preview draws of it: the cut it makes, its
    // pieces' cap faces (the pattern's walls inside the target, in world
    // space, `cut_of` the piece of each triangle), and the lines where the
    // caps meet the surface (the cracks as they will open on it).
    std::shared_ptr<const FractureResult> result;
    Mesh cut;
    std::vector<int> cut_of;
    std::vector<SceneLine> cut_lines;
  };
  Preview preview(const Library& lib, const SurfaceHit& hit, const FractureOptions& opt);
  // The same with a pattern grown for this hit (crackkit/grown.hpp) instead
  // of a library's: at the hit's (u, v) on the grower's texture.
  Preview preview(const PatternGrower& grower, const SurfaceHit& hit, const GrowPatternOptions& grow,
                  const FractureOptions& opt);
  FractureResult crack(const Preview& p, const FractureOptions& opt) const;
  const RepairReport& repairs() const { return repairs_; }

 private:
  Preview finish_preview(const ResolvedImpact& impact, const FractureOptions& opt);
  Mesh mesh_;
  RepairReport repairs_;
  std::unique_ptr<TargetQueries> queries_;  // on mesh_
  std::unique_ptr<FractureTarget> prepared_;  // on mesh_; null when fracture refuses the target
  std::exception_ptr prepare_error_;
  PatternCache patterns_;  // read and prepared once each
};

}  // namespace crackkit::view
