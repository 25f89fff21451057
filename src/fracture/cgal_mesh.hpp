// Internal to src/fracture: the CGAL types and the Surface_mesh builder that
// the two CGAL translation units (split_cgal.cpp: the reference split and the
// self-intersection oracle; resolve_solid.cpp: resolving a self-intersecting
// target) share. Included only by those two files, which pay CGAL's compile
// time; everything else sees fracture_split.hpp's plain types.
#pragma once
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Polygon_mesh_processing/corefinement.h>

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "crackkit/error.hpp"
#include "crackkit/fracture_split.hpp"

namespace PMP = CGAL::Polygon_mesh_processing;

namespace crackkit::fracture_detail::cgal {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using P3 = K::Point_3;
using SM = CGAL::Surface_mesh<P3>;
using VD = SM::Vertex_index;
using FD = SM::Face_index;
using HD = SM::Halfedge_index;
using ED = SM::Edge_index;

// Exact coordinates as a hash key (-0 = +0).
struct PosHash {
  size_t operator()(const Vec3& p) const {
    auto h = [](double d) {
      uint64_t u;
      d = d == 0 ? 0.0 : d;  // -0 == +0
      std::memcpy(&u, &d, 8);
      return u;
    };
    uint64_t x = h(p.x) * 0x9E3779B97F4A7C15ULL;
    x ^= h(p.y) + 0x7F4A7C159E3779B9ULL + (x << 6) + (x >> 2);
    x ^= h(p.z) * 0xC2B2AE3D27D4EB4FULL + (x << 6) + (x >> 2);
    return static_cast<size_t>(x ^ (x >> 31));
  }
};

// Builds a Surface_mesh from triangles of `src` (a subset `faces`, or all).
// A subset of a manifold mesh may pinch at a vertex; Surface_mesh cannot hold
// that, so such a face gets its own copy of the vertex (same coordinates; the
// welding later joins them again). Pinches lie on the subset's border, which
// is outside the volume's box, so the copies never meet an intersection.
// f:src holds the source triangle (>= 0) or -(1 + volume face).
inline void build_mesh(const GeoMesh& src, const std::vector<uint32_t>* faces, bool as_cap, SM& out,
                const std::string& what) {
  auto fsrc = out.add_property_map<FD, int>("f:src", 0).first;
  std::vector<VD> vmap(src.points.size(), SM::null_vertex());
  auto vertex = [&](uint32_t i) {
    if (vmap[i] == SM::null_vertex()) vmap[i] = out.add_vertex(P3(src.points[i].x, src.points[i].y, src.points[i].z));
    return vmap[i];
  };
  size_t n = faces ? faces->size() : src.tris.size();
  std::vector<uint32_t> failed;
  auto add = [&](uint32_t t, bool duplicate) {
    const auto& tri = src.tris[t];
    VD a, b, c;
    if (duplicate) {
      auto nv = [&](uint32_t i) { return out.add_vertex(P3(src.points[i].x, src.points[i].y, src.points[i].z)); };
      a = nv(tri[0]), b = nv(tri[1]), c = nv(tri[2]);
    } else {
      a = vertex(tri[0]), b = vertex(tri[1]), c = vertex(tri[2]);
    }
    FD f = out.add_face(a, b, c);
    if (f == SM::null_face()) return false;
    fsrc[f] = as_cap ? -(1 + static_cast<int>(t)) : static_cast<int>(t);
    return true;
  };
  for (size_t k = 0; k < n; ++k) {
    uint32_t t = faces ? (*faces)[k] : static_cast<uint32_t>(k);
    if (!add(t, false)) failed.push_back(t);
  }
  // Retry once in the other order (add_face can fail only for the order), then copy vertices.
  std::vector<uint32_t> still;
  for (uint32_t t : failed)
    if (!add(t, false)) still.push_back(t);
  if (!still.empty() && as_cap)
    fail_input("", what + " is not an oriented 2-manifold (" + std::to_string(still.size()) + " triangles do not fit)");
  for (uint32_t t : still) add(t, true);
  (void)what;
}

// Tracks which input triangle every sub-triangle of a corefined mesh lies in.
struct SourceVisitor : PMP::Corefinement::Default_visitor<SM> {
  int current1 = 0, current2 = 0;
  SM* m1 = nullptr;
  void before_subface_creations(FD f_old, SM& tm) {
    auto p = tm.property_map<FD, int>("f:src").first;
    (&tm == m1 ? current1 : current2) = p[f_old];
  }
  void after_subface_created(FD f_new, SM& tm) {
    auto p = tm.property_map<FD, int>("f:src").first;
    p[f_new] = &tm == m1 ? current1 : current2;
  }
};

}  // namespace crackkit::fracture_detail::cgal
