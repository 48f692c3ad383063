#include "base/sha256.h"

#include <openssl/evp.h>

#include <array>
#include <cstdio>

#include "base/check.h"

namespace faultbench::base {

std::string sha256_hex(std::string_view bytes) {
  // OpenSSL's one-shot EVP digest: the library Debian keeps patched, not a hand-written hash.
  std::array<unsigned char, EVP_MAX_MD_SIZE> digest{};
  unsigned int size = 0;
  FB_CHECK(EVP_Digest(bytes.data(), bytes.size(), digest.data(), &size, EVP_sha256(), nullptr) ==
           1);
  std::string hex;
  hex.reserve(2 * size);
  for (unsigned int i = 0; i < size; ++i) {
    char pair[3];
    std::snprintf(pair, sizeof pair, "%02x", digest[i]);
    hex += pair;
  }
  return hex;
}

}  // namespace faultbench::base
