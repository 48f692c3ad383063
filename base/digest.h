#pragma once
// Message digests computed by OpenSSL's libcrypto. SHA-256 (FIPS 180-4) records which exact file
// produced a result and makes the golden digests; it matches `sha256sum FILE`. MD5 (RFC 1321) is
// here only because ROS 1 names its message types' versions by it (robots/ros1_types.h): it is
// no integrity check.

#include <string>
#include <string_view>

namespace faultbench::base {

// The lower-case hexadecimal SHA-256 digest of bytes.
std::string sha256_hex(std::string_view bytes);

// The lower-case hexadecimal MD5 digest of bytes, as `md5sum` prints it.
std::string md5_hex(std::string_view bytes);

}  // namespace faultbench::base
