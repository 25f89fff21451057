// The one translation unit that holds CGAL's Polygon_mesh_processing: a
// self-intersection test for lofted crack volumes. Walls lofted between two
// layers whose chains moved past each other (a chain of layer k+1 lying where
// another chain of layer k was) can cross; crackmesh then falls back to
// straight walls so fracture always gets valid volumes.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>

#include <unordered_map>

#include "crackkit/cells.hpp"

namespace crackkit::cells {

bool volume_self_intersects(const std::vector<Vec3>& vertices, const std::vector<std::array<uint32_t, 3>>& tris,
                            size_t first, size_t count) {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  namespace PMP = CGAL::Polygon_mesh_processing;
  std::vector<K::Point_3> pts;
  std::vector<std::vector<size_t>> faces;
  std::unordered_map<uint32_t, size_t> local;
  for (size_t t = first; t < first + count; ++t) {
    std::vector<size_t> f;
    for (uint32_t v : tris[t]) {
      auto it = local.emplace(v, pts.size());
      if (it.second) pts.emplace_back(vertices[v].x, vertices[v].y, vertices[v].z);
      f.push_back(it.first->second);
    }
    faces.push_back(std::move(f));
  }
  // A pinched volume (two wall fans on one vertical edge) becomes manifold here
  // by duplicating that edge's vertices; it is not a self-intersection.
  PMP::orient_polygon_soup(pts, faces);
  CGAL::Surface_mesh<K::Point_3> m;
  PMP::polygon_soup_to_polygon_mesh(pts, faces, m);
  return PMP::does_self_intersect(m);
}

}  // namespace crackkit::cells
