// OFF, PLY and STL through OpenMesh's readers.
//
// OpenMesh's readers feed a BaseImporter; the usual one builds a half-edge
// mesh and drops faces that would make it non-manifold (with a message on
// stdout). Our importer keeps the polygon soup exactly as the file has it, in
// file order, so nothing is dropped silently and validation decides.
#include <OpenMesh/Core/IO/MeshIO.hh>  // before any mesh header (registers the readers)
#include <OpenMesh/Core/IO/importer/BaseImporter.hh>

#include <charconv>
#include <cmath>
#include <cstring>
#include <mutex>
#include <set>
#include <sstream>

#include "crackkit/error.hpp"
#include "crackkit/files.hpp"
#include "mesh_detail.hpp"

namespace crackkit::detail {

namespace {

using OpenMesh::EdgeHandle;
using OpenMesh::FaceHandle;
using OpenMesh::HalfedgeHandle;
using OpenMesh::VertexHandle;
using OpenMesh::Vec2f;
using OpenMesh::Vec3d;
using OpenMesh::Vec3f;
using OpenMesh::Vec3uc;
using OpenMesh::Vec4f;
using OpenMesh::Vec4uc;

class SoupImporter : public OpenMesh::IO::BaseImporter {
 public:
  std::vector<Vec3> pos, nrm;
  std::vector<Vec2> uv;
  std::vector<bool> has_n, has_t;
  std::vector<std::vector<long>> faces;
  long bad_index = -2;  // first out-of-range index a face used (-2 = none)

  VertexHandle add_vertex(const Vec3f& p) override { return add_vertex(Vec3d(p[0], p[1], p[2])); }
  VertexHandle add_vertex(const Vec3d& p) override {
    pos.push_back({p[0], p[1], p[2]});
    nrm.push_back({});
    uv.push_back({});
    has_n.push_back(false);
    has_t.push_back(false);
    return VertexHandle(static_cast<int>(pos.size()) - 1);
  }
  VertexHandle add_vertex() override { return add_vertex(Vec3d(0, 0, 0)); }
  HalfedgeHandle add_edge(VertexHandle, VertexHandle) override { return HalfedgeHandle(); }
  FaceHandle add_face(const VHandles& idx) override {
    std::vector<long> f;
    for (const auto& vh : idx) {
      long i = vh.idx();
      if ((i < 0 || static_cast<size_t>(i) >= pos.size()) && bad_index == -2) bad_index = i;
      f.push_back(i);
    }
    faces.push_back(std::move(f));
    return FaceHandle(static_cast<int>(faces.size()) - 1);
  }
  FaceHandle add_face(HalfedgeHandle) override { return FaceHandle(); }
  void add_face_texcoords(FaceHandle, VertexHandle, const std::vector<Vec2f>&) override {}
  void add_face_texcoords(FaceHandle, VertexHandle, const std::vector<Vec3f>&) override {}
  void set_face_texindex(FaceHandle, int) override {}
  void set_point(VertexHandle vh, const Vec3f& p) override {
    if (valid(vh)) pos[static_cast<size_t>(vh.idx())] = {p[0], p[1], p[2]};
  }
  void set_halfedge(VertexHandle, HalfedgeHandle) override {}
  void set_normal(VertexHandle vh, const Vec3f& n) override { set_normal(vh, Vec3d(n[0], n[1], n[2])); }
  void set_normal(VertexHandle vh, const Vec3d& n) override {
    if (!valid(vh)) return;
    nrm[static_cast<size_t>(vh.idx())] = {n[0], n[1], n[2]};
    has_n[static_cast<size_t>(vh.idx())] = true;
  }
  void set_color(VertexHandle, const Vec3uc&) override {}
  void set_color(VertexHandle, const Vec4uc&) override {}
  void set_color(VertexHandle, const Vec3f&) override {}
  void set_color(VertexHandle, const Vec4f&) override {}
  void set_texcoord(VertexHandle vh, const Vec2f& t) override {
    if (!valid(vh)) return;
    // PLY/OFF texture coordinates are OpenGL-style (v up); Mesh is v-down.
    uv[static_cast<size_t>(vh.idx())] = {t[0], 1.0 - t[1]};
    has_t[static_cast<size_t>(vh.idx())] = true;
  }
  void set_status(VertexHandle, const OpenMesh::Attributes::StatusInfo&) override {}
  void set_next(HalfedgeHandle, HalfedgeHandle) override {}
  void set_face(HalfedgeHandle, FaceHandle) override {}
  void request_face_texcoords2D() override {}
  void set_texcoord(HalfedgeHandle, const Vec2f&) override {}
  void set_texcoord(VertexHandle vh, const Vec3f& t) override { set_texcoord(vh, Vec2f(t[0], t[1])); }
  void set_texcoord(HalfedgeHandle, const Vec3f&) override {}
  void set_status(HalfedgeHandle, const OpenMesh::Attributes::StatusInfo&) override {}
  void set_color(EdgeHandle, const Vec3uc&) override {}
  void set_color(EdgeHandle, const Vec4uc&) override {}
  void set_color(EdgeHandle, const Vec3f&) override {}
  void set_color(EdgeHandle, const Vec4f&) override {}
  void set_status(EdgeHandle, const OpenMesh::Attributes::StatusInfo&) override {}
  void set_normal(FaceHandle, const Vec3f&) override {}
  void set_normal(FaceHandle, const Vec3d&) override {}
  void set_color(FaceHandle, const Vec3uc&) override {}
  void set_color(FaceHandle, const Vec4uc&) override {}
  void set_color(FaceHandle, const Vec3f&) override {}
  void set_color(FaceHandle, const Vec4f&) override {}
  void set_status(FaceHandle, const OpenMesh::Attributes::StatusInfo&) override {}
  void add_texture_information(int, std::string) override {}
  size_t n_vertices() const override { return pos.size(); }
  size_t n_faces() const override { return faces.size(); }
  size_t n_edges() const override { return 0; }

 private:
  bool valid(VertexHandle vh) const { return vh.idx() >= 0 && static_cast<size_t>(vh.idx()) < pos.size(); }
};

// OpenMesh's readers and its global streams are not thread-safe.
std::mutex& om_mutex() {
  static std::mutex m;
  return m;
}

bool finite_number(std::string_view t) {
  if (!t.empty() && t[0] == '+') t.remove_prefix(1);
  double v;
  auto r = std::from_chars(t.data(), t.data() + t.size(), v);
  return r.ec == std::errc() && r.ptr == t.data() + t.size() && std::isfinite(v);
}

// OpenMesh's ASCII readers ignore stream failures: a "nan" or a stray word
// leaves the stream failed and every later value uninitialised, yet the read
// "succeeds". So before handing an ASCII OFF/PLY/STL to OpenMesh, check that
// every value it will parse is a finite number (a lexical check, not a parse).
void check_ascii_numbers(const std::string& path, const std::string& ext, const std::string& bytes) {
  enum { Off, Ply, Stl } kind = ext == "off" ? Off : ext == "ply" ? Ply : Stl;
  if (kind == Stl && bytes.size() >= 84) {
    uint32_t n;
    std::memcpy(&n, bytes.data() + 80, 4);
    if (84 + 50ull * n == bytes.size()) {
      // Binary: OpenMesh welds corners through a map of floats, where a NaN
      // breaks the ordering and its triangle vanishes; refuse it here.
      for (uint32_t t = 0; t < n; ++t)
        for (int k = 3; k < 12; ++k) {
          float f;
          std::memcpy(&f, bytes.data() + 84 + 50ull * t + 4 * k, 4);
          if (!std::isfinite(f)) fail_input(path, "triangle " + std::to_string(t) + ": non-finite coordinate");
        }
      return;
    }
  }
  if (kind == Stl && bytes.rfind("solid", 0) != 0) return;
  bool body = kind != Ply;  // PLY: only after end_header, and only for ascii
  bool ply_ascii = false;
  bool first = true;
  std::vector<double> off_values;  // OFF: every number after the keyword
  struct OffLine {
    double first;
    size_t count;
    int line;
  };
  std::vector<OffLine> off_lines;  // OFF: each data line's first value and value count
  size_t pos = 0;
  int line = 0;
  while (pos < bytes.size()) {
    size_t nl = bytes.find('\n', pos);
    if (nl == std::string::npos) nl = bytes.size();
    std::string_view l(bytes.data() + pos, nl - pos);
    pos = nl + 1;
    ++line;
    size_t hash = l.find('#');
    if (kind == Off && hash != std::string_view::npos) l = l.substr(0, hash);
    std::vector<std::string_view> tok;
    for (size_t i = 0; i < l.size();) {
      while (i < l.size() && std::isspace(static_cast<unsigned char>(l[i]))) ++i;
      size_t j = i;
      while (j < l.size() && !std::isspace(static_cast<unsigned char>(l[j]))) ++j;
      if (j > i) tok.push_back(l.substr(i, j - i));
      i = j;
    }
    if (tok.empty()) continue;
    if (kind == Ply && !body) {
      // OpenMesh loops forever on some garbled headers and reserves whatever
      // an element count says (FINDINGS F18): check the header first.
      if (first) {
        first = false;
        if (tok.size() != 1 || tok[0] != "ply") fail_input(path, "not a PLY file (no 'ply' line first)");
        continue;
      }
      static const std::set<std::string_view> keywords = {"format", "comment", "obj_info", "element", "property",
                                                          "end_header"};
      if (!keywords.count(tok[0]))
        fail_input(path, "line " + std::to_string(line) + ": unknown PLY header keyword '" +
                             std::string(tok[0].substr(0, 40)) + "'");
      if (tok[0] == "element") {
        unsigned long long n = 0;
        auto r = tok.size() == 3 ? std::from_chars(tok[2].data(), tok[2].data() + tok[2].size(), n)
                                 : std::from_chars_result{tok[0].data(), std::errc::invalid_argument};
        if (r.ec != std::errc() || r.ptr != tok[2].data() + tok[2].size())
          fail_input(path, "line " + std::to_string(line) + ": PLY element line is not 'element NAME COUNT'");
        if (n > bytes.size())  // every element takes at least one byte
          fail_input(path, "line " + std::to_string(line) + ": element count " + std::to_string(n) +
                               " cannot fit in a " + std::to_string(bytes.size()) + "-byte file");
      }
      if (tok[0] == "format") ply_ascii = tok.size() > 1 && tok[1] == "ascii";
      if (tok[0] == "end_header") {
        if (!ply_ascii) return;
        body = true;
      }
      continue;
    }
    size_t from = 0;
    if (kind == Off && first) {
      first = false;
      if (tok[0].find("OFF") == std::string_view::npos) return;  // not OFF: OpenMesh will say so
      // The keyword is [ST][C][N][4][n]OFF; anything else in it is garbage that
      // OpenMesh would read as a binary header with huge counts (FINDINGS F17).
      std::string_view kw = tok[0];
      if (kw.size() < 3 || kw.substr(kw.size() - 3) != "OFF" ||
          kw.substr(0, kw.size() - 3).find_first_not_of("STCN4n") != std::string_view::npos)
        fail_input(path, "not an OFF file (bad keyword line)");
      if (tok.size() > 1 && tok[1] == "BINARY") {
        // Binary counts follow the keyword line as 32-bit integers; a vertex
        // takes 12 bytes, so refuse counts the file cannot hold.
        if (pos + 12 > bytes.size()) fail_input(path, "truncated binary OFF header");
        uint32_t c[2];
        std::memcpy(c, bytes.data() + pos, 8);
        auto swap = [](uint32_t v) { return __builtin_bswap32(v); };
        uint64_t room = bytes.size() / 12;
        if ((c[0] > room || c[1] > bytes.size()) && (swap(c[0]) > room || swap(c[1]) > bytes.size()))
          fail_input(path, "binary OFF header counts cannot fit in a " + std::to_string(bytes.size()) + "-byte file");
        return;
      }
      from = 1;
    }
    if (kind == Stl) {
      if (tok[0] == "vertex") from = 1;
      else if (tok[0] == "facet" && tok.size() > 1 && tok[1] == "normal") from = 2;
      else continue;
    }
    for (size_t i = from; i < tok.size(); ++i) {
      if (!finite_number(tok[i]))
        fail_input(path, "line " + std::to_string(line) + ": '" + std::string(tok[i]) + "' is not a finite number");
      if (kind == Off) off_values.push_back(std::strtod(std::string(tok[i]).c_str(), nullptr));
    }
    if (kind == Off && from < tok.size())
      off_lines.push_back({std::strtod(std::string(tok[from]).c_str(), nullptr), tok.size() - from, line});
  }
  // A truncated OFF also reads as "success" with garbage: the header's counts
  // promise at least 3 numbers per vertex and 4 per face.
  if (kind == Off && off_values.size() >= 2) {
    double nv = off_values[0], nf = off_values[1];
    if (nv < 0 || nf < 0) fail_input(path, "negative counts in the OFF header");
    if (static_cast<double>(off_values.size()) < 3 + 3 * nv + 4 * nf)
      fail_input(path, "truncated: the header promises " + std::to_string(static_cast<long>(nv)) + " vertices and " +
                           std::to_string(static_cast<long>(nf)) + " faces");
    // Each face line is "n i1 .. in [colour]": OpenMesh reserves n, so an n the
    // line does not hold is refused (FINDINGS F17: 5e10-corner faces).
    size_t first_face = off_lines.empty() || off_lines[0].count < 2 ? 0 : 1 + static_cast<size_t>(nv);
    for (size_t k = first_face; first_face > 0 && k < off_lines.size() && k < first_face + static_cast<size_t>(nf); ++k) {
      const OffLine& fl = off_lines[k];
      if (fl.first < 1 || fl.first != std::floor(fl.first) || fl.first > static_cast<double>(fl.count - 1))
        fail_input(path, "line " + std::to_string(fl.line) + ": a face with " + std::to_string(static_cast<long long>(fl.first)) +
                             " corners on a line of " + std::to_string(fl.count - 1) + " indices");
    }
  }
}

}  // namespace

std::vector<NamedMesh> read_openmesh(const std::string& path, const std::string& bytes) {
  const std::string ext = extension_lower(path);
  check_ascii_numbers(path, ext, bytes);
  SoupImporter imp;
  bool ok;
  std::string why;
  {
    std::lock_guard<std::mutex> lock(om_mutex());
    // OpenMesh's streams would print on stdout/stderr, which are the tools'
    // data and diagnostics: silence them. (Re-routing omerr into a buffer
    // needs disconnecting std::cerr, which leaks inside OpenMesh.)
    static bool once = [] {
      omlog().disable();
      omout().disable();
      omerr().disable();
      return true;
    }();
    (void)once;
    OpenMesh::IO::Options opt;
    opt += OpenMesh::IO::Options::VertexNormal;
    opt += OpenMesh::IO::Options::VertexTexCoord;
    try {
      ok = OpenMesh::IO::IOManager().read(path, imp, opt);
    } catch (const std::exception& e) {
      why = std::string(": ") + e.what();
      ok = false;
    }
  }
  if (!ok) fail_input(path, "not a readable " + ext + " file (OpenMesh could not parse it" + why + ")");
  if (imp.bad_index != -2)
    fail_input(path, "index " + std::to_string(imp.bad_index) + " out of range (file has " +
                         std::to_string(imp.pos.size()) + " vertices)");
  for (size_t i = 0; i < imp.pos.size(); ++i) {
    const Vec3& p = imp.pos[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      fail_input(path, "vertex " + std::to_string(i) + ": non-finite coordinate");
  }
  bool all_n = !imp.pos.empty(), any_t = false;
  for (size_t i = 0; i < imp.pos.size(); ++i) {
    all_n = all_n && imp.has_n[i];
    any_t = any_t || imp.has_t[i];
  }
  CornerMesh cm(&imp.pos, &imp.uv, &imp.nrm);
  for (const auto& f : imp.faces) {
    if (f.size() < 3) continue;
    auto corner = [&](long i) {
      CornerMesh::Corner c;
      c.p = i;
      c.t = any_t ? i : -1;
      c.n = all_n ? i : -1;
      return c;
    };
    for (size_t i = 1; i + 1 < f.size(); ++i) cm.add_triangle(corner(f[0]), corner(f[i]), corner(f[i + 1]), 0);
  }
  std::vector<NamedMesh> parts;
  if (cm.empty()) return parts;
  NamedMesh nm;
  nm.mesh = cm.build({Material{}});
  parts.push_back(std::move(nm));
  return parts;
}

}  // namespace crackkit::detail
