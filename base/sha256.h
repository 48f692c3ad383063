#pragma once
// SHA-256 (FIPS 180-4), for recording which exact scenario file produced a result; the digest
// matches `sha256sum FILE`.

#include <string>
#include <string_view>

namespace faultbench::base {

// The lower-case hexadecimal SHA-256 digest of bytes.
std::string sha256_hex(std::string_view bytes);

}  // namespace faultbench::base
