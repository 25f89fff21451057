// The geodesic sphere both the bundled data (crackdata) and the fracture
// tests are made from: an icosahedron subdivided `levels` times (each
// triangle into four, midpoints pushed onto the sphere). Positions are on the
// unit sphere; callers scale them and choose their own UVs.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "crackkit/vec.hpp"

namespace crackkit {

struct UnitIcosphere {
  std::vector<Vec3> positions;                     // |p| = 1
  std::vector<std::array<uint32_t, 3>> triangles;  // 20 * 4^levels, counter-clockwise seen from outside
};

UnitIcosphere unit_icosphere(int levels);

}  // namespace crackkit
