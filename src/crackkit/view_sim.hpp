// The pieces' motion in crackview: rigid-body dynamics through Bullet 3.24
// (btDiscreteDynamicsWorld, sequential-impulse solver), as Blender and
// Houdini simulate their fractures. Each piece is a rigid body with the mass,
// centre of mass and inertia tensor of its own closed mesh (exact polyhedral
// integrals, Mirtich 1996), colliding as its convex hull, or, where the hull
// is poor (a ring around a hole, a bowl's rest: the hull would fill the hole
// or the hollow), as a compound of convex parts: the hulls of the piece cut
// by the coarsest grid that fits it well (at most 32 parts; sim.cpp's
// convex_parts says how well); a flat or tiny piece whose
// hull cannot be built is a box. A static plane is the ground. The world advances in fixed steps
// (1/240 s): the same bodies give the same trajectories, every run. Bullet's
// semi-implicit Euler makes a body from rest fall 1/2 g t (t + dt) by time t,
// dt/2 of a step ahead of the exact 1/2 g t^2 (report appendix B); at
// 1/240 s that is 2 cm after a second.
//
// Neighbours in the intact object collide from the start: hulls are shrunk
// by Bullet's margin, so they touch rather than overlap, and what
// penetration there is (a compound part reaching into a neighbour) is undone
// by split impulses, which move positions only: a crack does not blow the
// object apart.
#pragma once
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "crackkit/mesh.hpp"
#include "crackkit/physical_material.hpp"
#include "crackkit/view_math.hpp"

namespace crackkit::view {

struct SimParams {
  Vec3 gravity{0, -9.81, 0};
  double ground_y = 0;
  double dt = 1.0 / 240.0;       // fixed step (s)
  bool piece_collisions = true;
  double sleep_linear = 0.1;     // Bullet's sleeping thresholds (m/s, rad/s) ...
  double sleep_angular = 0.5;
  double sleep_time = 0.5;       // ... held this long (s): the body sleeps
};

// How a body collides.
enum class BodyShape { Hull, Compound, Box };
const char* shape_name(BodyShape s);

struct BodyInit {
  Vec3 centre;                   // centre of mass in the mesh's own coordinates
  Vec3 velocity, angular_velocity;
  double mass = 1;
  double volume = 0;             // of the closed mesh (0: open, mass from area)
  // Inertia about `centre`: principal moments along the axes `principal`
  // (body frame -> mesh frame).
  Vec3 inertia{1, 1, 1};
  Quat principal;
  Vec3 half_extents{0.5, 0.5, 0.5};  // of the mesh's box around `centre` (Box shape, spin)
  double radius = 0.5;               // mean half extent
  BodyShape shape = BodyShape::Box;
  // Hull: one convex part, Compound: several; each its points, relative to
  // `centre` in the mesh's axes (the hull shrunk by `margin`).
  std::vector<std::vector<Vec3>> parts;
  double hull_volume = 0;            // of the parts together, shrunk (Bullet's margin not included)
  std::string why_box;               // Box: why the hull could not be built ("" otherwise)
  // Bullet's collision margin: the parts are the hulls shrunk by it (the
  // margin grows them back to the piece); the Box's is inside it.
  double margin = 1e-3;
  double friction = 0.6, restitution = 0.2;
  double rolling_friction = 0.02;    // m: resistance to rolling and spinning on a contact
  bool fixed = false;                // never moves (an anchored rest, a static target)
};

struct BodyState {
  Vec3 x;    // centre of mass, world
  Quat q;    // orientation of the mesh's own axes
  Vec3 v, w; // linear, angular velocity (world)
  bool asleep = false;
};

class Simulation {
 public:
  explicit Simulation(SimParams p = {});
  ~Simulation();
  Simulation(Simulation&&) noexcept;
  Simulation& operator=(Simulation&&) noexcept;
  const SimParams& params() const { return p_; }
  // Changing the parameters takes effect at the next clear() or reset().
  SimParams& params() { return p_; }
  int add_body(const BodyInit& b);
  size_t size() const { return init_.size(); }
  void clear();
  // Back to the initial state of every body, time 0 (the world is rebuilt:
  // a reset run repeats the first one exactly).
  void reset();
  // Builds Bullet's world now (shapes, broadphase) rather than at the first
  // step: crackview builds it while the preview is shown.
  void prepare();
  // One fixed step (params().dt).
  void step();
  // Whole fixed steps up to `seconds` from now (rounded to the nearest step).
  void advance(double seconds);
  double time() const { return time_; }
  const BodyState& state(size_t i) const;
  const BodyInit& body(size_t i) const { return init_[i]; }
  // Model matrix taking the mesh's own coordinates to the world.
  Mat4 model(size_t i) const;
  // How many movable bodies are still moving (not asleep).
  size_t awake_count() const;

 private:
  struct World;
  void build();
  void read_states();
  SimParams p_;
  std::vector<BodyInit> init_;
  std::vector<BodyState> st_;
  std::unique_ptr<World> world_;
  double time_ = 0;
  long steps_ = 0;
};

// What a piece is made of: PhysicalMaterial (crackkit/physical_material.hpp).

// Mass properties of a mesh: volume, centre of mass and inertia tensor about
// it (density 1), from the divergence theorem over its triangles (Mirtich,
// "Fast and accurate computation of polyhedral mass properties", 1996: the
// tetrahedra of each triangle with a reference point). Valid for a closed,
// outward mesh; `volume` <= 0 otherwise.
struct MassProperties {
  double volume = 0;
  Vec3 centre;
  double inertia[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
};
MassProperties mass_properties(const Mesh& m);

// A body for a piece mesh: mass = density x volume with the inertia of the
// solid (open meshes: density x area x 0.01 and the inertia of the box
// around them), the collision shape as the header says (the hull unless its
// volume exceeds 1.5x the piece's, then convex parts; a box when the hull is
// flat or tiny).
BodyInit body_from_mesh(const Mesh& m, double density = 1000.0);

}  // namespace crackkit::view
