// Shared helpers of the grow/layer unit tests.
#pragma once
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <string>

#include "crackkit/error.hpp"
#include "crackkit/grow.hpp"

namespace growtest {

namespace fs = std::filesystem;
using namespace crackkit;

inline std::string data(const std::string& rel) { return std::string(CRACKKIT_SOURCE_DIR) + "/data/" + rel; }
inline bool have(const std::string& rel) { return fs::exists(data(rel)); }

inline fs::path scratch(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("crackkit_grow_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d / name;
}

// Message and exit code of the crackkit::Error f throws ("(no error)" if none).
inline std::pair<std::string, int> error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return {e.message(), static_cast<int>(e.code())};
  }
  return {"(no error)", 0};
}

// A texture as a grid directly (values 1 = weak).
inline StrengthGrid grid_of(int w, int h, const std::function<float(int, int)>& f) {
  StrengthGrid g;
  g.w = w;
  g.h = h;
  g.s.resize(static_cast<size_t>(w) * h);
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) g.s[static_cast<size_t>(j) * w + i] = f(i, j);
  return g;
}

inline GrowResult grow_on(const StrengthGrid& g, const std::string& material, uint64_t seed, double force = 1.0,
                          int roots = 4, double radius = 0) {
  GrowSetup s;
  s.impact = {g.w / 2, g.h / 2};
  s.seed = seed;
  s.force = force;
  s.roots = roots;
  s.radius = radius;
  Grower gr;
  return gr.grow(g, load_material(material), s);
}

inline double total_length(const std::vector<Crack>& cracks) {
  double l = 0;
  for (const Crack& c : cracks)
    for (size_t k = 1; k < c.path.size(); ++k)
      l += std::hypot(c.path[k].i - c.path[k - 1].i, c.path[k].j - c.path[k - 1].j);
  return l;
}

inline int branches(const std::vector<Crack>& cracks) {
  int n = 0;
  for (const Crack& c : cracks) n += c.branch;
  return n;
}

// Everything the grow/layer contract promises about one set of cracks.
inline void expect_valid(const std::vector<Crack>& cracks, int w, int h, const std::string& what) {
  EXPECT_EQ(check_cracks(cracks, w, h), "") << what;
  for (size_t k = 0; k < cracks.size(); ++k) {
    const Crack& c = cracks[k];
    EXPECT_EQ(c.id, static_cast<int>(k)) << what;
    ASSERT_GE(c.path.size(), 2u) << what;
    if (c.branch) {
      ASSERT_GE(c.parent, 0) << what;
      ASSERT_LT(c.parent, static_cast<int>(cracks.size())) << what;
      const auto& pp = cracks[c.parent].path;
      EXPECT_NE(std::find(pp.begin(), pp.end(), c.path.front()), pp.end()) << what << ": branch " << k << " off its parent";
    } else {
      EXPECT_EQ(c.parent, -1) << what;
    }
    GridPt e = c.path.back();
    bool on_edge = e.i == 0 || e.j == 0 || e.i == w - 1 || e.j == h - 1;
    if (c.end == End::Collision) {
      ASSERT_GE(c.junction_crack, 0) << what;
      ASSERT_LT(c.junction_crack, static_cast<int>(cracks.size())) << what;
      const auto& tp = cracks[c.junction_crack].path;
      ASSERT_GE(c.junction_node, 0) << what;
      ASSERT_LT(c.junction_node, static_cast<int>(tp.size())) << what;
      EXPECT_EQ(tp[c.junction_node], e) << what << ": junction of crack " << k << " is not its end node";
      EXPECT_NE(c.junction_crack, c.id) << what;
    } else {
      EXPECT_EQ(c.junction_crack, -1) << what;
      if (c.end == End::Edge) EXPECT_TRUE(on_edge) << what << ": crack " << k << " ends 'edge' inside";
    }
  }
}

}  // namespace growtest
