// Rigid pieces through Bullet (view_sim.hpp).
#include "crackkit/view_sim.hpp"

#include "crackkit/geometry.hpp"

#include <btBulletCollisionCommon.h>
#include <btBulletDynamicsCommon.h>
#include <LinearMath/btConvexHullComputer.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace crackkit::view {

const char* shape_name(BodyShape s) {
  switch (s) {
    case BodyShape::Hull: return "hull";
    case BodyShape::Compound: return "compound";
    case BodyShape::Box: return "box";
  }
  return "?";
}

namespace {

btVector3 bt(Vec3 v) { return {btScalar(v.x), btScalar(v.y), btScalar(v.z)}; }
Vec3 of(const btVector3& v) { return {v.x(), v.y(), v.z()}; }
btQuaternion bt(const Quat& q) { return {btScalar(q.x), btScalar(q.y), btScalar(q.z), btScalar(q.w)}; }
Quat of(const btQuaternion& q) { return {q.w(), q.x(), q.y(), q.z()}; }

// The hull's volume from btConvexHullComputer's faces (each an edge ring,
// fanned from its first vertex), about the hull's first vertex.
double hull_volume(const btConvexHullComputer& h) {
  double v = 0;
  const btVector3 o = h.vertices[0];
  for (int f = 0; f < h.faces.size(); ++f) {
    const btConvexHullComputer::Edge* first = &h.edges[h.faces[f]];
    const btVector3 a = h.vertices[first->getSourceVertex()] - o;
    const btConvexHullComputer::Edge* e = first->getNextEdgeOfFace();
    while (e->getTargetVertex() != first->getSourceVertex()) {
      const btVector3 b = h.vertices[e->getSourceVertex()] - o, c = h.vertices[e->getTargetVertex()] - o;
      v += double(a.dot(b.cross(c))) / 6.0;
      e = e->getNextEdgeOfFace();
    }
  }
  return std::abs(v);
}


// Hull of points; its volume (0 when it cannot be built or is flat).
double hull_of(const std::vector<double>& xyz, btConvexHullComputer& h, double shrink) {
  const int n = int(xyz.size() / 3);
  if (n < 4 || h.compute(xyz.data(), int(3 * sizeof(double)), n, btScalar(shrink), shrink > 0 ? 0.5 : 0) < 0 ||
      h.vertices.size() < 4)
    return 0;
  return hull_volume(h);
}

// The part of a polygon on one side of the plane x_k = v (Sutherland and
// Hodgman, 1974): keep x_k <= v (below) or >= v.
void clip(std::vector<Vec3>& poly, int k, double v, bool below) {
  std::vector<Vec3> out;
  for (size_t i = 0; i < poly.size(); ++i) {
    const Vec3 a = poly[i], b = poly[(i + 1) % poly.size()];
    const double da = below ? v - a[k] : a[k] - v, db = below ? v - b[k] : b[k] - v;
    if (da >= 0) out.push_back(a);
    if ((da >= 0) != (db >= 0)) out.push_back(a + (b - a) * (da / (da - db)));
  }
  poly.swap(out);
}

struct ConvexPart {
  std::vector<Vec3> points;  // the hull shrunk by the margin, relative to the centre, mesh axes
  double volume = 0;         // of `points`' hull
};

// Convex parts covering the solid: the hulls of the solid cut by a grid in
// its principal axes, each the hull of the solid within one cell that the
// surface crosses (its surface clipped to the cell, and the cell's corners
// inside the solid); cells wholly inside are left out (nothing reaches them
// but through a part). The plain hull when it is a fair likeness (under 50%
// over the solid, or a thin gap: a curved shard), not where it fills a hole
// or a hollow (a ring, a bowl's rest); then the coarsest grid (2, 3, 4, 6, 8
// or 12 cells along the longest axis, cubic cells) whose parts are a good
// likeness (`good` below), else the finest that the surface crosses in at
// most 32 cells. Fewer parts, fewer contact pairs: each costs Bullet a GJK
// run per step. Open meshes (volume 0): their hull.
std::vector<ConvexPart> convex_parts(const Mesh& m, Vec3 centre, const Quat& principal, double volume, double margin) {
  const Quat to_body = conjugate(principal);
  std::vector<Vec3> p(m.positions.size());
  for (size_t i = 0; i < p.size(); ++i) p[i] = rotate(to_body, m.positions[i] - centre);
  const Bounds box = bounds_of(p);
  const Vec3 lo = box.lo, hi = box.hi;
  double area = 0;
  for (const auto& t : m.triangles) area += 0.5 * length(cross(p[t[1]] - p[t[0]], p[t[2]] - p[t[0]]));
  const Vec3 ext = hi - lo;
  const double longest = std::max({ext.x, ext.y, ext.z});
  std::vector<std::vector<double>> best;
  const size_t max_parts = 32;
  // Good enough: the parts exceed the solid by under 20%, or by a mean gap
  // (the excess volume over half the surface: a shell's footprint) under
  // 0.5% of the solid's length: a curved shard then rests within 0.5% of
  // where it would on its own surface. (At 1% and more, the lens-shaped
  // hulls of a plate's shards rock on the ground and on each other and never
  // sleep: measured on patterns grown on the plate's texture.)
  auto good = [&](double parts_volume, double ratio) {
    return parts_volume <= ratio * volume || parts_volume - volume <= 0.005 * longest * 0.5 * area;
  };
  for (int s : {1, 2, 3, 4, 6, 8, 12}) {
    const double cell = longest / s;
    int n[3];
    for (int k = 0; k < 3; ++k) n[k] = std::max(1, int(std::ceil(ext[k] / cell - 1e-9)));
    const size_t cells = size_t(n[0]) * n[1] * n[2];
    std::vector<std::vector<double>> pts(cells);
    auto cell_of = [&](int k, double x) { return std::clamp(int((x - lo[k]) / cell), 0, n[k] - 1); };
    for (const auto& t : m.triangles) {
      int c0[3], c1[3];
      for (int k = 0; k < 3; ++k) {
        const double a = std::min({p[t[0]][k], p[t[1]][k], p[t[2]][k]}), b = std::max({p[t[0]][k], p[t[1]][k], p[t[2]][k]});
        c0[k] = cell_of(k, a), c1[k] = cell_of(k, b);
      }
      for (int i = c0[0]; i <= c1[0]; ++i)
        for (int j = c0[1]; j <= c1[1]; ++j)
          for (int l = c0[2]; l <= c1[2]; ++l) {
            std::vector<Vec3> poly = {p[t[0]], p[t[1]], p[t[2]]};
            const int idx[3] = {i, j, l};
            for (int k = 0; k < 3 && !poly.empty(); ++k) {
              // Inner cell faces only: the outermost cells reach past the box.
              if (idx[k] > 0) clip(poly, k, lo[k] + idx[k] * cell, false);
              if (!poly.empty() && idx[k] < n[k] - 1) clip(poly, k, lo[k] + (idx[k] + 1) * cell, true);
            }
            auto& q = pts[(size_t(l) * n[1] + j) * n[0] + i];
            for (const Vec3& v : poly) q.insert(q.end(), {v.x, v.y, v.z});
          }
    }
    // The cell corners inside the solid are corners of its part too (the
    // rest of its vertices are the clipped surface's): where the solid fills
    // a cell's face the part then reaches it, so no shape is hollow behind its
    // surface. Inside by the parity of the crossings along each grid line in
    // x (nudged off the mesh's vertices and edges), one pass per line.
    if (volume > 0 && s > 1)
      for (int l = 0; l <= n[2]; ++l)
        for (int j = 0; j <= n[1]; ++j) {
          const double y = lo.y + j * cell + 1.0e-7 * longest, z = lo.z + l * cell + 1.3e-7 * longest;
          std::vector<double> xs;
          for (const auto& t : m.triangles) {
            const Vec3 a = p[t[0]], b = p[t[1]], c = p[t[2]];
            const double d = (b.y - a.y) * (c.z - a.z) - (c.y - a.y) * (b.z - a.z);
            if (d == 0) continue;
            const double u = ((y - a.y) * (c.z - a.z) - (c.y - a.y) * (z - a.z)) / d;
            const double v = ((b.y - a.y) * (z - a.z) - (y - a.y) * (b.z - a.z)) / d;
            if (u < 0 || v < 0 || u + v > 1) continue;
            xs.push_back(a.x + u * (b.x - a.x) + v * (c.x - a.x));
          }
          std::sort(xs.begin(), xs.end());
          for (int i = 0; i <= n[0]; ++i) {
            const double x = lo.x + i * cell;
            if ((std::lower_bound(xs.begin(), xs.end(), x) - xs.begin()) % 2 == 0) continue;
            // The corner belongs to the (up to 8) cells around it.
            for (int dl = -1; dl <= 0; ++dl)
              for (int dj = -1; dj <= 0; ++dj)
                for (int di = -1; di <= 0; ++di) {
                  const int ci = i + di, cj = j + dj, cl = l + dl;
                  if (ci < 0 || cj < 0 || cl < 0 || ci >= n[0] || cj >= n[1] || cl >= n[2]) continue;
                  auto& q = pts[(size_t(cl) * n[1] + cj) * n[0] + ci];
                  if (!q.empty()) q.insert(q.end(), {x, lo.y + j * cell, lo.z + l * cell});
                }
          }
        }
    for (auto& q : pts) {
      // Each clipped vertex comes once per triangle around it: once is enough.
      std::vector<std::array<double, 3>> u(q.size() / 3);
      for (size_t k = 0; k < u.size(); ++k) u[k] = {q[3 * k], q[3 * k + 1], q[3 * k + 2]};
      std::sort(u.begin(), u.end());
      u.erase(std::unique(u.begin(), u.end()), u.end());
      q.clear();
      for (const auto& v : u) q.insert(q.end(), v.begin(), v.end());
    }
    pts.erase(std::remove_if(pts.begin(), pts.end(), [](const auto& q) { return q.empty(); }), pts.end());
    if (s == 1) {
      // The plain hull unless it is poor (a hole, a crater, a hollow).
      btConvexHullComputer h;
      const double v = hull_of(pts[0], h, 0);
      best = pts;
      if (volume <= 0 || good(v, 1.5)) break;
      continue;
    }
    // Else the coarsest good grid, or the finest of at most max_parts cells.
    if (pts.size() > max_parts) break;
    best = std::move(pts);
    double parts_volume = 0;
    for (const auto& q : best) {
      btConvexHullComputer h;
      parts_volume += hull_of(q, h, 0);
    }
    if (good(parts_volume, 1.2)) break;
  }
  std::vector<ConvexPart> out;
  for (const auto& q : best) {
    // Shrunk by the margin, which Bullet adds back; unshrunk where shrinking
    // leaves nothing (a part thinner than two margins).
    btConvexHullComputer shrunk, h;
    const double flat = 1e-12 * longest * longest * longest;
    const double shrunk_volume = hull_of(q, shrunk, margin);
    const bool shrinks = shrunk_volume > flat;
    ConvexPart part;
    part.volume = shrinks ? shrunk_volume : hull_of(q, h, 0);
    if (!shrinks && !(part.volume > flat)) continue;  // a flat sliver of surface in a corner
    const btConvexHullComputer& use = shrinks ? shrunk : h;
    for (int i = 0; i < use.vertices.size(); ++i)
      part.points.push_back(rotate(principal, Vec3{use.vertices[i].x(), use.vertices[i].y(), use.vertices[i].z()}));
    out.push_back(std::move(part));
  }
  return out;
}
}  // namespace

// Bullet's objects for one run; rebuilt by reset() so that a run repeats
// exactly (Bullet keeps warm-starting and contact caches otherwise).
struct Simulation::World {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world{&dispatcher, &broadphase, &solver, &config};
  btStaticPlaneShape ground_shape;
  std::unique_ptr<btRigidBody> ground;
  std::vector<std::unique_ptr<btConvexHullShape>> children;  // of the compounds
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btDefaultMotionState>> motions;
  std::vector<std::unique_ptr<btRigidBody>> bodies;

  explicit World(const SimParams& p) : ground_shape(btVector3(0, 1, 0), btScalar(p.ground_y)) {
    world.setGravity(bt(p.gravity));
    // Penetration is undone by split impulses (positions only), never by
    // velocity: resting pieces do not gain energy from their contacts.
    world.getSolverInfo().m_splitImpulse = 1;
    world.getSolverInfo().m_splitImpulsePenetrationThreshold = 0;
    // Twice Bullet's default iterations: piles of compound shards settle.
    world.getSolverInfo().m_numIterations = 20;
    btRigidBody::btRigidBodyConstructionInfo ci(0, nullptr, &ground_shape);
    // Bullet multiplies the two bodies' coefficients: 1 leaves the piece's.
    ci.m_friction = 1, ci.m_restitution = 1;
    ground = std::make_unique<btRigidBody>(ci);
    ground->setUserIndex(-1);
    world.addRigidBody(ground.get());
  }
  ~World() {
    for (auto& b : bodies) world.removeRigidBody(b.get());
    world.removeRigidBody(ground.get());
  }

  void add(const BodyInit& b, int index, const SimParams& p) {
    // Shapes live in the body frame: principal axes through the centre of mass.
    const Quat to_body = conjugate(b.principal);
    std::unique_ptr<btCollisionShape> shape;
    auto hull_shape = [&](const std::vector<Vec3>& pts) {
      auto hull = std::make_unique<btConvexHullShape>();
      for (const Vec3& q : pts) hull->addPoint(bt(rotate(to_body, q)), false);
      hull->recalcLocalAabb();
      hull->setMargin(btScalar(b.margin));
      return hull;
    };
    if (b.shape == BodyShape::Hull) {
      shape = hull_shape(b.parts[0]);
    } else if (b.shape == BodyShape::Compound) {
      auto compound = std::make_unique<btCompoundShape>(true, int(b.parts.size()));
      for (const auto& part : b.parts) {
        children.push_back(hull_shape(part));
        compound->addChildShape(btTransform::getIdentity(), children.back().get());
      }
      shape = std::move(compound);
    } else {
      shape = std::make_unique<btBoxShape>(bt(b.half_extents));
      shape->setMargin(btScalar(b.margin));
    }
    const double mass = b.fixed ? 0.0 : std::max(b.mass, 1e-9);
    btTransform start(bt(b.principal), bt(b.centre));
    auto motion = std::make_unique<btDefaultMotionState>(start);
    btRigidBody::btRigidBodyConstructionInfo ci(btScalar(mass), motion.get(), shape.get(),
                                                b.fixed ? btVector3(0, 0, 0) : bt(b.inertia));
    ci.m_friction = btScalar(b.friction);
    ci.m_restitution = btScalar(b.restitution);
    ci.m_linearSleepingThreshold = btScalar(p.sleep_linear);
    ci.m_angularSleepingThreshold = btScalar(p.sleep_angular);
    ci.m_angularDamping = 0.05;  // air losses: a shard in flight spins down slowly
    // A contact's own resistance to rolling and spinning (Bullet's rolling
    // and spinning friction, metres): a curved shard rocks to a stop rather
    // than forever on its one contact point (measured on plates grown at
    // several impacts and forces: with none, piles never slept).
    ci.m_rollingFriction = btScalar(b.rolling_friction);
    ci.m_spinningFriction = btScalar(b.rolling_friction);
    auto body = std::make_unique<btRigidBody>(ci);
    body->setUserIndex(index);
    if (!b.fixed) {
      body->setLinearVelocity(bt(b.velocity));
      body->setAngularVelocity(bt(b.angular_velocity));
      // Swept-sphere CCD: a fast small shard does not tunnel through the ground.
      body->setCcdMotionThreshold(btScalar(0.5 * b.radius));
      body->setCcdSweptSphereRadius(btScalar(0.4 * b.radius));
    }
    world.addRigidBody(body.get());
    shapes.push_back(std::move(shape));
    motions.push_back(std::move(motion));
    bodies.push_back(std::move(body));
  }

};

Simulation::Simulation(SimParams p) : p_(p) {}
Simulation::~Simulation() = default;
Simulation::Simulation(Simulation&&) noexcept = default;
Simulation& Simulation::operator=(Simulation&&) noexcept = default;

int Simulation::add_body(const BodyInit& b) {
  init_.push_back(b);
  BodyState s;
  s.x = b.centre;
  s.v = b.fixed ? Vec3{} : b.velocity;
  s.w = b.fixed ? Vec3{} : b.angular_velocity;
  st_.push_back(s);
  world_.reset();  // built on the first step, with every body
  return static_cast<int>(init_.size() - 1);
}

void Simulation::clear() {
  init_.clear();
  st_.clear();
  world_.reset();
  time_ = 0;
  steps_ = 0;
}

void Simulation::reset() {
  world_.reset();
  for (size_t i = 0; i < init_.size(); ++i) {
    BodyState s;
    s.x = init_[i].centre;
    s.v = init_[i].fixed ? Vec3{} : init_[i].velocity;
    s.w = init_[i].fixed ? Vec3{} : init_[i].angular_velocity;
    st_[i] = s;
  }
  time_ = 0;
  steps_ = 0;
}

void Simulation::build() {
  world_ = std::make_unique<World>(p_);
  // Bullet's sleep timer is a global: the same for every world.
  // (Written only when it changes: worlds are built on other threads while one steps.)
  if (gDeactivationTime != btScalar(p_.sleep_time)) gDeactivationTime = btScalar(p_.sleep_time);
  for (size_t i = 0; i < init_.size(); ++i) world_->add(init_[i], static_cast<int>(i), p_);
  if (!p_.piece_collisions)
    for (size_t i = 0; i < init_.size(); ++i)
      world_->bodies[i]->getBroadphaseHandle()->m_collisionFilterMask = btBroadphaseProxy::StaticFilter;
}

void Simulation::read_states() {
  for (size_t i = 0; i < init_.size(); ++i) {
    const btRigidBody& b = *world_->bodies[i];
    const btTransform& t = b.getCenterOfMassTransform();
    BodyState& s = st_[i];
    s.x = of(t.getOrigin());
    s.q = normalized(of(t.getRotation()) * conjugate(init_[i].principal));
    s.v = of(b.getLinearVelocity());
    s.w = of(b.getAngularVelocity());
    s.asleep = !init_[i].fixed && b.getActivationState() == ISLAND_SLEEPING;
  }
}

void Simulation::prepare() {
  if (!world_) build();
}

void Simulation::step() {
  prepare();
  // maxSubSteps 0: exactly one step of dt (no interpolation, no accumulator).
  world_->world.stepSimulation(btScalar(p_.dt), 0);
  read_states();
  ++steps_;
  time_ = steps_ * p_.dt;
}

void Simulation::advance(double seconds) {
  if (!(seconds > 0)) return;
  const long n = std::lround(seconds / p_.dt);
  for (long k = 0; k < n; ++k) step();
}

const BodyState& Simulation::state(size_t i) const { return st_[i]; }

Mat4 Simulation::model(size_t i) const {
  return translation(st_[i].x) * rotation_matrix(st_[i].q) * translation(-init_[i].centre);
}

size_t Simulation::awake_count() const {
  size_t n = 0;
  for (size_t i = 0; i < st_.size(); ++i) n += (!st_[i].asleep && !init_[i].fixed);
  return n;
}

MassProperties mass_properties(const Mesh& m) {
  MassProperties mp;
  if (m.positions.empty()) return mp;
  // About a point near the mesh (its first vertex), for precision far from the origin.
  const Vec3 o = m.positions[0];
  double vol = 0, c[3] = {0, 0, 0}, cov[3][3] = {};
  for (const auto& t : m.triangles) {
    const Vec3 a = m.positions[t[0]] - o, b = m.positions[t[1]] - o, d = m.positions[t[2]] - o;
    const double det = dot(a, cross(b, d));  // 6 x the tetrahedron (o, a, b, d)'s signed volume
    vol += det / 6;
    const Vec3 s = a + b + d;
    for (int i = 0; i < 3; ++i) {
      c[i] += det * s[i] / 24;
      // Its second moments: det/120 (sum of v v^T + s s^T).
      for (int j = 0; j < 3; ++j) cov[i][j] += det / 120 * (a[i] * a[j] + b[i] * b[j] + d[i] * d[j] + s[i] * s[j]);
    }
  }
  mp.volume = vol;
  if (!(vol > 0)) return mp;
  Vec3 cm{c[0] / vol, c[1] / vol, c[2] / vol};
  mp.centre = o + cm;
  // About the centre of mass (parallel axes), then I = tr(C) 1 - C.
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) cov[i][j] -= vol * cm[i] * cm[j];
  const double tr = cov[0][0] + cov[1][1] + cov[2][2];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) mp.inertia[i][j] = (i == j ? tr : 0.0) - cov[i][j];
  return mp;
}

BodyInit body_from_mesh(const Mesh& m, double density) {
  BodyInit b;
  if (m.positions.empty()) return b;
  const MassProperties mp = mass_properties(m);
  const Bounds box = bounds_of(m.positions);
  const Vec3 lo = box.lo, hi = box.hi;
  const double diag = length(hi - lo);
  double area = 0;
  Vec3 surface_centre;
  for (const auto& t : m.triangles) {
    const Vec3 p0 = m.positions[t[0]], p1 = m.positions[t[1]], p2 = m.positions[t[2]];
    const double a = 0.5 * length(cross(p1 - p0, p2 - p0));
    area += a;
    surface_centre += (p0 + p1 + p2) * (a / 3.0);
  }
  const bool solid = mp.volume > 1e-9 * diag * diag * diag;
  b.centre = solid ? mp.centre : area > 0 ? surface_centre / area : (lo + hi) * 0.5;
  Vec3 h;
  for (int k = 0; k < 3; ++k) h[k] = std::max(std::max(b.centre[k] - lo[k], hi[k] - b.centre[k]), 1e-9);
  b.half_extents = h;
  b.radius = (h.x + h.y + h.z) / 3.0;
  if (solid) {
    b.volume = mp.volume;
    b.mass = density * mp.volume;
    btMatrix3x3 inertia(btScalar(mp.inertia[0][0]), btScalar(mp.inertia[0][1]), btScalar(mp.inertia[0][2]),
                        btScalar(mp.inertia[1][0]), btScalar(mp.inertia[1][1]), btScalar(mp.inertia[1][2]),
                        btScalar(mp.inertia[2][0]), btScalar(mp.inertia[2][1]), btScalar(mp.inertia[2][2]));
    btMatrix3x3 rot;
    rot.setIdentity();
    inertia.diagonalize(rot, btScalar(1e-9), 32);  // old = rot * diagonal * rot^T: rot is body -> mesh
    btQuaternion q;
    rot.getRotation(q);
    b.principal = normalized(of(q));
    b.inertia = Vec3{inertia[0][0], inertia[1][1], inertia[2][2]} * density;
  } else {  // open: a thin shell, the inertia of its box
    b.mass = std::max(area, 1e-12) * 0.01 * density;
    b.inertia = Vec3{h.y * h.y + h.z * h.z, h.x * h.x + h.z * h.z, h.x * h.x + h.y * h.y} * (b.mass / 3);
  }
  // The collision shape (view_sim.hpp).
  b.margin = std::clamp(0.05 * std::min({h.x, h.y, h.z}), 1e-4, 4e-3);
  const double min_extent = 2 * std::min({h.x, h.y, h.z});
  if (!(min_extent > 1e-6 * diag) || !(diag > 0)) {
    b.why_box = "flat (its smallest extent is under 1e-6 of its diagonal)";
  } else {
    std::vector<ConvexPart> parts = convex_parts(m, b.centre, b.principal, solid ? mp.volume : 0.0, b.margin);
    if (parts.empty()) {
      b.why_box = "flat or tiny (no convex hull of it has volume)";
    } else {
      b.shape = parts.size() == 1 ? BodyShape::Hull : BodyShape::Compound;
      for (ConvexPart& p : parts) b.hull_volume += p.volume, b.parts.push_back(std::move(p.points));
    }
  }
  if (b.shape == BodyShape::Box) b.principal = Quat{}, b.inertia = Vec3{h.y * h.y + h.z * h.z, h.x * h.x + h.z * h.z, h.x * h.x + h.y * h.y} * (b.mass / 3);
  return b;
}

}  // namespace crackkit::view
