// crackdiff's library side: the structural JSON walk, file-type dispatch,
// following the files a JSON names, and the summary text (docs/crackdiff.md).
// Meshes: diff_mesh.cpp.
#include <algorithm>
#include <charconv>
#include <cstdio>
#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>

#include "crackkit/diff.hpp"
#include "crackkit/error.hpp"
#include "crackkit/files.hpp"
#include "diff_detail.hpp"

namespace fs = std::filesystem;

namespace crackkit {

bool numbers_close(double a, double b, double tol) {
  if (a == b) return true;  // also equal infinities
  if (!std::isfinite(a) || !std::isfinite(b)) return false;
  double scale = std::max({1.0, std::fabs(a), std::fabs(b)});
  return std::fabs(a - b) <= tol * scale;
}

namespace detail {


std::string short_num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string singular(const std::string& key) {
  if (key.empty()) return "element";
  if (key == "vertices") return "vertex";
  if (key == "indices") return "index";
  if (key.size() > 3 && key.compare(key.size() - 3, 3, "ies") == 0) return key.substr(0, key.size() - 3) + "y";
  if (key.size() > 1 && key.back() == 's' && key[key.size() - 2] != 's') return key.substr(0, key.size() - 1);
  return key;
}

namespace {
const char* type_name(const Json& v) {
  if (v.is_null()) return "null";
  if (v.is_boolean()) return "a boolean";
  if (v.is_number()) return "a number";
  if (v.is_string()) return "a string";
  if (v.is_array()) return "an array";
  return "an object";
}

std::string short_value(const Json& v) {
  std::string s = v.is_number_float() ? shortest_number(v.get<double>()) : v.dump();
  if (s.size() > 60) s = s.substr(0, 57) + "...";
  return s;
}

// The label of an element of an array of objects: its id, else index, else name, else position.
std::string entity_label(const std::string& key, const Json& elem, size_t i) {
  for (const char* f : {"id", "index", "name"}) {
    auto it = elem.find(f);
    if (it != elem.end() && (it->is_number() || it->is_string()))
      return singular(key) + " " + (it->is_string() ? it->get<std::string>() : short_value(*it));
  }
  return singular(key) + " #" + std::to_string(i);
}
}  // namespace

void DiffWalker::note(const std::string& path, const std::string& what) {
  if (r_.differences++ == 0) {
    r_.first_path = path.empty() ? "(document)" : path;
    r_.first = what;
    r_.first_entity.clear();
    for (size_t i = 0; i < entity_.size(); ++i) r_.first_entity += (i ? ", " : "") + entity_[i];
  }
}

void DiffWalker::number(const std::string& path, double a, double b) {
  double d = std::fabs(a - b);
  if (std::isnan(d)) d = INFINITY;
  if (r_.max_path.empty() || d > r_.max_abs) {
    r_.max_abs = d;
    r_.max_a = a;
    r_.max_b = b;
    r_.max_path = path.empty() ? "(document)" : path;
  }
  if (!numbers_close(a, b, opt_.tol)) note(path, shortest_number(a) + " vs " + shortest_number(b));
}

void DiffWalker::merge(const DiffReport& o) {
  if (!o.max_path.empty() && (r_.max_path.empty() || o.max_abs > r_.max_abs)) {
    r_.max_abs = o.max_abs;
    r_.max_a = o.max_a;
    r_.max_b = o.max_b;
    r_.max_path = o.max_path;
  }
  if (o.differences == 0) return;
  note(o.first_path, o.first);
  r_.differences += o.differences - 1;
}

void DiffWalker::integer(const std::string& path, long long a, long long b) {
  if (a != b) note(path, std::to_string(a) + " vs " + std::to_string(b));
}

void DiffWalker::text(const std::string& path, const std::string& a, const std::string& b) {
  if (a != b) note(path, Json(a).dump() + " vs " + Json(b).dump());
}

bool DiffWalker::ignored(const std::string& key) const {
  return std::find(opt_.ignore.begin(), opt_.ignore.end(), key) != opt_.ignore.end();
}

void DiffWalker::json(const Json& a, const Json& b, const std::string& path, const std::string& key) {
  if (a.is_number() && b.is_number()) {
    // Integers (ids, counts, grid nodes, indices) must be equal; anything
    // written as a double is compared within tolerance.
    if (a.is_number_integer() && b.is_number_integer()) {
      if (a.is_number_unsigned() || b.is_number_unsigned()) {
        if (a != b) note(path, a.dump() + " vs " + b.dump());
      } else {
        integer(path, a.get<long long>(), b.get<long long>());
      }
    } else {
      number(path, a.get<double>(), b.get<double>());
    }
    return;
  }
  if (a.type() != b.type()) {
    note(path, std::string(type_name(a)) + " (" + short_value(a) + ") vs " + type_name(b) + " (" + short_value(b) + ")");
    return;
  }
  if (a.is_object()) {
    auto ia = a.begin(), ib = b.begin();
    // Keys are sorted (nlohmann keeps objects in a std::map): merge the two lists.
    auto sub = [&](const std::string& k) { return path.empty() ? k : path + "." + k; };
    while (ia != a.end() || ib != b.end()) {
      if (ib == b.end() || (ia != a.end() && ia.key() < ib.key())) {
        if (!ignored(ia.key())) note(sub(ia.key()), "only in A (" + short_value(ia.value()) + ")");
        ++ia;
      } else if (ia == a.end() || ib.key() < ia.key()) {
        if (!ignored(ib.key())) note(sub(ib.key()), "only in B (" + short_value(ib.value()) + ")");
        ++ib;
      } else {
        if (!ignored(ia.key())) json(ia.value(), ib.value(), sub(ia.key()), ia.key());
        ++ia;
        ++ib;
      }
    }
    return;
  }
  if (a.is_array()) {
    if (a.size() != b.size())
      note(path, "array length " + std::to_string(a.size()) + " vs " + std::to_string(b.size()));
    size_t n = std::min(a.size(), b.size());
    for (size_t i = 0; i < n; ++i) {
      std::string p = path + "[" + std::to_string(i) + "]";
      bool entity = a[i].is_object();
      if (entity) push_entity(entity_label(key, a[i], i));
      json(a[i], b[i], p, key);
      if (entity) pop_entity();
    }
    return;
  }
  if (a.is_string()) {
    text(path, a.get<std::string>(), b.get<std::string>());
    return;
  }
  if (a != b) note(path, short_value(a) + " vs " + short_value(b));
}

}  // namespace detail

namespace {

bool is_array_of_objects(const Json* v) {
  if (!v || !v->is_array() || v->empty()) return false;
  return std::all_of(v->begin(), v->end(), [](const Json& e) { return e.is_object(); });
}

// Entity-list sizes: top-level arrays of objects ("cracks: 12 vs 13") and the
// arrays of objects inside their elements, summed ("layers[*].cracks: 36 vs 37").
void entity_counts(const Json& a, const Json& b, std::vector<std::string>& out) {
  if (!a.is_object() || !b.is_object()) return;
  std::set<std::string> keys;
  for (auto it = a.begin(); it != a.end(); ++it) keys.insert(it.key());
  for (auto it = b.begin(); it != b.end(); ++it) keys.insert(it.key());
  auto get = [](const Json& j, const std::string& k) -> const Json* {
    auto it = j.find(k);
    return it == j.end() ? nullptr : &*it;
  };
  for (const auto& k : keys) {
    const Json *va = get(a, k), *vb = get(b, k);
    if (!is_array_of_objects(va) && !is_array_of_objects(vb)) continue;
    auto size = [](const Json* v) { return v && v->is_array() ? std::to_string(v->size()) : std::string("none"); };
    out.push_back(k + ": " + size(va) + " vs " + size(vb));
    std::set<std::string> inner;
    for (const Json* v : {va, vb})
      if (is_array_of_objects(v))
        for (const auto& e : *v)
          for (auto it = e.begin(); it != e.end(); ++it)
            if (is_array_of_objects(&it.value())) inner.insert(it.key());
    for (const auto& ik : inner) {
      auto total = [&](const Json* v) {
        size_t n = 0;
        if (v && v->is_array())
          for (const auto& e : *v)
            if (const Json* x = e.is_object() ? get(e, ik) : nullptr; x && x->is_array()) n += x->size();
        return n;
      };
      out.push_back(k + "[*]." + ik + ": " + std::to_string(total(va)) + " vs " + std::to_string(total(vb)));
    }
  }
}

const std::set<std::string>& mesh_exts() {
  static const std::set<std::string> s(mesh_read_formats().begin(), mesh_read_formats().end());
  return s;
}

std::string kind_of(const std::string& path) {
  if (path == "-") return "json";
  std::string ext = extension_lower(path);
  if (mesh_exts().count(ext)) return "mesh";
  if (ext == "json" || ext.empty()) return "json";
  return "";
}

std::string crackkit_format(const Json& j, const std::string& name) {
  if (j.is_object()) {
    auto f = j.find("format");
    if (f != j.end() && f->is_string() && f->get<std::string>().rfind("crackkit.", 0) == 0) return f->get<std::string>();
    if (j.contains("asset") && j["asset"].is_object() && j["asset"].contains("version"))
      throw Error(Exit::Usage, name, "a glTF document in a .json file: name it .gltf to compare it as a mesh");
  }
  throw Error(Exit::Usage, name, "not a crackkit file (no \"format\": \"crackkit.<stage>\" field)");
}

// String values that look like a relative reference to a file crackdiff can compare.
void collect_refs(const Json& j, const std::string& path, std::vector<std::pair<std::string, std::string>>& out) {
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it)
      collect_refs(it.value(), path.empty() ? it.key() : path + "." + it.key(), out);
  } else if (j.is_array()) {
    for (size_t i = 0; i < j.size(); ++i) collect_refs(j[i], path + "[" + std::to_string(i) + "]", out);
  } else if (j.is_string()) {
    const std::string s = j.get<std::string>();
    if (s.empty() || s[0] == '/' || s.find('\n') != std::string::npos || s.size() > 4096) return;
    std::string ext = extension_lower(s);
    if (ext == "json" || mesh_exts().count(ext)) out.emplace_back(path, s);
  }
}

// The value at a path written by collect_refs ("entries[0].pattern").
const Json* at_path(const Json& root, const std::string& path) {
  const Json* cur = &root;
  size_t i = 0;
  while (i < path.size() && cur) {
    if (path[i] == '[') {
      size_t close = path.find(']', i);
      size_t idx = std::stoul(path.substr(i + 1, close - i - 1));
      cur = cur->is_array() && idx < cur->size() ? &(*cur)[idx] : nullptr;
      i = close + 1;
    } else {
      if (path[i] == '.') ++i;
      size_t end = path.find_first_of(".[", i);
      std::string key = path.substr(i, end == std::string::npos ? std::string::npos : end - i);
      auto it = cur->is_object() ? cur->find(key) : Json::const_iterator();
      cur = cur->is_object() && it != cur->end() ? &*it : nullptr;
      i = end == std::string::npos ? path.size() : end;
    }
  }
  return cur;
}

std::string folder_of(const std::string& path) {
  if (path == "-") return ".";
  fs::path p(path);
  return p.has_parent_path() ? p.parent_path().string() : std::string(".");
}

using Visited = std::set<std::pair<std::string, std::string>>;

DiffReport diff_files_rec(const std::string& a, const std::string& b, const DiffOptions& opt, Visited& visited);

void follow_refs(const Json& ja, const Json& jb, const std::string& a, const std::string& b, const DiffOptions& opt,
                 Visited& visited, DiffReport& r) {
  std::vector<std::pair<std::string, std::string>> refs;
  collect_refs(ja, "", refs);
  detail::DiffWalker w(opt, r);
  for (const auto& [path, ref_a] : refs) {
    const Json* vb = at_path(jb, path);
    if (!vb || !vb->is_string()) continue;  // the walk reported it already
    std::error_code ec;
    fs::path pa = fs::path(folder_of(a)) / ref_a, pb = fs::path(folder_of(b)) / vb->get<std::string>();
    bool ea = fs::is_regular_file(pa, ec), eb = fs::is_regular_file(pb, ec);
    if (!ea && !eb) continue;  // names something that is not beside either file (an input elsewhere)
    if (ea != eb) {
      w.note(path, "names " + (ea ? pa.string() : pb.string()) + ", which exists beside " + (ea ? "A" : "B") +
                       " only");
      continue;
    }
    auto ca = fs::weakly_canonical(pa, ec), cb = fs::weakly_canonical(pb, ec);
    if (ca == cb) continue;  // one shared file: trivially the same
    if (kind_of(pa.string()).empty()) continue;
    if (visited.count({ca.string(), cb.string()})) continue;  // a pair named twice, or a cycle
    r.referenced.push_back(diff_files_rec(pa.lexically_normal().string(), pb.lexically_normal().string(), opt, visited));
  }
}

DiffReport diff_files_rec(const std::string& a, const std::string& b, const DiffOptions& opt, Visited& visited) {
  const std::string na = display_name(a), nb = display_name(b);
  std::string ka = kind_of(a), kb = kind_of(b);
  for (const auto& [k, n] : {std::pair{ka, na}, std::pair{kb, nb}})
    if (k.empty()) {
      std::string known;
      for (const auto& e : mesh_read_formats()) known += " ." + e;
      throw Error(Exit::Usage, n, "not a file crackdiff compares (crackkit .json, or a mesh:" + known + ")");
    }
  if (ka != kb)
    throw Error(Exit::Usage, "", na + " is " + (ka == "mesh" ? "a mesh" : "JSON") + " but " + nb + " is " +
                                     (kb == "mesh" ? "a mesh" : "JSON") + ": different formats");
  std::error_code ec;
  visited.insert({fs::weakly_canonical(a, ec).string(), fs::weakly_canonical(b, ec).string()});
  DiffReport r;
  if (ka == "mesh") {
    auto pa = read_mesh_parts(a);
    auto pb = read_mesh_parts(b);
    r = diff_mesh_parts(pa, pb, opt);
    r.a = na;
    r.b = nb;
    return r;
  }
  if (a == "-" && b == "-") throw Error(Exit::Usage, "", "only one of A and B can be '-' (stdin)");
  Json ja = parse_json(read_file(a), na);
  Json jb = parse_json(read_file(b), nb);
  std::string fa = crackkit_format(ja, na), fb = crackkit_format(jb, nb);
  if (fa != fb) throw Error(Exit::Usage, "", na + " is " + fa + " but " + nb + " is " + fb + ": different formats");
  r = diff_json(ja, jb, opt);
  r.a = na;
  r.b = nb;
  r.kind = fa;
  if (opt.follow && a != "-" && b != "-") {
    follow_refs(ja, jb, a, b, opt, visited, r);
  }
  return r;
}

}  // namespace

DiffReport diff_json(const Json& a, const Json& b, const DiffOptions& opt) {
  DiffReport r;
  r.kind = "json";
  detail::DiffWalker w(opt, r);
  w.json(a, b, "");
  entity_counts(a, b, r.counts);
  return r;
}

DiffReport diff_files(const std::string& a, const std::string& b, const DiffOptions& opt) {
  if (!(opt.tol >= 0) || !std::isfinite(opt.tol)) fail_usage("--tol must be a finite number >= 0");
  Visited visited;
  return diff_files_rec(a, b, opt, visited);
}

bool DiffReport::same() const {
  if (differences) return false;
  for (const auto& s : referenced)
    if (!s.same()) return false;
  return true;
}

std::string DiffReport::text(double tol) const {
  if (same()) return "";
  std::ostringstream o;
  o << a << " " << b << ": ";
  if (differences) {
    o << "differ (" << kind << ", " << differences << (differences == 1 ? " difference" : " differences")
      << ", tolerance " << shortest_number(tol) << ")\n";
    for (const auto& c : counts) o << "  " << c << "\n";
    o << "  first difference: ";
    if (!first_entity.empty()) o << first_entity << ": ";
    o << first_path << ": " << first << "\n";
    if (!max_path.empty() && max_abs > 0)
      o << "  largest numeric difference: " << detail::short_num(max_abs) << " at " << max_path << " ("
        << shortest_number(max_a) << " vs " << shortest_number(max_b) << ")\n";
    for (const auto& d : details) o << "  " << d << "\n";
  } else {
    o << "same (" << kind << "), but files it names differ\n";
  }
  for (const auto& s : referenced) {
    std::string t = s.text(tol);
    std::istringstream lines(t);
    std::string line;
    while (std::getline(lines, line)) o << "  " << line << "\n";
  }
  return o.str();
}

}  // namespace crackkit
