// Mesh comparison for crackdiff: part by part (names, order and count of parts
// matter), each part vertex by vertex and triangle by triangle; where that
// fails only because vertices or triangles come in another order (another
// writer, OBJ vs glTF corner splitting) the part is still the same surface and
// counts as the same. The summary adds whole-mesh volume, area and bounds so a
// reader can judge how much a difference matters.
#include <algorithm>
#include <cmath>

#include "crackkit/diff.hpp"
#include "diff_detail.hpp"

namespace crackkit {

namespace {


std::string vec(Vec3 v) { return "(" + shortest_number(v.x) + ", " + shortest_number(v.y) + ", " + shortest_number(v.z) + ")"; }

std::string part_label(const NamedMesh& p, size_t i) {
  return p.name.empty() ? "part #" + std::to_string(i) : "part " + p.name;
}

void compare_vec3s(detail::DiffWalker& w, const std::vector<Vec3>& a, const std::vector<Vec3>& b,
                   const std::string& path) {
  for (size_t v = 0; v < a.size(); ++v)
    for (int k = 0; k < 3; ++k) w.number(path + "[" + std::to_string(v) + "][" + std::to_string(k) + "]", a[v][k], b[v][k]);
}

// Vertex/triangle order and attribute layout, compared position by position.
void compare_geometry(detail::DiffWalker& w, const Mesh& a, const Mesh& b, const std::string& pre, const DiffOptions& opt) {
  if (a.positions.size() != b.positions.size()) {
    w.note(pre + ".vertices", "vertex count " + std::to_string(a.positions.size()) + " vs " + std::to_string(b.positions.size()));
  } else {
    compare_vec3s(w, a.positions, b.positions, pre + ".positions");
    if (a.has_normals() != b.has_normals()) {
      w.note(pre + ".normals", std::string(a.has_normals() ? "present" : "absent") + " vs " +
                                   (b.has_normals() ? "present" : "absent"));
    } else {
      compare_vec3s(w, a.normals, b.normals, pre + ".normals");
    }
    if (a.has_uvs() != b.has_uvs()) {
      w.note(pre + ".uvs", std::string(a.has_uvs() ? "present" : "absent") + " vs " + (b.has_uvs() ? "present" : "absent"));
    } else {
      for (size_t v = 0; v < a.uvs.size(); ++v) {
        std::string p = pre + ".uvs[" + std::to_string(v) + "]";
        w.number(p + "[0]", a.uvs[v].x, b.uvs[v].x);
        w.number(p + "[1]", a.uvs[v].y, b.uvs[v].y);
      }
    }
  }
  if (a.triangles.size() != b.triangles.size()) {
    w.note(pre + ".triangles",
           "triangle count " + std::to_string(a.triangles.size()) + " vs " + std::to_string(b.triangles.size()));
    return;
  }
  for (size_t t = 0; t < a.triangles.size(); ++t) {
    const auto &ta = a.triangles[t], &tb = b.triangles[t];
    if (ta != tb)
      w.note(pre + ".triangles[" + std::to_string(t) + "]",
             "(" + std::to_string(ta[0]) + ", " + std::to_string(ta[1]) + ", " + std::to_string(ta[2]) + ") vs (" +
                 std::to_string(tb[0]) + ", " + std::to_string(tb[1]) + ", " + std::to_string(tb[2]) + ")");
    // The material each triangle shows (indices into the material list may differ harmlessly).
    int ma = t < a.tri_material.size() ? a.tri_material[t] : -1, mb = t < b.tri_material.size() ? b.tri_material[t] : -1;
    bool va = ma >= 0 && static_cast<size_t>(ma) < a.materials.size();
    bool vb = mb >= 0 && static_cast<size_t>(mb) < b.materials.size();
    std::string p = pre + ".triangles[" + std::to_string(t) + "].material";
    if (va != vb) {
      w.note(p, std::string(va ? "set" : "none") + " vs " + (vb ? "set" : "none"));
    } else if (va) {
      const Material &x = a.materials[static_cast<size_t>(ma)], &y = b.materials[static_cast<size_t>(mb)];
      if (x.name != y.name || x.base_color_texture != y.base_color_texture) {
        w.note(p, "'" + x.name + "' vs '" + y.name + "'");
      } else {
        for (size_t k = 0; k < 4; ++k)
          if (!numbers_close(x.base_color[k], y.base_color[k], opt.tol)) {
            w.note(p + ".base_color", "material '" + x.name + "' colour differs");
            break;
          }
      }
    }
  }
}

// The same surface in another order: every triangle as its corners' values
// (position, normal, uv), rotated to start at its smallest corner (winding
// kept), plus its material; the triangles sorted. Two meshes whose sorted
// soups agree within tolerance show the same thing (another writer's vertex
// numbering, OBJ vs glTF corner splitting).
struct SoupTri {
  std::array<std::vector<double>, 3> c;
  std::string material;
};
std::vector<SoupTri> soup(const Mesh& m) {
  std::vector<SoupTri> out;
  out.reserve(m.triangles.size());
  for (size_t t = 0; t < m.triangles.size(); ++t) {
    SoupTri s;
    for (int k = 0; k < 3; ++k) {
      uint32_t v = m.triangles[t][static_cast<size_t>(k)];
      auto& c = s.c[static_cast<size_t>(k)];
      const Vec3& p = m.positions[v];
      c = {p.x, p.y, p.z};
      if (m.has_normals()) c.insert(c.end(), {m.normals[v].x, m.normals[v].y, m.normals[v].z});
      if (m.has_uvs()) c.insert(c.end(), {m.uvs[v].x, m.uvs[v].y});
    }
    int r = 0;
    for (int k = 1; k < 3; ++k)
      if (s.c[static_cast<size_t>(k)] < s.c[static_cast<size_t>(r)]) r = k;
    std::rotate(s.c.begin(), s.c.begin() + r, s.c.end());
    int mi = t < m.tri_material.size() ? m.tri_material[t] : -1;
    if (mi >= 0 && static_cast<size_t>(mi) < m.materials.size()) {
      const Material& mat = m.materials[static_cast<size_t>(mi)];
      s.material = mat.name + "\n" + mat.base_color_texture;
      for (double x : mat.base_color) s.material += "\n" + shortest_number(x);
    }
    out.push_back(std::move(s));
  }
  std::sort(out.begin(), out.end(), [](const SoupTri& x, const SoupTri& y) {
    return x.c != y.c ? x.c < y.c : x.material < y.material;
  });
  return out;
}
bool same_soup(const Mesh& a, const Mesh& b, double tol) {
  if (a.triangles.size() != b.triangles.size() || a.has_normals() != b.has_normals() || a.has_uvs() != b.has_uvs())
    return false;
  auto sa = soup(a), sb = soup(b);
  for (size_t t = 0; t < sa.size(); ++t) {
    if (sa[t].material != sb[t].material) return false;
    for (size_t k = 0; k < 3; ++k)
      for (size_t i = 0; i < sa[t].c[k].size(); ++i)
        if (!numbers_close(sa[t].c[k][i], sb[t].c[k][i], tol)) return false;
  }
  return true;
}

void compare_part(detail::DiffWalker& w, const NamedMesh& pa, const NamedMesh& pb, const std::string& pre,
                  const DiffOptions& opt) {
  w.text(pre + ".name", pa.name, pb.name);
  for (int k = 0; k < 3; ++k) w.number(pre + ".translation[" + std::to_string(k) + "]", pa.translation[k], pb.translation[k]);
  DiffReport g;
  detail::DiffWalker gw(opt, g);
  compare_geometry(gw, pa.mesh, pb.mesh, pre, opt);
  // Differences of order alone are not differences of the surface.
  if (g.differences > 0 && same_soup(pa.mesh, pb.mesh, opt.tol)) {
    g.differences = 0;
    g.max_path.clear();  // positional numbers of a reordered mesh mean nothing
  }
  w.merge(g);
  w.json(pa.extras, pb.extras, pre + ".extras", "extras");
}

std::string measure_line(const char* what, double a, double b) {
  std::string s = std::string(what) + ": " + shortest_number(a) + " vs " + shortest_number(b);
  double d = b - a;
  if (d != 0) {
    s += " (difference " + detail::short_num(d);
    if (a != 0) s += ", relative " + detail::short_num(d / std::fabs(a));
    s += ")";
  }
  return s;
}

Mesh placed(const NamedMesh& p) {
  Mesh m = p.mesh;
  for (Vec3& v : m.positions) v += p.translation;
  return m;
}

}  // namespace

DiffReport diff_mesh_parts(const std::vector<NamedMesh>& a, const std::vector<NamedMesh>& b, const DiffOptions& opt) {
  DiffReport r;
  r.kind = "mesh";
  detail::DiffWalker w(opt, r);
  if (a.size() != b.size())
    w.note("parts", "part count " + std::to_string(a.size()) + " vs " + std::to_string(b.size()));
  size_t first_part = static_cast<size_t>(-1);
  for (size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
    size_t before = r.differences;
    w.push_entity(part_label(a[i], i));
    compare_part(w, a[i], b[i], "parts[" + std::to_string(i) + "]", opt);
    w.pop_entity();
    if (r.differences > before && first_part == static_cast<size_t>(-1)) first_part = i;
  }
  if (r.differences == 0) return r;

  auto totals = [](const std::vector<NamedMesh>& parts, size_t& v, size_t& t) {
    v = t = 0;
    for (const auto& p : parts) {
      v += p.mesh.positions.size();
      t += p.mesh.triangles.size();
    }
  };
  size_t va, ta, vb, tb;
  totals(a, va, ta);
  totals(b, vb, tb);
  r.counts.push_back("parts: " + std::to_string(a.size()) + " vs " + std::to_string(b.size()));
  r.counts.push_back("vertices: " + std::to_string(va) + " vs " + std::to_string(vb));
  r.counts.push_back("triangles: " + std::to_string(ta) + " vs " + std::to_string(tb));
  Mesh ma = merge_parts(a), mb = merge_parts(b);
  r.details.push_back(measure_line("volume", signed_volume(ma), signed_volume(mb)));
  r.details.push_back(measure_line("area", surface_area(ma), surface_area(mb)));
  Bounds ba = bounds(ma), bb = bounds(mb);
  r.details.push_back("bounds: " + vec(ba.lo) + " .. " + vec(ba.hi) + " vs " + vec(bb.lo) + " .. " + vec(bb.hi));
  if (first_part != static_cast<size_t>(-1) && (a.size() > 1 || b.size() > 1)) {
    Mesh pa = placed(a[first_part]), pb = placed(b[first_part]);
    std::string label = part_label(a[first_part], first_part);
    r.details.push_back(label + ": " + measure_line("volume", signed_volume(pa), signed_volume(pb)));
    r.details.push_back(label + ": " + measure_line("area", surface_area(pa), surface_area(pb)));
  }
  return r;
}

}  // namespace crackkit
