// libcrackkit's public API: what a game, an engine or a tool needs to break a
// mesh at run time, as the fracture tool and crackview do (docs/api.md has
// the whole example, and the install test builds it against the installed
// package). Link with find_package(crackkit) -> crackkit::crackkit, or
// pkg-config crackkit.
//
//   crackkit::Library lib = crackkit::read_library(path);            // pattern.hpp
//   crackkit::Mesh target = crackkit::read_mesh("vase.glb");         // mesh.hpp
//   crackkit::TargetQueries q(target);                               // fracture.hpp
//   crackkit::SurfaceHit hit = crackkit::snap_to_surface(q, point);  // or ray_hit(q, origin, dir)
//   crackkit::PatternCache patterns;                                 // impact.hpp
//   crackkit::FractureOptions opt;                                   // force, seed, ...
//   crackkit::ResolvedImpact imp = crackkit::resolve_impact(q, hit, &lib, "", patterns, true,
//                                                           std::nullopt, opt);
//   crackkit::FractureTarget prepared(target);                       // once per target
//   crackkit::FractureResult r = crackkit::fracture(prepared, *imp.pattern->prepared,
//                                                   imp.placement, opt);
//   crackkit::write_meshes("pieces.glb", crackkit::pieces_to_named_meshes(r));
//
// Errors are crackkit::Error (error.hpp): a message, the file it is about and
// the exit code a tool would give.
#pragma once
#include "crackkit/error.hpp"
#include "crackkit/fracture.hpp"
#include "crackkit/hold.hpp"
#include "crackkit/impact.hpp"
#include "crackkit/mesh.hpp"
#include "crackkit/pattern.hpp"
#include "crackkit/physical_material.hpp"
#include "crackkit/repair.hpp"
#include "crackkit/version.hpp"
