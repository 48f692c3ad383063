#pragma once
// Whole files as bytes, with errors that name the file.

#include <cstdint>
#include <string>

namespace faultbench::base {

// The file's bytes; throws base::InputError naming it when it cannot be read.
std::string read_file_bytes(const std::string& path);
// The most an input file a person writes (a scenario, campaign, robot or URDF file) may hold.
inline constexpr std::uintmax_t kMaxInputFileBytes = std::uintmax_t{16} << 20;

// The bytes of an input file a person writes; `what` names its kind in errors ("scenario
// file"). Throws base::InputError naming the file unless it is a regular file (after symbolic
// links) of at most max_bytes: a device such as /dev/zero would never end, a FIFO would block.
std::string read_input_file(const std::string& path, const std::string& what,
                            std::uintmax_t max_bytes = kMaxInputFileBytes);
// Writes (truncates) the file; throws base::InputError naming it when the write fails.
void write_file_bytes(const std::string& path, const std::string& bytes);

}  // namespace faultbench::base
