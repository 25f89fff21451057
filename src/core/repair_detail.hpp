// Internal to repair on read (src/core/mesh_repair*.cpp).
#pragma once
#include <cstddef>

#include "crackkit/mesh.hpp"
#include "crackkit/vec.hpp"

namespace crackkit::repair_detail {

// The corners exactly collinear (exact expansion arithmetic on the doubles).
bool exactly_collinear(const Vec3& a, const Vec3& b, const Vec3& c);
// Zero area as the pieces' checks and the self-intersection check count it:
// the double cross product exactly zero, or the corners exactly collinear.
bool zero_area(const Vec3& a, const Vec3& b, const Vec3& c);
// Splits the neighbour across the long edge of each zero-area triangle with
// three distinct corners at its middle corner and drops the triangle (an
// edge flip), or drops it when that edge is on the border; in place. Returns
// how many were repaired; `left`: how many could not be.
size_t repair_zero_area(Mesh& mesh, size_t& left);

}  // namespace crackkit::repair_detail
