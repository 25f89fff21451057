// Private to src/core/diff*.cpp: the walker that records differences into a
// DiffReport, shared by the JSON and the mesh comparisons.
#pragma once
#include <string>
#include <vector>

#include "crackkit/diff.hpp"

namespace crackkit::detail {

// 6 significant digits (for differences; shortest_number, json.hpp, for the values).
std::string short_num(double v);

class DiffWalker {
 public:
  DiffWalker(const DiffOptions& opt, DiffReport& r) : opt_(opt), r_(r) {}

  // Records one difference at `path`; the first one is kept with the entity
  // stack as it is now.
  void note(const std::string& path, const std::string& what);
  // Compares two numbers (exactly when both are integers) and tracks the largest difference.
  void number(const std::string& path, double a, double b);
  void integer(const std::string& path, long long a, long long b);
  void text(const std::string& path, const std::string& a, const std::string& b);

  // Structural JSON walk; `key` is the object key that holds this value
  // (names the entities of an array of objects: "cracks" -> "crack 4").
  void json(const Json& a, const Json& b, const std::string& path, const std::string& key = "");

  // Adds another walk's differences (its first one at this walker's entity)
  // and its largest numeric difference.
  void merge(const DiffReport& other);

  void push_entity(std::string e) { entity_.push_back(std::move(e)); }
  void pop_entity() { entity_.pop_back(); }

 private:
  bool ignored(const std::string& key) const;
  const DiffOptions& opt_;
  DiffReport& r_;
  std::vector<std::string> entity_;
};

// "cracks" -> "crack", "entries" -> "entry", "vertices" -> "vertex".
std::string singular(const std::string& key);

}  // namespace crackkit::detail
