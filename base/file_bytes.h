#pragma once
// Whole files as bytes, with errors that name the file.

#include <string>

namespace faultbench::base {

// The file's bytes; throws base::InputError naming it when it cannot be read.
std::string read_file_bytes(const std::string& path);
// Writes (truncates) the file; throws base::InputError naming it when the write fails.
void write_file_bytes(const std::string& path, const std::string& bytes);

}  // namespace faultbench::base
