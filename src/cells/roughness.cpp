// Rough crack walls (crackkit/roughness.hpp, docs/crackmesh.md "Roughness").
//
// Why over the lofted pattern and not over the chains: the relief varies
// with depth as much as along a chain, and a wall of straight walls has
// only two levels, so it cannot be made from the layers' chains (which are
// polylines in the plane). Over the lofted mesh it needs nothing but the
// triangles and which volumes use them; whichever way the loft was made
// (through all layers, some, or straight), the same code applies, and the
// lofting's own invariant (a shared wall is the same triangles in both
// volumes) is what keeps the tiling exact: a split edge and a moved vertex
// are one edge and one vertex for both neighbours.
#include "crackkit/roughness.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <queue>
#include <unordered_map>

#include "crackkit/cells.hpp"
#include "crackkit/crackmesh.hpp"
#include "crackkit/error.hpp"
#include "crackkit/geometry.hpp"
#include "crackkit/rng.hpp"

namespace crackkit {

namespace {

// Perlin's improved gradient noise (Perlin, "Improving Noise", SIGGRAPH
// 2002): a seeded permutation instead of the fixed table. Values in about
// [-1, 1], zero at integer lattice points, smooth (C2) in between.
class GradientNoise {
 public:
  explicit GradientNoise(uint64_t seed) {
    Pcg32 rng(seed, 0x726f756768ULL);
    for (int i = 0; i < 256; ++i) p_[i] = i;
    for (int i = 255; i > 0; --i) std::swap(p_[i], p_[rng.below(static_cast<uint32_t>(i + 1))]);
    for (int i = 0; i < 256; ++i) p_[256 + i] = p_[i];
  }
  double operator()(Vec3 q) const {
    const double fx = std::floor(q.x), fy = std::floor(q.y), fz = std::floor(q.z);
    const int X = static_cast<int>(static_cast<long long>(fx) & 255), Y = static_cast<int>(static_cast<long long>(fy) & 255),
              Z = static_cast<int>(static_cast<long long>(fz) & 255);
    const double x = q.x - fx, y = q.y - fy, z = q.z - fz;
    const double u = fade(x), v = fade(y), w = fade(z);
    const int A = p_[X] + Y, AA = p_[A] + Z, AB = p_[A + 1] + Z, B = p_[X + 1] + Y, BA = p_[B] + Z, BB = p_[B + 1] + Z;
    return lerp(w,
                lerp(v, lerp(u, grad(p_[AA], x, y, z), grad(p_[BA], x - 1, y, z)),
                     lerp(u, grad(p_[AB], x, y - 1, z), grad(p_[BB], x - 1, y - 1, z))),
                lerp(v, lerp(u, grad(p_[AA + 1], x, y, z - 1), grad(p_[BA + 1], x - 1, y, z - 1)),
                     lerp(u, grad(p_[AB + 1], x, y - 1, z - 1), grad(p_[BB + 1], x - 1, y - 1, z - 1))));
  }

 private:
  static double fade(double t) { return t * t * t * (t * (t * 6 - 15) + 10); }
  static double lerp(double t, double a, double b) { return a + t * (b - a); }
  static double grad(int hash, double x, double y, double z) {
    const int h = hash & 15;
    const double u = h < 8 ? x : y, v = h < 4 ? y : (h == 12 || h == 14 ? x : z);
    return ((h & 1) ? -u : u) + ((h & 2) ? -v : v);
  }
  int p_[512];
};

uint64_t edge_key(uint32_t a, uint32_t b) {
  if (a > b) std::swap(a, b);
  return (static_cast<uint64_t>(a) << 32) | b;
}

// A triangle of the pattern counted once (sorted corners), with the volumes
// using it: vol[0] uses it as `v`, vol[1] (if any) the other way round.
struct Face {
  std::array<uint32_t, 3> v;
  int vol[2] = {-1, -1};
  bool cap = false;
  bool shared() const { return vol[1] >= 0 && !cap; }
};

}  // namespace

LoftedPattern roughen_walls(const LoftedPattern& lp, const Roughness& r, size_t wall_budget, RoughnessStats* stats) {
  if (!(r.amplitude >= 0) || !std::isfinite(r.amplitude))
    fail_usage("the roughness amplitude must be a finite number >= 0 (pattern units)");
  if (!(r.scale > 0) || !std::isfinite(r.scale))
    fail_usage("the roughness scale must be a finite number > 0 (pattern units)");
  RoughnessStats local;
  RoughnessStats& S = stats ? *stats : local;
  S = {};
  if (r.amplitude == 0 || lp.volumes.empty() || lp.level_z.size() < 2) return lp;
  const double ztop = lp.level_z.front(), zbot = lp.level_z.back();
  std::vector<Vec3> P = lp.vertices;

  // Every triangle once, with its users.
  std::vector<Face> faces;
  std::vector<uint32_t> face_of(lp.triangles.size());
  {
    std::map<std::array<uint32_t, 3>, uint32_t> at;
    for (size_t vi = 0; vi < lp.volumes.size(); ++vi) {
      const auto& vol = lp.volumes[vi];
      for (size_t t = vol.first; t < vol.first + vol.count; ++t) {
        const auto& tr = lp.triangles[t];
        std::array<uint32_t, 3> key = tr;
        std::sort(key.begin(), key.end());
        auto [it, fresh] = at.try_emplace(key, static_cast<uint32_t>(faces.size()));
        if (fresh) {
          Face f;
          f.v = tr;
          f.vol[0] = static_cast<int>(vi);
          f.cap = P[tr[0]].z == P[tr[1]].z && P[tr[1]].z == P[tr[2]].z;
          faces.push_back(f);
        } else if (faces[it->second].vol[1] < 0) {
          faces[it->second].vol[1] = static_cast<int>(vi);
        }
        face_of[t] = it->second;
      }
    }
  }
  auto same_pair = [&](const Face& a, const Face& b) { return a.vol[0] == b.vol[0] && a.vol[1] == b.vol[1]; };

  // Refinement: longest-edge bisection (Rivara 1984) of the shared walls,
  // the longest of their edges first, globally: when an edge comes up every
  // longer one is split already, so it is the longest edge of each shared
  // wall triangle it borders and those keep their shape (angles at least
  // half the smallest they had). Every triangle on the edge is bisected (a junction
  // edge has 3 or more; a cap triangle on a cap-level edge is halved in its
  // plane), so the mesh stays conforming and each volume closed; the new
  // vertex is one vertex for all of them. Triangles are kept as vol[0]
  // orients them.
  std::vector<std::array<uint32_t, 3>> tri;  // current triangles, each a part of one face
  std::vector<uint32_t> origin;              // their face
  std::vector<std::vector<uint32_t>> subs(faces.size());
  std::unordered_map<uint64_t, std::vector<uint32_t>> on_edge;  // edge -> triangles on it
  for (uint32_t f = 0; f < faces.size(); ++f) {
    const uint32_t t = static_cast<uint32_t>(tri.size());
    subs[f] = {t};
    tri.push_back(faces[f].v);
    origin.push_back(f);
    for (int k = 0; k < 3; ++k) on_edge[edge_key(faces[f].v[k], faces[f].v[(k + 1) % 3])].push_back(t);
  }
  // Wall triangles as the budget counts them: each once (what a cut meets).
  auto weight = [&](uint32_t t) { return faces[origin[t]].cap ? 0 : 1; };
  struct Cand {
    double len;
    uint32_t a, b;
    bool operator<(const Cand& o) const { return len != o.len ? len < o.len : std::tie(a, b) > std::tie(o.a, o.b); }
  };
  std::priority_queue<Cand> pq;
  auto push = [&](uint32_t a, uint32_t b) {
    if (a > b) std::swap(a, b);
    pq.push({length(P[a] - P[b]), a, b});
  };
  // Only edges of shared walls are split (the relief is only there); a
  // triangle on the uncracked rest or a cap that holds such an edge is halved
  // with it, in its plane.
  auto on_shared = [&](const std::vector<uint32_t>& ts) {
    return std::any_of(ts.begin(), ts.end(), [&](uint32_t t) { return faces[origin[t]].shared(); });
  };
  for (const auto& [e, ts] : on_edge)
    if (on_shared(ts))
      push(static_cast<uint32_t>(e >> 32), static_cast<uint32_t>(e & 0xffffffffu));
  size_t walls_now = lp.unique_wall_triangles, added_walls = 0;
  const double min_len = 0.5 * r.scale;
  while (!pq.empty()) {
    const Cand c = pq.top();
    pq.pop();
    if (c.len < min_len) break;
    auto it = on_edge.find(edge_key(c.a, c.b));
    if (it == on_edge.end()) continue;  // split already
    const std::vector<uint32_t> ts = std::move(it->second);
    size_t cost = 0;
    for (uint32_t t : ts) cost += weight(t);
    if (wall_budget > 0 && walls_now + cost > wall_budget) break;
    on_edge.erase(it);
    const uint32_t m = static_cast<uint32_t>(P.size());
    P.push_back((P[c.a] + P[c.b]) * 0.5);
    for (uint32_t t : ts) {
      std::array<uint32_t, 3> T = tri[t];
      int k = 0;
      while (!((T[k] == c.a && T[(k + 1) % 3] == c.b) || (T[k] == c.b && T[(k + 1) % 3] == c.a))) ++k;
      const uint32_t x = T[k], y = T[(k + 1) % 3], p = T[(k + 2) % 3];
      const uint32_t t2 = static_cast<uint32_t>(tri.size());
      tri[t] = {x, m, p};
      tri.push_back({m, y, p});
      origin.push_back(origin[t]);
      auto& list = subs[origin[t]];
      list.insert(std::find(list.begin(), list.end(), t) + 1, t2);
      for (uint32_t& u : on_edge[edge_key(y, p)])
        if (u == t) u = t2;
      on_edge[edge_key(x, m)].push_back(t);
      on_edge[edge_key(m, y)].push_back(t2);
      on_edge[edge_key(m, p)] = {t, t2};
      if (faces[origin[t]].shared()) push(m, p);
      if (weight(t) > 0) ++added_walls;
    }
    push(c.a, m), push(m, c.b);
    walls_now += cost;
    ++S.splits;
  }

  // Which vertices may move: inside one shared wall (every triangle around
  // it part of a face the same two volumes share), off the cap planes.
  const size_t nv = P.size();
  std::vector<int> wall_of(nv, -1);  // a face of the wall it lies inside; -2: fixed
  std::vector<Vec3> normal(nv);      // area-weighted, as vol[0] orients the wall
  for (uint32_t t = 0; t < tri.size(); ++t) {
    const Face& f = faces[origin[t]];
    const auto& T = tri[t];
    const Vec3 n = cross(P[T[1]] - P[T[0]], P[T[2]] - P[T[0]]);
    for (uint32_t v : T) {
      normal[v] += n;
      if (!f.shared()) wall_of[v] = -2;
      else if (wall_of[v] == -1) wall_of[v] = static_cast<int>(origin[t]);
      else if (wall_of[v] >= 0 && !same_pair(faces[wall_of[v]], f)) wall_of[v] = -2;
    }
  }
  // The walls of each volume (not caps: the relief is horizontal), with their face.
  struct Wall {
    std::array<Vec3, 3> p;
    uint32_t face;
  };
  std::vector<std::vector<Wall>> walls(lp.volumes.size());
  for (uint32_t t = 0; t < tri.size(); ++t) {
    const Face& f = faces[origin[t]];
    if (f.cap) continue;
    for (int vol : f.vol)
      if (vol >= 0) walls[vol].push_back({{P[tri[t][0]], P[tri[t][1]], P[tri[t][2]]}, origin[t]});
  }
  const GradientNoise noise(r.seed);
  std::vector<Vec3> offset(nv);  // the full relief of each moving vertex
  std::vector<uint32_t> moving;
  for (uint32_t v = 0; v < nv; ++v) {
    if (wall_of[v] < 0 || P[v].z == ztop || P[v].z == zbot) continue;
    Vec3 n{normal[v].x, normal[v].y, 0};
    const double nl = length(n);
    if (!(nl > 1e-9 * length(normal[v]))) continue;
    n = n / nl;
    const Vec3 q = P[v] / r.scale;
    const double h = (noise(q) + 0.5 * noise(q * 2.0 + Vec3{17.1, 5.3, 11.7})) / 1.5 * r.amplitude;
    // Bounded by a third of the distance to the other walls of both volumes.
    const Face& f = faces[wall_of[v]];
    double dist = 1e300;
    for (int vol : f.vol)
      for (const Wall& w : walls[vol])
        if (!same_pair(faces[w.face], f))
          dist = std::min(dist, length(closest_on_triangle(P[v], w.p[0], w.p[1], w.p[2]) - P[v]));
    const double d = std::clamp(h, -dist / 3, dist / 3);
    if (d == 0) continue;
    offset[v] = n * d;
    moving.push_back(v);
  }

  // The pattern with its walls refined, each volume's triangles in place of
  // the face they refine (its own orientation).
  LoftedPattern out = lp;
  out.vertices = P;
  out.triangles.clear();
  out.wall_triangles = 0;
  out.unique_wall_triangles = lp.unique_wall_triangles + added_walls;
  out.cap_triangles = 0;
  for (size_t vi = 0; vi < out.volumes.size(); ++vi) {
    auto& vol = out.volumes[vi];
    const size_t first = out.triangles.size();
    for (size_t t = lp.volumes[vi].first; t < lp.volumes[vi].first + lp.volumes[vi].count; ++t) {
      const Face& f = faces[face_of[t]];
      for (uint32_t s : subs[face_of[t]]) {
        const auto& T = tri[s];
        out.triangles.push_back(f.vol[0] == static_cast<int>(vi) ? T : std::array<uint32_t, 3>{T[0], T[2], T[1]});
        ++(f.cap ? out.cap_triangles : out.wall_triangles);
      }
    }
    vol.first = first;
    vol.count = out.triangles.size() - first;
  }

  // Relief, then the volumes that cross themselves get less of it.
  std::vector<double> factor(nv, 1.0);
  std::vector<std::vector<uint32_t>> vol_moving(out.volumes.size());
  {
    std::vector<char> is_moving(nv, 0);
    for (uint32_t v : moving) is_moving[v] = 1;
    for (size_t vi = 0; vi < out.volumes.size(); ++vi) {
      const auto& vol = out.volumes[vi];
      for (size_t t = vol.first; t < vol.first + vol.count; ++t)
        for (uint32_t v : out.triangles[t])
          if (is_moving[v]) vol_moving[vi].push_back(v);
      std::sort(vol_moving[vi].begin(), vol_moving[vi].end());
      vol_moving[vi].erase(std::unique(vol_moving[vi].begin(), vol_moving[vi].end()), vol_moving[vi].end());
    }
  }
  auto place = [&](uint32_t v) { out.vertices[v] = P[v] + offset[v] * factor[v]; };
  for (uint32_t v : moving) place(v);
  std::vector<char> check(out.volumes.size(), 0), reduced(out.volumes.size(), 0);
  for (size_t vi = 0; vi < out.volumes.size(); ++vi) check[vi] = !vol_moving[vi].empty();
  constexpr int kHalvings = 6;
  for (int round = 0; round <= kHalvings; ++round) {
    std::vector<size_t> crossing;
    for (size_t vi = 0; vi < out.volumes.size(); ++vi)
      if (check[vi] && cells::volume_self_intersects(out.vertices, out.triangles, out.volumes[vi].first,
                                                     out.volumes[vi].count))
        crossing.push_back(vi);
    if (crossing.empty()) break;
    std::fill(check.begin(), check.end(), 0);
    std::vector<char> touched(nv, 0);
    for (size_t vi : crossing) {
      reduced[vi] = 1;
      for (uint32_t v : vol_moving[vi]) {
        if (touched[v]) continue;
        touched[v] = 1;
        factor[v] = round < kHalvings ? factor[v] * 0.5 : 0.0;
        place(v);
      }
    }
    if (round == kHalvings) break;  // no relief left there: the walls as lofted
    for (size_t vi = 0; vi < out.volumes.size(); ++vi)
      for (uint32_t v : vol_moving[vi])
        if (touched[v]) check[vi] = 1;
  }
  for (size_t vi = 0; vi < out.volumes.size(); ++vi) {
    S.reduced_volumes += reduced[vi];
    measure_volume(out, out.volumes[vi]);
  }
  for (uint32_t v : moving) {
    const double d = length(offset[v]) * factor[v];
    if (d > 0) ++S.displaced;
    S.max_displacement = std::max(S.max_displacement, d);
  }
  return out;
}

}  // namespace crackkit
