// Rough crack surfaces (src/cells/roughness.cpp): the lofted walls of a
// crack pattern, flat between two levels (a grid path lofted through the
// layers, then simplified), get seeded relief at a chosen scale, so that up
// close they no longer read as extruded pixels (docs/crackmesh.md,
// "Roughness").
#pragma once
#include <cstddef>
#include <cstdint>

namespace crackkit {

struct LoftedPattern;  // crackkit/crackmesh.hpp

// Lengths in pattern units (one unit = the grid's width), so a pattern grown
// on a coarser grid (fracture's in-process growth) gets the same relief as
// the library's.
struct Roughness {
  double amplitude = 0;  // largest displacement off the wall; 0 = off (the pattern unchanged, bit for bit)
  double scale = 0.05;   // wavelength of the relief's coarsest octave
  uint64_t seed = 1;
};
// Off by default: the relief fills the wall budget (every pattern's walls
// refined up to it), which costs the plate's real-time fracture (measured in
// docs/crackmesh.md, "Roughness"); --roughness turns it on.
inline constexpr double kDefaultRoughness = 0;
inline constexpr double kDefaultRoughnessScale = 0.05;

struct RoughnessStats {
  size_t splits = 0;              // wall edges split (each halves every triangle on it)
  size_t displaced = 0;           // wall vertices moved off their wall
  double max_displacement = 0;    // pattern units
  size_t reduced_volumes = 0;     // volumes whose relief was halved (or removed) because they crossed themselves
};

// Relief on the walls that two volumes share. Only the interior of such a
// wall moves: its vertices on the surface's and the bottom's planes (the
// caps stay the same planar triangles), at chain ends and junctions, and on
// walls bordering the uncracked rest stay where they are. The walls are
// first refined by longest-edge bisection of their edges (a triangle of a
// cap or of the uncracked rest's walls on such an edge is halved in its
// plane), longest first, while the pattern's distinct wall triangles (what
// crackmesh's wall budget counts) stay within `wall_budget` (0: no budget)
// and edges are longer than half the scale; then each movable vertex goes horizontally along its wall's
// normal by seeded gradient noise of its position (two octaves; Perlin 2002,
// "Improving noise"): a pure function of the position and the seed, so
// walls meeting at a junction agree. The displacement is bounded by a third
// of the vertex's distance to the other walls of both volumes it belongs
// to; a volume that still crosses itself (CGAL's self-intersection test, as
// crackmesh's --walls auto uses it) has the relief of its vertices halved,
// up to 6 times, then removed: no crossing volume comes out of a valid one.
// Both neighbours use each moved vertex, so the volumes still tile exactly:
// the total volume is unchanged, each volume's volume and centroid are
// recomputed. Deterministic. Throws Error(Usage) for a negative or
// non-finite amplitude or a scale that is not positive.
LoftedPattern roughen_walls(const LoftedPattern& lp, const Roughness& r, size_t wall_budget,
                            RoughnessStats* stats = nullptr);

}  // namespace crackkit
