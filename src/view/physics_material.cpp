// What pieces are made of for the dynamics (view_sim.hpp): the values of
// data/materials/physics.json, compiled in so crackview needs no data folder
// (tests/unit/view keeps the two identical). Densities are handbook values;
// friction and restitution are typical dry-contact coefficients of each
// material on a hard floor; the rolling friction (2 cm) was chosen by
// measurement (view_sim.hpp, PhysicalMaterial).
#include "crackkit/view_sim.hpp"

namespace crackkit::view {

const std::vector<PhysicalMaterial>& physical_materials() {
  static const std::vector<PhysicalMaterial> all = {
      {"default", 1000, 0.6, 0.2, 0.02}, {"ceramic", 2400, 0.6, 0.25, 0.02}, {"glass", 2500, 0.5, 0.3, 0.02},
      {"stone", 2600, 0.7, 0.15, 0.02},  {"wood", 700, 0.5, 0.35, 0.02},
  };
  return all;
}

const PhysicalMaterial& physical_material(const std::string& name) {
  for (const PhysicalMaterial& m : physical_materials())
    if (m.name == name) return m;
  return physical_materials().front();
}

}  // namespace crackkit::view
