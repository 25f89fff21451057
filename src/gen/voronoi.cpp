// 3D Voronoi cells in a box, for crackgen's voronoi and clustered modes
// (docs/crackgen.md): the point-source fracture of Blender's Cell Fracture
// and NVIDIA Blast's Voronoi fracture (uniform and clustered sites).
//
// Each cell is the box clipped by the bisector half-spaces of its seed's
// Delaunay neighbours (CGAL Delaunay_triangulation_3: the Voronoi cell is
// exactly that intersection). The clipping is done on exact points (CGAL
// Epeck): every vertex is the intersection of three input planes (box sides
// or bisectors of two seeds), so its construction never grows, and every
// side test is an exact predicate. Exactness is what makes the walls shared:
// the face two cells have on their bisector is the same set of exact points
// seen from either side, and its triangles are made once and used by both
// cells (opposite orientation), so the cells tile the box with no gap and no
// overlap. Points are rounded to doubles only when the pattern is written.
#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "crackkit/cells.hpp"
#include "crackkit/error.hpp"
#include "crackkit/gen.hpp"
#include "crackkit/rng.hpp"

namespace crackkit {

namespace {

using EK = CGAL::Exact_predicates_exact_constructions_kernel;
using IK = CGAL::Exact_predicates_inexact_constructions_kernel;
using EPoint = EK::Point_3;
using EPlane = EK::Plane_3;

struct LessXYZ {
  bool operator()(const EPoint& a, const EPoint& b) const { return CGAL::compare_xyz(a, b) == CGAL::SMALLER; }
};

// A corner of a face ring and the plane of the edge from it to the next
// corner (the face on the other side of that edge).
struct Corner {
  EPoint p;
  int edge;
};
// Labels: a seed index >= 0 (the bisector with that seed), or -1 - k for box side k
// (0: -x, 1: +x, 2: -y, 3: +y, 4: -z, 5: +z).
struct Face {
  int label;
  std::vector<Corner> ring;  // counter-clockwise seen from outside the cell
};

struct ConvexCell {
  std::vector<Face> faces;
};

ConvexCell box_cell(const GenBox& b) {
  auto corner = [&](int ix, int iy, int iz) {
    return EPoint(ix ? b.hi.x : b.lo.x, iy ? b.hi.y : b.lo.y, iz ? b.hi.z : b.lo.z);
  };
  // Corner indices (ix, iy, iz), each ring counter-clockwise from outside.
  const int rings[6][4][3] = {
      {{0, 0, 0}, {0, 0, 1}, {0, 1, 1}, {0, 1, 0}}, {{1, 0, 0}, {1, 1, 0}, {1, 1, 1}, {1, 0, 1}},
      {{0, 0, 0}, {1, 0, 0}, {1, 0, 1}, {0, 0, 1}}, {{0, 1, 0}, {0, 1, 1}, {1, 1, 1}, {1, 1, 0}},
      {{0, 0, 0}, {0, 1, 0}, {1, 1, 0}, {1, 0, 0}}, {{0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}}};
  auto key = [&](int f, int i) { return rings[f][i % 4][0] * 4 + rings[f][i % 4][1] * 2 + rings[f][i % 4][2]; };
  ConvexCell c;
  for (int f = 0; f < 6; ++f) {
    Face face{-1 - f, {}};
    for (int i = 0; i < 4; ++i) {
      const int a = key(f, i), bb = key(f, i + 1);
      int other = -1;
      for (int g = 0; g < 6 && other < 0; ++g) {
        if (g == f) continue;
        bool ha = false, hb = false;
        for (int k = 0; k < 4; ++k) ha |= key(g, k) == a, hb |= key(g, k) == bb;
        if (ha && hb) other = g;
      }
      face.ring.push_back({corner(rings[f][i][0], rings[f][i][1], rings[f][i][2]), -1 - other});
    }
    c.faces.push_back(std::move(face));
  }
  return c;
}

EPlane box_plane(const GenBox& b, int side) {
  switch (side) {
    case 0: return EPlane(-1, 0, 0, b.lo.x);
    case 1: return EPlane(1, 0, 0, -b.hi.x);
    case 2: return EPlane(0, -1, 0, b.lo.y);
    case 3: return EPlane(0, 1, 0, -b.hi.y);
    case 4: return EPlane(0, 0, -1, b.lo.z);
    default: return EPlane(0, 0, 1, -b.hi.z);
  }
}

// Keeps the part of `c` on the negative side of `h` (label `label`); the cut
// becomes a new face. Returns false when nothing was cut away.
bool clip(ConvexCell& c, const EPlane& h, int label, const std::map<int, EPlane>& planes) {
  std::vector<std::vector<int>> side(c.faces.size());
  bool any_pos = false, any_neg = false;
  std::map<int, size_t> face_of;
  for (size_t f = 0; f < c.faces.size(); ++f) {
    face_of[c.faces[f].label] = f;
    for (const Corner& k : c.faces[f].ring) {
      const CGAL::Oriented_side s = h.oriented_side(k.p);
      const int v = s == CGAL::ON_NEGATIVE_SIDE ? -1 : s == CGAL::ON_POSITIVE_SIDE ? 1 : 0;
      side[f].push_back(v);
      any_pos |= v > 0;
      any_neg |= v < 0;
    }
  }
  if (!any_pos) return false;
  if (!any_neg) {
    c.faces.clear();
    return true;
  }
  std::vector<bool> keeps(c.faces.size());
  for (size_t f = 0; f < c.faces.size(); ++f)
    keeps[f] = std::any_of(side[f].begin(), side[f].end(), [](int v) { return v < 0; });
  auto new_point = [&](int face_label, int edge_label) {
    auto r = CGAL::intersection(planes.at(face_label), planes.at(edge_label), h);
    const EPoint* p = r ? boost::get<EPoint>(&*r) : nullptr;
    if (!p) throw std::logic_error("voronoi: an edge crossing a plane has no single crossing point");
    return *p;
  };
  std::map<EPoint, std::pair<EPoint, int>, LessXYZ> cap;  // cap edge: start -> (end, label of the face across)
  std::vector<Face> out;
  for (size_t f = 0; f < c.faces.size(); ++f) {
    if (!keeps[f]) continue;
    const Face& F = c.faces[f];
    const size_t n = F.ring.size();
    Face G{F.label, {}};
    for (size_t i = 0; i < n; ++i) {
      const Corner& cur = F.ring[i];
      const int sc = side[f][i], sn = side[f][(i + 1) % n];
      if (sc <= 0) {
        int e = cur.edge;
        if (sc == 0 && sn > 0) e = label;
        // An edge lying in h whose other face is cut away entirely borders the cap.
        if (sc == 0 && sn == 0 && !keeps[face_of.at(cur.edge)]) e = label;
        G.ring.push_back({cur.p, e});
      }
      if (sc < 0 && sn > 0) {
        G.ring.push_back({new_point(F.label, cur.edge), label});
      } else if (sc > 0 && sn < 0) {
        G.ring.push_back({new_point(F.label, cur.edge), cur.edge});
      }
    }
    if (G.ring.size() < 3) continue;
    const size_t m = G.ring.size();
    for (size_t i = 0; i < m; ++i)
      if (G.ring[i].edge == label) cap.emplace(G.ring[(i + 1) % m].p, std::make_pair(G.ring[i].p, F.label));
    out.push_back(std::move(G));
  }
  if (cap.size() >= 3) {
    Face C{label, {}};
    EPoint at = cap.begin()->first;
    for (size_t guard = 0; guard <= cap.size(); ++guard) {
      auto it = cap.find(at);
      if (it == cap.end()) throw std::logic_error("voronoi: the cut's boundary is not a closed loop");
      C.ring.push_back({at, it->second.second});
      at = it->second.first;
      if (CGAL::compare_xyz(at, cap.begin()->first) == CGAL::EQUAL) break;
    }
    if (C.ring.size() != cap.size()) throw std::logic_error("voronoi: the cut's boundary is not one loop");
    out.push_back(std::move(C));
  }
  c.faces = std::move(out);
  return true;
}

using Vb = CGAL::Triangulation_vertex_base_with_info_3<int, IK>;
using Tds = CGAL::Triangulation_data_structure_3<Vb>;
using Delaunay = CGAL::Delaunay_triangulation_3<IK, Tds>;

}  // namespace

GenBox gen_box(Vec2 uv, double depth) { return {{-uv.x, uv.y - 1, -depth}, {1 - uv.x, uv.y, 0}}; }

LoftedPattern voronoi_cells(const std::vector<Vec3>& seeds, const GenBox& box, const std::string& what) {
  const int n = static_cast<int>(seeds.size());
  // Delaunay neighbours of every seed, nearest first (the near bisectors cut
  // most; the far ones then often cut nothing and cost only predicates).
  std::vector<std::vector<int>> nb(n);
  {
    std::vector<std::pair<IK::Point_3, int>> pts;
    for (int i = 0; i < n; ++i) pts.push_back({IK::Point_3(seeds[i].x, seeds[i].y, seeds[i].z), i});
    Delaunay dt(pts.begin(), pts.end());
    if (static_cast<int>(dt.number_of_vertices()) != n) fail_input(what, "two seed points coincide");
    for (auto e = dt.finite_edges_begin(); e != dt.finite_edges_end(); ++e) {
      const int a = e->first->vertex(e->second)->info(), b = e->first->vertex(e->third)->info();
      nb[a].push_back(b);
      nb[b].push_back(a);
    }
    for (int i = 0; i < n; ++i) {
      auto d2 = [&](int j) { const Vec3 d = seeds[j] - seeds[i]; return dot(d, d); };
      std::sort(nb[i].begin(), nb[i].end(), [&](int a, int b) { return d2(a) != d2(b) ? d2(a) < d2(b) : a < b; });
    }
  }
  std::vector<EPoint> ep;
  for (const Vec3& s : seeds) ep.emplace_back(s.x, s.y, s.z);
  std::map<int, EPlane> box_planes;
  for (int k = 0; k < 6; ++k) box_planes.emplace(-1 - k, box_plane(box, k));

  std::vector<ConvexCell> cells(n);
  std::vector<std::map<int, EPlane>> cell_planes(n);
  for (int i = 0; i < n; ++i) {
    std::map<int, EPlane> planes = box_planes;
    ConvexCell c = box_cell(box);
    for (int j : nb[i]) {
      // Oriented so that seed i lies on the negative side (the side kept).
      EPlane h = CGAL::bisector(ep[j], ep[i]);
      planes.emplace(j, h);
      clip(c, h, j, planes);
      if (c.faces.empty()) fail_input(what, "cell " + std::to_string(i) + " is empty");
    }
    cells[i] = std::move(c);
    cell_planes[i] = std::move(planes);
  }

  // The top band. fracture lifts the pattern's top band (above its
  // second-highest vertex level) by moving those vertices up (docs/fracture.md,
  // "Placement"); that is an affine map of the band, so it keeps the volumes
  // valid only when no triangle crosses the band's lower level. crackmesh's
  // walls run between levels; here every face that crosses the highest level
  // below the surface (the highest cell corner under z = 0) is split along it
  // (exact points, the same on both sides of a wall). No cell is split: only
  // its faces gain that chord.
  {
    const EK::FT top = box.hi.z;
    bool have = false;
    EK::FT z1 = top;
    for (const ConvexCell& c : cells)
      for (const Face& f : c.faces)
        for (const Corner& k : f.ring)
          if (k.p.z() < top && (!have || k.p.z() > z1)) z1 = k.p.z(), have = true;
    if (have) {
      const EPlane zp(0, 0, 1, -z1);
      for (int i = 0; i < n; ++i) {
        std::vector<Face> out;
        for (const Face& f : cells[i].faces) {
          const size_t m = f.ring.size();
          std::vector<int> side(m);
          bool above = false, below = false;
          for (size_t k = 0; k < m; ++k) {
            const CGAL::Comparison_result c = CGAL::compare(f.ring[k].p.z(), z1);
            side[k] = c == CGAL::LARGER ? 1 : c == CGAL::SMALLER ? -1 : 0;
            above |= side[k] > 0, below |= side[k] < 0;
          }
          if (!(above && below)) {
            out.push_back(f);
            continue;
          }
          std::vector<Corner> ring;
          std::vector<int> rs;
          for (size_t k = 0; k < m; ++k) {
            ring.push_back(f.ring[k]);
            rs.push_back(side[k]);
            if (side[k] * side[(k + 1) % m] < 0) {
              auto r = CGAL::intersection(cell_planes[i].at(f.label), cell_planes[i].at(f.ring[k].edge), zp);
              const EPoint* q = r ? boost::get<EPoint>(&*r) : nullptr;
              if (!q) throw std::logic_error("voronoi: a face edge crossing the top band has no crossing point");
              ring.push_back({*q, f.ring[k].edge});
              rs.push_back(0);
            }
          }
          std::vector<size_t> on;
          for (size_t k = 0; k < ring.size(); ++k)
            if (rs[k] == 0) on.push_back(k);
          if (on.size() != 2) throw std::logic_error("voronoi: a convex face meets a plane in more than a chord");
          // The two parts, each closed by the chord (an edge inside the face: its own label).
          for (int part = 0; part < 2; ++part) {
            const size_t from = on[part], to = on[1 - part];
            Face g{f.label, {}};
            for (size_t k = from;; k = (k + 1) % ring.size()) {
              g.ring.push_back(ring[k]);
              if (k == to) break;
            }
            g.ring.back().edge = f.label;
            out.push_back(std::move(g));
          }
        }
        cells[i].faces = std::move(out);
      }
    }
  }

  // Global vertices (exact, deduplicated), in order of first use.
  std::map<EPoint, uint32_t, LessXYZ> vid;
  std::vector<EPoint> vexact;
  auto id_of = [&](const EPoint& p) {
    auto [it, fresh] = vid.emplace(p, static_cast<uint32_t>(vexact.size()));
    if (fresh) vexact.push_back(p);
    return it->second;
  };
  struct IdFace {
    int label;
    std::vector<uint32_t> ring;
    std::vector<int> edge;
  };
  std::vector<std::vector<IdFace>> faces(n);
  std::vector<std::vector<uint32_t>> cell_vertices(n);
  for (int i = 0; i < n; ++i) {
    for (const Face& f : cells[i].faces) {
      IdFace g{f.label, {}, {}};
      for (const Corner& k : f.ring) g.ring.push_back(id_of(k.p)), g.edge.push_back(k.edge);
      faces[i].push_back(std::move(g));
    }
    for (const IdFace& g : faces[i]) cell_vertices[i].insert(cell_vertices[i].end(), g.ring.begin(), g.ring.end());
    std::sort(cell_vertices[i].begin(), cell_vertices[i].end());
    cell_vertices[i].erase(std::unique(cell_vertices[i].begin(), cell_vertices[i].end()), cell_vertices[i].end());
  }
  std::vector<Vec3> vd;
  for (const EPoint& p : vexact) vd.push_back({CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())});

  // A vertex of a cell around an edge lying inside that edge of another face
  // (only in degenerate positions: several seeds on one sphere) is inserted
  // into the edge, so both sides of every wall have the same corners.
  for (int i = 0; i < n; ++i)
    for (IdFace& g : faces[i]) {
      std::vector<uint32_t> ring;
      std::vector<int> edge;
      const size_t m = g.ring.size();
      for (size_t k = 0; k < m; ++k) {
        const uint32_t a = g.ring[k], b = g.ring[(k + 1) % m];
        ring.push_back(a);
        edge.push_back(g.edge[k]);
        std::vector<uint32_t> inside;
        for (int cell : {i, g.label, g.edge[k]}) {
          if (cell < 0) continue;
          for (uint32_t c : cell_vertices[cell]) {
            if (c == a || c == b) continue;
            bool near = true;
            for (int d = 0; d < 3; ++d) {
              const double lo = std::min(vd[a][d], vd[b][d]), hi = std::max(vd[a][d], vd[b][d]);
              const double tol = 1e-9 * (1 + std::abs(lo) + std::abs(hi));
              near &= vd[c][d] >= lo - tol && vd[c][d] <= hi + tol;
            }
            if (near && CGAL::collinear(vexact[a], vexact[c], vexact[b]) &&
                CGAL::collinear_are_strictly_ordered_along_line(vexact[a], vexact[c], vexact[b]))
              inside.push_back(c);
          }
        }
        std::sort(inside.begin(), inside.end());
        inside.erase(std::unique(inside.begin(), inside.end()), inside.end());
        std::sort(inside.begin(), inside.end(), [&](uint32_t p, uint32_t q) {
          return CGAL::compare_distance_to_point(vexact[a], vexact[p], vexact[q]) == CGAL::SMALLER;
        });
        for (uint32_t c : inside) ring.push_back(c), edge.push_back(g.edge[k]);
      }
      g.ring = std::move(ring);
      g.edge = std::move(edge);
    }

  // Triangles of a face ring, outward for its cell: a fan from a corner when
  // every ring point is a strict corner, else a constrained Delaunay
  // triangulation of its projection (no triangle of three collinear points).
  auto triangulate = [&](const IdFace& g) {
    std::vector<std::array<uint32_t, 3>> tris;
    const size_t m = g.ring.size();
    bool strict = true;
    for (size_t k = 0; k < m && strict; ++k)
      strict = !CGAL::collinear(vexact[g.ring[(k + m - 1) % m]], vexact[g.ring[k]], vexact[g.ring[(k + 1) % m]]);
    if (strict) {
      for (size_t k = 1; k + 1 < m; ++k) tris.push_back({g.ring[0], g.ring[k], g.ring[k + 1]});
      return tris;
    }
    // Drop the coordinate of the normal's largest component.
    Vec3 nrm;
    for (size_t k = 0; k < m; ++k) nrm += cross(vd[g.ring[k]], vd[g.ring[(k + 1) % m]]);
    int drop = 0;
    for (int d = 1; d < 3; ++d)
      if (std::abs(nrm[d]) > std::abs(nrm[drop])) drop = d;
    const int u = (drop + 1) % 3, w = (drop + 2) % 3;
    std::vector<Vec2> loop;
    std::vector<int> ids;
    for (uint32_t v : g.ring) loop.push_back({vd[v][u], vd[v][w]}), ids.push_back(static_cast<int>(v));
    // The projection is counter-clockwise in (u, w) when the normal's dropped component is positive.
    const bool flip = nrm[drop] < 0;
    for (const auto& t : cells::triangulate_polygon({loop}, {ids})) {
      if (flip)
        tris.push_back({uint32_t(t[0]), uint32_t(t[2]), uint32_t(t[1])});
      else
        tris.push_back({uint32_t(t[0]), uint32_t(t[1]), uint32_t(t[2])});
    }
    return tris;
  };

  LoftedPattern out;
  out.vertices = vd;
  {
    // Levels: the surface, the top band's lower level, the bottom.
    double z1 = box.lo.z;
    for (const Vec3& q : vd)
      if (q.z < box.hi.z) z1 = std::max(z1, q.z);
    out.level_z = {box.hi.z};
    if (z1 > box.lo.z) out.level_z.push_back(z1);
    out.level_z.push_back(box.lo.z);
  }
  out.scale = 1;
  // A wall's triangles as the lower cell made them, by the cell pair and the
  // wall's corners (a wall split by the top band is two walls).
  using WallKey = std::pair<std::pair<int, int>, std::vector<uint32_t>>;
  std::map<WallKey, std::vector<std::array<uint32_t, 3>>> shared;
  for (int i = 0; i < n; ++i) {
    LoftedPattern::Volume v;
    v.id = i;
    v.first = out.triangles.size();
    for (const IdFace& g : faces[i]) {
      std::vector<std::array<uint32_t, 3>> tris;
      std::vector<uint32_t> corners = g.ring;
      std::sort(corners.begin(), corners.end());
      if (g.label >= 0 && g.label < i) {
        auto it = shared.find({{g.label, i}, corners});
        if (it == shared.end())
          fail_input(what, "cells " + std::to_string(g.label) + " and " + std::to_string(i) +
                               " disagree on the corners of a shared wall");
        for (const auto& t : it->second) tris.push_back({t[0], t[2], t[1]});
        shared.erase(it);
      } else {
        tris = triangulate(g);
        if (g.label > i) shared[{{i, g.label}, corners}] = tris;
      }
      if (g.label >= 0) {
        v.neighbours.push_back(g.label);
        out.wall_triangles += tris.size();
        if (g.label > i) out.unique_wall_triangles += tris.size();
      } else if (g.label == -5 || g.label == -6) {
        out.cap_triangles += tris.size();
      } else {
        v.outside = true;
        out.wall_triangles += tris.size();
        out.unique_wall_triangles += tris.size();
      }
      if (g.label == -6)
        for (const auto& t : tris) {
          const Vec3 a = vd[t[0]], b = vd[t[1]], c = vd[t[2]];
          v.top_area += 0.5 * ((b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y));
        }
      out.triangles.insert(out.triangles.end(), tris.begin(), tris.end());
    }
    std::sort(v.neighbours.begin(), v.neighbours.end());
    v.neighbours.erase(std::unique(v.neighbours.begin(), v.neighbours.end()), v.neighbours.end());
    v.count = out.triangles.size() - v.first;
    if (v.count < 4) fail_input(what, "cell " + std::to_string(i) + " has fewer than 4 triangles");
    const Vec3 ref = vd[out.triangles[v.first][0]];
    double vol = 0;
    Vec3 cen;
    for (size_t t = v.first; t < v.first + v.count; ++t) {
      const Vec3 a = vd[out.triangles[t][0]] - ref, b = vd[out.triangles[t][1]] - ref, c = vd[out.triangles[t][2]] - ref;
      const double w = dot(a, cross(b, c)) / 6.0;
      vol += w;
      cen += (a + b + c) * (w / 4.0);
    }
    if (!(vol > 0)) fail_input(what, "cell " + std::to_string(i) + ": its volume is not positive");
    v.volume = vol;
    v.centroid = cen / vol + ref;
    out.volumes.push_back(std::move(v));
  }
  // Every wall a lower cell made must have been used by the higher one.
  if (!shared.empty())
    fail_input(what, "cells " + std::to_string(shared.begin()->first.first.first) + " and " +
                         std::to_string(shared.begin()->first.first.second) +
                         " disagree on a shared wall (one side has none)");
  return out;
}

namespace {

// Seeds closer than this give sliver cells that no cut can resolve once
// placed and rounded (fracture refuses a pattern in special position): a
// fifth of the mean spacing of n uniform seeds in the box.
double min_gap(int n, const GenBox& b) {
  const double v = (b.hi.x - b.lo.x) * (b.hi.y - b.lo.y) * (b.hi.z - b.lo.z);
  return 0.2 * std::cbrt(v / std::max(n, 1));
}

// Adds p when it keeps the minimum gap to every seed so far.
bool add_seed(std::vector<Vec3>& s, Vec3 p, double gap) {
  for (const Vec3& q : s) {
    const Vec3 d = q - p;
    if (dot(d, d) < gap * gap) return false;
  }
  s.push_back(p);
  return true;
}

}  // namespace

std::vector<Vec3> uniform_seeds(int n, const GenBox& b, uint64_t seed) {
  Pcg32 rng(seed, 0x9e3779b97f4a7c15ULL);
  std::vector<Vec3> s;
  const double gap = min_gap(n, b);
  while (static_cast<int>(s.size()) < n) {
    Vec3 p{rng.uniform(b.lo.x, b.hi.x), rng.uniform(b.lo.y, b.hi.y), rng.uniform(b.lo.z, b.hi.z)};
    if (p.x <= b.lo.x || p.y <= b.lo.y || p.z <= b.lo.z) continue;  // strictly inside
    add_seed(s, p, gap);
  }
  return s;
}

std::vector<Vec3> clustered_seeds(int n, const GenBox& b, double radius, double falloff, double uniform,
                                  uint64_t seed) {
  Pcg32 rng(seed, 0x2545f4914f6cdd1dULL);
  const int nu = std::min(n, static_cast<int>(std::lround(uniform * n)));
  std::vector<Vec3> s = uniform_seeds(nu, b, seed);
  // The cluster's seeds keep a gap of their own: a fifth of the mean spacing
  // of n seeds in the half ball (what keeps its cells from being slivers).
  const double ball = 2.0 / 3 * M_PI * radius * radius * radius;
  const double gap = 0.2 * std::cbrt(ball / std::max(n, 1));
  long tries = 0;
  while (static_cast<int>(s.size()) < n) {
    if (++tries > 2000L * n + 100000)
      fail_usage("clustered: cannot place " + std::to_string(n) + " seeds within --radius " + std::to_string(radius) +
                 " apart enough; give fewer --cells, a larger --radius or a smaller --falloff");
    // A uniform direction in the lower half-space (z < 0), by rejection from the cube.
    Vec3 d{rng.uniform(-1, 1), rng.uniform(-1, 1), -rng.uniform()};
    const double l = length(d);
    if (!(l > 1e-6) || l > 1) continue;
    const double r = radius * std::pow(rng.uniform(), falloff);
    const Vec3 p = d * (r / l);
    if (!(p.x > b.lo.x && p.x < b.hi.x && p.y > b.lo.y && p.y < b.hi.y && p.z > b.lo.z && p.z < b.hi.z)) continue;
    add_seed(s, p, gap);
  }
  return s;
}

}  // namespace crackkit
