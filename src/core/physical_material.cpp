// The values of data/materials/physics.json (crackkit/physical_material.hpp).
// Densities are handbook values; friction and restitution are typical
// dry-contact coefficients of each material on a hard floor; the rolling
// friction (2 cm) was chosen by measurement (crackview's physics, docs/crackview.md).
// Breaking forces rank the materials by toughness (glass and ceramic break
// at a light hit, stone and wood need a harder one), all below the force 1
// the shipped library is grown for, so a default hit breaks every material.
#include "crackkit/physical_material.hpp"

namespace crackkit {

const std::vector<PhysicalMaterial>& physical_materials() {
  static const std::vector<PhysicalMaterial> all = {
      {"default", 1000, 0.6, 0.2, 0.02, 0.3}, {"ceramic", 2400, 0.6, 0.25, 0.02, 0.3},
      {"glass", 2500, 0.5, 0.3, 0.02, 0.2},   {"stone", 2600, 0.7, 0.15, 0.02, 0.5},
      {"wood", 700, 0.5, 0.35, 0.02, 0.6},
  };
  return all;
}

const PhysicalMaterial& physical_material(const std::string& name) {
  for (const PhysicalMaterial& m : physical_materials())
    if (m.name == name) return m;
  return physical_materials().front();
}

}  // namespace crackkit
