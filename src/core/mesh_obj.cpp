// Wavefront OBJ (+ MTL) in and out.
//
// Why not OpenMesh's OBJ reader (which OFF/PLY/STL do use): it parses
// coordinates as float, keeps one normal per vertex (per-corner normals are
// lost), drops "o" object and "usemtl" material names (it keeps only a Kd
// colour), and silently skips a "v" line it cannot parse, shifting every later
// index. crackkit's pattern and piece OBJs rely on all four (double
// coordinates, one object per volume, per-corner attributes, material names),
// so OBJ is read here: only v, vt, vn, f, o, usemtl and mtllib matter and
// everything else (g, s, l, p, curves) is ignored.
#include <algorithm>
#include <deque>
#include <filesystem>
#include <map>
#include <string_view>

#include "crackkit/error.hpp"
#include "crackkit/files.hpp"
#include "crackkit/parallel.hpp"
#include "mesh_detail.hpp"

namespace fs = std::filesystem;

namespace crackkit::detail {

namespace {

// Into `out` (cleared), so a caller reading many lines reuses one vector.
void split_ws(std::string_view s, std::vector<std::string_view>& out) {
  out.clear();
  size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && (s[i] == ' ' || s[i] == '\t')) ++i;
    size_t j = i;
    while (j < s.size() && s[j] != ' ' && s[j] != '\t') ++j;
    if (j > i) out.push_back(s.substr(i, j - i));
    i = j;
  }
}
std::vector<std::string_view> split_ws(std::string_view s) {
  std::vector<std::string_view> out;
  split_ws(s, out);
  return out;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

// Whole token as a double; from_chars does not take a leading '+'.
bool parse_double(std::string_view t, double& v) {
  if (!t.empty() && t[0] == '+') t.remove_prefix(1);
  auto r = std::from_chars(t.data(), t.data() + t.size(), v);
  return r.ec == std::errc() && r.ptr == t.data() + t.size();
}

bool parse_long(std::string_view t, long& v) {
  if (!t.empty() && t[0] == '+') t.remove_prefix(1);
  auto r = std::from_chars(t.data(), t.data() + t.size(), v);
  return r.ec == std::errc() && r.ptr == t.data() + t.size();
}

// Lines with their 1-based numbers; a trailing backslash continues a line.
template <class F>
void for_each_line(std::string_view bytes, F&& f) {
  size_t pos = 0;
  int number = 0;
  std::string joined;
  int joined_start = 0;
  while (pos < bytes.size()) {
    size_t nl = bytes.find('\n', pos);
    if (nl == std::string::npos) nl = bytes.size();
    std::string_view line(bytes.data() + pos, nl - pos);
    pos = nl + 1;
    ++number;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (!line.empty() && line.back() == '\\') {
      if (joined.empty()) joined_start = number;
      joined.append(line.substr(0, line.size() - 1)).push_back(' ');
      continue;
    }
    if (!joined.empty()) {
      joined.append(line);
      f(std::string_view(joined), joined_start);
      joined.clear();
      continue;
    }
    f(line, number);
  }
  if (!joined.empty()) f(std::string_view(joined), joined_start);
}

struct MtlEntry {
  std::array<double, 4> colour{0.8, 0.8, 0.8, 1.0};
  std::string texture;
};

// Reads the MTL materials OBJ refers to. A missing or unreadable .mtl is not
// an error (OBJ files travel without theirs all the time): the materials then
// keep their names and the default colour.
void read_mtl(const std::string& path, std::map<std::string, MtlEntry>& out) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return;
  std::string bytes;
  try {
    bytes = read_file(path);
  } catch (const Error&) {
    return;
  }
  MtlEntry* cur = nullptr;
  for_each_line(bytes, [&](std::string_view line, int) {
    line = trim(line);
    if (line.empty() || line[0] == '#') return;
    auto tok = split_ws(line);
    if (tok[0] == "newmtl" && tok.size() >= 2) {
      std::string name(trim(line.substr(6)));
      cur = &out[name];
    } else if (!cur) {
      return;
    } else if (tok[0] == "Kd" && tok.size() >= 4) {
      double c[3];
      bool ok = true;
      for (int i = 0; i < 3; ++i) ok = ok && parse_double(tok[i + 1], c[i]) && std::isfinite(c[i]);
      if (ok) cur->colour = {c[0], c[1], c[2], cur->colour[3]};
    } else if (tok[0] == "d" && tok.size() >= 2) {
      double d;
      if (parse_double(tok[1], d) && std::isfinite(d)) cur->colour[3] = d;
    } else if (tok[0] == "Tr" && tok.size() >= 2) {
      double t;
      if (parse_double(tok[1], t) && std::isfinite(t)) cur->colour[3] = 1.0 - t;
    } else if (tok[0] == "map_Kd" && tok.size() >= 2) {
      cur->texture = std::string(tok.back());  // options such as -s come first
    }
  });
}

struct RawFace {
  int line;
  int part;
  int material;  // index into material_names
  long np, nt, nn;  // pool sizes when the face was read (for negative indices)
  size_t first, count;  // its corners in read_obj's `corners`: raw OBJ indices, 0 = absent
};

}  // namespace

std::vector<NamedMesh> read_obj(const std::string& file, std::string_view bytes, size_t chunk_bytes) {
  std::vector<Vec3> pos, nrm;
  std::vector<Vec2> uv;
  std::vector<RawFace> faces;
  std::vector<std::array<long, 3>> corners;  // every face's, in order (one vector, not one per face)
  std::vector<std::string> part_names{""};
  std::vector<std::string> material_names;
  std::map<std::string, int> material_ids;
  std::vector<std::string> mtllibs;
  int part = 0, material = -1;
  bool part_used = false;

  auto fail_line = [&](int line, const std::string& what) {
    fail_input(file, "line " + std::to_string(line) + ": " + what);
  };
  auto numbers = [&](const std::vector<std::string_view>& tok, size_t need, size_t max, int line,
                     const char* what) {
    std::array<double, 3> v{0, 0, 0};
    if (tok.size() < need + 1) fail_line(line, std::string("expected ") + std::to_string(need) + " numbers after '" + what + "'");
    for (size_t i = 0; i < std::min(max, tok.size() - 1); ++i) {
      if (!parse_double(tok[i + 1], v[i]))
        fail_line(line, "cannot parse '" + std::string(tok[i + 1]) + "' as a number");
      if (!std::isfinite(v[i]))
        fail_line(line, std::string("non-finite ") +
                            (std::string_view(what) == "v" ? "vertex coordinate"
                                                           : std::string_view(what) == "vt" ? "texture coordinate" : "normal"));
    }
    return v;
  };

  // Names end up in glTF (JSON) and MTL files, which must be UTF-8 (FINDINGS F11).
  auto valid_utf8 = [](std::string_view t) {
    bool ascii = true;  // the common case, checked first in one branch-free pass
    for (char ch : t) ascii &= static_cast<unsigned char>(ch) < 0x80;
    if (ascii) return true;
    for (size_t i = 0; i < t.size();) {
      unsigned char c = static_cast<unsigned char>(t[i]);
      size_t n = c < 0x80 ? 1 : (c >> 5) == 6 ? 2 : (c >> 4) == 14 ? 3 : (c >> 3) == 30 ? 4 : 0;
      if (n == 0 || i + n > t.size()) return false;
      for (size_t k = 1; k < n; ++k)
        if ((static_cast<unsigned char>(t[i + k]) >> 6) != 2) return false;
      i += n;
    }
    return true;
  };
  // The lines, in chunks over threads (a big mesh is mostly "v X Y Z",
  // "vt U V", "vn X Y Z" and "f A B C" lines with plain or A/B/C indices):
  // each chunk reads those in place into pools of its own and records every
  // line's kind; any other line, and any line the fast reading does not take
  // exactly, is kept for the replay. The replay then goes through the lines
  // in file order on one thread: the chunks' pools appended as their lines
  // come, the kept lines read by the general code below (which holds the
  // state: objects, materials, and gives the errors, so the first error in the
  // file is the one reported). The result does not depend on the chunking.
  const bool ascii = valid_utf8(bytes);  // then no line needs the check
  enum Kind : uint8_t { kV, kVt, kVn, kF, kKept, kBlank };
  struct Kept {
    int line;  // in its chunk, 1-based
    std::string_view text;
  };
  struct Chunk {
    size_t begin = 0, end = 0;
    int first_line = 1;  // its first line's number in the file (1-based)
    std::vector<uint8_t> kinds;
    std::vector<Vec3> pos, nrm;
    std::vector<Vec2> uv;
    std::vector<std::array<long, 3>> corners;
    std::vector<std::pair<int, uint32_t>> faces;  // (line in chunk, corner count)
    std::vector<Kept> kept;
    std::deque<std::string> joined;  // backslash-continued lines, kept by their text (stable addresses)
  };
  auto fast_line = [&](std::string_view s, Chunk& ch) -> Kind {
    const size_t key_len = s.size() > 3 && s[0] == 'v' && (s[1] == 't' || s[1] == 'n') ? 2 : 1;
    if (!(s.size() > key_len + 1 && (s[0] == 'v' || s[0] == 'f') && s[key_len] == ' ')) return kKept;
    const char* p = s.data() + key_len + 1;
    const char* e = s.data() + s.size();
    auto blank = [&] {
      while (p < e && (*p == ' ' || *p == '\t')) ++p;
    };
    auto ends_token = [&] { return p == e || *p == ' ' || *p == '\t'; };
    if (s[0] == 'v') {
      // v: 3 numbers; vn: 3; vt: 1 to 3 (w, the third, is not kept).
      const int least = key_len == 2 && s[1] == 't' ? 1 : 3;
      double v[3] = {0, 0, 0};
      bool ok = true;
      for (int got = 0; got < 3 && ok; ++got) {
        blank();
        if (p == e && got >= least) break;
        auto r = std::from_chars(p, e, v[got]);
        ok = r.ec == std::errc() && r.ptr != p && std::isfinite(v[got]);
        p = r.ptr;
        ok = ok && ends_token();
      }
      blank();
      if (!ok || p != e) return kKept;
      if (key_len == 1) return ch.pos.push_back({v[0], v[1], v[2]}), kV;
      if (s[1] == 'n') return ch.nrm.push_back({v[0], v[1], v[2]}), kVn;
      return ch.uv.push_back({v[0], 1.0 - v[1]}), kVt;  // OBJ is v-up, Mesh is glTF's v-down
    }
    const size_t first = ch.corners.size();
    bool ok = true;
    while (ok) {
      blank();
      if (p == e) break;
      std::array<long, 3> c{0, 0, 0};
      for (int k = 0; k < 3 && ok; ++k) {
        auto r = std::from_chars(p, e, c[k]);
        ok = r.ec == std::errc() && r.ptr != p && c[k] != 0;
        p = r.ptr;
        if (!ok || ends_token()) break;
        ok = *p == '/' && k < 2;
        ++p;
      }
      ok = ok && ends_token();
      if (ok) ch.corners.push_back(c);
    }
    const size_t count = ch.corners.size() - first;
    if (ok && count >= 3) return kF;
    ch.corners.resize(first);
    return kKept;
  };
  auto read_chunk = [&](Chunk& ch) {
    std::string_view part(bytes.data() + ch.begin, ch.end - ch.begin);
    for_each_line(part, [&](std::string_view raw, int local) {
      std::string_view s = trim(raw);
      if (s.empty() || s[0] == '#') return ch.kinds.push_back(kBlank);
      Kind k = ascii || valid_utf8(s) ? fast_line(s, ch) : kKept;
      if (k == kF) ch.faces.push_back({local, static_cast<uint32_t>(ch.corners.size())});
      if (k == kKept) {
        if (s.data() < bytes.data() || s.data() >= bytes.data() + bytes.size()) {  // a joined line
          ch.joined.emplace_back(s);
          s = ch.joined.back();
        }
        ch.kept.push_back({local, s});
      }
      ch.kinds.push_back(k);
    });
  };
  // Chunks of about `chunk_bytes` (at most 1024), each cut after a newline
  // that does not continue its line (no backslash before it, as
  // for_each_line reads them); each chunk's first line number from the
  // newlines in the chunks before it.
  auto line_ends_at = [&](size_t cut) {  // bytes[cut - 1] ends a line that goes on no further
    if (bytes[cut - 1] != '\n') return false;
    size_t k = cut - 1;
    if (k > 0 && bytes[k - 1] == '\r') --k;
    return k == 0 || bytes[k - 1] != '\\';
  };
  std::vector<Chunk> chunks(std::clamp<size_t>(bytes.size() / std::max<size_t>(chunk_bytes, 1), 1, 1024));
  for (size_t i = 0, at = 0; i < chunks.size(); ++i) {
    chunks[i].begin = at;
    size_t cut = i + 1 == chunks.size() ? bytes.size() : std::max(at, bytes.size() * (i + 1) / chunks.size());
    while (cut < bytes.size() && (cut == 0 || !line_ends_at(cut))) ++cut;
    chunks[i].end = at = cut;
  }
  std::vector<size_t> newlines(chunks.size());
  parallel_for(chunks.size(), 0, [&](size_t i, unsigned) {
    read_chunk(chunks[i]);
    newlines[i] = static_cast<size_t>(std::count(bytes.data() + chunks[i].begin, bytes.data() + chunks[i].end, '\n'));
  });
  for (size_t i = 1; i < chunks.size(); ++i) chunks[i].first_line = chunks[i - 1].first_line + static_cast<int>(newlines[i - 1]);

  std::vector<std::string_view> tok;
  auto general = [&](std::string_view s, int line) {
    if (!ascii && !valid_utf8(s)) fail_line(line, "not valid UTF-8 text");
    split_ws(s, tok);
    std::string_view key = tok[0];
    if (key == "v") {
      auto v = numbers(tok, 3, 3, line, "v");
      pos.push_back({v[0], v[1], v[2]});
    } else if (key == "vt") {
      auto v = numbers(tok, 1, 2, line, "vt");
      uv.push_back({v[0], 1.0 - v[1]});  // OBJ is v-up, Mesh is glTF's v-down
    } else if (key == "vn") {
      auto v = numbers(tok, 3, 3, line, "vn");
      nrm.push_back({v[0], v[1], v[2]});
    } else if (key == "f") {
      if (tok.size() < 4) fail_line(line, "face with fewer than 3 vertices");
      RawFace f{line, part, material, static_cast<long>(pos.size()), static_cast<long>(uv.size()),
                static_cast<long>(nrm.size()), corners.size(), tok.size() - 1};
      for (size_t i = 1; i < tok.size(); ++i) {
        std::array<long, 3> c{0, 0, 0};
        std::string_view t = tok[i];
        for (int k = 0; k < 3; ++k) {
          size_t slash = t.find('/');
          std::string_view field = t.substr(0, slash);
          if (!field.empty() && (!parse_long(field, c[k]) || c[k] == 0))
            fail_line(line, "bad face vertex '" + std::string(tok[i]) + "'");
          if (k == 0 && field.empty()) fail_line(line, "bad face vertex '" + std::string(tok[i]) + "'");
          if (slash == std::string_view::npos) break;
          t.remove_prefix(slash + 1);
          if (k == 2) fail_line(line, "bad face vertex '" + std::string(tok[i]) + "'");
        }
        corners.push_back(c);
      }
      faces.push_back(std::move(f));
      part_used = true;
    } else if (key == "o") {
      // A new object starts a part; an "o" before any face renames the
      // current (still empty) one.
      std::string name(trim(s.substr(1)));
      if (part_used) {
        part_names.push_back(name);
        part = static_cast<int>(part_names.size()) - 1;
      } else {
        part_names[static_cast<size_t>(part)] = name;
      }
      part_used = false;
    } else if (key == "usemtl") {
      std::string name(trim(s.substr(6)));
      if (name.empty()) fail_line(line, "usemtl without a name");
      auto it = material_ids.find(name);
      if (it == material_ids.end()) {
        it = material_ids.emplace(name, static_cast<int>(material_names.size())).first;
        material_names.push_back(name);
      }
      material = it->second;
    } else if (key == "mtllib") {
      for (size_t i = 1; i < tok.size(); ++i) mtllibs.emplace_back(tok[i]);
    }
    // g, s, l, p, vp, curves, ...: not meshes' business here.
  };
  for (Chunk& ch : chunks) {
    size_t ip = 0, it = 0, in = 0, iface = 0, ik = 0;
    pos.reserve(pos.size() + ch.pos.size());
    uv.reserve(uv.size() + ch.uv.size());
    nrm.reserve(nrm.size() + ch.nrm.size());
    corners.reserve(corners.size() + ch.corners.size());
    size_t corner_at = 0;
    for (uint8_t k : ch.kinds) {
      switch (k) {
        case kV: pos.push_back(ch.pos[ip++]); break;
        case kVt: uv.push_back(ch.uv[it++]); break;
        case kVn: nrm.push_back(ch.nrm[in++]); break;
        case kF: {
          const auto& [local, corner_end] = ch.faces[iface++];
          faces.push_back({ch.first_line + local - 1, part, material, static_cast<long>(pos.size()),
                           static_cast<long>(uv.size()), static_cast<long>(nrm.size()), corners.size(),
                           corner_end - corner_at});
          corners.insert(corners.end(), ch.corners.begin() + static_cast<std::ptrdiff_t>(corner_at),
                         ch.corners.begin() + static_cast<std::ptrdiff_t>(corner_end));
          corner_at = corner_end;
          part_used = true;
          break;
        }
        case kKept: general(ch.kept[ik].text, ch.first_line + ch.kept[ik].line - 1), ++ik; break;
        default: break;
      }
    }
    ch = Chunk{};  // its memory back before the next
  }

  std::map<std::string, MtlEntry> mtl;
  fs::path dir = file == "<stdin>" ? fs::path() : fs::path(file).parent_path();
  for (const auto& lib : mtllibs) read_mtl((dir / lib).string(), mtl);

  // Resolve indices (OBJ allows positive indices to refer forward; negative
  // ones count back from the pool size at the face).
  auto resolve = [&](long raw, long count_then, size_t pool, int line, const char* what, const char* plural) -> long {
    if (raw == 0) return -1;
    long idx = raw > 0 ? raw - 1 : count_then + raw;
    if (idx < 0 || static_cast<size_t>(idx) >= pool)
      fail_line(line, std::string(what) + " index " + std::to_string(raw) + " out of range (file has " +
                          std::to_string(pool) + " " + plural + ")");
    return idx;
  };

  std::vector<CornerMesh> builders;
  std::vector<std::vector<int>> local_mat(part_names.size());  // global material -> local
  std::vector<std::vector<Material>> part_mats(part_names.size());
  builders.reserve(part_names.size());
  for (size_t i = 0; i < part_names.size(); ++i) builders.emplace_back(&pos, &uv, &nrm);
  std::vector<CornerMesh::Corner> cs;
  for (const RawFace& f : faces) {
    cs.clear();
    for (size_t ci = f.first; ci < f.first + f.count; ++ci) {
      const auto& c = corners[ci];
      CornerMesh::Corner k;
      k.p = resolve(c[0], f.np, pos.size(), f.line, "vertex", "vertices");
      k.t = resolve(c[1], f.nt, uv.size(), f.line, "texture coordinate", "texture coordinates");
      k.n = resolve(c[2], f.nn, nrm.size(), f.line, "normal", "normals");
      cs.push_back(k);
    }
    size_t p = static_cast<size_t>(f.part);
    auto& lm = local_mat[p];
    int g = f.material;  // -1 = no usemtl yet -> "default"
    size_t slot = static_cast<size_t>(g + 1);
    if (lm.size() <= slot) lm.resize(slot + 1, -1);
    if (lm[slot] < 0) {
      Material m;
      if (g >= 0) {
        m.name = material_names[static_cast<size_t>(g)];
        auto it = mtl.find(m.name);
        if (it != mtl.end()) {
          m.base_color = it->second.colour;
          m.base_color_texture = it->second.texture;
          if (!m.base_color_texture.empty())  // map_Kd is relative to the OBJ's folder
            m.base_color_texture_file = (dir / m.base_color_texture).lexically_normal().string();
        }
      }
      lm[slot] = static_cast<int>(part_mats[p].size());
      part_mats[p].push_back(m);
    }
    // Fan triangulation: OBJ polygons are meant to be convex and planar.
    for (size_t i = 1; i + 1 < cs.size(); ++i) builders[p].add_triangle(cs[0], cs[i], cs[i + 1], lm[slot]);
  }
  std::vector<NamedMesh> parts;
  for (size_t i = 0; i < part_names.size(); ++i) {
    if (builders[i].empty()) continue;
    NamedMesh nm;
    nm.name = part_names[i];
    nm.mesh = builders[i].build(part_mats[i]);
    parts.push_back(std::move(nm));
  }
  return parts;
}

namespace {

struct MaterialTable {
  std::vector<Material> list;  // unique by (name, colour, texture and its image), names made unique
  std::map<std::tuple<std::string, std::array<double, 4>, std::string, const void*, std::string>, int> index;
  std::map<std::string, int> name_uses;
  int add(const Material& m) {
    auto key = std::make_tuple(m.name, m.base_color, m.base_color_texture,
                               static_cast<const void*>(m.base_color_image.get()), m.base_color_texture_file);
    auto it = index.find(key);
    if (it != index.end()) return it->second;
    Material u = m;
    if (u.name.empty()) u.name = "material";
    for (char& c : u.name)
      if (c == ' ' || c == '\t' || c == '\n' || c == '\r') c = '_';
    std::string base = u.name;
    int& uses = name_uses[base];
    if (uses > 0) u.name = base + "_" + std::to_string(uses + 1);
    ++uses;
    int id = static_cast<int>(list.size());
    list.push_back(u);
    index.emplace(key, id);
    return id;
  }
};

void header(std::string& out, const std::vector<std::string>& comments) {
  for (const auto& c : comments) {
    size_t start = 0;
    for (;;) {
      size_t nl = c.find('\n', start);
      out += "# " + c.substr(start, nl == std::string::npos ? std::string::npos : nl - start) + "\n";
      if (nl == std::string::npos) break;
      start = nl + 1;
    }
  }
}

}  // namespace

void write_obj(const std::string& path, const std::vector<NamedMesh>& parts, const MeshWriteOptions& options) {
  const auto& header_comments = options.header_comments;
  MaterialTable table;
  std::vector<std::vector<int>> remap(parts.size());
  for (size_t p = 0; p < parts.size(); ++p)
    for (const Material& m : parts[p].mesh.materials) remap[p].push_back(table.add(m));
  bool any_material = false;
  for (const auto& p : parts) any_material = any_material || !p.mesh.tri_material.empty();
  const bool with_mtl = any_material && path != "-";
  fs::path mtl_path = fs::path(path).replace_extension(".mtl");

  std::string out;
  header(out, header_comments);
  if (with_mtl) out += "mtllib " + mtl_path.filename().string() + "\n";
  size_t base = 1;
  for (size_t p = 0; p < parts.size(); ++p) {
    const NamedMesh& part = parts[p];
    const Mesh& m = part.mesh;
    std::string name = part.name.empty() ? "part_" + std::to_string(p) : part.name;
    for (char& c : name)
      if (c == '\n' || c == '\r') c = ' ';
    out += "o " + name + "\n";
    for (const Vec3& v : m.positions) {
      Vec3 w = v + part.translation;
      out += "v " + fmt_double(w.x) + " " + fmt_double(w.y) + " " + fmt_double(w.z) + "\n";
    }
    for (const Vec2& t : m.uvs) out += "vt " + fmt_double(t.x) + " " + fmt_double(1.0 - t.y) + "\n";
    for (const Vec3& n : m.normals) out += "vn " + fmt_double(n.x) + " " + fmt_double(n.y) + " " + fmt_double(n.z) + "\n";
    int current = -1;
    for (size_t t = 0; t < m.triangles.size(); ++t) {
      if (with_mtl && !m.tri_material.empty()) {
        int g = remap[p][static_cast<size_t>(m.tri_material[t])];
        if (g != current) {
          out += "usemtl " + table.list[static_cast<size_t>(g)].name + "\n";
          current = g;
        }
      }
      out += "f";
      for (uint32_t v : m.triangles[t]) {
        std::string i = std::to_string(base + v);
        out += ' ';
        out += i;
        if (m.has_uvs() && m.has_normals()) out += "/" + i + "/" + i;
        else if (m.has_uvs()) out += "/" + i;
        else if (m.has_normals()) out += "//" + i;
      }
      out += '\n';
    }
    base += m.positions.size();
  }
  if (with_mtl) {
    std::string mtl;
    header(mtl, header_comments);
    OutputTextures textures(path, options, /*gltf=*/false);  // map_Kd relative to the output (mesh_texture.cpp)
    for (const Material& m : table.list) {
      mtl += "newmtl " + m.name + "\n";
      mtl += "Kd " + fmt_double(m.base_color[0]) + " " + fmt_double(m.base_color[1]) + " " +
             fmt_double(m.base_color[2]) + "\n";
      mtl += "d " + fmt_double(m.base_color[3]) + "\n";
      std::string map = textures.reference(m);
      if (!map.empty()) mtl += "map_Kd " + map + "\n";
    }
    write_file_atomic(mtl_path.string(), mtl);
  }
  write_file_atomic(path, out);
}

}  // namespace crackkit::detail
