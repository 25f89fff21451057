// Repair on read (crackkit/repair.hpp). Each step works on the mesh welded by
// its exact positions (attribute seams stay split in the Mesh itself) and is
// only a fix where it finds something to fix, so a clean mesh passes through
// untouched.
#include "crackkit/repair.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <unordered_map>

#include "crackkit/manifold.hpp"
#include "repair_detail.hpp"

namespace crackkit {

namespace {

using Tri = std::array<uint32_t, 3>;

uint64_t edge_key(uint32_t a, uint32_t b) { return (static_cast<uint64_t>(std::min(a, b)) << 32) | std::max(a, b); }

// "1 triangle", "2 triangles".
std::string count_of(size_t n, const std::string& one, const std::string& many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

// Moeller-Trumbore: whether the ray o + s d (s > 0) crosses triangle abc, and
// whether it passes too near the triangle's border to count reliably.
bool ray_crosses(Vec3 o, Vec3 d, Vec3 a, Vec3 b, Vec3 c, bool& unclear) {
  Vec3 e1 = b - a, e2 = c - a, p = cross(d, e2);
  double det = dot(e1, p);
  if (std::abs(det) < 1e-300) return false;
  double inv = 1 / det;
  Vec3 t = o - a;
  double u = dot(t, p) * inv;
  Vec3 q = cross(t, e1);
  double v = dot(d, q) * inv, s = dot(e2, q) * inv;
  if (u < -1e-9 || v < -1e-9 || u + v > 1 + 1e-9 || s <= 0) return false;
  if (u < 1e-9 || v < 1e-9 || u + v > 1 - 1e-9) unclear = true;
  return true;
}

}  // namespace

Json RepairReport::to_json() const {
  Json a = Json::array();
  for (const RepairFix& f : fixes) a.push_back(Json{{"kind", f.kind}, {"count", f.count}, {"what", f.what}});
  return a;
}

namespace {

// Whether a welded mesh needs nothing: a closed, consistently oriented
// 2-manifold without collapsed or repeated triangles, in one piece, facing
// outward. Linear time (edge_use), the common case's only cost.
bool clean_solid(const std::vector<Vec3>& gpos, const std::vector<Tri>& tris) {
  // Duplicates need no pass: a repeated triangle repeats its directed edges,
  // and a pair facing each other is a component of its own.
  EdgeUse e = edge_use(gpos.size(), tris, false);
  if (e.collapsed || e.extra_directed || e.overused_edges || e.duplicate_triangles || e.boundary_edges) return false;
  for (const Tri& t : tris)
    if (repair_detail::zero_area(gpos[t[0]], gpos[t[1]], gpos[t[2]])) return false;
  std::vector<uint32_t> parent(gpos.size());
  for (uint32_t v = 0; v < parent.size(); ++v) parent[v] = v;
  auto find = [&](uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (const Tri& t : tris)
    for (int k = 1; k < 3; ++k) {
      uint32_t a = find(t[0]), b = find(t[k]);
      if (a != b) parent[std::max(a, b)] = std::min(a, b);
    }
  const uint32_t root = find(tris[0][0]);
  double v = 0;
  const Vec3 o = gpos[tris[0][0]];
  for (const Tri& t : tris) {
    if (find(t[0]) != root) return false;  // several components: nesting decides their sides
    v += dot(gpos[t[0]] - o, cross(gpos[t[1]] - o, gpos[t[2]] - o));
  }
  return v > 0;
}

}  // namespace

namespace {
void apply(Mesh& m, const std::vector<char>& keep, const std::vector<char>& flip, Mesh& mesh);
}  // namespace

void repair_mesh(Mesh& mesh, const RepairOptions& opt, RepairReport& report) {
  report.fixes.clear();
  if (mesh.triangles.empty()) return;
  std::vector<uint32_t> gid;
  std::vector<Vec3> gpos;
  weld_by_position(mesh.positions, gid, gpos);
  {
    std::vector<Tri> tris(mesh.triangles.size());
    for (size_t t = 0; t < tris.size(); ++t)
      tris[t] = {gid[mesh.triangles[t][0]], gid[mesh.triangles[t][1]], gid[mesh.triangles[t][2]]};
    if (clean_solid(gpos, tris)) return;
  }
  auto fix = [&](const char* kind, size_t count, std::string what) {
    if (count > 0) report.fixes.push_back({kind, count, std::move(what)});
  };
  Mesh m = mesh;
  const size_t nt = m.triangles.size();
  auto geo = [&](size_t t) { return Tri{gid[m.triangles[t][0]], gid[m.triangles[t][1]], gid[m.triangles[t][2]]}; };

  // 1. Seams: border vertices within the tolerance of an earlier one.
  if (opt.weld_tolerance > 0 && !gpos.empty()) {
    // Each distinct triangle once: a repeated one (dropped below) must not
    // hide the border it lies on.
    std::vector<Tri> distinct(nt);
    for (size_t t = 0; t < nt; ++t) {
      distinct[t] = geo(t);
      std::sort(distinct[t].begin(), distinct[t].end());
    }
    std::sort(distinct.begin(), distinct.end());
    distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
    std::vector<uint64_t> edges;
    edges.reserve(3 * distinct.size());
    for (const Tri& g : distinct)
      for (int k = 0; k < 3; ++k)
        if (g[k] != g[(k + 1) % 3]) edges.push_back(edge_key(g[k], g[(k + 1) % 3]));
    std::sort(edges.begin(), edges.end());
    std::vector<uint32_t> border;
    for (size_t i = 0; i < edges.size();) {
      size_t j = i;
      while (j < edges.size() && edges[j] == edges[i]) ++j;
      if (j - i == 1) border.push_back(static_cast<uint32_t>(edges[i] >> 32)), border.push_back(static_cast<uint32_t>(edges[i]));
      i = j;
    }
    std::sort(border.begin(), border.end());
    border.erase(std::unique(border.begin(), border.end()), border.end());
    Vec3 lo = gpos[0], hi = gpos[0];
    for (const Vec3& p : gpos)
      for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], p[k]), hi[k] = std::max(hi[k], p[k]);
    const double tol = opt.weld_tolerance * length(hi - lo);
    if (!border.empty() && tol > 0 && std::isfinite(tol)) {
      // Representatives in a grid of cells `tol` wide: a vertex looks in the 27 around it.
      auto cell = [&](Vec3 p) {
        return std::array<int64_t, 3>{static_cast<int64_t>(std::floor((p.x - lo.x) / tol)),
                                      static_cast<int64_t>(std::floor((p.y - lo.y) / tol)),
                                      static_cast<int64_t>(std::floor((p.z - lo.z) / tol))};
      };
      auto hash = [](std::array<int64_t, 3> c) {
        return static_cast<uint64_t>(c[0]) * 0x9E3779B97F4A7C15ULL ^ static_cast<uint64_t>(c[1]) * 0xC2B2AE3D27D4EB4FULL ^
               static_cast<uint64_t>(c[2]) * 0x165667B19E3779F9ULL;
      };
      std::unordered_map<uint64_t, std::vector<uint32_t>> reps;
      std::vector<uint32_t> to(gpos.size(), UINT32_MAX);
      size_t welded = 0;
      for (uint32_t b : border) {
        const Vec3 p = gpos[b];
        const auto c = cell(p);
        uint32_t best = UINT32_MAX;
        double bd = tol;
        for (int64_t dx = -1; dx <= 1; ++dx)
          for (int64_t dy = -1; dy <= 1; ++dy)
            for (int64_t dz = -1; dz <= 1; ++dz) {
              auto it = reps.find(hash({c[0] + dx, c[1] + dy, c[2] + dz}));
              if (it == reps.end()) continue;
              for (uint32_t r : it->second) {
                double d = length(gpos[r] - p);
                if (d <= tol && (best == UINT32_MAX || d < bd || (d == bd && r < best))) bd = d, best = r;
              }
            }
        if (best != UINT32_MAX) {
          to[b] = best;
          ++welded;
        } else {
          reps[hash(c)].push_back(b);
        }
      }
      if (welded > 0) {
        for (size_t v = 0; v < m.positions.size(); ++v)
          if (to[gid[v]] != UINT32_MAX) {
            gid[v] = to[gid[v]];
            m.positions[v] = gpos[gid[v]];
          }
        fix("weld_near", welded,
            "welded " + count_of(welded, "border vertex", "border vertices") + " to another within " + fmt("%.3g", tol) + " (" +
                fmt("%g", opt.weld_tolerance) + " of the bounding box's diagonal)");
      }
    }
  }

  // 2. Collapsed and repeated triangles.
  std::vector<char> keep(nt, 1);
  size_t collapsed = 0, duplicate = 0, double_sided = 0;
  {
    struct Key {
      Tri sorted;
      bool even;  // the winding is an even permutation of the sorted corners
      uint32_t t;
    };
    std::vector<Key> keys;
    keys.reserve(nt);
    for (size_t t = 0; t < nt; ++t) {
      Tri g = geo(t);
      if (g[0] == g[1] || g[1] == g[2] || g[0] == g[2]) {
        keep[t] = 0;
        ++collapsed;
        continue;
      }
      Tri s = g;
      std::sort(s.begin(), s.end());
      bool even = (g[0] == s[0] && g[1] == s[1]) || (g[0] == s[1] && g[1] == s[2]) || (g[0] == s[2] && g[1] == s[0]);
      keys.push_back({s, even, static_cast<uint32_t>(t)});
    }
    std::sort(keys.begin(), keys.end(),
              [](const Key& a, const Key& b) { return a.sorted != b.sorted ? a.sorted < b.sorted : a.t < b.t; });
    for (size_t i = 0; i < keys.size();) {
      size_t j = i;
      while (j < keys.size() && keys[j].sorted == keys[i].sorted) ++j;
      if (j - i > 1) {
        int first_even = -1, first_odd = -1;
        for (size_t k = i; k < j; ++k) {
          int& first = keys[k].even ? first_even : first_odd;
          if (first < 0) {
            first = static_cast<int>(keys[k].t);
          } else {
            keep[keys[k].t] = 0;
            ++duplicate;
          }
        }
        if (first_even >= 0 && first_odd >= 0) {
          keep[static_cast<size_t>(first_even)] = keep[static_cast<size_t>(first_odd)] = 0;
          ++double_sided;
        }
      }
      i = j;
    }
  }
  fix("collapsed", collapsed, "dropped " + count_of(collapsed, "triangle", "triangles") + " with a corner twice");
  fix("duplicate", duplicate, "dropped " + count_of(duplicate, "repeated triangle", "repeated triangles"));
  fix("double_sided", double_sided,
      "dropped " + count_of(double_sided, "pair", "pairs") + " of triangles facing each other (double-sided or shared faces)");

  // 3. Consistent orientation per component, across edges two triangles share.
  struct Half {
    uint64_t key;
    uint32_t t;
    bool forward;  // the triangle runs the edge from its lower corner to its higher
  };
  std::vector<Half> half;
  half.reserve(3 * nt);
  for (size_t t = 0; t < nt; ++t) {
    if (!keep[t]) continue;
    Tri g = geo(t);
    for (int k = 0; k < 3; ++k)
      half.push_back({edge_key(g[k], g[(k + 1) % 3]), static_cast<uint32_t>(t), g[k] < g[(k + 1) % 3]});
  }
  std::sort(half.begin(), half.end(), [](const Half& a, const Half& b) { return a.key != b.key ? a.key < b.key : a.t < b.t; });
  // Per triangle edge, the other triangle of a two-triangle edge (and whether
  // the two run it the same way), else none; and whether the triangle's
  // component is closed.
  std::vector<std::array<int64_t, 3>> across(nt, {-1, -1, -1});
  std::vector<std::array<bool, 3>> same_way(nt);
  std::vector<char> open_edge(nt, 0);
  {
    auto slot = [&](uint32_t t, uint64_t key) {
      Tri g = geo(t);
      for (int k = 0; k < 3; ++k)
        if (edge_key(g[k], g[(k + 1) % 3]) == key) return k;
      return 0;
    };
    for (size_t i = 0; i < half.size();) {
      size_t j = i;
      while (j < half.size() && half[j].key == half[i].key) ++j;
      if (j - i == 2) {
        const Half &a = half[i], &b = half[i + 1];
        int ka = slot(a.t, a.key), kb = slot(b.t, b.key);
        across[a.t][ka] = b.t, across[b.t][kb] = a.t;
        same_way[a.t][ka] = same_way[b.t][kb] = a.forward == b.forward;
      } else {
        for (size_t k = i; k < j; ++k) open_edge[half[k].t] = 1;
      }
      i = j;
    }
  }
  std::vector<int> comp(nt, -1);
  std::vector<char> flip(nt, 0);
  std::vector<std::vector<uint32_t>> members;
  std::vector<char> comp_closed;  // every edge held by two triangles, oriented consistently
  size_t conflicts = 0;
  for (size_t t0 = 0; t0 < nt; ++t0) {
    if (!keep[t0] || comp[t0] >= 0) continue;
    const int c = static_cast<int>(members.size());
    members.emplace_back(1, static_cast<uint32_t>(t0));
    comp_closed.push_back(1);
    comp[t0] = c;
    for (size_t qi = 0; qi < members[c].size(); ++qi) {
      const uint32_t f = members[c][qi];
      if (open_edge[f]) comp_closed[c] = 0;
      for (int k = 0; k < 3; ++k) {
        if (across[f][k] < 0) continue;
        const uint32_t g = static_cast<uint32_t>(across[f][k]);
        // Consistent: the two run the edge opposite ways once both flips are applied.
        const bool g_flip = same_way[f][k] != static_cast<bool>(flip[f]);
        if (comp[g] < 0) {
          comp[g] = c;
          flip[g] = g_flip;
          members[c].push_back(g);
        } else if (static_cast<bool>(flip[g]) != g_flip) {
          ++conflicts;
          comp_closed[c] = 0;
        }
      }
    }
  }
  conflicts /= 2;  // each disagreement is met from both sides
  // The component's majority keeps its winding (step 4 may still turn it all).
  for (const auto& tris : members) {
    size_t n = 0;
    for (uint32_t t : tris) n += flip[t];
    if (2 * n > tris.size())
      for (uint32_t t : tris) flip[t] = !flip[t];
  }
  size_t flipped = 0;
  for (size_t t = 0; t < nt; ++t) flipped += flip[t];
  fix("orient", flipped, "flipped " + count_of(flipped, "triangle", "triangles") + " to agree with their neighbours");
  fix("not_orientable", conflicts,
      count_of(conflicts, "edge", "edges") + " where a component cannot be oriented consistently (left as it is)");

  // 4. Closed components outward, or inward inside an odd number of others (cavities).
  auto signed_volume6 = [&](int c) {
    double v = 0;
    const Vec3 o = gpos[geo(members[c][0])[0]];
    for (uint32_t t : members[c]) {
      Tri g = geo(t);
      if (flip[t]) std::swap(g[1], g[2]);
      v += dot(gpos[g[0]] - o, cross(gpos[g[1]] - o, gpos[g[2]] - o));
    }
    return v;
  };
  std::vector<int> closed;
  for (size_t c = 0; c < members.size(); ++c)
    if (comp_closed[c]) closed.push_back(static_cast<int>(c));
  std::vector<std::array<Vec3, 2>> box(members.size());
  for (int c : closed) {
    Vec3 lo = gpos[geo(members[c][0])[0]], hi = lo;
    for (uint32_t t : members[c])
      for (uint32_t v : geo(t))
        for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], gpos[v][k]), hi[k] = std::max(hi[k], gpos[v][k]);
    box[c] = {lo, hi};
  }
  // Whether point p is inside closed component c, by ray parity (a ray too
  // near an edge is replaced by another).
  static const Vec3 kDirs[3] = {{0.5773502691896258, 0.5773719, 0.5772986},
                                {-0.2672612419124244, 0.8017837257372732, 0.5345224838248488},
                                {0.7071067811865476, -0.0001234, -0.7071067811865475}};
  auto inside = [&](Vec3 p, int c) {
    for (int k = 0; k < 3; ++k)
      if (p[k] < box[c][0][k] || p[k] > box[c][1][k]) return false;
    for (const Vec3& d : kDirs) {
      bool unclear = false;
      int hits = 0;
      for (uint32_t t : members[c]) {
        Tri g = geo(t);
        hits += ray_crosses(p, d, gpos[g[0]], gpos[g[1]], gpos[g[2]], unclear);
        if (unclear) break;
      }
      if (!unclear) return hits % 2 == 1;
    }
    return false;
  };
  // Component c lies inside o when its box does and so do its extreme
  // vertices along each axis and a point of its first triangle: a component
  // that intersects o (a character's arm pushed into its torso) has some of
  // them outside and is no cavity; it stays outward for the resolution of
  // the self-intersections (fracture).
  auto nested = [&](int c, int o) {
    for (int k = 0; k < 3; ++k)
      if (box[c][0][k] < box[o][0][k] || box[c][1][k] > box[o][1][k]) return false;
    std::array<Vec3, 7> probe;
    std::array<bool, 6> found{};
    for (uint32_t t : members[c])
      for (uint32_t v : geo(t))
        for (int k = 0; k < 3; ++k) {
          if (!found[2 * k] || gpos[v][k] < probe[2 * k][k]) probe[2 * k] = gpos[v], found[2 * k] = true;
          if (!found[2 * k + 1] || gpos[v][k] > probe[2 * k + 1][k]) probe[2 * k + 1] = gpos[v], found[2 * k + 1] = true;
        }
    const Tri g = geo(members[c][0]);
    probe[6] = (gpos[g[0]] + gpos[g[1]] + gpos[g[2]]) / 3;
    for (const Vec3& p : probe)
      if (!inside(p, o)) return false;
    return true;
  };
  size_t outward = 0, cavities = 0;
  for (int c : closed) {
    int depth = 0;
    for (int o : closed)
      if (o != c && nested(c, o)) ++depth;
    const double v = signed_volume6(c);
    const bool want_positive = depth % 2 == 0;
    if (v != 0 && (v > 0) != want_positive) {
      for (uint32_t t : members[c]) flip[t] = !flip[t];
      ++(want_positive ? outward : cavities);
    }
  }
  fix("outward", outward, "turned " + count_of(outward, "closed component", "closed components") + " outward (facing inwards)");
  fix("cavity", cavities,
      "turned " + count_of(cavities, "closed component", "closed components") + " inside another inward (a cavity)");

  if (report.changed()) apply(m, keep, flip, mesh);
  // 5. Zero-area triangles with three distinct corners (needles, caps): on
  // the mesh as repaired so far (mesh_repair_caps.cpp).
  size_t left = 0;
  const size_t caps = repair_detail::repair_zero_area(mesh, left);
  fix("zero_area", caps,
      "flipped away " + count_of(caps, "zero-area triangle", "zero-area triangles") +
          " with three distinct corners on a line (its long edge flipped: the neighbour split at its middle corner)");
  fix("zero_area_kept", left,
      count_of(left, "zero-area triangle", "zero-area triangles") +
          " with three distinct corners kept (no edge flip keeps the surface a 2-manifold)");
}

namespace {

// Applies the flips (a corner whose normal disagrees with the new winding
// gets its own vertex, normal negated) and drops of repair_mesh's steps 2-4
// to m, into mesh; unused vertices go.
void apply(Mesh& m, const std::vector<char>& keep, const std::vector<char>& flip, Mesh& mesh) {
  const size_t nt = m.triangles.size();
  std::vector<uint32_t> negated(m.positions.size(), UINT32_MAX);
  Mesh out;
  out.materials = m.materials;
  std::vector<Tri> tris;
  std::vector<int> mats;
  for (size_t t = 0; t < nt; ++t) {
    if (!keep[t]) continue;
    Tri tr = m.triangles[t];
    if (flip[t]) {
      std::swap(tr[1], tr[2]);
      if (m.has_normals()) {
        Vec3 n = cross(m.positions[tr[1]] - m.positions[tr[0]], m.positions[tr[2]] - m.positions[tr[0]]);
        for (uint32_t& v : tr) {
          if (dot(m.normals[v], n) >= 0) continue;
          if (negated[v] == UINT32_MAX) {
            negated[v] = static_cast<uint32_t>(m.positions.size());
            m.positions.push_back(m.positions[v]);
            m.normals.push_back(-m.normals[v]);
            if (m.has_uvs()) m.uvs.push_back(m.uvs[v]);
          }
          v = negated[v];
        }
      }
    }
    tris.push_back(tr);
    if (!m.tri_material.empty()) mats.push_back(m.tri_material[t]);
  }
  std::vector<uint32_t> remap(m.positions.size(), UINT32_MAX);
  for (Tri& tr : tris)
    for (uint32_t& v : tr) {
      if (remap[v] == UINT32_MAX) {
        remap[v] = static_cast<uint32_t>(out.positions.size());
        out.positions.push_back(m.positions[v]);
        if (m.has_normals()) out.normals.push_back(m.normals[v]);
        if (m.has_uvs()) out.uvs.push_back(m.uvs[v]);
      }
      v = remap[v];
    }
  out.triangles = std::move(tris);
  out.tri_material = std::move(mats);
  mesh = std::move(out);
}

}  // namespace

}  // namespace crackkit
