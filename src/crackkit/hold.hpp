// Cracks that hold (report §1 spec 7, "minor deformation with a crack
// pattern"; docs/fracture.md): a hit weaker than the material's breaking
// force (crackkit/physical_material.hpp) cracks the object along the pattern
// without breaking it apart. The pieces are cut as for any hit but stay
// bonded: at rest, every interface a bond in the manifest's graph. A later
// hit at or above the breaking force breaks every bond, and the pieces come
// apart along the cracks the first hit made (and any its own pattern adds).
#pragma once
#include "crackkit/fracture.hpp"

namespace crackkit {

// Whether a hit of `force` leaves an object of breaking force `break_force`
// whole (cracked, bonded).
inline bool hit_holds(double force, double break_force) { return force < break_force; }

// Every piece at rest, every interface bonded, r.held.
void hold_pieces(FractureResult& r);

// Every bond broken; each piece still at rest takes the velocity the hit at
// `pl` gives it (piece_velocity): the pieces a held crack left come apart.
void release_pieces(FractureResult& r, const Placement& pl);

}  // namespace crackkit
