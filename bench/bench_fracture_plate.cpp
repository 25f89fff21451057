// bench_fracture_plate: the fracture crackview makes for its preview on the
// bundled plate (docs/bench.md), timed in process without the viewer, so the
// cut itself can be measured and profiled: data/meshes/plate.obj repaired as
// crackview repairs it, prepared once (FractureTarget), each sampled library
// entry prepared once (FracturePattern), the impact crackview's bench clicks
// (0.2, 0.1, 0.1 snapped to the surface), placed as resolve_impact places it
// (place_pattern with the default options), then fracture() called
// CRACKKIT_BENCH_REPS times after CRACKKIT_BENCH_WARMUP calls nobody counts.
//
// Per entry: the pattern's volumes and wall triangles, the pieces and their
// triangles, the median, quartiles and range of fracture()'s wall time, the median
// CPU time of the process per call (all threads), the
// medians of the FractureStats parts, and a hash of every output byte (the
// pieces' meshes and measures, the adjacency), which must not change when
// only the speed of the cut does. Figures only: crackview's bench holds the
// target (the `fracture` part of its crack_to_first_frame_ms).
//
// Figures go to stdout (bench/run.sh keeps them in out/bench/bench_fracture_plate.txt);
// the --benchmark_out arguments run.sh gives every program are ignored.
// Environment (all optional):
//   CRACKKIT_BENCH_LIBRARY  library.json (default out/lib/library.json)
//   CRACKKIT_BENCH_ENTRIES  comma-separated texture/material/impact keys (default: the plate's five
//                           glass entries and two 4-layer lofted glass entries)
//   CRACKKIT_BENCH_REPS     timed calls per entry (default 41)
//   CRACKKIT_BENCH_WARMUP   calls before them (default 5)
//   CRACKKIT_BENCH_THREADS  FractureOptions::threads (default 0: one per hardware thread, as crackview)
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include "crackkit/error.hpp"
#include "crackkit/fracture.hpp"
#include "crackkit/mesh.hpp"
#include "crackkit/pattern.hpp"
#include "crackkit/repair.hpp"

using namespace crackkit;

namespace {

std::string env(const char* name, const std::string& fallback) {
  const char* v = std::getenv(name);
  return v && *v ? v : fallback;
}

struct Fnv {
  uint64_t h = 1469598103934665603ULL;
  void bytes(const void* p, size_t n) {
    const auto* c = static_cast<const unsigned char*>(p);
    for (size_t i = 0; i < n; ++i) h = (h ^ c[i]) * 1099511628211ULL;
  }
  template <class T>
  void vec(const std::vector<T>& v) {
    size_t n = v.size();
    bytes(&n, sizeof n);
    if (n) bytes(v.data(), n * sizeof(T));
  }
  template <class T>
  void pod(const T& x) {
    bytes(&x, sizeof x);
  }
};

uint64_t result_hash(const FractureResult& r) {
  Fnv f;
  for (const Piece& p : r.pieces) {
    f.pod(p.id), f.pod(p.source_volume), f.pod(p.impact);
    f.vec(p.mesh.positions), f.vec(p.mesh.normals), f.vec(p.mesh.uvs), f.vec(p.mesh.triangles);
    f.vec(p.mesh.tri_material);
    for (const Material& m : p.mesh.materials) f.bytes(m.name.data(), m.name.size());
    f.pod(p.volume), f.pod(p.area), f.pod(p.interior_area), f.pod(p.mass), f.pod(p.centroid), f.pod(p.velocity);
    f.pod(p.closed);
  }
  for (const Adjacency& a : r.adjacency) f.pod(a.a), f.pod(a.b), f.pod(a.area);
  for (const std::string& w : r.warnings) f.bytes(w.data(), w.size());
  return f.h;
}

double cpu_ms() {
  timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return 1e3 * static_cast<double>(ts.tv_sec) + 1e-6 * static_cast<double>(ts.tv_nsec);
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  double x = q * static_cast<double>(v.size() - 1);
  size_t i = static_cast<size_t>(x);
  double t = x - static_cast<double>(i);
  return i + 1 < v.size() ? v[i] * (1 - t) + v[i + 1] * t : v[i];
}

}  // namespace

int main() {  // arguments: none read (see above)
  const std::string src = CRACKKIT_SOURCE_DIR;
  const std::string lib_path = env("CRACKKIT_BENCH_LIBRARY", src + "/out/lib/library.json");
  const std::string entries =
      env("CRACKKIT_BENCH_ENTRIES",
          "plate/glass/c,plate/glass/q1,plate/glass/q2,plate/glass/q3,plate/glass/q4,flat2/glass/q2,glassy/glass/q3");
  const int reps = std::max(1, std::atoi(env("CRACKKIT_BENCH_REPS", "41").c_str()));
  const int warmup = std::max(0, std::atoi(env("CRACKKIT_BENCH_WARMUP", "5").c_str()));
  auto say = [&](const std::string& s) {
    std::fputs(s.c_str(), stdout);
    std::fflush(stdout);
  };
  try {
    Library lib = read_library(lib_path);
    Mesh plate = read_mesh(src + "/data/meshes/plate.obj");
    RepairReport repairs;
    repair_mesh(plate, RepairOptions{}, repairs);  // as crackview's session does
    TargetQueries q(plate);
    FractureTarget target(plate, true);
    const Bounds& b = q.bounds();
    SurfaceHit hit = snap_to_surface(q, {0.2, 0.1, 0.1}, 0.1 * length(b.hi - b.lo));
    FractureOptions opt;
    opt.threads = static_cast<unsigned>(std::atoi(env("CRACKKIT_BENCH_THREADS", "0").c_str()));
    char line[512];
    std::snprintf(line, sizeof line, "plate: %zu triangles; impact (0.2, 0.1, 0.1) snapped; %d calls per entry after %d\n",
                  plate.triangles.size(), reps, warmup);
    say(line);
    say("entry                 vols walls pieces out_tris   median     p25     p75     min     max    cpu | place "
           "select intersect triang  label assemble pieces (ms, medians) | hash\n");
    std::stringstream keys(entries);
    std::string key;
    while (std::getline(keys, key, ',')) {
      const LibraryEntry* e = nullptr;
      for (const LibraryEntry& x : lib.entries) {
        const std::string tail = "/" + key + "/pattern.json";
        if (x.pattern.size() >= tail.size() && x.pattern.compare(x.pattern.size() - tail.size(), tail.size(), tail) == 0)
          e = &x;
      }
      if (!e) {
        say(key + ": not in " + lib_path + "\n");
        continue;
      }
      Pattern pat = read_pattern(e->pattern);
      FracturePattern prepared(pat);
      Placement pl = place_pattern(q, pat, hit, std::nullopt, opt);
      std::vector<double> wall, cpu, place, select, intersect, triang, label, assemble, pieces;
      FractureResult r;
      for (int i = 0; i < warmup + reps; ++i) {
        auto t0 = std::chrono::steady_clock::now();
        double c0 = cpu_ms();
        r = fracture(target, prepared, pl, opt);
        double c1 = cpu_ms();
        double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
        if (i < warmup) continue;
        wall.push_back(ms);
        cpu.push_back(c1 - c0);
        const FractureStats& s = r.stats;
        place.push_back(1e3 * s.seconds_place), select.push_back(1e3 * s.seconds_select);
        intersect.push_back(1e3 * s.seconds_intersect), triang.push_back(1e3 * s.seconds_triangulate);
        label.push_back(1e3 * s.seconds_label), assemble.push_back(1e3 * s.seconds_assemble);
        pieces.push_back(1e3 * s.seconds_pieces);
      }
      std::snprintf(line, sizeof line,
                    "%-20s %5zu %5zu %6zu %8zu %8.3f %7.3f %7.3f %7.3f %7.3f %6.2f | %5.2f %6.2f %9.2f %6.2f %6.2f %8.2f "
                    "%6.2f | %016llx\n",
                    key.c_str(), pat.volumes.size(), r.stats.wall_triangles, r.pieces.size(), r.stats.output_triangles,
                    quantile(wall, 0.5), quantile(wall, 0.25), quantile(wall, 0.75), quantile(wall, 0), quantile(wall, 1), quantile(cpu, 0.5),
                    quantile(place, 0.5), quantile(select, 0.5), quantile(intersect, 0.5), quantile(triang, 0.5),
                    quantile(label, 0.5), quantile(assemble, 0.5), quantile(pieces, 0.5),
                    static_cast<unsigned long long>(result_hash(r)));
      say(line);
      const FractureStats& s = r.stats;
      std::snprintf(line, sizeof line,
                    "%-20s pairs %zu, segments %zu, new points %zu, cut target triangles %zu in %zu facets, cut wall "
                    "triangles %zu, nudges %d\n",
                    "", s.pairs, s.segments, s.new_points, s.cut_target, s.target_facets, s.cut_walls, s.nudges);
      say(line);
    }
  } catch (const Error& e) {
    std::fprintf(stderr, "bench_fracture_plate: %s\n", e.what());
    return 1;
  }
  return 0;
}
