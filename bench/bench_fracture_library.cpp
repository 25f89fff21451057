// bench_fracture_library: fracture with the shipped crack library (issue 11),
// measured as a user meets it. See docs/bench.md.
//
// The library is the one `make lib` builds (bench/run.sh builds it into the
// bench folder); a fixed sample of its entries (kSample, or
// CRACKKIT_BENCH_ENTRIES) breaks
//   - every bundled mesh (data/meshes/*.obj), hit by a ray from above (the
//     meshes are y-up, as the demo does), and
//   - geodesic icospheres of ~1k, 10k, 20k, 100k and 1M triangles (radius 1,
//     the ray from above at x = 0.05, z = 0.03),
// through the public API exactly as the fracture tool does (src/fracture/run.cpp):
// ray_hit (snap_to_surface on a miss), place_pattern with the target's bounds,
// fracture() with the default options (force 1, seed 1: the tool's defaults).
// Every case runs in its own forked process, so its peak RSS is its own and
// a crash or a hang (CRACKKIT_BENCH_CASE_TIMEOUT_S) loses one row, not the run.
// Per case: the pattern's size, pieces and their triangles, the time of
// hit + place and of fracture() (median wall of the repetitions, and CPU),
// every field of FractureStats (whatever fields it has), peak RSS, the naive
// per-volume baseline (fracture_naive_volumes) in the same process, as a ratio.
// On the 20k and 100k icospheres also fracture()'s reference split
// (Split::Corefine) where the API has one. Then the fitted exponent per entry,
// and a CLI run: the `fracture` tool's wall time on a 74,420-triangle
// icosphere written as OBJ, with its start-up alone and the job in process.
// Last, one line per target of issue 11 ("target ...: measured X, limit Y:
// PASS/MISS", plus two "[part 1]" lines); a miss is reported, never an exit
// status.
//
// Environment (all optional):
//   CRACKKIT_BENCH_LIBRARY   library.json (default $CRACKKIT_BENCH_OUT/lib/library.json)
//   CRACKKIT_BENCH_OUT       folder for the generated OBJ and the CLI's outputs (default out/bench)
//   CRACKKIT_BENCH_ENTRIES   comma-separated texture/material/impact keys (default kSample)
//   CRACKKIT_BENCH_MAX_TRIS  skip icospheres above this many triangles (default 1100000)
//   CRACKKIT_BENCH_MESHES    0: skip the bundled meshes
//   CRACKKIT_BENCH_NAIVE     all (default): the naive baseline on every closed target up to
//                            CRACKKIT_BENCH_NAIVE_MAX_TRIS; target: only the 100k x 32-volume case; 0: none
//   CRACKKIT_BENCH_NAIVE_MAX_TRIS (default 120000)
//   CRACKKIT_BENCH_REFERENCE target (default): also time fracture()'s reference split
//                            (FractureOptions::Split::Corefine, where it exists) on the 20k and
//                            100k icospheres; all: on every case; 0: never
//   CRACKKIT_BENCH_REPS      repetitions of fracture() on targets up to 120k triangles (default 3;
//                            larger targets run once)
//   CRACKKIT_BENCH_CASE_TIMEOUT_S  per case (default 300)
//   CRACKKIT_BENCH_CLI       0: skip the CLI run
//   CRACKKIT_BENCH_FRACTURE  the fracture tool (default: beside this program)
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "bench_api.hpp"
#include "bench_meshes.hpp"
#include "bench_reflect.hpp"
#include "crackkit/error.hpp"
#include "crackkit/files.hpp"
#include "crackkit/fracture.hpp"
#include "crackkit/json.hpp"
#include "crackkit/mesh.hpp"
#include "crackkit/pattern.hpp"

extern char** environ;

namespace fs = std::filesystem;
using namespace crackkit;
using Clock = std::chrono::steady_clock;

namespace {

// The sample (docs/bench.md): one entry per material, on four textures, light
// to heavy patterns, and the library's one 32-volume entry (glassy c) for the
// naive-baseline target (100k x 32).
const char* const kSample[] = {"glassy/glass/c", "plate/glass/c", "radial/ceramic/q1", "fig35/stone/q2",
                               "fig35/wood/q1"};

// mk/library.mk's impact names.
const std::map<std::string, Vec2> kImpacts = {
    {"c", {0.5, 0.5}}, {"q1", {0.25, 0.25}}, {"q2", {0.75, 0.25}}, {"q3", {0.25, 0.75}}, {"q4", {0.75, 0.75}}};

// Icospheres: (label, subdivision f: 20 f^2 triangles).
const std::pair<const char*, int> kSpheres[] = {{"1k", 7}, {"10k", 22}, {"20k", 32}, {"100k", 71}, {"1M", 224}};
const int kCliFreq = 61;  // 74,420 triangles

// The targets of issue 11 (limits).
const double kLimitSphere20kMs = 30, kLimitCliMs = 150, kLimitNaiveRatio = 20, kLimitExponent = 1.1;
const double kLimit1MMs = 1500, kLimit1MMB = 1024;

double env_num(const char* name, double d) {
  const char* s = std::getenv(name);
  return s && *s ? std::atof(s) : d;
}
std::string env_str(const char* name, const std::string& d) {
  const char* s = std::getenv(name);
  return s && *s ? std::string(s) : d;
}

double cpu_s() {  // the whole process (the fracture may use threads)
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec + ts.tv_nsec * 1e-9;
}
long rss_now_kb() {
  std::ifstream f("/proc/self/statm");
  long size = 0, res = 0;
  f >> size >> res;
  return res * (sysconf(_SC_PAGESIZE) / 1024);
}
long rss_peak_kb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss;
}
double median(std::vector<double> v) {
  if (v.empty()) return -1;
  std::sort(v.begin(), v.end());
  size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

struct Entry {
  std::string key;  // texture/material/impact
  size_t index = 0;
  Pattern pat;
  size_t triangles = 0;       // all volumes' triangles (shared walls counted per volume)
  long wall_triangles = -1;   // PATTERN.json stats.wall_triangles, when it has it
};

struct Case {
  std::string name;      // mesh stem or sphere label
  std::string mesh;      // file; empty: icosphere
  int freq = 0;
  size_t entry = 0;
  bool naive = false;
  bool reference = false;  // also time fracture()'s reference split, where the API has one
  bool sphere = false;
};

struct Result {
  bool ok = false;
  std::string error;
  double tris = 0, pieces = 0, out_tris = 0, open_pieces = 0, volumes_hit = 0;
  double place_ms = -1, wall_ms = -1, cpu_ms = -1, first_ms = -1, best_ms = -1, reps = 0;
  double rss0_mb = 0, peak_mb = 0;
  double naive_ms = -1, naive_cpu_ms = -1;
  std::string naive_error;
  double ref_ms = -1, ref_cpu_ms = -1;
  std::vector<std::pair<std::string, double>> stats;  // FractureStats, every numeric field
};

Mesh load_target(const Case& c) { return c.sphere ? bench_meshes::geodesic_sphere(c.freq) : read_mesh(c.mesh); }

// The ray from above (y-up), offset from the centre a little as the demo's.
SurfaceHit impact_on(const Mesh& m) {
  Bounds b = bounds(m);
  Vec3 c = (b.lo + b.hi) * 0.5, e = b.hi - b.lo;
  Vec3 o{c.x + 0.03 * e.x, b.hi.y + e.y + 1, c.z + 0.015 * e.z};
  if (auto h = ray_hit(m, o, {0, -1, 0})) return *h;
  return snap_to_surface(m, {o.x, b.hi.y, o.z});
}

// The naive baseline in the child (bench_api.hpp: skipped if the API drops it).
void naive_part(const Mesh& target, const Pattern& pat, const Placement& pl, std::ostream& o) {
  try {
    double c0 = cpu_s();
    auto w0 = Clock::now();
    if (!bench_api::run_naive(target, pat, pl)) {
      o << "naive_error fracture_naive_volumes is not in the API\n";
      return;
    }
    o << "naive_ms " << std::chrono::duration<double, std::milli>(Clock::now() - w0).count() << "\nnaive_cpu_ms "
      << (cpu_s() - c0) * 1e3 << "\n";
  } catch (const std::exception& ex) {
    std::string msg = ex.what();
    std::replace(msg.begin(), msg.end(), '\n', ' ');
    o << "naive_error " << msg << "\n";
  }
}

// Runs in the child: writes "key value" lines to fd.
void child_case(const Case& c, const Entry& e, int reps, int fd) {
  std::ostringstream o;
  o.precision(17);
  try {
    Mesh target = load_target(c);
    FractureOptions opt;  // the tool's defaults: force 1, seed 1 (spin drawn from it)
    Bounds ref = bounds(target);
    auto t0 = Clock::now();
    SurfaceHit hit = impact_on(target);
    Placement pl = place_pattern(target, e.pat, hit, std::nullopt, opt, &ref);
    double place_ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    long rss0 = rss_now_kb();
    std::vector<double> walls, cpus;
    FractureResult r;
    for (int k = 0; k < reps; ++k) {
      double c0 = cpu_s();
      auto w0 = Clock::now();
      r = fracture(target, e.pat, pl, opt);
      walls.push_back(std::chrono::duration<double, std::milli>(Clock::now() - w0).count());
      cpus.push_back((cpu_s() - c0) * 1e3);
      if (k + 1 < reps) r = FractureResult{};
    }
    long peak = rss_peak_kb();
    size_t out_tris = 0, open = 0;
    for (const Piece& p : r.pieces) out_tris += p.mesh.triangles.size(), open += p.closed ? 0 : 1;
    o << "ok 1\ntris " << target.triangles.size() << "\npieces " << r.pieces.size() << "\nout_tris " << out_tris
      << "\nopen_pieces " << (r.closed_target ? open : 0) << "\nplace_ms " << place_ms << "\nwall_ms " << median(walls)
      << "\ncpu_ms " << median(cpus) << "\nfirst_ms " << walls[0] << "\nbest_ms " << *std::min_element(walls.begin(), walls.end()) << "\nreps " << reps << "\nrss0_mb " << rss0 / 1024.0
      << "\npeak_mb " << peak / 1024.0 << "\n";
    // The stats of the last call (every numeric field, whatever FractureStats holds).
    std::vector<std::pair<std::string, double>> st;
    bench_reflect::numeric_fields(r.stats, st);
    for (auto& [k, v] : st) o << "stat." << k << " " << v << "\n";
    bool r_closed = r.closed_target;
    r = FractureResult{};
    FractureOptions ref_opt = opt;
    if (c.reference && bench_api::use_reference_split(ref_opt)) {
      double c0 = cpu_s();
      auto w0 = Clock::now();
      FractureResult rr = fracture(target, e.pat, pl, ref_opt);
      o << "ref_ms " << std::chrono::duration<double, std::milli>(Clock::now() - w0).count() << "\nref_cpu_ms "
        << (cpu_s() - c0) * 1e3 << "\n";
    }
    if (c.naive && r_closed) naive_part(target, e.pat, pl, o);  // the baseline is for closed targets
  } catch (const std::exception& ex) {
    std::string msg = ex.what();
    std::replace(msg.begin(), msg.end(), '\n', ' ');
    o << "error " << msg << "\n";
  }
  std::string s = o.str();
  for (size_t at = 0; at < s.size();) {
    ssize_t w = write(fd, s.data() + at, s.size() - at);
    if (w <= 0) break;
    at += static_cast<size_t>(w);
  }
}

std::string fmt(const char* f, double x) {
  char b[64];
  std::snprintf(b, sizeof b, f, x);
  return b;
}

Result run_forked(const Case& c, const Entry& e, int reps, double timeout_s) {
  Result res;
  int p[2];
  if (pipe(p) != 0) {
    res.error = "pipe failed";
    return res;
  }
  std::fflush(stdout);
  pid_t pid = fork();
  if (pid == 0) {
    close(p[0]);
    child_case(c, e, reps, p[1]);
    close(p[1]);
    _exit(0);
  }
  close(p[1]);
  std::string text;
  auto deadline = Clock::now() + std::chrono::duration<double>(timeout_s);
  bool timed_out = false;
  for (;;) {
    double left = std::chrono::duration<double, std::milli>(deadline - Clock::now()).count();
    if (left <= 0) {
      timed_out = true;
      break;
    }
    pollfd pf{p[0], POLLIN, 0};
    int n = poll(&pf, 1, static_cast<int>(std::min(left, 1e9)));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) continue;
    char buf[4096];
    ssize_t got = read(p[0], buf, sizeof buf);
    if (got <= 0) break;
    text.append(buf, static_cast<size_t>(got));
  }
  close(p[0]);
  if (timed_out) kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    size_t sp = line.find(' ');
    if (sp == std::string::npos) continue;
    std::string k = line.substr(0, sp), v = line.substr(sp + 1);
    double x = std::atof(v.c_str());
    if (k == "error") res.error = v;
    else if (k == "ok") res.ok = true;
    else if (k.rfind("stat.", 0) == 0) res.stats.emplace_back(k.substr(5), x);
    else if (k == "tris") res.tris = x;
    else if (k == "pieces") res.pieces = x;
    else if (k == "out_tris") res.out_tris = x;
    else if (k == "open_pieces") res.open_pieces = x;
    else if (k == "place_ms") res.place_ms = x;
    else if (k == "wall_ms") res.wall_ms = x;
    else if (k == "cpu_ms") res.cpu_ms = x;
    else if (k == "first_ms") res.first_ms = x;
    else if (k == "best_ms") res.best_ms = x;
    else if (k == "reps") res.reps = x;
    else if (k == "rss0_mb") res.rss0_mb = x;
    else if (k == "peak_mb") res.peak_mb = x;
    else if (k == "naive_ms") res.naive_ms = x;
    else if (k == "naive_cpu_ms") res.naive_cpu_ms = x;
    else if (k == "naive_error") res.naive_error = v;
    else if (k == "ref_ms") res.ref_ms = x;
    else if (k == "ref_cpu_ms") res.ref_cpu_ms = x;
  }
  if (timed_out) res.ok = false, res.error = "timed out after " + fmt("%g", timeout_s) + " s (CRACKKIT_BENCH_CASE_TIMEOUT_S)";
  else if (WIFSIGNALED(status)) res.ok = false, res.error = std::string("crashed: ") + strsignal(WTERMSIG(status));
  else if (!res.ok && res.error.empty()) res.error = "no result";
  return res;
}

double stat_of(const Result& r, const std::string& name) {
  for (auto& [k, v] : r.stats)
    if (k == name) return v;
  return -1;
}

// Wall time of one run of a program, with its peak RSS; -1 when it failed.
double run_tool(const std::vector<std::string>& args, long* peak_kb, std::string* err) {
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
  std::string errfile = fs::temp_directory_path() / ("crackkit_bench_cli_" + std::to_string(getpid()) + ".err");
  posix_spawn_file_actions_addopen(&fa, 2, errfile.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = 0;
  auto t0 = Clock::now();
  int rc = posix_spawn(&pid, argv[0], &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) {
    *err = std::string("cannot start ") + args[0] + ": " + std::strerror(rc);
    return -1;
  }
  int status = 0;
  rusage u{};
  wait4(pid, &status, 0, &u);
  double ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
  *peak_kb = u.ru_maxrss;
  std::ifstream ef(errfile);
  std::string first;
  std::getline(ef, first);
  fs::remove(errfile);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    *err = "exit " + std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ": " + first;
    return -1;
  }
  return ms;
}


struct Target {
  std::string name, measured, limit;
  std::string verdict;  // PASS, MISS or "not measured"
};

}  // namespace

int main(int argc, char** argv) {
  std::string json_out;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a.rfind("--benchmark_out=", 0) == 0) json_out = a.substr(16);
    else if (a.rfind("--benchmark_", 0) == 0) continue;  // bench/run.sh's flags for Google Benchmark programs
    else {
      std::fprintf(stderr, "usage: bench_fracture_library [--benchmark_out=FILE.json]  (settings: environment, see docs/bench.md)\n");
      return 2;
    }
  }
  const std::string src = CRACKKIT_SOURCE_DIR;
  const std::string outdir = env_str("CRACKKIT_BENCH_OUT", "out/bench");
  const std::string lib_path = env_str("CRACKKIT_BENCH_LIBRARY", outdir + "/lib/library.json");
  std::string self_dir = fs::canonical("/proc/self/exe").parent_path().string();
  const std::string fracture_tool = env_str("CRACKKIT_BENCH_FRACTURE", self_dir + "/fracture");
  const double max_tris = env_num("CRACKKIT_BENCH_MAX_TRIS", 1100000);
  const std::string naive_mode = env_str("CRACKKIT_BENCH_NAIVE", "all");
  const double naive_max = env_num("CRACKKIT_BENCH_NAIVE_MAX_TRIS", 120000);
  const int reps = std::max(1, static_cast<int>(env_num("CRACKKIT_BENCH_REPS", 3)));
  const double timeout_s = env_num("CRACKKIT_BENCH_CASE_TIMEOUT_S", 300);
  const std::string ref_mode = env_str("CRACKKIT_BENCH_REFERENCE", "target");

  if (!fs::exists(lib_path)) {
    std::printf("bench_fracture_library: no library at %s (make bench builds it; or set CRACKKIT_BENCH_LIBRARY)\n",
                lib_path.c_str());
    return 1;
  }
  Library lib = read_library(lib_path);
  std::vector<std::string> keys;
  if (const char* s = std::getenv("CRACKKIT_BENCH_ENTRIES"); s && *s) {
    std::stringstream ss(s);
    for (std::string k; std::getline(ss, k, ',');)
      if (!k.empty()) keys.push_back(k);
  } else {
    keys.assign(std::begin(kSample), std::end(kSample));
  }
  std::vector<Entry> entries;
  for (const std::string& key : keys) {
    size_t a = key.find('/'), b = key.rfind('/');
    auto imp = a != std::string::npos && b > a ? kImpacts.find(key.substr(b + 1)) : kImpacts.end();
    if (imp == kImpacts.end()) {
      std::printf("entry %s: not texture/material/impact (impact c, q1..q4)\n", key.c_str());
      return 1;
    }
    std::string tex = key.substr(0, a), mat = key.substr(a + 1, b - a - 1);
    std::optional<size_t> found;
    for (size_t i = 0; i < lib.entries.size(); ++i) {
      const LibraryEntry& le = lib.entries[i];
      if (le.texture == tex && le.material == mat && std::abs(le.impact.x - imp->second.x) < 1e-9 &&
          std::abs(le.impact.y - imp->second.y) < 1e-9)
        found = i;
    }
    if (!found) {
      std::printf("entry %s: not in %s, left out\n", key.c_str(), lib_path.c_str());
      continue;
    }
    Entry e;
    e.key = key;
    e.index = *found;
    try {
      e.pat = read_pattern(lib.entries[*found].pattern);
    } catch (const std::exception& ex) {
      std::printf("entry %s: %s, left out\n", key.c_str(), ex.what());
      continue;
    }
    for (const PatternVolume& v : e.pat.volumes) e.triangles += v.mesh.triangles.size();
    try {
      Json j = parse_json(read_file(lib.entries[*found].pattern), lib.entries[*found].pattern);
      if (j.contains("stats") && j["stats"].contains("wall_triangles"))
        e.wall_triangles = j["stats"]["wall_triangles"].get<long>();
    } catch (const std::exception&) {
    }
    entries.push_back(std::move(e));
  }
  if (entries.empty()) {
    std::printf("bench_fracture_library: no sampled entry in %s\n", lib_path.c_str());
    return 1;
  }
  // The entry the naive target uses: the one with the number of volumes nearest 32.
  size_t e32 = 0;
  for (size_t i = 0; i < entries.size(); ++i)
    if (std::abs(static_cast<int>(entries[i].pat.volumes.size()) - 32) <
        std::abs(static_cast<int>(entries[e32].pat.volumes.size()) - 32))
      e32 = i;

  std::vector<Case> cases;
  if (env_num("CRACKKIT_BENCH_MESHES", 1) != 0) {
    std::vector<std::string> meshes;
    for (const auto& f : fs::directory_iterator(src + "/data/meshes"))
      if (f.path().extension() == ".obj") meshes.push_back(f.path().string());
    std::sort(meshes.begin(), meshes.end());
    for (const std::string& m : meshes)
      for (size_t i = 0; i < entries.size(); ++i) {
        Case c;
        c.name = fs::path(m).stem().string();
        c.mesh = m;
        c.entry = i;
        c.naive = naive_mode == "all";
        c.reference = ref_mode == "all";
        cases.push_back(c);
      }
  }
  for (auto [label, f] : kSpheres) {
    if (20.0 * f * f > max_tris) continue;
    for (size_t i = 0; i < entries.size(); ++i) {
      Case c;
      c.name = std::string("sphere_") + label;
      c.sphere = true;
      c.freq = f;
      c.entry = i;
      double n = 20.0 * f * f;
      c.naive = (naive_mode == "all" && n <= naive_max) || (naive_mode != "0" && f == 71 && i == e32);
      c.reference = ref_mode == "all" || (ref_mode != "0" && (f == 32 || f == 71));
      cases.push_back(c);
    }
  }

  char stamp[64];
  time_t now = time(nullptr);
  strftime(stamp, sizeof stamp, "%Y-%m-%d %H:%M:%S UTC", gmtime(&now));
  std::printf("fracture x shipped library (%s), %s\n", lib_path.c_str(), stamp);
  std::printf("entries (texture/material/impact: volumes, pattern triangles, wall triangles from PATTERN.json stats):\n");
  for (const Entry& e : entries)
    std::printf("  %-18s %3zu volumes %6zu triangles %6s wall triangles  (library entry %zu)\n", e.key.c_str(),
                e.pat.volumes.size(), e.triangles, e.wall_triangles < 0 ? "-" : std::to_string(e.wall_triangles).c_str(),
                e.index);
  std::printf("each case in its own process; times: median of %d calls (targets up to 120k triangles), else 1\n", reps);
  std::fflush(stdout);

  std::vector<Result> results;
  for (const Case& c : cases) {
    const Entry& e = entries[c.entry];
    int r = 1;
    if (c.sphere ? 20.0 * c.freq * c.freq <= 120000 : true) r = reps;
    Result res = run_forked(c, e, r, timeout_s);
    results.push_back(res);
    if (res.ok)
      std::printf("  %-12s %-18s %8.0f tris  %4.0f pieces  fracture %9.2f ms%s\n", c.name.c_str(), e.key.c_str(),
                  res.tris, res.pieces, res.wall_ms,
                  res.naive_ms > 0 ? (", naive " + fmt("%.1f", res.naive_ms) + " ms").c_str() : "");
    else
      std::printf("  %-12s %-18s FAILED: %s\n", c.name.c_str(), e.key.c_str(), res.error.c_str());
    std::fflush(stdout);
  }

  // ---- the table
  std::printf("\nfracture x shipped patterns: one case per row (wall = median wall of the calls; cpu = process CPU)\n");
  std::printf("%-12s %-18s %4s %6s %6s %8s %6s %8s %6s %4s %8s %9s %9s %9s %8s %8s %10s %8s %9s %8s\n", "case", "entry",
              "vols", "p_tris", "walls", "tris", "pieces", "out_tris", "out/in", "open", "place_ms", "wall_ms", "best_ms", "cpu_ms",
              "rss_MB", "+MB", "naive_ms", "ratio", "ref_ms", "ref/wall");
  for (size_t i = 0; i < cases.size(); ++i) {
    const Case& c = cases[i];
    const Entry& e = entries[c.entry];
    const Result& r = results[i];
    if (!r.ok) {
      std::printf("%-12s %-18s %4zu %6zu %6s  FAILED: %s\n", c.name.c_str(), e.key.c_str(), e.pat.volumes.size(),
                  e.triangles, e.wall_triangles < 0 ? "-" : std::to_string(e.wall_triangles).c_str(), r.error.c_str());
      continue;
    }
    std::string naive = r.naive_ms > 0 ? fmt("%.1f", r.naive_ms) : r.naive_error.empty() ? "-" : "error";
    std::string ratio = r.naive_ms > 0 ? fmt("%.1fx", r.naive_ms / r.wall_ms) : "-";
    std::string ref = r.ref_ms > 0 ? fmt("%.1f", r.ref_ms) : "-";
    std::string ref_ratio = r.ref_ms > 0 ? fmt("%.1fx", r.ref_ms / r.wall_ms) : "-";
    std::printf("%-12s %-18s %4zu %6zu %6s %8.0f %6.0f %8.0f %6.2f %4.0f %8.2f %9.2f %9.2f %9.2f %8.1f %8.1f %10s %8s %9s %8s\n",
                c.name.c_str(), e.key.c_str(), e.pat.volumes.size(), e.triangles,
                e.wall_triangles < 0 ? "-" : std::to_string(e.wall_triangles).c_str(), r.tris, r.pieces, r.out_tris,
                r.out_tris / std::max(r.tris, 1.0), r.open_pieces, r.place_ms, r.wall_ms, r.best_ms, r.cpu_ms, r.peak_mb,
                r.peak_mb - r.rss0_mb, naive.c_str(), ratio.c_str(), ref.c_str(), ref_ratio.c_str());
  }
  for (size_t i = 0; i < cases.size(); ++i)
    if (!results[i].naive_error.empty())
      std::printf("naive baseline on %s x %s: %s\n", cases[i].name.c_str(), entries[cases[i].entry].key.c_str(),
                  results[i].naive_error.c_str());
  std::printf("p_tris: the pattern's triangles (every volume's); walls: PATTERN.json stats.wall_triangles;\n"
              "out/in: the pieces' triangles over the target's; open: pieces of a closed target not closed;\n"
              "place_ms: ray_hit + place_pattern; best_ms: the fastest call (the median is judged);\n"
              "rss_MB: the case's peak RSS (its own process: target, library sample, fracture),\n"
              "+MB: above the RSS before fracture(); ratio: naive wall / wall;\n"
              "ref_ms: one fracture() with the reference split (FractureOptions::Split::Corefine, where the API\n"
              "has it), ref/wall: its wall over wall_ms.\n");

  // ---- every FractureStats field (times as ms)
  std::vector<std::string> stat_names;
  for (const Result& r : results)
    for (auto& [k, v] : r.stats)
      if (std::find(stat_names.begin(), stat_names.end(), k) == stat_names.end()) stat_names.push_back(k);
  auto is_time = [](const std::string& k) { return k.rfind("seconds_", 0) == 0 || k.find(".seconds_") != std::string::npos; };
  auto short_name = [&](const std::string& k) {  // seconds_split -> split_ms
    std::string s = k;
    size_t at = s.find("seconds_");
    if (at != std::string::npos) s.erase(at, 8), s += "_ms";
    return s;
  };
  std::printf("\nFractureStats of the last call per case, every field (seconds_X as X_ms)\n%-12s %-18s", "case", "entry");
  for (const std::string& k : stat_names) std::printf(" %*s", std::max<int>(9, static_cast<int>(short_name(k).size())), short_name(k).c_str());
  std::printf("\n");
  for (size_t i = 0; i < cases.size(); ++i) {
    if (!results[i].ok) continue;
    std::printf("%-12s %-18s", cases[i].name.c_str(), entries[cases[i].entry].key.c_str());
    for (const std::string& k : stat_names) {
      int w = std::max<int>(9, static_cast<int>(short_name(k).size()));
      double v = stat_of(results[i], k);
      if (is_time(k)) std::printf(" %*.2f", w, v * 1e3);
      else std::printf(" %*.0f", w, v);
    }
    std::printf("\n");
  }

  // ---- fitted exponents (wall, 10k..1M)
  std::printf("\nscaling: least squares of log(wall) on log(triangles), icospheres of 10k..%s triangles\n",
              max_tris >= 1e6 ? "1M" : "max");
  double worst_exp = -1;
  std::string worst_exp_entry;
  int fitted = 0;
  for (size_t ei = 0; ei < entries.size(); ++ei) {
    double sx = 0, sy = 0, sxx = 0, sxy = 0, sc = 0, sxc = 0;
    int n = 0;
    double top = 0;
    for (size_t i = 0; i < cases.size(); ++i)
      if (cases[i].sphere && cases[i].entry == ei && results[i].ok && results[i].tris >= 9000) {
        double x = std::log(results[i].tris), y = std::log(results[i].wall_ms), yc = std::log(results[i].cpu_ms);
        sx += x, sy += y, sxx += x * x, sxy += x * y, sc += yc, sxc += x * yc, ++n;
        top = std::max(top, results[i].tris);
      }
    if (n < 2) continue;
    double ex = (n * sxy - sx * sy) / (n * sxx - sx * sx);
    double ex_cpu = (n * sxc - sx * sc) / (n * sxx - sx * sx);
    std::printf("  %-18s exponent %.3f wall, %.3f CPU (%d sizes, up to %.0f triangles)\n", entries[ei].key.c_str(), ex,
                ex_cpu, n, top);
    if (top >= 1e6) {
      ++fitted;
      if (ex > worst_exp) worst_exp = ex, worst_exp_entry = entries[ei].key;
    }
  }

  // ---- the CLI: fracture on a 74,420-triangle icosphere
  double cli_ms = -1, startup_ms = -1;
  const bool cli_ran = env_num("CRACKKIT_BENCH_CLI", 1) != 0;
  if (cli_ran) {
    fs::create_directories(outdir + "/cli");
    std::string obj = outdir + "/cli/sphere_74k.obj";
    if (!fs::exists(obj)) {
      NamedMesh nm;
      nm.name = "sphere";
      nm.mesh = bench_meshes::geodesic_sphere(kCliFreq);
      write_meshes(obj, {nm}, {"geodesic icosphere, f = 61 (bench_fracture_library)"});
    }
    const Entry& e = entries[0];
    std::string tex = e.key.substr(0, e.key.find('/'));
    std::string mat = e.key.substr(tex.size() + 1, e.key.rfind('/') - tex.size() - 1);
    std::vector<std::string> args = {fracture_tool, obj,       "--library", lib_path, "--texture", tex, "--material",
                                     mat,           "--ray",   "0.05,3,0.03,0,-1,0", "-o", outdir + "/cli/pieces.glb",
                                     "--manifest",  outdir + "/cli/pieces.json"};
    std::vector<double> ms;
    long peak = 0, worst_peak = 0;
    std::string err;
    for (int k = 0; k < reps; ++k) {
      double t = run_tool(args, &peak, &err);
      if (t < 0) break;
      ms.push_back(t);
      worst_peak = std::max(worst_peak, peak);
    }
    // The tool's start-up alone (dynamic loading, static initialisation): --version.
    std::vector<double> up;
    for (int k = 0; k < reps; ++k) {
      long pk = 0;
      std::string e2;
      double t = run_tool({fracture_tool, "--version"}, &pk, &e2);
      if (t >= 0) up.push_back(t);
    }
    startup_ms = median(up);
    std::string used = "?";
    size_t pieces = 0;
    try {
      Json m = parse_json(read_file(outdir + "/cli/pieces.json"), "pieces.json");
      const Json& en = m["impacts"][0]["entry"];
      used = en["texture"].get<std::string>() + "/" + en["material"].get<std::string>() + " impact_uv (" +
             fmt("%g", en["impact_uv"][0].get<double>()) + ", " + fmt("%g", en["impact_uv"][1].get<double>()) + ")";
      pieces = m["pieces"].size();
    } catch (const std::exception&) {
    }
    std::printf("\nCLI: %s sphere_74k.obj (74,420 triangles) --library ... --texture %s --material %s --ray 0.05,3,0.03,0,-1,0\n",
                fracture_tool.c_str(), tex.c_str(), mat.c_str());
    if (ms.empty()) {
      std::printf("  FAILED: %s\n", err.c_str());
    } else {
      cli_ms = median(ms);
      std::printf("  wall %.1f ms (median of %zu runs: start, read, place, fracture, write GLB + manifest), peak RSS %.1f MB, "
                  "%zu pieces, entry %s\n",
                  cli_ms, ms.size(), worst_peak / 1024.0, pieces, used.c_str());
      if (startup_ms >= 0)
        std::printf("  start-up alone (fracture --version, median of %zu): %.1f ms; the rest: %.1f ms\n", up.size(),
                    startup_ms, cli_ms - startup_ms);
      // The same job in process (run_fracture: the tool minus its start-up), and its read alone.
      try {
        FractureJob job;
        job.target = obj;
        job.library = lib_path;
        job.ray = std::array<double, 6>{0.05, 3, 0.03, 0, -1, 0};
        job.options.texture = tex;
        job.options.material = mat;
        job.output = outdir + "/cli/pieces_inprocess.glb";
        job.manifest = outdir + "/cli/pieces_inprocess.json";
        std::vector<double> whole, rd;
        for (int k = 0; k < reps; ++k) {
          auto t0 = Clock::now();
          Mesh m = read_mesh(obj);
          rd.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
          t0 = Clock::now();
          run_fracture(job, [](const std::string&) {});
          whole.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
        }
        std::printf("  in process: run_fracture %.1f ms (median of %zu), of which reading the OBJ alone %.1f ms\n",
                    median(whole), whole.size(), median(rd));
      } catch (const std::exception& ex) {
        std::printf("  in process: run_fracture failed: %s\n", ex.what());
      }
    }
  }

  // ---- targets
  std::vector<Target> targets;
  // The worst sampled entry on one kind of case: value(result) over the cases named `name`.
  struct Worst {
    bool any = false, failed = false;
    double v = -1, cpu = -1, best = -1;
    std::string who;
  };
  auto worst_over = [&](const std::string& name, auto value) {
    Worst w;
    for (size_t i = 0; i < cases.size(); ++i)
      if (cases[i].name == name) {
        w.any = true;
        if (!results[i].ok) {
          w.failed = true;
          continue;
        }
        double x = value(results[i]);
        if (x > w.v) w.v = x, w.cpu = results[i].cpu_ms, w.best = results[i].best_ms, w.who = entries[cases[i].entry].key;
      }
    return w;
  };
  // "not measured" when no case ran, MISS when one failed.
  auto verdict_of = [](const Worst& w, bool pass) {
    return !w.any ? std::string("not measured") : (w.failed || w.v < 0) ? "MISS" : pass ? "PASS" : "MISS";
  };
  auto measured_of = [](const Worst& w, const std::string& text) {
    return w.failed ? "a case failed" + (w.v >= 0 ? "; the others: " + text : std::string()) : w.v >= 0 ? text : "-";
  };
  auto worst_label = [](const Worst& w) { return w.who.empty() ? std::string() : " (worst of the sample: " + w.who + ")"; };
  {
    Worst w = worst_over("sphere_20k", [](const Result& r) { return r.place_ms + r.wall_ms; });
    targets.push_back({"sphere_20k x shipped pattern, in process, hit + place + fracture" + worst_label(w),
                       measured_of(w, fmt("%.1f ms wall", w.v) + fmt(" (fracture: %.1f ms CPU", w.cpu) +
                                          fmt(", best call %.1f ms wall)", w.best)),
                       fmt("%.0f ms", kLimitSphere20kMs), verdict_of(w, w.v <= kLimitSphere20kMs)});
  }
  {
    Worst w;
    w.any = cli_ran, w.failed = cli_ran && cli_ms < 0, w.v = cli_ms;
    targets.push_back({"75k-triangle mesh via the CLI (fracture wall, 74,420-triangle icosphere)",
                       measured_of(w, fmt("%.1f ms wall", cli_ms) +
                                          (startup_ms >= 0 ? fmt(" (start-up alone %.1f ms)", startup_ms) : std::string())),
                       fmt("%.0f ms", kLimitCliMs), verdict_of(w, cli_ms <= kLimitCliMs)});
  }
  {
    Worst w;
    double cpu_ratio = -1;
    for (size_t i = 0; i < cases.size(); ++i)
      if (cases[i].name == "sphere_100k" && cases[i].entry == e32 && cases[i].naive) {
        w.any = true;
        if (!results[i].ok || results[i].naive_ms <= 0) {
          w.failed = true;
          continue;
        }
        w.v = results[i].naive_ms / results[i].wall_ms, cpu_ratio = results[i].naive_cpu_ms / results[i].cpu_ms;
      }
    targets.push_back({"naive per-volume baseline / fracture, sphere_100k x " + entries[e32].key + " (" +
                           std::to_string(entries[e32].pat.volumes.size()) + " volumes), same process",
                       measured_of(w, fmt("%.1fx wall", w.v) + fmt(" (%.1fx CPU)", cpu_ratio)),
                       fmt(">= %.0fx", kLimitNaiveRatio), verdict_of(w, w.v >= kLimitNaiveRatio)});
  }
  {
    Worst w;
    w.any = fitted > 0, w.v = worst_exp, w.who = worst_exp_entry;
    targets.push_back({"scaling exponent of wall time 10k..1M" + worst_label(w), measured_of(w, fmt("%.3f", worst_exp)),
                       fmt("<= %.1f", kLimitExponent), verdict_of(w, worst_exp <= kLimitExponent)});
  }
  {
    Worst t = worst_over("sphere_1M", [](const Result& r) { return r.place_ms + r.wall_ms; });
    Worst m = worst_over("sphere_1M", [](const Result& r) { return r.peak_mb; });
    targets.push_back({"sphere_1M time, hit + place + fracture" + worst_label(t),
                       measured_of(t, fmt("%.0f ms wall", t.v) + fmt(" (fracture %.0f ms CPU)", t.cpu)),
                       fmt("%.0f ms", kLimit1MMs), verdict_of(t, t.v <= kLimit1MMs)});
    targets.push_back({"sphere_1M peak RSS of the case's process" + worst_label(m), measured_of(m, fmt("%.0f MB", m.v)),
                       fmt("%.0f MB", kLimit1MMB), verdict_of(m, m.v <= kLimit1MMB)});
  }
  {  // Part 1's figures, for the record: wall triangles over the whole library, plate pieces' triangles.
    long most = -1;
    std::string who;
    size_t known = 0;
    for (const LibraryEntry& le : lib.entries) {
      try {
        Json j = parse_json(read_file(le.pattern), le.pattern);
        // The budget's measure: each wall once, as the fracture cuts it
        // (stats.wall_triangles counts a shared wall in both volumes).
        const char* key = j.contains("stats") && j["stats"].contains("wall_triangles_unique") ? "wall_triangles_unique"
                                                                                              : "wall_triangles";
        if (j.contains("stats") && j["stats"].contains(key)) {
          ++known;
          long w = j["stats"][key].get<long>();
          if (w > most) most = w, who = fs::path(le.pattern).parent_path().lexically_relative(fs::path(lib_path).parent_path()).generic_string();
        }
      } catch (const std::exception&) {
      }
    }
    Worst w;
    w.any = true, w.failed = known < lib.entries.size(), w.v = static_cast<double>(most);
    targets.push_back({"[part 1] distinct wall triangles of every shipped pattern (PATTERN.json stats.wall_triangles_unique of " +
                           std::to_string(known) + " of " + std::to_string(lib.entries.size()) + " entries; most: " + who + ")",
                       most >= 0 ? std::to_string(most) : "-", "<= 1500", verdict_of(w, most <= 1500)});
    Worst p = worst_over("plate", [](const Result& r) { return r.out_tris / std::max(r.tris, 1.0); });
    targets.push_back({"[part 1] plate pieces' triangles / the plate's" + worst_label(p), measured_of(p, fmt("%.2fx", p.v)),
                       "<= 3x", verdict_of(p, p.v <= 3)});
  }
  std::printf("\n");
  for (const Target& t : targets)
    std::printf("target %s: measured %s, limit %s: %s\n", t.name.c_str(), t.measured.c_str(), t.limit.c_str(),
                t.verdict.c_str());
  std::printf("(the crackview plate targets are in crackview's bench; a MISS is reported, not an error)\n");

  if (!json_out.empty()) {
    Json j;
    j["library"] = lib_path;
    j["date"] = stamp;
    Json rows = Json::array();
    for (size_t i = 0; i < cases.size(); ++i) {
      const Result& r = results[i];
      Json row{{"case", cases[i].name},       {"entry", entries[cases[i].entry].key},
               {"volumes", entries[cases[i].entry].pat.volumes.size()},
               {"pattern_triangles", entries[cases[i].entry].triangles},
               {"wall_triangles", entries[cases[i].entry].wall_triangles},
               {"ok", r.ok}};
      if (!r.ok) row["error"] = r.error;
      else {
        row.update(Json{{"triangles", r.tris},      {"pieces", r.pieces},     {"output_triangles", r.out_tris},
                        {"open_pieces", r.open_pieces}, {"place_ms", r.place_ms}, {"wall_ms", r.wall_ms},
                        {"cpu_ms", r.cpu_ms},       {"first_ms", r.first_ms}, {"best_ms", r.best_ms}, {"calls", r.reps},
                        {"peak_rss_mb", r.peak_mb}, {"rss_before_mb", r.rss0_mb}});
        if (r.naive_ms > 0) row["naive_ms"] = r.naive_ms, row["naive_cpu_ms"] = r.naive_cpu_ms;
        if (r.ref_ms > 0) row["reference_split_ms"] = r.ref_ms, row["reference_split_cpu_ms"] = r.ref_cpu_ms;
        Json st = Json::object();
        for (auto& [k, v] : r.stats) st[k] = v;
        row["stats"] = st;
      }
      rows.push_back(row);
    }
    j["cases"] = rows;
    j["cli_ms"] = cli_ms;
    Json tj = Json::array();
    for (const Target& t : targets)
      tj.push_back(Json{{"target", t.name}, {"measured", t.measured}, {"limit", t.limit}, {"verdict", t.verdict}});
    j["targets"] = tj;
    std::ofstream(json_out) << j.dump(1) << "\n";
  }
  return 0;
}
