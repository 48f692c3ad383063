#pragma once
// SHA-256 (FIPS 180-4, computed by OpenSSL's libcrypto), for recording which exact file produced
// a result, and for the golden digests; the digest matches `sha256sum FILE`.

#include <string>
#include <string_view>

namespace faultbench::base {

// The lower-case hexadecimal SHA-256 digest of bytes.
std::string sha256_hex(std::string_view bytes);

}  // namespace faultbench::base
