// Invariant checks shared by the cells tests (docs/formats.md, "Contracts between stages"): planar PSLGs,
// cells that tile the enclosed region, volumes that are closed, outward,
// positive, sum to the slab, and share their walls exactly.
#pragma once
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "crackkit/cells.hpp"
#include "crackkit/crackmesh.hpp"
#include "crackkit/mesh.hpp"
#include "crackkit/pslg.hpp"
#include "crackkit/volumize.hpp"

namespace crackkit {
inline bool operator==(const Vec2& a, const Vec2& b) { return a.x == b.x && a.y == b.y; }
inline bool operator!=(const Vec2& a, const Vec2& b) { return !(a == b); }
}  // namespace crackkit

namespace cells_check {

using namespace crackkit;

// No two edges cross, overlap or touch except at shared end points (exact predicates).
inline void pslg_planar(const Pslg& p, const std::string& what) {
  for (const PslgLayer& L : p.layers) {
    std::vector<std::array<int, 2>> segs;
    for (const PslgEdge& e : L.edges) segs.push_back({e.a, e.b});
    EXPECT_EQ(cells::check_strict_pslg(L.vertices, segs), "") << what << " layer " << L.index;
  }
}

// The chains of every layer of a cells document (e.g. after simplification)
// form a strict PSLG: no crossing, overlap or touch but at shared end points.
inline void chains_planar(const CellsDoc& d, const std::string& what) {
  for (const CellsLayer& L : d.layers) {
    std::vector<Vec2> pts;
    std::map<std::pair<double, double>, int> id;
    std::vector<std::array<int, 2>> segs;
    auto vid = [&](Vec2 p) {
      auto [it, fresh] = id.emplace(std::make_pair(p.x, p.y), static_cast<int>(pts.size()));
      if (fresh) pts.push_back(p);
      return it->second;
    };
    for (const auto& cp : L.chain_points)
      for (size_t i = 0; i + 1 < cp.size(); ++i) segs.push_back({vid(cp[i]), vid(cp[i + 1])});
    EXPECT_EQ(cells::check_strict_pslg(pts, segs), "") << what << " layer " << L.index;
  }
}

// Sum of cell areas = enclosed area; every chain side belongs to one cell or
// the outside, and no chain has the outside on both sides unless listed as
// such; dangling chains have their cell on both sides.
inline void cells_tile(const CellsDoc& d, const std::string& what) {
  ASSERT_FALSE(d.cells.empty()) << what;
  for (const CellsLayer& L : d.layers) {
    double sum = 0;
    for (double a : L.area) {
      EXPECT_GT(a, 0) << what;
      sum += a;
    }
    EXPECT_NEAR(sum, L.enclosed_area, 1e-12 * L.enclosed_area) << what << " layer " << L.index;
  }
  std::map<std::pair<int, int>, int> side_owner;  // (chain, dir) -> cell
  for (const Cell& c : d.cells) {
    std::vector<const CellRing*> rings{&c.outer};
    for (const CellRing& h : c.holes) rings.push_back(&h);
    for (const CellRing* r : rings)
      for (const ChainSide& s : r->sides)
        EXPECT_TRUE(side_owner.emplace(std::make_pair(s.chain, s.dir), c.id).second)
            << what << ": chain side used twice";
    for (int dc : c.dangling) {
      EXPECT_TRUE(side_owner.emplace(std::make_pair(dc, 1), c.id).second) << what;
      EXPECT_TRUE(side_owner.emplace(std::make_pair(dc, -1), c.id).second) << what;
    }
  }
  std::set<int> outside_both(d.layers[0].outside_dangling.begin(), d.layers[0].outside_dangling.end());
  for (const CellChain& ch : d.chains) {
    bool a = side_owner.count({ch.id, 1}), b = side_owner.count({ch.id, -1});
    if (outside_both.count(ch.id)) {
      EXPECT_FALSE(a || b) << what << ": chain " << ch.id;
    } else {
      EXPECT_TRUE(a || b) << what << ": chain " << ch.id << " borders no cell";
    }
  }
  // Neighbours are symmetric.
  for (const Cell& c : d.cells)
    for (int n : c.neighbours) {
      const auto& o = d.cells[n].neighbours;
      EXPECT_TRUE(std::find(o.begin(), o.end(), c.id) != o.end()) << what;
    }
}

// No cell meets a point twice: its rings (outer and holes) are simple and
// disjoint in every layer, so it lofts into a 2-manifold (no pinch left).
inline void rings_simple(const CellsDoc& d, const std::string& what) {
  for (const CellsLayer& L : d.layers)
    for (const Cell& c : d.cells) {
      std::set<std::pair<double, double>> seen;
      std::vector<const CellRing*> rings{&c.outer};
      for (const CellRing& h : c.holes) rings.push_back(&h);
      for (const CellRing* r : rings)
        for (const Vec2& q : ring_points(L, *r))
          EXPECT_TRUE(seen.insert({q.x, q.y}).second)
              << what << " layer " << L.index << ": cell " << c.id << " meets (" << q.x << ", " << q.y << ") twice";
    }
}

// One layer from chains given as polylines (shared points merge by position).
inline PslgLayer layer_of(const std::vector<std::vector<Vec2>>& chains, int index, double depth) {
  PslgLayer L;
  L.index = index;
  L.depth = depth;
  std::map<std::pair<double, double>, int> id;
  auto vid = [&](Vec2 p) {
    auto [it, fresh] = id.emplace(std::make_pair(p.x, p.y), static_cast<int>(L.vertices.size()));
    if (fresh) L.vertices.push_back(p);
    return it->second;
  };
  for (size_t c = 0; c < chains.size(); ++c)
    for (size_t i = 0; i + 1 < chains[c].size(); ++i)
      L.edges.push_back({vid(chains[c][i]), vid(chains[c][i + 1]), static_cast<int>(c)});
  return L;
}

struct LoftSummary {
  double total = 0;
  int shared_walls = 0;
};

// Every volume closed and consistently oriented (each directed edge once,
// its reverse once), positive; interior wall triangles shared exactly by two
// neighbouring volumes with opposite orientation.
inline LoftSummary loft_valid(const LoftedPattern& lp, const std::string& what) {
  LoftSummary s;
  const double ztop = lp.level_z.front(), zbot = lp.level_z.back();
  std::map<std::array<uint32_t, 3>, std::vector<std::pair<int, int>>> tri_users;  // canonical -> (volume, parity)
  for (const auto& v : lp.volumes) {
    std::map<std::pair<uint32_t, uint32_t>, int> directed;
    Mesh m;
    m.positions = lp.vertices;
    for (size_t t = v.first; t < v.first + v.count; ++t) {
      const auto& tr = lp.triangles[t];
      for (int c = 0; c < 3; ++c) ++directed[{tr[c], tr[(c + 1) % 3]}];
      m.triangles.push_back(tr);
      bool cap = true;
      for (int c = 0; c < 3; ++c) cap &= lp.vertices[tr[c]].z == ztop;
      bool capb = true;
      for (int c = 0; c < 3; ++c) capb &= lp.vertices[tr[c]].z == zbot;
      if (cap || capb) continue;
      // Canonical form: rotate so the smallest index is first; parity = orientation.
      std::array<uint32_t, 3> a = tr;
      std::rotate(a.begin(), std::min_element(a.begin(), a.end()), a.end());
      int parity = 0;
      if (a[1] > a[2]) {
        std::swap(a[1], a[2]);
        parity = 1;
      }
      tri_users[a].push_back({v.id, parity});
    }
    bool closed = true;
    for (const auto& [e, n] : directed) {
      if (n != 1) closed = false;
      auto r = directed.find({e.second, e.first});
      if (r == directed.end() || r->second != 1) closed = false;
    }
    EXPECT_TRUE(closed) << what << ": volume " << v.id << " is not closed and consistently oriented";
    m.tri_material.assign(m.triangles.size(), 0);
    m.materials.push_back({});
    EXPECT_TRUE(is_closed_manifold(m)) << what << ": volume " << v.id << " (core check)";
    double sv = signed_volume(m);
    EXPECT_GT(sv, 0) << what << ": volume " << v.id;
    EXPECT_NEAR(sv, v.volume, 1e-9 * std::fabs(v.volume)) << what;
    s.total += v.volume;
  }
  for (const auto& [tri, users] : tri_users) {
    EXPECT_LE(users.size(), 2u) << what << ": a wall triangle is used by " << users.size() << " volumes";
    if (users.size() == 2) {
      EXPECT_NE(users[0].second, users[1].second) << what << ": a shared wall triangle has the same orientation twice";
      EXPECT_NE(users[0].first, users[1].first) << what;
      const auto& nb = lp.volumes[users[0].first].neighbours;
      EXPECT_TRUE(std::find(nb.begin(), nb.end(), users[1].first) != nb.end()) << what;
      ++s.shared_walls;
    } else {
      EXPECT_TRUE(lp.volumes[users[0].first].outside) << what << ": an unshared wall on an inner volume";
    }
  }
  return s;
}

// True when every chain that borders the outside has the same points in every
// layer: then the enclosure's walls are vertical and the volumes must sum to
// enclosed area x depth.
inline bool outer_walls_vertical(const CellsDoc& d) {
  for (const Cell& c : d.cells) {
    std::vector<const CellRing*> rings{&c.outer};
    for (const CellRing& h : c.holes) rings.push_back(&h);
    for (const CellRing* r : rings)
      for (size_t i = 0; i < r->sides.size(); ++i)
        if (r->across[i] < 0)
          for (const CellsLayer& L : d.layers)
            if (L.chain_points[r->sides[i].chain] != d.layers[0].chain_points[r->sides[i].chain]) return false;
  }
  return true;
}

}  // namespace cells_check
