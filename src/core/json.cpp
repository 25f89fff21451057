#include "crackkit/json.hpp"

#include <charconv>
#include <cmath>

#include "crackkit/error.hpp"
#include "crackkit/files.hpp"
#include "crackkit/version.hpp"

namespace crackkit {

namespace {

void dump_number(const Json& j, std::string& out) {
  if (j.is_number_integer()) {
    out += j.dump();
    return;
  }
  double d = j.get<double>();
  if (!std::isfinite(d)) throw Error(Exit::BadInput, "", "refusing to write a non-finite number to JSON");
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof buf, d);  // (-0 stays: JSON keeps what it was given)
  std::string s(buf, r.ptr);
  // Keep doubles recognisable as doubles when read back ("1" -> "1.0").
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  out += s;
}

bool holds_object(const Json& j) {
  if (j.is_object()) return true;
  if (j.is_array())
    for (const auto& e : j)
      if (holds_object(e)) return true;
  return false;
}

void dump_rec(const Json& j, int indent, std::string& out) {
  if (j.is_object()) {
    if (j.empty()) {
      out += "{}";
      return;
    }
    out += "{\n";
    bool first = true;
    for (auto it = j.begin(); it != j.end(); ++it) {
      if (!first) out += ",\n";
      first = false;
      out.append(indent + 2, ' ');
      out += Json(it.key()).dump();
      out += ": ";
      dump_rec(it.value(), indent + 2, out);
    }
    out += "\n";
    out.append(indent, ' ');
    out += "}";
  } else if (j.is_array()) {
    if (j.empty()) {
      out += "[]";
      return;
    }
    if (!holds_object(j)) {
      out += "[";
      bool first = true;
      for (const auto& e : j) {
        if (!first) out += ",";
        first = false;
        dump_rec(e, indent, out);
      }
      out += "]";
      return;
    }
    out += "[\n";
    bool first = true;
    for (const auto& e : j) {
      if (!first) out += ",\n";
      first = false;
      out.append(indent + 2, ' ');
      dump_rec(e, indent + 2, out);
    }
    out += "\n";
    out.append(indent, ' ');
    out += "]";
  } else if (j.is_number()) {
    dump_number(j, out);
  } else {
    out += j.dump(-1, ' ', false, Json::error_handler_t::strict);
  }
}

std::string at(const std::string& where, const char* key) {
  return where.empty() ? std::string(key) : where + "." + key;
}

const char* type_name(const Json& v) {
  if (v.is_null()) return "null";
  if (v.is_boolean()) return "a boolean";
  if (v.is_number()) return "a number";
  if (v.is_string()) return "a string";
  if (v.is_array()) return "an array";
  return "an object";
}

}  // namespace

std::string dump_canonical(const Json& j) {
  std::string out;
  dump_rec(j, 0, out);
  out += "\n";
  return out;
}

Json parse_json(const std::string& bytes, const std::string& file) {
  if (bytes.empty()) fail_input(file, "empty file (expected JSON)");
  try {
    return Json::parse(bytes);
  } catch (const Json::exception& e) {
    // parse_error, and out_of_range for numbers too large for a double (1e999).
    std::string msg = e.what();
    // nlohmann's text: "[json.exception.parse_error.101] parse error at line 1, ..."
    auto p = msg.find("] ");
    if (p != std::string::npos) msg = msg.substr(p + 2);
    // nlohmann quotes the bytes it last read; from a binary file those are
    // not text (FINDINGS F5): escape them so stderr stays one clean line.
    std::string clean;
    for (unsigned char c : msg) {
      if (c >= 0x20 && c < 0x7f) {
        clean += static_cast<char>(c);
      } else {
        static const char* hex = "0123456789abcdef";
        clean += "\\x";
        clean += hex[c >> 4];
        clean += hex[c & 15];
      }
    }
    fail_input(file, "not valid JSON: " + clean);
  }
}

Json make_header(std::string_view format, int version, std::string_view tool) {
  Json h = Json::object();
  h["format"] = std::string(format);
  h["version"] = version;
  h["generator"] = std::string(tool) + " " + kVersion;
  return h;
}

int check_header(const Json& j, std::string_view format, int max_version, const std::string& file) {
  if (!j.is_object()) fail_input(file, std::string("expected a JSON object with \"format\": \"") +
                                           std::string(format) + "\"");
  auto f = j.find("format");
  if (f == j.end() || !f->is_string())
    fail_input(file, std::string("no \"format\" field (expected \"") + std::string(format) + "\")");
  if (f->get<std::string>() != format)
    fail_input(file, "format is \"" + f->get<std::string>() + "\", expected \"" + std::string(format) + "\"");
  auto v = j.find("version");
  if (v == j.end() || !v->is_number_integer()) fail_input(file, "no integer \"version\" field");
  int version = v->get<int>();
  if (version < 1) fail_input(file, "invalid version " + std::to_string(version));
  if (version > max_version)
    fail_input(file, std::string(format) + " version " + std::to_string(version) +
                         " is newer than this tool reads (" + std::to_string(max_version) + ")");
  auto g = j.find("generator");
  if (g == j.end() || !g->is_string()) fail_input(file, "no \"generator\" field");
  return version;
}

const Json& need(const Json& obj, const char* key, const std::string& file, const std::string& where) {
  if (!obj.is_object()) fail_input(file, (where.empty() ? std::string("document") : where) + ": expected an object");
  auto it = obj.find(key);
  if (it == obj.end()) fail_input(file, "missing field \"" + at(where, key) + "\"");
  return *it;
}

double as_number(const Json& v, const std::string& file, const std::string& where) {
  if (!v.is_number()) fail_input(file, where + ": expected a number, got " + type_name(v));
  double d = v.get<double>();
  if (!std::isfinite(d)) fail_input(file, where + ": not a finite number");
  return d;
}

long long as_int(const Json& v, const std::string& file, const std::string& where) {
  if (v.is_number_integer()) return v.get<long long>();
  if (v.is_number_float()) {
    double d = v.get<double>();
    if (std::isfinite(d) && d == std::floor(d) && std::fabs(d) < 9e15) return static_cast<long long>(d);
  }
  fail_input(file, where + ": expected an integer, got " + type_name(v));
}

double need_number(const Json& obj, const char* key, const std::string& file, const std::string& where) {
  return as_number(need(obj, key, file, where), file, at(where, key));
}
long long need_int(const Json& obj, const char* key, const std::string& file, const std::string& where) {
  return as_int(need(obj, key, file, where), file, at(where, key));
}
std::string need_string(const Json& obj, const char* key, const std::string& file, const std::string& where) {
  const Json& v = need(obj, key, file, where);
  if (!v.is_string()) fail_input(file, at(where, key) + ": expected a string, got " + type_name(v));
  return v.get<std::string>();
}
const Json& need_array(const Json& obj, const char* key, const std::string& file, const std::string& where) {
  const Json& v = need(obj, key, file, where);
  if (!v.is_array()) fail_input(file, at(where, key) + ": expected an array, got " + type_name(v));
  return v;
}
const Json& need_object(const Json& obj, const char* key, const std::string& file, const std::string& where) {
  const Json& v = need(obj, key, file, where);
  if (!v.is_object()) fail_input(file, at(where, key) + ": expected an object, got " + type_name(v));
  return v;
}

Json read_json_file(const std::string& path, std::string_view format, int max_version) {
  std::string name = display_name(path);
  Json j = parse_json(read_file(path), name);
  check_header(j, format, max_version, name);
  return j;
}

std::string shortest_number(double v) {
  if (v == 0) v = 0;  // no "-0"
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

}  // namespace crackkit
