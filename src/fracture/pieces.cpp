// Pieces from the split parts: each part's attributed mesh cut into its
// islands (a cavity kept with the island around it), measured (area, volume,
// centroid, mass, closed by position), small pieces merged into the
// neighbour they share the most interface with, velocities.
#include "fracture_detail.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <unordered_map>

#include "crackkit/geometry.hpp"
#include "crackkit/manifold.hpp"
#include "crackkit/parallel.hpp"

namespace crackkit::fracture_detail {

namespace {

// Point in closed triangle set by ray parity (a fixed, irrational direction).
bool inside_by_parity(const GeoMesh& g, const std::vector<uint32_t>& tris, Vec3 p) {
  Vec3 d = normalized(Vec3{0.5773502691896258, 0.5773502691896257 * 1.0000123, 0.57735026918962 * 0.99991});
  int n = 0;
  for (uint32_t t : tris) {
    const auto& tr = g.tris[t];
    if (ray_triangle(p, d, g.points[tr[0]], g.points[tr[1]], g.points[tr[2]]) > 0) ++n;
  }
  return n % 2 == 1;
}

}  // namespace

// Connected components of a welded mesh, in order of first triangle. Joined
// through shared vertices: pieces of a closed target are closed 2-manifolds,
// where that is the same as through shared edges, and it needs no edge sort.
std::vector<std::vector<uint32_t>> islands(const GeoMesh& g) {
  UnionFind sets(g.points.size());
  for (const auto& t : g.tris)
    for (int k = 1; k < 3; ++k) sets.unite(t[0], t[k]);
  std::vector<std::vector<uint32_t>> out;
  std::vector<uint32_t> which(g.points.size(), UINT32_MAX);
  for (uint32_t t = 0; t < g.tris.size(); ++t) {
    uint32_t r = sets.find(g.tris[t][0]);
    if (which[r] == UINT32_MAX) {
      which[r] = static_cast<uint32_t>(out.size());
      out.emplace_back();
    }
    out[which[r]].push_back(t);
  }
  return out;
}

void measure(Work& w, bool closed_target, double density) {
  Piece& pc = w.piece;
  const GeoMesh& g = w.geo;
  pc.area = pc.interior_area = pc.volume = 0;
  Vec3 ref = g.points.empty() ? Vec3{} : g.points[0];
  Vec3 acc{}, aacc{};
  double vol6 = 0;
  for (size_t t = 0; t < g.tris.size(); ++t) {
    Vec3 a = g.points[g.tris[t][0]] - ref, b = g.points[g.tris[t][1]] - ref, c = g.points[g.tris[t][2]] - ref;
    double area = 0.5 * length(cross(b - a, c - a));
    pc.area += area;
    if (w.cap[t]) pc.interior_area += area;
    double v = dot(a, cross(b, c));
    vol6 += v;
    acc += (a + b + c) * v;
    aacc += (a + b + c) * (area / 3);
  }
  if (closed_target) {
    pc.volume = vol6 / 6;
    pc.centroid = vol6 != 0 ? ref + acc / (4 * vol6) : ref;
    pc.mass = density * pc.volume;
  } else {
    pc.volume = 0;
    pc.centroid = pc.area > 0 ? ref + aacc / pc.area : ref;
    pc.mass = density * pc.area;
  }
  // Closed as an engine sees it: welded by position as the floats a glTF
  // stores (re-centred at the centroid, as the writer does). `g` is welded by
  // its doubles already, so when the floats merge no vertex the two welds
  // agree and only the zero-area test differs.
  PositionTopology f = topology_by_position(g.points, g.tris, true, pc.centroid);
  std::vector<char> used(g.points.size(), 0);
  size_t distinct = 0, flat = 0;
  for (const auto& t : g.tris) {
    for (uint32_t v : t) distinct += used[v] ? 0 : (used[v] = 1);
    Vec3 n = cross(g.points[t[1]] - g.points[t[0]], g.points[t[2]] - g.points[t[0]]);
    flat += n.x == 0 && n.y == 0 && n.z == 0;
  }
  pc.closed = (closed_target ? f.closed() : f.open_clean()) && f.vertices == distinct && flat == 0;
}

Work concat(const Work& a, const Work& b) {
  Work w = a;
  auto offset = static_cast<uint32_t>(w.piece.mesh.positions.size());
  const Mesh& bm = b.piece.mesh;
  w.piece.mesh.positions.insert(w.piece.mesh.positions.end(), bm.positions.begin(), bm.positions.end());
  w.piece.mesh.normals.insert(w.piece.mesh.normals.end(), bm.normals.begin(), bm.normals.end());
  w.piece.mesh.uvs.insert(w.piece.mesh.uvs.end(), bm.uvs.begin(), bm.uvs.end());
  for (auto t : bm.triangles) w.piece.mesh.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  w.piece.mesh.tri_material.insert(w.piece.mesh.tri_material.end(), bm.tri_material.begin(), bm.tri_material.end());
  w.cap.insert(w.cap.end(), b.cap.begin(), b.cap.end());
  std::unordered_map<Vec3, uint32_t, PosHash> idx;
  for (size_t i = 0; i < w.geo.points.size(); ++i) idx.emplace(w.geo.points[i], static_cast<uint32_t>(i));
  std::vector<uint32_t> remap(b.geo.points.size());
  for (size_t i = 0; i < b.geo.points.size(); ++i) {
    auto [it, fresh] = idx.try_emplace(b.geo.points[i], static_cast<uint32_t>(w.geo.points.size()));
    if (fresh) w.geo.points.push_back(b.geo.points[i]);
    remap[i] = it->second;
  }
  for (auto t : b.geo.tris) w.geo.tris.push_back({remap[t[0]], remap[t[1]], remap[t[2]]});
  return w;
}

Work subset(const Work& w, const std::vector<char>& drop) {
  Work o;
  o.piece = w.piece;
  o.piece.mesh.triangles.clear();
  o.piece.mesh.tri_material.clear();
  o.piece.mesh.positions.clear();
  o.piece.mesh.normals.clear();
  o.piece.mesh.uvs.clear();
  const Mesh& m = w.piece.mesh;
  std::vector<uint32_t> vmap(m.positions.size(), UINT32_MAX), gmap(w.geo.points.size(), UINT32_MAX);
  for (size_t t = 0; t < w.geo.tris.size(); ++t) {
    if (drop[t]) continue;
    std::array<uint32_t, 3> mt, gt;
    for (int k = 0; k < 3; ++k) {
      uint32_t v = m.triangles[t][k], g = w.geo.tris[t][k];
      if (vmap[v] == UINT32_MAX) {
        vmap[v] = static_cast<uint32_t>(o.piece.mesh.positions.size());
        o.piece.mesh.positions.push_back(m.positions[v]);
        if (m.has_normals()) o.piece.mesh.normals.push_back(m.normals[v]);
        if (m.has_uvs()) o.piece.mesh.uvs.push_back(m.uvs[v]);
      }
      if (gmap[g] == UINT32_MAX) {
        gmap[g] = static_cast<uint32_t>(o.geo.points.size());
        o.geo.points.push_back(w.geo.points[g]);
      }
      mt[k] = vmap[v], gt[k] = gmap[g];
    }
    o.piece.mesh.triangles.push_back(mt);
    o.piece.mesh.tri_material.push_back(m.tri_material[t]);
    o.geo.tris.push_back(gt);
    o.cap.push_back(w.cap[t]);
  }
  return o;
}

// Builds pieces from the split parts, merges small ones, fills the result.
FractureResult assemble(const std::vector<SplitPart>& parts, const Source& src, const Placement& pl,
                        const FractureOptions& opt, const std::vector<int>& volume_ids, bool closed,
                        int impact_index) {
  FractureResult r;
  r.closed_target = closed;
  std::vector<Material> materials = src.mesh->materials;
  if (materials.empty()) materials.push_back(Material{});
  int interior = -1;
  for (size_t i = 0; i < materials.size(); ++i)
    if (materials[i].name == opt.interior_material) interior = static_cast<int>(i);
  if (interior < 0) {
    Material m;
    m.name = opt.interior_material;
    m.base_color = {0.85, 0.55, 0.35, 1.0};
    materials.push_back(m);
    interior = static_cast<int>(materials.size()) - 1;
  }
  // Each part into its pieces: independent, spread over the workers, kept in part order.
  std::vector<std::vector<Work>> per_part(parts.size());
  std::vector<size_t> cost(parts.size());
  for (size_t i = 0; i < parts.size(); ++i) cost[i] = parts[i].mesh.tris.size();
  parallel_for_costliest_first(cost, opt.threads, [&](size_t pi, unsigned) {
    const SplitPart& part = parts[pi];
    std::vector<uint32_t> all(part.mesh.tris.size());
    std::iota(all.begin(), all.end(), 0);
    Work whole = attribute(part, all, src, pl, materials, interior);
    std::vector<std::vector<uint32_t>> isl = islands(whole.geo);
    // Cavities (inward islands) belong to the island that contains them.
    std::vector<double> vols(isl.size(), 0);
    if (closed && isl.size() > 1) {
      const GeoMesh& g = whole.geo;
      for (size_t i = 0; i < isl.size(); ++i) {
        Vec3 o = g.points[g.tris[isl[i][0]][0]];
        for (uint32_t t : isl[i])
          vols[i] += dot(g.points[g.tris[t][0]] - o, cross(g.points[g.tris[t][1]] - o, g.points[g.tris[t][2]] - o)) / 6;
      }
      for (size_t i = 0; i < isl.size(); ++i) {
        if (vols[i] >= 0 || isl[i].empty()) continue;
        Vec3 p = whole.geo.points[whole.geo.tris[isl[i][0]][0]];
        int host = -1;
        for (size_t j = 0; j < isl.size(); ++j)
          if (vols[j] > 0 && !isl[j].empty() && inside_by_parity(whole.geo, isl[j], p + Vec3{1e-12, 0, 0}) &&
              (host < 0 || vols[j] < vols[host]))
            host = static_cast<int>(j);
        if (host >= 0) {
          isl[host].insert(isl[host].end(), isl[i].begin(), isl[i].end());
          isl[i].clear();
        }
      }
    }
    size_t nonempty = 0;
    for (const auto& one : isl) nonempty += !one.empty();
    for (auto& one : isl) {
      if (one.empty()) continue;
      Work w;
      if (nonempty == 1) {
        w = std::move(whole);
      } else {
        std::sort(one.begin(), one.end());
        std::vector<char> drop(whole.geo.tris.size(), 1);
        for (uint32_t t : one) drop[t] = 0;
        w = subset(whole, drop);
      }
      w.piece.source_volume = volume_ids[part.volume];
      w.piece.impact = impact_index;
      measure(w, closed, opt.density);
      per_part[pi].push_back(std::move(w));
    }
  });
  std::vector<Work> ws;
  for (auto& pp : per_part)
    for (Work& w : pp) ws.push_back(std::move(w));

  CapMatch cm = match_caps(ws);
  // Small pieces merge into the neighbour with the largest shared interface.
  if (opt.min_piece_volume > 0 && closed) {
    for (;;) {
      int small = -1;
      for (size_t i = 0; i < ws.size(); ++i)
        if (ws[i].piece.volume < opt.min_piece_volume && (small < 0 || ws[i].piece.volume < ws[small].piece.volume)) {
          bool has = false;
          for (int o : cm.other[i]) has = has || o >= 0;
          if (has) small = static_cast<int>(i);
        }
      if (small < 0) break;
      int best = -1;
      double ba = 0;
      for (const auto& [pr, a] : cm.area) {
        int o = pr.first == small ? pr.second : (pr.second == small ? pr.first : -1);
        if (o >= 0 && a > ba) ba = a, best = o;
      }
      if (best < 0) break;
      std::vector<char> da(ws[small].geo.tris.size(), 0), db(ws[best].geo.tris.size(), 0);
      for (size_t t = 0; t < da.size(); ++t) da[t] = cm.other[small][t] == best;
      for (size_t t = 0; t < db.size(); ++t) db[t] = cm.other[best][t] == small;
      Work merged = concat(subset(ws[best], db), subset(ws[small], da));
      measure(merged, closed, opt.density);
      if (!merged.piece.closed) {
        r.warnings.push_back("could not merge a small piece (volume " + std::to_string(ws[small].piece.volume) +
                             "): its interface does not match its neighbour's; kept apart");
        // Never try this pair again: forget their interface.
        for (size_t t = 0; t < da.size(); ++t)
          if (da[t]) cm.other[small][t] = -1;
        for (size_t t = 0; t < db.size(); ++t)
          if (db[t]) cm.other[best][t] = -1;
        cm.area.erase({std::min(small, best), std::max(small, best)});
        continue;
      }
      // The merged solid's interior interface is gone: those caps no longer count.
      ws[best] = std::move(merged);
      ws.erase(ws.begin() + small);
      cm = match_caps(ws);
    }
  }

  for (size_t i = 0; i < ws.size(); ++i) {
    Piece& p = ws[i].piece;
    p.id = static_cast<int>(i);
    p.velocity = piece_velocity(p, pl);
    r.stats.output_triangles += p.mesh.triangles.size();
    r.pieces.push_back(std::move(p));
  }
  for (const auto& [pr, a] : cm.area) r.adjacency.push_back({pr.first, pr.second, a});
  return r;
}

}  // namespace crackkit::fracture_detail

namespace crackkit {

Vec3 piece_velocity(const Piece& p, const Placement& pl) {
  if (p.source_volume < 0) return {};
  Vec3 d = p.centroid - pl.origin;
  double r = length(d);
  Vec3 dir = r > 0 ? d / r : pl.direction;
  return dir * (pl.force * pl.scale_xy * std::exp(-r / pl.scale_xy));
}

}  // namespace crackkit
