// Internal to the fracture component: the one geometric kernel that needs CGAL
// (src/fracture/split_cgal.cpp), behind plain types so only that file pays
// CGAL's compile time. Positions only; attributes are the caller's business,
// recovered through `src` (which input triangle each output triangle lies in).
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "crackkit/vec.hpp"

namespace crackkit::fracture_detail {

struct GeoMesh {
  std::vector<Vec3> points;
  std::vector<std::array<uint32_t, 3>> tris;
};

struct SplitVolume {
  GeoMesh mesh;             // closed, outward oriented, no self-intersection
  bool keep_inside = true;  // true: target ∩ volume; false: target − volume (the pattern's hull)
};

struct SplitPart {
  int volume = 0;   // index into the volumes given
  GeoMesh mesh;     // welded by exact coordinates
  // Per triangle: >= 0: the target triangle it lies in; < 0: -(1 + f) with f
  // the triangle of volumes[volume].mesh it lies in (a cap; for a
  // keep_inside=false volume the cap is flipped).
  std::vector<int> src;
  size_t cap_triangles = 0;
};

struct SplitTimings {
  double select = 0, build = 0, corefine = 0, classify = 0, assemble = 0;
};

// For each volume, the part of the target it keeps (inside or outside), closed
// by caps when `caps` (the volume's faces inside the target). Empty parts are
// omitted. Only target triangles whose bounding box meets the volume's take
// part in its corefinement (CGAL PMP::corefine, exact predicates); the others
// are classified wholesale (outside it). Throws Error(BadInput) on
// self-intersections met near a cut or a target CGAL cannot represent.
// `target_closed` says whether a volume's faces can be classified by
// point-in-target tests (caps need it).
std::vector<SplitPart> split_by_volumes(const GeoMesh& target, bool target_closed, bool caps,
                                        const std::vector<SplitVolume>& volumes, SplitTimings* timings = nullptr);

// Naive baseline (bench, cross-check): corefine_and_compute_intersection of the
// whole target with each volume (keep_inside) or corefine_and_compute_difference
// (keep_inside=false). Returns each result's volume.
std::vector<double> naive_boolean_volumes(const GeoMesh& target, const std::vector<SplitVolume>& volumes);

}  // namespace crackkit::fracture_detail
