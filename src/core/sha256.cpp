// SHA-256 (FIPS 180-4) of the input digests every output records
// (docs/formats.md): OpenSSL's libcrypto, which uses the CPU's SHA
// instructions where there are any (a 10 MB mesh in a few milliseconds).
#include <openssl/evp.h>

#include <string>
#include <string_view>

#include "crackkit/error.hpp"
#include "crackkit/json.hpp"

namespace crackkit {

std::string sha256_hex(std::string_view bytes) {
  unsigned char md[EVP_MAX_MD_SIZE];
  unsigned int len = 0;
  if (EVP_Digest(bytes.data(), bytes.size(), md, &len, EVP_sha256(), nullptr) != 1 || len != 32)
    throw Error(Exit::BadInput, "", "SHA-256 failed (OpenSSL)");
  static const char* hex = "0123456789abcdef";
  std::string out;
  out.reserve(64);
  for (unsigned int i = 0; i < len; ++i) out += hex[md[i] >> 4], out += hex[md[i] & 15];
  return out;
}

}  // namespace crackkit
