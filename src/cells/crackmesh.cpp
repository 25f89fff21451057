// crackmesh: cells lofted into closed crack volumes (docs/crackmesh.md): a
// volume is the loft of one cell through the layers, its walls are triangle
// strips between corresponding edges (resampled by arc length), and its two
// ends are the cell triangulated by constrained Delaunay.
//
// Why walls are built per chain, not per volume: the report's figure 6.13
// error came from a gap between neighbouring volumes. A chain's wall is
// computed once and used by the volume on each side (opposite orientation),
// so neighbours share every wall vertex and triangle exactly and the volumes
// tile the slab with no gap and no overlap.
#include <algorithm>
#include <charconv>
#include <cstdio>
#include <cmath>
#include <filesystem>
#include <map>
#include <stdexcept>

#include "crackkit/cells.hpp"
#include "crackkit/crackmesh.hpp"
#include "crackkit/error.hpp"
#include "crackkit/files.hpp"
#include "crackkit/geometry.hpp"
#include "crackkit/image.hpp"
#include "crackkit/pattern.hpp"
#include "crackkit/simplify.hpp"

namespace fs = std::filesystem;

namespace crackkit {

Vec2 to_pattern_xy(const CellsDoc& d, Vec2 g) {
  const double s = d.has_grid ? 1.0 / (d.grid_w - 1) : 1.0;
  return {(g.x - d.impact.x) * s, -(g.y - d.impact.y) * s};
}

namespace {

// Normalised arc-length parameter of each point of a polyline.
std::vector<double> arc_params(const std::vector<Vec2>& pts) {
  std::vector<double> t(pts.size(), 0.0);
  for (size_t i = 1; i < pts.size(); ++i) t[i] = t[i - 1] + length(pts[i] - pts[i - 1]);
  const double total = t.back();
  for (double& x : t) x /= total;
  t.back() = 1.0;
  return t;
}

}  // namespace

LoftedPattern loft_cells(const CellsDoc& d, const std::string& file, bool straight) {
  LoftedPattern out;
  out.scale = d.has_grid ? 1.0 / (d.grid_w - 1) : 1.0;
  const size_t nl = d.layers.size();
  // Levels: every layer at its depth; the surface and the slab's bottom get a
  // straight copy of the first/last layer when no layer lies there.
  struct Level {
    size_t layer;
    double z;
  };
  std::vector<Level> levels;
  if (straight) {
    levels = {{0, 0.0}, {0, -d.depth}};
  } else {
    if (d.layers.front().depth > 0) levels.push_back({0, 0.0});
    for (size_t k = 0; k < nl; ++k) levels.push_back({k, -d.layers[k].depth});
    if (d.depth > d.layers.back().depth * (1 + 1e-12)) levels.push_back({nl - 1, -d.depth});
  }
  const size_t nv = levels.size();
  if (nv < 2) fail_input(file, "the slab has no thickness (depth 0)");
  for (const Level& l : levels) {
    out.level_z.push_back(l.z);
    out.level_layer.push_back(l.layer);
  }

  // Vertices of every chain at every level: the level's layer's own points,
  // nothing resampled (a point added at another layer's parameter would be
  // one more vertex on each cap and two more wall triangles per level pair).
  // Chain ends are shared by every chain meeting there.
  const size_t nc = d.chains.size();
  std::vector<std::vector<std::vector<uint32_t>>> sample_id(nc, std::vector<std::vector<uint32_t>>(nv));
  std::map<std::tuple<size_t, double, double>, uint32_t> node_vertex;  // (level, grid x, y) -> vertex
  auto add_vertex = [&](Vec2 g, double z) {
    Vec2 q = to_pattern_xy(d, g);
    out.vertices.push_back({q.x, q.y, z});
    return static_cast<uint32_t>(out.vertices.size() - 1);
  };
  std::vector<std::vector<std::vector<double>>> params(nc, std::vector<std::vector<double>>(nl));
  for (size_t c = 0; c < nc; ++c) {
    for (size_t k = 0; k < nl; ++k) params[c][k] = arc_params(d.layers[k].chain_points[c]);
    for (size_t l = 0; l < nv; ++l) {
      const auto& P = d.layers[levels[l].layer].chain_points[c];
      auto& ids = sample_id[c][l];
      for (size_t r = 0; r < P.size(); ++r) {
        const Vec2 g = P[r];
        if (r == 0 || r + 1 == P.size()) {
          auto key = std::make_tuple(l, g.x, g.y);
          auto it = node_vertex.find(key);
          if (it == node_vertex.end()) it = node_vertex.emplace(key, add_vertex(g, levels[l].z)).first;
          ids.push_back(it->second);
        } else {
          ids.push_back(add_vertex(g, levels[l].z));
        }
      }
    }
  }
  // Walls, once per chain and level pair, oriented for the cell on the
  // chain's left in grid space (= its right in pattern space, y flipped).
  // The strip between the two levels' polylines is stitched by normalised
  // arc length: each triangle advances along the polyline whose next point
  // comes first, so corresponding parts of the chain are joined and the
  // strip has (m - 1) + (n - 1) triangles for m and n points; where both
  // next points have the same parameter (always, when the two levels are the
  // same layer) the quad is split along its shorter diagonal.
  std::vector<std::vector<std::array<uint32_t, 3>>> wall(nc);
  std::vector<std::vector<uint32_t>> wall_level(nc);  // each wall triangle's level pair
  std::vector<char> used(nc, 0);  // chains on some cell's ring (dangling ones have no wall)
  for (size_t c = 0; c < nc; ++c) {
    for (size_t l = 0; l + 1 < nv; ++l) {
      const auto& A = sample_id[c][l];
      const auto& B = sample_id[c][l + 1];
      const auto& tA = params[c][levels[l].layer];
      const auto& tB = params[c][levels[l + 1].layer];
      const size_t m = A.size() - 1, n = B.size() - 1;
      size_t i = 0, j = 0;
      while (i < m || j < n) {
        bool along_a = j == n;
        if (i < m && j < n) {
          if (std::fabs(tA[i + 1] - tB[j + 1]) <= 1e-12) {
            const uint32_t a0 = A[i], a1 = A[i + 1], b0 = B[j], b1 = B[j + 1];
            double d1 = length(out.vertices[a1] - out.vertices[b0]);
            double d2 = length(out.vertices[a0] - out.vertices[b1]);
            wall_level[c].insert(wall_level[c].end(), 2, static_cast<uint32_t>(l));
            if (d1 < d2) {
              wall[c].push_back({a0, a1, b0});
              wall[c].push_back({a1, b1, b0});
            } else {
              wall[c].push_back({a0, a1, b1});
              wall[c].push_back({a0, b1, b0});
            }
            ++i, ++j;
            continue;
          }
          along_a = tA[i + 1] < tB[j + 1];
        }
        wall_level[c].push_back(static_cast<uint32_t>(l));
        if (along_a) {
          wall[c].push_back({A[i], A[i + 1], B[j]});
          ++i;
        } else {
          wall[c].push_back({A[i], B[j + 1], B[j]});
          ++j;
        }
      }
    }
  }
  for (const Cell& cell : d.cells) {
    for (const ChainSide& s : cell.outer.sides) used[s.chain] = 1;
    for (const CellRing& h : cell.holes)
      for (const ChainSide& s : h.sides) used[s.chain] = 1;
  }
  for (size_t c = 0; c < nc; ++c)
    if (used[c]) out.unique_wall_triangles += wall[c].size();
  // Volumes.
  for (const Cell& cell : d.cells) {
    LoftedPattern::Volume v;
    v.id = cell.id;
    v.first = out.triangles.size();
    v.neighbours = cell.neighbours;
    v.outside = cell.outside;
    std::vector<const CellRing*> rings{&cell.outer};
    for (const CellRing& h : cell.holes) rings.push_back(&h);
    for (const CellRing* r : rings)
      for (const ChainSide& s : r->sides) {
        for (const auto& t : wall[s.chain]) {
          if (s.dir > 0) out.triangles.push_back(t);
          else out.triangles.push_back({t[0], t[2], t[1]});
        }
        out.triangle_chain.insert(out.triangle_chain.end(), wall[s.chain].size(), static_cast<int32_t>(s.chain));
        out.triangle_level.insert(out.triangle_level.end(), wall_level[s.chain].begin(), wall_level[s.chain].end());
      }
    out.wall_triangles += out.triangles.size() - v.first;
    for (size_t l : {size_t{0}, nv - 1}) {
      std::vector<std::vector<Vec2>> loops;
      std::vector<std::vector<int>> ids;
      for (const CellRing* r : rings) {
        std::vector<Vec2> lp;
        std::vector<int> li;
        for (const ChainSide& s : r->sides) {
          const auto& S = sample_id[s.chain][l];
          const size_t n = S.size();
          for (size_t i = 0; i + 1 < n; ++i) {
            uint32_t id = s.dir > 0 ? S[i] : S[n - 1 - i];
            li.push_back(static_cast<int>(id));
            lp.push_back({out.vertices[id].x, out.vertices[id].y});
          }
        }
        loops.push_back(std::move(lp));
        ids.push_back(std::move(li));
      }
      std::vector<std::array<int, 3>> tris;
      try {
        tris = cells::triangulate_polygon(loops, ids);
      } catch (const std::runtime_error& e) {
        fail_input(file, "cell " + std::to_string(cell.id) + ": cannot triangulate its end cap: " + e.what());
      }
      if (tris.empty()) fail_input(file, "cell " + std::to_string(cell.id) + ": its end cap has no area");
      double area = 0;
      for (const auto& t : tris) {
        const Vec3 a = out.vertices[t[0]], b = out.vertices[t[1]], c = out.vertices[t[2]];
        area += 0.5 * ((b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y));
        if (l == 0)
          out.triangles.push_back({uint32_t(t[0]), uint32_t(t[1]), uint32_t(t[2])});  // up, +z
        else
          out.triangles.push_back({uint32_t(t[0]), uint32_t(t[2]), uint32_t(t[1])});  // down, -z
      }
      if (l == 0) v.top_area = area;
      out.cap_triangles += tris.size();
      out.triangle_chain.insert(out.triangle_chain.end(), tris.size(), -1);
      out.triangle_level.insert(out.triangle_level.end(), tris.size(), static_cast<uint32_t>(l));
    }
    v.count = out.triangles.size() - v.first;
    measure_volume(out, v);
    if (!(v.volume > 0))
      fail_input(file, "cell " + std::to_string(cell.id) + ": its volume is not positive (" + std::to_string(v.volume) + ")");
    out.volumes.push_back(std::move(v));
  }
  return out;
}

void measure_volume(const LoftedPattern& p, LoftedPattern::Volume& v) {
  const Vec3 ref = p.vertices[p.triangles[v.first][0]];
  double vol = 0;
  Vec3 cen;
  for (size_t t = v.first; t < v.first + v.count; ++t) {
    const Vec3 a = p.vertices[p.triangles[t][0]] - ref, b = p.vertices[p.triangles[t][1]] - ref,
               c = p.vertices[p.triangles[t][2]] - ref;
    double w = dot(a, cross(b, c)) / 6.0;
    vol += w;
    cen += (a + b + c) * (w / 4.0);
  }
  v.volume = vol;
  v.centroid = cen / vol + ref;
}

std::string pattern_obj_bytes(const LoftedPattern& p, const std::vector<std::string>& header) {
  std::string s;
  s.reserve(p.vertices.size() * 48 + p.triangles.size() * 24);
  for (const std::string& h : header) s += "# " + h + "\n";
  auto num = [&](double x) { s += shortest_number(x); };
  for (const Vec3& v : p.vertices) {
    s += "v ";
    num(v.x);
    s += ' ';
    num(v.y);
    s += ' ';
    num(v.z);
    s += '\n';
  }
  for (const auto& v : p.volumes) {
    s += "o volume_" + std::to_string(v.id) + "\n";
    for (size_t t = v.first; t < v.first + v.count; ++t) {
      const auto& tri = p.triangles[t];
      s += "f " + std::to_string(tri[0] + 1) + " " + std::to_string(tri[1] + 1) + " " + std::to_string(tri[2] + 1) + "\n";
    }
  }
  return s;
}

Json library_json(const std::string& library_path, const std::vector<std::string>& patterns) {
  struct Row {
    std::string texture, material;
    Vec2 uv;
    std::string rel, sha;
  };
  std::vector<Row> rows;
  const fs::path base = fs::absolute(library_path).lexically_normal().parent_path();
  for (const std::string& pj : patterns) {
    Pattern p = read_pattern(pj);  // validates the pattern and its OBJ
    Row r;
    r.texture = p.texture;
    r.material = p.material;
    r.uv = p.impact_uv;
    r.rel = fs::absolute(pj).lexically_normal().lexically_proximate(base).generic_string();
    r.sha = sha256_hex(read_file(pj));
    rows.push_back(std::move(r));
  }
  std::sort(rows.begin(), rows.end(), [](const Row& a, const Row& b) {
    return std::tie(a.texture, a.material, a.uv.y, a.uv.x, a.rel) < std::tie(b.texture, b.material, b.uv.y, b.uv.x, b.rel);
  });
  for (size_t i = 1; i < rows.size(); ++i)
    if (rows[i].rel == rows[i - 1].rel) fail_usage("pattern " + rows[i].rel + " is given twice");
  Json j = make_header("crackkit.library", 1, "crackmesh");
  Json entries = Json::array();
  std::map<std::string, int> textures, materials;
  for (const Row& r : rows) {
    entries.push_back({{"texture", r.texture},
                       {"material", r.material},
                       {"impact", Json::array({r.uv.x, r.uv.y})},
                       {"pattern", r.rel},
                       {"pattern_sha256", r.sha}});
    ++textures[r.texture];
    ++materials[r.material];
  }
  j["entries"] = entries;
  j["textures"] = textures;
  j["materials"] = materials;
  return j;
}

void draw_pattern_png(const LoftedPattern& p, const std::string& path, double explode) {
  // Each volume pushed out from the pattern's centre (in x, y), then viewed
  // from above at a slant: rotate about z by 30 degrees, tilt 55 degrees.
  const Bounds box = bounds_of(p.vertices);
  const Vec3 mid = (box.lo + box.hi) * 0.5;
  const double ca = std::cos(M_PI / 6), sa = std::sin(M_PI / 6), ct = std::cos(55 * M_PI / 180), stt = std::sin(55 * M_PI / 180);
  auto view = [&](Vec3 q) {
    Vec3 r{ca * q.x - sa * q.y, sa * q.x + ca * q.y, q.z};
    return Vec3{r.x, ct * r.y + stt * r.z, -stt * r.y + ct * r.z};  // x right, y up on screen, z towards the viewer
  };
  struct Tri {
    std::array<Vec3, 3> s;
    double depth;
    float shade;
    int vol;
  };
  std::vector<Tri> tris;
  const Vec3 light = normalized(Vec3{-0.3, 0.5, 0.8});
  for (const auto& v : p.volumes) {
    Vec3 off{(v.centroid.x - mid.x) * explode, (v.centroid.y - mid.y) * explode, 0};
    for (size_t t = v.first; t < v.first + v.count; ++t) {
      Tri tr;
      for (int c = 0; c < 3; ++c) tr.s[c] = view(p.vertices[p.triangles[t][c]] + off);
      Vec3 n = cross(tr.s[1] - tr.s[0], tr.s[2] - tr.s[0]);
      if (n.z <= 0) continue;  // facing away
      tr.shade = static_cast<float>(0.35 + 0.65 * std::max(0.0, dot(normalized(n), light)));
      tr.depth = (tr.s[0].z + tr.s[1].z + tr.s[2].z) / 3;
      tr.vol = v.id;
      tris.push_back(tr);
    }
  }
  std::stable_sort(tris.begin(), tris.end(), [](const Tri& a, const Tri& b) { return a.depth < b.depth; });
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (const Tri& t : tris)
    for (const Vec3& s : t.s) x0 = std::min(x0, s.x), y0 = std::min(y0, s.y), x1 = std::max(x1, s.x), y1 = std::max(y1, s.y);
  const int W = 1024, H = 768, pad = 16;
  const double sc = std::min((W - 2 * pad) / std::max(x1 - x0, 1e-12), (H - 2 * pad) / std::max(y1 - y0, 1e-12));
  Canvas cv(W, H, {0.12f, 0.12f, 0.14f});
  for (const Tri& t : tris) {
    std::vector<std::array<double, 2>> poly;
    for (const Vec3& s : t.s) poly.push_back({pad + (s.x - x0) * sc, H - pad - (s.y - y0) * sc});
    auto col = palette(t.vol);
    cv.fill_polygon(poly, {col[0] * t.shade, col[1] * t.shade, col[2] * t.shade}, 1.0f);
  }
  cv.save_png(path);
}

std::string pattern_json_path(const std::string& obj, const std::string& json) {
  if (obj == "-") fail_usage("-o: the pattern OBJ must be a file (PATTERN.json names it)");
  if (extension_lower(obj) != "obj") fail_usage("-o: " + obj + ": the pattern is written as OBJ; name it .obj");
  std::string json_path = json;
  if (json_path.empty()) json_path = fs::path(obj).replace_extension(".json").string();
  if (json_path == obj) fail_usage("--json: the side file would overwrite the OBJ (" + obj + ")");
  return json_path;
}

void check_pattern_side_file(const std::string& json_path) {
  // The side file's default name (PATTERN.obj -> PATTERN.json) may be some
  // other stage's file: overwrite only an earlier pattern.
  std::error_code ec;
  if (fs::exists(json_path, ec)) {
    std::string fmt;
    try {
      Json old = parse_json(read_file(json_path), json_path);
      if (old.is_object() && old.contains("format") && old["format"].is_string()) fmt = old["format"].get<std::string>();
    } catch (const Error&) {
    }
    if (fmt != "crackkit.pattern")
      fail_usage(json_path + " exists and is not a crackkit.pattern file" + (fmt.empty() ? "" : " (it is " + fmt + ")") +
                 "; refusing to overwrite it (give --json)");
  }
}

std::string pattern_relative(const std::string& json_path, const std::string& p) {
  if (p == "-") return "-";
  const fs::path json_dir = fs::absolute(json_path).lexically_normal().parent_path();
  return fs::absolute(p).lexically_normal().lexically_proximate(json_dir).generic_string();
}

void write_pattern(const LoftedPattern& lp, Json pj, const std::vector<std::string>& header, const std::string& obj_path,
                   const std::string& json_path) {
  const std::string obj = pattern_obj_bytes(lp, header);
  pj["obj"] = pattern_relative(json_path, obj_path);
  pj["obj_sha256"] = sha256_hex(obj);
  const Bounds box = bounds_of(lp.vertices);
  pj["extent"] = {{"min", Json::array({box.lo.x, box.lo.y, box.lo.z})}, {"max", Json::array({box.hi.x, box.hi.y, box.hi.z})}};
  Json vols = Json::array();
  double total = 0;
  for (const auto& v : lp.volumes) {
    vols.push_back({{"id", v.id},
                    {"triangles", Json::array({static_cast<long long>(v.first), static_cast<long long>(v.count)})},
                    {"volume", v.volume},
                    {"centroid", Json::array({v.centroid.x, v.centroid.y, v.centroid.z})},
                    {"top_area", v.top_area},
                    {"neighbours", v.neighbours},
                    {"outside", v.outside}});
    total += v.volume;
  }
  pj["volumes"] = vols;
  pj["total_volume"] = total;
  pj["stats"] = {{"vertices", static_cast<long long>(lp.vertices.size())},
                 {"triangles", static_cast<long long>(lp.triangles.size())},
                 {"wall_triangles", static_cast<long long>(lp.wall_triangles)},
                 {"wall_triangles_unique", static_cast<long long>(lp.unique_wall_triangles)},
                 {"cap_triangles", static_cast<long long>(lp.cap_triangles)}};
  const std::string pattern = dump_canonical(pj);
  // The OBJ first, PATTERN.json (which names it) last; remove the OBJ if the second write fails.
  write_file_atomic(obj_path, obj);
  try {
    write_file_atomic(json_path, pattern);
  } catch (...) {
    std::error_code ec;
    fs::remove(obj_path, ec);
    throw;
  }
}

MeshedPattern mesh_pattern(const CellsDoc& d, const std::string& file, const MeshParams& o) {
  if (!(o.simplify >= 0) || !std::isfinite(o.simplify))
    fail_usage("the simplification tolerance must be a finite number >= 0 (grid units)");
  if (o.walls != "auto" && o.walls != "loft" && o.walls != "straight")
    fail_usage("walls: \"" + o.walls + "\" is not auto, loft or straight");
  // One pattern from the chains simplified with tolerance tol: the chains
  // are simplified before any loft, so every variant (full, partial,
  // straight) lofts the same simplified chains.
  auto build = [&](double tol) {
    MeshedPattern b;
    CellsDoc s = d;
    b.simp = simplify_chains(s, tol);
    b.walls = o.walls == "straight" ? "straight" : "loft";
    b.lofted_layers = o.walls == "straight" ? 1 : s.layers.size();
    if (o.walls == "auto" && s.layers.size() > 1) {
      FullDepthLoft full = loft_full_depth(s, file);
      b.lp = std::move(full.lp);
      b.routes_kept = full.kept;
      const int crossed = full.crossed;
      if (crossed >= 0) {
        // Keep as much of the 3D pattern as stays valid: loft through the
        // first k layers only (the k-th extended straight to the slab's
        // bottom), for the largest k whose volumes do not cross themselves.
        b.reason = "lofted volume " + std::to_string(crossed) + " intersected itself with all " +
                   std::to_string(s.layers.size()) + " layers";
        b.lofted_layers = 1;
        for (size_t k = s.layers.size() - 1; k >= 2; --k) {
          CellsDoc part = s;
          part.layers.resize(k);
          FullDepthLoft q = loft_full_depth(part, file);
          if (q.crossed < 0) {
            b.lp = std::move(q.lp);
            b.routes_kept = full.kept + q.kept;
            b.lofted_layers = k;
            break;
          }
        }
        if (b.lofted_layers == 1) {
          b.lp = loft_cells(s, file, true);
          b.walls = "straight";
          b.routes_kept = 0;
        }
        std::string what = b.lofted_layers == 1
                               ? "writing straight walls from layer " + std::to_string(s.layers.front().index)
                               : "lofting through the first " + std::to_string(b.lofted_layers) +
                                     " layers only, straight below";
        b.warning = "lofted volume " + std::to_string(crossed) +
                    " intersects itself (its layers' cracks move past each other); " + what;
      }
    } else {
      b.lp = loft_cells(s, file, o.walls == "straight");
    }
    return b;
  };
  MeshedPattern best = build(o.simplify);
  // The wall budget counts each wall triangle once, however many volumes
  // share it: what the fracture's one pass cuts the target against (the
  // OBJ, which writes every volume whole, has shared walls twice).
  // A pattern with many short chains (glassy textures) can
  // stay over it at the asked tolerance; coarser tolerances are tried, up to
  // 4 times the asked one, and the first pattern within budget (else the
  // leanest) is kept. PATTERN.json records the tolerance used.
  const double max_tol = o.simplify * 4;
  for (double tol = o.simplify; o.wall_budget > 0 && o.simplify > 0 && best.lp.unique_wall_triangles > o.wall_budget &&
                                tol < max_tol;) {
    tol = std::min(tol * 1.25, max_tol);
    MeshedPattern b = build(tol);
    if (b.lp.unique_wall_triangles < best.lp.unique_wall_triangles) best = std::move(b);
  }
  // Still over budget at the coarsest tolerance: the pattern has so many
  // cells that its chains are single segments already, and every lofted
  // layer adds a band of wall triangles. The deepest layers (the coarsest
  // detail) go first, until the pattern fits; PATTERN.json says why.
  if (o.wall_budget > 0 && best.lp.unique_wall_triangles > o.wall_budget && best.walls == "loft" && best.lofted_layers > 1) {
    CellsDoc s = d;
    simplify_chains(s, best.simp.tolerance);
    const size_t had = best.lofted_layers;
    for (size_t k = had - 1; k >= 1 && best.lp.unique_wall_triangles > o.wall_budget; --k) {
      LoftedPattern q;
      size_t kept = 0;
      if (k == 1) {
        q = loft_cells(s, file, true);
      } else {
        CellsDoc part = s;
        part.layers.resize(k);
        FullDepthLoft full = loft_full_depth(part, file);
        if (full.crossed >= 0) continue;
        q = std::move(full.lp);
        kept = full.kept;
      }
      best.lp = std::move(q);
      best.routes_kept = kept;
      best.lofted_layers = k;
      if (k == 1) best.walls = "straight";
      best.reason = "over the wall budget of " + std::to_string(o.wall_budget) + " triangles when lofted through " +
                    std::to_string(had) + " layers";
      best.warning = best.reason + (k == 1 ? std::string("; writing straight walls")
                                           : "; lofting through the first " + std::to_string(k) + " layers only");
    }
  }
  if (o.wall_budget > 0 && best.lp.unique_wall_triangles > o.wall_budget) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "%zu distinct wall triangles, over the budget of %zu even at tolerance %g",
                  best.lp.unique_wall_triangles, o.wall_budget, best.simp.tolerance);
    best.budget_warning = buf;
  }
  best.lp = roughen_walls(best.lp, o.roughness, o.wall_budget, &best.rough);
  return best;
}

namespace {
// The impact's (u, v) as the cells carry it: the PSLG's pass-through, else
// the impact node over the grid, else the centre.
Json impact_uv_of(const CellsDoc& d) {
  Json uv = d.info.contains("impact_uv") ? d.info["impact_uv"] : Json(nullptr);
  if (uv.is_null() && d.has_grid) uv = Json::array({d.impact.x / (d.grid_w - 1), d.impact.y / (d.grid_h - 1)});
  if (uv.is_null()) uv = Json::array({0.5, 0.5});
  return uv;
}
std::string info_string(const CellsDoc& d, const char* key, const char* dflt) {
  return d.info.contains(key) && d.info[key].is_string() ? d.info[key].get<std::string>() : dflt;
}
}  // namespace

Pattern pattern_of(const MeshedPattern& m, const CellsDoc& d) {
  const LoftedPattern& lp = m.lp;
  Pattern p;
  p.texture = info_string(d, "texture", "unknown");
  p.texture_sha256 = info_string(d, "texture_sha256", "");
  p.material = info_string(d, "material", "unknown");
  p.mode = info_string(d, "mode", "");
  const Json uv = impact_uv_of(d);
  p.impact_uv = {uv[0].get<double>(), uv[1].get<double>()};
  p.depth = d.depth;
  for (const CellsLayer& L : d.layers) p.layer_depths.push_back(L.depth);
  p.levels_z = lp.level_z;
  if (d.has_grid) p.grid_w = d.grid_w, p.grid_h = d.grid_h;
  p.wall_triangles = static_cast<long long>(lp.wall_triangles);
  for (const LoftedPattern::Volume& lv : lp.volumes) {
    PatternVolume v;
    v.id = lv.id;
    v.mesh = volume_mesh(lp.vertices, lp.triangles, lv.first, lv.count);
    v.volume = lv.volume;
    v.centroid = lv.centroid;
    v.neighbours = lv.neighbours;
    v.first_triangle = static_cast<int>(lv.first);
    v.triangle_count = static_cast<int>(lv.count);
    v.outside = lv.outside;
    p.volumes.push_back(std::move(v));
  }
  p.extent = volumes_extent(p.volumes);
  return p;
}

void run_crackmesh(const MeshOptions& o, const WarningSink& warn) {
  if (o.library) {
    if (o.inputs.empty()) fail_usage("--library needs at least one PATTERN.json");
    for (const std::string& in : o.inputs) check_not_same_file(in, o.output);
    Json j = library_json(o.output, o.inputs);
    write_file_atomic(o.output, dump_canonical(j));
    return;
  }
  if (o.inputs.size() != 1) fail_usage("give exactly one CELLS.json (or --library with PATTERN.json files)");
  const std::string& input = o.inputs[0];
  const std::string json_path = pattern_json_path(o.output, o.json);
  check_not_same_file(input, o.output);
  check_not_same_file(input, json_path);
  check_pattern_side_file(json_path);
  const std::string file = display_name(input);
  std::string bytes = read_file(input);
  Json j = parse_json(bytes, file);
  check_header(j, "crackkit.cells", 1, file);
  CellsDoc d = cells_from_json(j, file);
  if (!(o.simplify >= 0) || !std::isfinite(o.simplify))
    fail_usage("--simplify: the tolerance must be a finite number >= 0 (grid units)");
  if (o.walls != "auto" && o.walls != "loft" && o.walls != "straight")
    fail_usage("--walls: \"" + o.walls + "\" is not auto, loft or straight");
  if (!(o.roughness.amplitude >= 0) || !std::isfinite(o.roughness.amplitude))
    fail_usage("--roughness: the amplitude must be a finite number >= 0 (pattern units)");
  if (!(o.roughness.scale > 0) || !std::isfinite(o.roughness.scale))
    fail_usage("--roughness-scale: the scale must be a finite number > 0 (pattern units)");

  MeshParams params;
  params.walls = o.walls;
  params.simplify = o.simplify;
  params.wall_budget = o.wall_budget;
  params.roughness = o.roughness;
  MeshedPattern best = mesh_pattern(d, file, params);
  if (warn) {
    if (!best.warning.empty()) warn(file + ": " + best.warning);
    if (!best.budget_warning.empty()) warn(file + ": " + best.budget_warning);
  }
  LoftedPattern& lp = best.lp;
  const std::string& walls = best.walls;
  const std::string& reason = best.reason;
  const size_t lofted_layers = best.lofted_layers;
  const SimplifyStats& simp = best.simp;

  auto rel = [&](const std::string& p) { return pattern_relative(json_path, p); };
  const std::string in_sha = sha256_hex(bytes);
  std::vector<std::string> header = {
      "crackkit pattern: one closed volume per object, pattern space (impact at the origin, y = -rows,",
      "surface z = 0, depth along -z, 1 unit = the grid's width)",
      "generator: " + make_header("x", 1, "crackmesh")["generator"].get<std::string>(),
      "source: " + rel(input) + " sha256 " + in_sha,
  };

  Json pj = make_header("crackkit.pattern", 1, "crackmesh");
  pj["source"] = {{"cells", rel(input)}, {"sha256", in_sha}};
  auto info = [&](const char* k, Json dflt) { return d.info.contains(k) ? d.info[k] : dflt; };
  pj["texture"] = info("texture", "unknown");
  pj["texture_sha256"] = info("texture_sha256", "");
  pj["material"] = info("material", "unknown");
  pj["mode"] = info("mode", "");
  pj["crush"] = info("crush", nullptr);
  pj["impact_uv"] = impact_uv_of(d);
  pj["impact_node"] = Json::array({d.impact.x, d.impact.y});
  if (d.has_grid) pj["grid"] = Json::array({d.grid_w, d.grid_h});
  pj["scale"] = lp.scale;
  pj["depth"] = d.depth;
  Json ld = Json::array();
  for (const CellsLayer& L : d.layers) ld.push_back(L.depth);
  pj["layer_depths"] = ld;
  Json lz = Json::array();
  for (double z : lp.level_z) lz.push_back(z);
  pj["levels_z"] = lz;
  pj["walls"] = walls;
  pj["walls_asked"] = o.walls;
  pj["walls_layers"] = static_cast<int>(lofted_layers);
  if (walls == "loft" && o.walls == "auto") pj["walls_routes_kept"] = static_cast<long long>(best.routes_kept);
  if (!reason.empty()) pj["walls_reason"] = reason;
  pj["simplify"] = {{"tolerance", simp.tolerance},
                    {"tolerance_asked", o.simplify},
                    {"wall_budget", static_cast<long long>(o.wall_budget)},
                    {"points_before", static_cast<long long>(simp.points_before)},
                    {"points_after", static_cast<long long>(simp.points_after)},
                    {"refused", static_cast<long long>(simp.refused)},
                    {"max_deviation", simp.max_deviation}};
  if (o.roughness.amplitude > 0)  // absent: flat walls (the pattern as before roughness existed)
    pj["roughness"] = {{"amplitude", o.roughness.amplitude},
                       {"scale", o.roughness.scale},
                       {"seed", o.roughness.seed},
                       {"splits", static_cast<long long>(best.rough.splits)},
                       {"displaced", static_cast<long long>(best.rough.displaced)},
                       {"max_displacement", best.rough.max_displacement},
                       {"reduced_volumes", static_cast<long long>(best.rough.reduced_volumes)}};
  if (!o.debug_png.empty()) draw_pattern_png(lp, o.debug_png);
  write_pattern(lp, std::move(pj), header, o.output, json_path);
}

}  // namespace crackkit
