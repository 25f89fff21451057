// Shared by the libFuzzer targets (fuzz/README.md). A reader may refuse any
// input with crackkit::Error (that is its job); anything else escaping it, a
// sanitizer report, a hang or a broken invariant is a finding: abort, so
// libFuzzer saves the input.
#pragma once
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>

#include "crackkit/error.hpp"

namespace fuzz {

// A private folder per process (fork mode runs several at once).
inline const std::filesystem::path& dir() {
  static const std::filesystem::path d = [] {
    const char* base = std::getenv("CRACKKIT_FUZZ_TMP");
    std::filesystem::path p = std::filesystem::path(base ? base : "/tmp") / ("crackkit_fuzz_" + std::to_string(::getpid()));
    std::filesystem::create_directories(p);
    return p;
  }();
  return d;
}

// Writes the input to dir()/name and returns the path.
inline std::string put(const std::string& name, const uint8_t* data, size_t size) {
  std::string p = (dir() / name).string();
  std::ofstream(p, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return p;
}

[[noreturn]] inline void finding(const std::string& what) {
  std::fprintf(stderr, "crackkit fuzz finding: %s\n", what.c_str());
  std::abort();
}

// Runs f; crackkit::Error is an expected refusal, any other exception a finding.
template <class F>
bool expected(F&& f) {
  try {
    f();
    return true;
  } catch (const crackkit::Error&) {
    return false;
  } catch (const std::exception& e) {
    finding(std::string("exception other than crackkit::Error escaped: ") + e.what());
  } catch (...) {
    finding("non-std exception escaped");
  }
}

}  // namespace fuzz
