// The reference split (FractureOptions::Split::Corefine), which the one-pass
// split (split.cpp) replaced and is tested against: split the target by each
// crack volume and pick the parts (report §4.5 "clipping", done with CGAL's
// corefinement so every case of the report's Clip1/Clip2/Clip3 — one, two or
// three corners inside, edges crossing several walls — is handled by exact
// predicates). Also the self-intersection diagnosis the one pass asks for.
//
// Why not CGAL's corefine_and_compute_intersection on the whole target per
// volume (the naive baseline, naive_cgal.cpp)? Its cost is O(n) per volume
// (it copies, boxes and traverses the whole target), so k volumes cost O(k n).
// Here each volume is corefined only with the target triangles whose boxes
// meet its box (one Box_intersection_d pass finds them all), and the parts
// are picked by flood fill + point-in-volume tests. The result is the same
// set of triangles the boolean would give: the local patch carries every
// intersection curve (a triangle that meets the volume has a box meeting the
// volume's box), and the patch's border lies outside the volume's box.
//
// Kept in one stable file: ~90 s to compile.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/box_intersection_d.h>
#include <CGAL/intersections.h>
#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <unordered_map>

#include "crackkit/error.hpp"
#include "crackkit/fracture_split.hpp"
#include "crackkit/geometry.hpp"
#include "cgal_mesh.hpp"

namespace crackkit::fracture_detail {
namespace {

using namespace cgal;
using Clock = std::chrono::steady_clock;

// Corefinement checks the triangles near each intersection for
// self-intersections, so a broken target is refused instead of split into
// garbage.
constexpr bool kCheckSelfIntersections = true;

double secs(Clock::time_point a) { return std::chrono::duration<double>(Clock::now() - a).count(); }


// Connected regions of faces that do not cross constrained edges.
std::vector<int> regions(const SM& m, const SM::Property_map<ED, bool>& constrained, int& count) {
  std::vector<int> reg(m.number_of_faces() + m.number_of_removed_faces(), -1);
  count = 0;
  std::vector<FD> stack;
  for (FD f : m.faces()) {
    if (reg[f] >= 0) continue;
    reg[f] = count;
    stack.push_back(f);
    while (!stack.empty()) {
      FD g = stack.back();
      stack.pop_back();
      for (HD h : CGAL::halfedges_around_face(m.halfedge(g), m)) {
        if (constrained[m.edge(h)]) continue;
        HD o = m.opposite(h);
        if (m.is_border(o)) continue;
        FD n = m.face(o);
        if (reg[n] < 0) {
          reg[n] = count;
          stack.push_back(n);
        }
      }
    }
    ++count;
  }
  return reg;
}

// A point strictly inside the largest face of each region, and that face's normal.
struct Sample {
  P3 point;
  K::Vector_3 normal;
  double area = -1;
};
std::vector<Sample> region_samples(const SM& m, const std::vector<int>& reg, int count) {
  std::vector<Sample> s(count);
  for (FD f : m.faces()) {
    HD h = m.halfedge(f);
    const P3& a = m.point(m.source(h));
    const P3& b = m.point(m.target(h));
    const P3& c = m.point(m.target(m.next(h)));
    K::Vector_3 n = CGAL::cross_product(b - a, c - a);
    double area = std::sqrt(n.squared_length());
    Sample& r = s[reg[f]];
    if (area > r.area) {
      r.area = area;
      r.point = P3((a.x() + b.x() + c.x()) / 3, (a.y() + b.y() + c.y()) / 3, (a.z() + b.z() + c.z()) / 3);
      r.normal = n / area;
    }
  }
  return s;
}

// Welds triangles into a GeoMesh by exact coordinates.
struct Welder {
  GeoMesh* out;
  std::unordered_map<Vec3, uint32_t, PosHash> index;
  uint32_t vertex(const Vec3& p) {
    auto [it, fresh] = index.try_emplace(p, static_cast<uint32_t>(out->points.size()));
    if (fresh) out->points.push_back(p);
    return it->second;
  }
  uint32_t vertex(const P3& p) { return vertex(Vec3{p.x(), p.y(), p.z()}); }
};

struct Box3 {
  double lo[3], hi[3];
};
Box3 box_of(const GeoMesh& m) {
  Box3 b{{1e300, 1e300, 1e300}, {-1e300, -1e300, -1e300}};
  for (const Vec3& p : m.points)
    for (int k = 0; k < 3; ++k) b.lo[k] = std::min(b.lo[k], p[k]), b.hi[k] = std::max(b.hi[k], p[k]);
  return b;
}

}  // namespace

std::vector<SplitPart> split_by_volumes(const GeoMesh& target, bool target_closed, bool caps,
                                        const std::vector<SplitVolume>& volumes, SplitTimings* timings) {
  SplitTimings tm_local;
  SplitTimings& T = timings ? *timings : tm_local;
  caps = caps && target_closed;
  auto t0 = Clock::now();

  // Which target triangles can touch which volume's surface: one
  // Box_intersection_d pass of target triangles against every volume triangle
  // (boxes grown by eps), then a conservative separating-plane test on each
  // pair (either triangle strictly on one side of the other's plane). Only the
  // touched triangles take part in a volume's corefinement; every untouched
  // triangle lies wholly inside one volume or outside all of them.
  Box3 tbox = box_of(target);
  double size = 0;
  for (int k = 0; k < 3; ++k) size = std::max(size, tbox.hi[k] - tbox.lo[k]);
  const double eps = 1e-9 * std::max(size, 1e-300);
  using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 3, uint64_t>;
  std::vector<Box> tboxes, vboxes;
  tboxes.reserve(target.tris.size());
  auto tri_box = [&](const GeoMesh& g, uint32_t t, uint64_t info) {
    double lo[3], hi[3];
    const auto& tr = g.tris[t];
    for (int k = 0; k < 3; ++k) {
      double x = g.points[tr[0]][k], y = g.points[tr[1]][k], z = g.points[tr[2]][k];
      lo[k] = std::min({x, y, z}) - eps;
      hi[k] = std::max({x, y, z}) + eps;
    }
    return Box(lo, hi, info);
  };
  for (uint32_t t = 0; t < target.tris.size(); ++t) tboxes.push_back(tri_box(target, t, t));
  for (uint32_t v = 0; v < volumes.size(); ++v)
    for (uint32_t f = 0; f < volumes[v].mesh.tris.size(); ++f)
      vboxes.push_back(tri_box(volumes[v].mesh, f, (static_cast<uint64_t>(v) << 32) | f));
  auto separated = [&](const Vec3* a, const Vec3* b) {  // b's corners strictly on one side of a's plane
    Vec3 n = cross(a[1] - a[0], a[2] - a[0]);
    double tol = eps * length(n);
    int pos = 0, neg = 0;
    for (int k = 0; k < 3; ++k) {
      double d = dot(n, b[k] - a[0]);
      pos += d > tol;
      neg += d < -tol;
    }
    return pos == 3 || neg == 3;
  };
  std::vector<std::vector<uint32_t>> patch(volumes.size());
  std::vector<char> touched(target.tris.size(), 0);
  CGAL::box_intersection_d(tboxes.begin(), tboxes.end(), vboxes.begin(), vboxes.end(), [&](const Box& tb, const Box& vb) {
    uint32_t t = static_cast<uint32_t>(tb.info()), v = static_cast<uint32_t>(vb.info() >> 32),
             f = static_cast<uint32_t>(vb.info() & 0xffffffffu);
    const GeoMesh& vm = volumes[v].mesh;
    Vec3 A[3] = {target.points[target.tris[t][0]], target.points[target.tris[t][1]], target.points[target.tris[t][2]]};
    Vec3 B[3] = {vm.points[vm.tris[f][0]], vm.points[vm.tris[f][1]], vm.points[vm.tris[f][2]]};
    if (separated(A, B) || separated(B, A)) return;
    // The plane tests alone are not a full separation (a triangle may straddle
    // a wall's plane beyond the wall's edges); the exact test decides, so that a
    // triangle marked for a volume really meets its surface and a triangle not
    // marked lies wholly inside or outside it.
    auto p3 = [](const Vec3& q) { return P3(q.x, q.y, q.z); };
    if (!CGAL::do_intersect(K::Triangle_3(p3(A[0]), p3(A[1]), p3(A[2])), K::Triangle_3(p3(B[0]), p3(B[1]), p3(B[2]))))
      return;
    patch[v].push_back(t);
    touched[t] = 1;
  });
  for (auto& p : patch) {  // deterministic order, independent of the box algorithm
    std::sort(p.begin(), p.end());
    p.erase(std::unique(p.begin(), p.end()), p.end());
  }
  // Untouched triangles: components through shared vertices (two untouched
  // triangles sharing a vertex lie on the same side of every wall there),
  // each classified by one point-in-volume test.
  std::vector<uint32_t> parent(target.tris.size());
  for (uint32_t t = 0; t < parent.size(); ++t) parent[t] = t;
  auto find = [&](uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  {
    std::vector<uint32_t> at_vertex(target.points.size(), UINT32_MAX);
    for (uint32_t t = 0; t < target.tris.size(); ++t) {
      if (touched[t]) continue;
      for (uint32_t v : target.tris[t]) {
        if (at_vertex[v] == UINT32_MAX) {
          at_vertex[v] = t;
        } else {
          uint32_t x = find(at_vertex[v]), y = find(t);
          if (x != y) parent[std::max(x, y)] = std::min(x, y);
        }
      }
    }
  }
  std::vector<int> label(target.tris.size(), -1);  // per component root: the volume it lies in (-1: none)
  {
    std::vector<std::unique_ptr<SM>> vsm(volumes.size());
    std::vector<std::unique_ptr<CGAL::Side_of_triangle_mesh<SM, K>>> vside(volumes.size());
    std::vector<Box3> vbox(volumes.size());
    for (uint32_t v = 0; v < volumes.size(); ++v) vbox[v] = box_of(volumes[v].mesh);
    for (uint32_t t = 0; t < target.tris.size(); ++t) {
      if (touched[t] || find(t) != t) continue;
      const auto& tr = target.tris[t];
      Vec3 c = (target.points[tr[0]] + target.points[tr[1]] + target.points[tr[2]]) / 3;
      for (uint32_t v = 0; v < volumes.size(); ++v) {
        if (!volumes[v].keep_inside) continue;
        bool in_box = true;
        for (int k = 0; k < 3; ++k) in_box = in_box && c[k] >= vbox[v].lo[k] && c[k] <= vbox[v].hi[k];
        if (!in_box) continue;
        if (!vside[v]) {
          vsm[v] = std::make_unique<SM>();
          build_mesh(volumes[v].mesh, nullptr, true, *vsm[v], "crack volume " + std::to_string(v));
          vside[v] = std::make_unique<CGAL::Side_of_triangle_mesh<SM, K>>(*vsm[v]);
        }
        if ((*vside[v])(P3(c.x, c.y, c.z)) == CGAL::ON_BOUNDED_SIDE) {
          label[t] = static_cast<int>(v);
          break;
        }
      }
    }
  }
  // Untouched triangles by the volume they lie in (last list: in none).
  std::vector<std::vector<uint32_t>> by_label(volumes.size() + 1);
  for (uint32_t t = 0; t < target.tris.size(); ++t)
    if (!touched[t]) {
      int l = label[find(t)];
      by_label[l < 0 ? volumes.size() : static_cast<size_t>(l)].push_back(t);
    }
  T.select += secs(t0);

  // The whole target as a Surface_mesh, only when caps need point-in-target tests.
  std::unique_ptr<SM> whole;
  std::unique_ptr<CGAL::Side_of_triangle_mesh<SM, K>> inside_target;
  auto target_side = [&](const P3& p) {
    if (!inside_target) {
      auto tb = Clock::now();
      whole = std::make_unique<SM>();
      build_mesh(target, nullptr, false, *whole, "the target");
      inside_target = std::make_unique<CGAL::Side_of_triangle_mesh<SM, K>>(*whole);
      T.build += secs(tb);
    }
    return (*inside_target)(p);
  };

  std::vector<SplitPart> parts;
  for (uint32_t vi = 0; vi < volumes.size(); ++vi) {
    const SplitVolume& vol = volumes[vi];
    auto tb = Clock::now();
    SM pm, vm;
    build_mesh(target, &patch[vi], false, pm, "the target");
    build_mesh(vol.mesh, nullptr, true, vm, "crack volume " + std::to_string(vi));
    auto pcon = pm.add_property_map<ED, bool>("e:c", false).first;
    auto vcon = vm.add_property_map<ED, bool>("e:c", false).first;
    T.build += secs(tb);

    auto tc = Clock::now();
    if (!patch[vi].empty()) {
      SourceVisitor vis;
      vis.m1 = &pm;
      try {
        PMP::corefine(pm, vm,
                      CGAL::parameters::visitor(vis).edge_is_constrained_map(pcon).throw_on_self_intersection(kCheckSelfIntersections),
                      CGAL::parameters::edge_is_constrained_map(vcon));
      } catch (const PMP::Corefinement::Self_intersection_exception&) {
        fail_input("", "the target self-intersects where crack volume " + std::to_string(vi) +
                           " cuts it (repair it first, e.g. with PMP::autorefine)");
      }
    }
    T.corefine += secs(tc);

    auto tcl = Clock::now();
    // Patch regions: inside or outside the volume.
    int pcount = 0, vcount = 0;
    std::vector<int> preg = regions(pm, pcon, pcount);
    std::vector<Sample> psam = region_samples(pm, preg, pcount);
    std::vector<char> pkeep(pcount, 0);
    CGAL::Side_of_triangle_mesh<SM, K> inside_vol(vm);
    for (int r = 0; r < pcount; ++r) {
      CGAL::Bounded_side s = inside_vol(psam[r].point);
      if (s == CGAL::ON_BOUNDARY) {
        // A target face on a wall: it bounds target ∩ volume when the solid
        // behind it (inside the target) is inside the volume.
        double eps = 1e-7 * std::sqrt(std::max(psam[r].area, 1e-300));
        P3 behind = psam[r].point - psam[r].normal * eps;
        s = inside_vol(behind);
        if (s == CGAL::ON_BOUNDARY) s = CGAL::ON_UNBOUNDED_SIDE;
      }
      bool in = s == CGAL::ON_BOUNDED_SIDE;
      pkeep[r] = in == vol.keep_inside;
    }
    // Volume regions: caps where inside the target.
    std::vector<char> vkeep;
    std::vector<int> vreg;
    if (caps) {
      vreg = regions(vm, vcon, vcount);
      std::vector<Sample> vsam = region_samples(vm, vreg, vcount);
      vkeep.assign(vcount, 0);
      // A volume whose box misses the target's box is outside it: no test needed.
      Box3 vb = box_of(vol.mesh);
      bool disjoint = false;
      for (int k = 0; k < 3; ++k) disjoint = disjoint || vb.hi[k] < tbox.lo[k] || vb.lo[k] > tbox.hi[k];
      for (int r = 0; r < vcount && !disjoint; ++r)
        vkeep[r] = target_side(vsam[r].point) == CGAL::ON_BOUNDED_SIDE;  // on a target face: no cap
    }
    T.classify += secs(tcl);

    auto ta = Clock::now();
    SplitPart part;
    part.volume = static_cast<int>(vi);
    Welder w{&part.mesh, {}};
    auto fsrc_p = pm.property_map<FD, int>("f:src").first;
    auto fsrc_v = vm.property_map<FD, int>("f:src").first;
    auto emit = [&](const SM& m, FD f, int src, bool flip) {
      HD h = m.halfedge(f);
      uint32_t a = w.vertex(m.point(m.source(h))), b = w.vertex(m.point(m.target(h))),
               c = w.vertex(m.point(m.target(m.next(h))));
      if (a == b || b == c || a == c) return;  // collapsed by rounding: drops no area
      part.mesh.tris.push_back(flip ? std::array<uint32_t, 3>{a, c, b} : std::array<uint32_t, 3>{a, b, c});
      part.src.push_back(src);
    };
    // Untouched triangles in this volume (or, for the hull, outside every volume), as they are.
    {
      const auto& mine = by_label[vol.keep_inside ? vi : volumes.size()];
      part.mesh.tris.reserve(mine.size());
      part.src.reserve(mine.size());
      for (uint32_t t : mine) {
        const auto& tr = target.tris[t];
        part.mesh.tris.push_back({w.vertex(target.points[tr[0]]), w.vertex(target.points[tr[1]]),
                                  w.vertex(target.points[tr[2]])});
        part.src.push_back(static_cast<int>(t));
      }
    }
    for (FD f : pm.faces())
      if (pkeep[preg[f]]) emit(pm, f, fsrc_p[f], false);
    size_t before_caps = part.mesh.tris.size();
    if (caps)
      for (FD f : vm.faces())
        if (vkeep[vreg[f]]) emit(vm, f, fsrc_v[f], !vol.keep_inside);
    part.cap_triangles = part.mesh.tris.size() - before_caps;
    T.assemble += secs(ta);
    if (!part.mesh.tris.empty()) parts.push_back(std::move(part));
  }
  return parts;
}

bool self_intersects_cgal(const GeoMesh& target) {
  SM m;
  build_mesh(target, nullptr, false, m, "the target");
  return PMP::does_self_intersect(m);
}

}  // namespace crackkit::fracture_detail
