// Canonical JSON out, checked JSON in (docs/formats.md).
//
// Output is byte-stable: keys sorted (nlohmann::json keeps them in a std::map),
// doubles in the shortest form that round-trips (std::to_chars), integers as
// integers, arrays that hold no objects on one line (so paths stay readable),
// two-space indent, trailing newline. Non-finite numbers are refused.
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

namespace crackkit {

using Json = nlohmann::json;

std::string dump_canonical(const Json& j);

// Parses bytes; a syntax error becomes Error(BadInput, file, "not valid JSON: ...").
Json parse_json(const std::string& bytes, const std::string& file);

// {"format": "crackkit.<stage>", "version": N, "generator": "<tool> <version>"}.
Json make_header(std::string_view format, int version, std::string_view tool);

// Refuses (Error(BadInput)) a document that is not an object, has another
// format, a newer version than `max_version`, or no generator. Returns the version.
int check_header(const Json& j, std::string_view format, int max_version, const std::string& file);

// Typed field access with messages that name the file and the JSON path:
// "grow.json: cracks[3].path: expected an array".
const Json& need(const Json& obj, const char* key, const std::string& file, const std::string& where = "");
double need_number(const Json& obj, const char* key, const std::string& file, const std::string& where = "");
long long need_int(const Json& obj, const char* key, const std::string& file, const std::string& where = "");
std::string need_string(const Json& obj, const char* key, const std::string& file, const std::string& where = "");
const Json& need_array(const Json& obj, const char* key, const std::string& file, const std::string& where = "");
const Json& need_object(const Json& obj, const char* key, const std::string& file, const std::string& where = "");
// A finite number; Error otherwise.
double as_number(const Json& v, const std::string& file, const std::string& where);
long long as_int(const Json& v, const std::string& file, const std::string& where);

// Reads and parses a file ("-" = stdin) and checks its header in one go.
Json read_json_file(const std::string& path, std::string_view format, int max_version);

// sha256 of bytes, lower-case hex.
std::string sha256_hex(std::string_view bytes);

// A double in the shortest form that reads back to the same bits
// (std::to_chars), -0 written as 0: numbers in text outputs (OBJ, reports).
std::string shortest_number(double v);

}  // namespace crackkit
