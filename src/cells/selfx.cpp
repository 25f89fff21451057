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

#include <algorithm>
#include <unordered_map>
#include <utility>

#include "crackkit/cells.hpp"

namespace crackkit::cells {

namespace {
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using SurfaceMesh = CGAL::Surface_mesh<K::Point_3>;
namespace PMP = CGAL::Polygon_mesh_processing;

// The volume tris[first, first + count) as a surface mesh whose face i is
// triangle first + i (the soup's faces are added in order).
SurfaceMesh volume_mesh(const std::vector<Vec3>& vertices, const std::vector<std::array<uint32_t, 3>>& tris,
                        size_t first, size_t count) {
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
  SurfaceMesh m;
  PMP::polygon_soup_to_polygon_mesh(pts, faces, m);
  return m;
}
}  // namespace

bool volume_self_intersects(const std::vector<Vec3>& vertices, const std::vector<std::array<uint32_t, 3>>& tris,
                            size_t first, size_t count) {
  return PMP::does_self_intersect(volume_mesh(vertices, tris, first, count));
}

std::vector<std::pair<size_t, size_t>> volume_self_intersections(const std::vector<Vec3>& vertices,
                                                                 const std::vector<std::array<uint32_t, 3>>& tris,
                                                                 size_t first, size_t count) {
  SurfaceMesh m = volume_mesh(vertices, tris, first, count);
  std::vector<std::pair<SurfaceMesh::Face_index, SurfaceMesh::Face_index>> faces;
  PMP::self_intersections(m, std::back_inserter(faces));
  std::vector<std::pair<size_t, size_t>> out;
  for (const auto& [a, b] : faces) out.emplace_back(first + a.idx(), first + b.idx());
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace crackkit::cells
