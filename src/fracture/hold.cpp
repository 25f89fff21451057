// Cracks that hold (crackkit/hold.hpp).
#include "crackkit/hold.hpp"

namespace crackkit {

void hold_pieces(FractureResult& r) {
  for (Piece& p : r.pieces) p.velocity = {};
  for (Adjacency& a : r.adjacency) a.bonded = true;
  r.held = true;
}

void release_pieces(FractureResult& r, const Placement& pl) {
  // A piece at rest after a later hit is one that hit's pattern did not
  // reach (a piece it cut took its velocity already): the bond that held it
  // is gone, so it moves as the hit sends it.
  for (Piece& p : r.pieces)
    if (p.velocity.x == 0 && p.velocity.y == 0 && p.velocity.z == 0) p.velocity = piece_velocity(p, pl);
  for (Adjacency& a : r.adjacency) a.bonded = false;
  r.held = false;
}

}  // namespace crackkit
