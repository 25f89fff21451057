// The pieces' motion in crackview (report appendix B, "kinematics"): every
// piece is a rigid body under constant gravity. In flight a step is the exact
// constant-acceleration update s = ut + 1/2 at^2, v = u + at (so a piece from
// rest has fallen exactly 1/2 g t^2 at time t, whatever the step), spinning at
// constant angular velocity. Contacts, resolved by impulses at a fixed time
// step (deterministic: same inputs, same trajectories):
//  - ground plane y = ground_y: each piece's contact points (up to 48 extreme
//    vertices of its mesh) below the plane get a normal impulse with
//    restitution and a Coulomb friction impulse, then the piece is lifted out;
//  - piece against piece: bounding-sphere proxies (radius = mean half-extent
//    of the piece's box, so flat shards are not padded to their diameter),
//    found through a uniform grid, resolved by a restitution impulse and a
//    position split by mass. Pairs that overlap when the simulation starts
//    were neighbours in the intact object; they are exempt until they first
//    separate, so a crack does not blow the object apart. A piece whose proxy
//    is over 3x the median radius (the big uncracked rest) takes no part: a
//    sphere is no likeness of a ring with a hole in it.
// Our own integrator rather than Bullet: Bullet's semi-implicit Euler falls
// 1/2 g t dt short of the report's kinematics, and this keeps per-frame cost
// at O(pieces) with no library state to reset.
#pragma once
#include <cstdint>
#include <vector>

#include "crackkit/mesh.hpp"
#include "crackkit/view_math.hpp"

namespace crackkit::view {

struct SimParams {
  Vec3 gravity{0, -9.81, 0};
  double ground_y = 0;
  double restitution = 0.35;     // ground and piece-piece bounce
  double friction = 0.6;         // Coulomb coefficient on the ground
  double dt = 1.0 / 240.0;       // fixed step (s)
  bool piece_collisions = true;
  double sleep_speed = 0.02;     // a grounded piece slower than this (m/s, rad/s*radius) ...
  int sleep_steps = 60;          // ... for this many steps stops moving
};

struct BodyInit {
  Vec3 centre;                   // centre of mass in the mesh's own coordinates
  Vec3 velocity, angular_velocity;
  double mass = 1;
  Vec3 half_extents{0.5, 0.5, 0.5};  // of the local box around `centre` (inertia)
  std::vector<Vec3> contact_points;  // relative to `centre`
  double radius = 0.5;               // piece-piece proxy
  bool fixed = false;                // never moves (e.g. a static target)
};

struct BodyState {
  Vec3 x;    // centre of mass, world
  Quat q;    // orientation
  Vec3 v, w; // linear, angular velocity (world)
  bool asleep = false;
  bool grounded = false;
  int slow_steps = 0;
};

class Simulation {
 public:
  explicit Simulation(SimParams p = {}) : p_(p) {}
  const SimParams& params() const { return p_; }
  SimParams& params() { return p_; }
  int add_body(const BodyInit& b);
  size_t size() const { return init_.size(); }
  void clear();
  // Back to the initial state of every body, time 0.
  void reset();
  // One fixed step, or a shorter one (exact kinematics hold for any dt).
  void step(double dt);
  void step() { step(p_.dt); }
  // Whole fixed steps, then one partial step for the remainder: the same T
  // always gives the same state.
  void advance(double seconds);
  double time() const { return time_; }
  const BodyState& state(size_t i) const { return st_[i]; }
  const BodyInit& body(size_t i) const { return init_[i]; }
  // Model matrix taking the mesh's own coordinates to the world.
  Mat4 model(size_t i) const;
  // How many bodies are still moving.
  size_t awake_count() const;

 private:
  void ground_contacts(size_t i);
  void piece_contacts();
  Vec3 inv_inertia_world(size_t i, Vec3 torque_like) const;
  void apply_impulse(size_t i, Vec3 at_offset, Vec3 impulse);

  SimParams p_;
  std::vector<BodyInit> init_;
  std::vector<BodyState> st_;
  std::vector<Vec3> inv_inertia_;          // body-frame diagonal
  std::vector<uint64_t> exempt_;           // sorted pair keys (i << 32 | j) overlapping at start
  bool exempt_ready_ = false;
  double time_ = 0;
};

// A body for a piece mesh: centre = area-weighted centroid of its surface (so
// open meshes work too), mass = density x |signed volume| (or area x 0.01
// for open meshes), box half extents and proxy radius from the vertices, and
// up to 48 contact points (the vertices extreme along 48 fixed directions).
BodyInit body_from_mesh(const Mesh& m, double density = 1000.0);

}  // namespace crackkit::view
