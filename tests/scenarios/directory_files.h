#pragma once
// The files of a run directory, name -> bytes: what the determinism and closed-loop tests compare
// for byte identity.

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

namespace faultbench::scenarios {

inline std::map<std::string, std::string> files_of(const std::filesystem::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    std::ifstream in(entry.path(), std::ios::binary);
    std::ostringstream bytes;
    bytes << in.rdbuf();
    out[entry.path().filename().string()] = bytes.str();
  }
  return out;
}

}  // namespace faultbench::scenarios
