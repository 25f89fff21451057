// What the dlopen'ed modules (src/imageio, src/assimp) share on their side of
// the C interface.
#pragma once
#include <algorithm>
#include <cstring>
#include <string>

namespace crackkit::module_abi {

// Copies an error message into the caller's buffer, cut to fit, terminated.
inline void put_error(const std::string& e, char* err, size_t errlen) {
  if (!err || errlen == 0) return;
  size_t n = std::min(e.size(), errlen - 1);
  std::memcpy(err, e.data(), n);
  err[n] = 0;
}

}  // namespace crackkit::module_abi
