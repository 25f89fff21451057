// The naive baseline the benchmark compares with: one CGAL boolean of
// the whole target per crack volume. Positions only; used by bench_fracture
// and as an independent cross-check of the volumes in tests.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Polygon_mesh_processing/measure.h>

#include "crackkit/error.hpp"
#include "crackkit/fracture_split.hpp"

namespace PMP = CGAL::Polygon_mesh_processing;

namespace crackkit::fracture_detail {
namespace {
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using SM = CGAL::Surface_mesh<K::Point_3>;

SM to_sm(const GeoMesh& g) {
  SM m;
  std::vector<SM::Vertex_index> v;
  v.reserve(g.points.size());
  for (const Vec3& p : g.points) v.push_back(m.add_vertex(K::Point_3(p.x, p.y, p.z)));
  for (const auto& t : g.tris)
    if (m.add_face(v[t[0]], v[t[1]], v[t[2]]) == SM::null_face()) fail_input("", "naive baseline: mesh is not a 2-manifold");
  return m;
}
}  // namespace

std::vector<double> naive_boolean_volumes(const GeoMesh& target, const std::vector<SplitVolume>& volumes) {
  std::vector<double> out;
  const SM whole = to_sm(target);
  for (const SplitVolume& v : volumes) {
    SM t = whole;  // the boolean modifies its inputs: a fresh copy each time, as a naive user would
    SM c = to_sm(v.mesh);
    SM result;
    bool ok = v.keep_inside ? PMP::corefine_and_compute_intersection(t, c, result)
                            : PMP::corefine_and_compute_difference(t, c, result);
    if (!ok) fail_input("", "naive baseline: CGAL could not compute the boolean");
    out.push_back(result.is_empty() ? 0.0 : PMP::volume(result));
  }
  return out;
}

}  // namespace crackkit::fracture_detail
