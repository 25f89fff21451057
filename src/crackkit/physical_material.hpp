// What an object is made of, physically (data/materials/physics.json,
// compiled in so no tool needs a data folder; a unit test keeps the two
// identical), by crack material name: the dynamics' mass and contacts
// (crackview), and the force a hit needs to break it apart (fracture,
// docs/fracture.md "Cracks that hold").
#pragma once
#include <string>
#include <vector>

namespace crackkit {

struct PhysicalMaterial {
  std::string name = "default";
  // kg/m^3; Coulomb friction and restitution against the ground, which
  // leaves the piece's own: Bullet multiplies the two bodies' coefficients.
  double density = 1000, friction = 0.6, restitution = 0.2;
  // Bullet's rolling and spinning friction (m): how far from the contact
  // point a contact resists rolling and spinning, as a real contact patch
  // does; without it curved shards rock on one point and piles never sleep.
  double rolling_friction = 0.02;
  // The least impact force (--force's units: 1 is the hit the shipped
  // library is grown for) that breaks the object apart; a weaker hit cracks
  // it and the pieces stay bonded (report spec 7, minor deformation).
  double break_force = 0.3;
};
const std::vector<PhysicalMaterial>& physical_materials();
// By name; an unknown name (or "") gets "default".
const PhysicalMaterial& physical_material(const std::string& name);

}  // namespace crackkit
