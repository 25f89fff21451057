// The bundled meshes (data/meshes/), built procedurally: +Y up, bounding box
// centred at the origin, largest dimension 1-2 units, triangles
// counter-clockwise seen from outside, UVs in the Mesh (glTF, v-down)
// convention. Closed ones are closed 2-manifolds with positive volume (the
// unit tests check each file).
//
// Surfaces of revolution ("lathe": plate, bowl, cup body, open bowl) revolve
// a profile polyline in the (r, y) half-plane about +Y; the material lies on
// the right of the profile's direction of travel, so its outward normal is
// the left normal (-dy, dr). The cup's handle is a swept tube whose end loops
// are the boundaries of two holes cut into the cup's outer wall, so the whole
// cup is one closed surface of genus 1 (no boolean union needed).
//
// Implemented in meshes.cpp.
#pragma once
#include <functional>
#include <vector>

#include "crackkit/mesh.hpp"

namespace crackdata::shapes {

using crackkit::Mesh;

struct MeshSpec {
  const char* file;
  const char* what;
  std::function<Mesh()> make;
};

// Every bundled mesh, in the order crackdata writes them.
const std::vector<MeshSpec>& meshes();

}  // namespace crackdata::shapes
