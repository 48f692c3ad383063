#include "app/data_files.h"

#include <cstdlib>
#include <filesystem>
#include <system_error>

namespace faultbench::app {

namespace fs = std::filesystem;

std::string data_dir() {
  if (const char* given = std::getenv("FAULTBENCH_DATA_DIR"); given != nullptr && *given != '\0')
    return given;
  std::error_code ec;
  const fs::path binary = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path installed =
        binary.parent_path().parent_path() / FAULTBENCH_INSTALL_DATADIR / "faultbench";
    if (binary.parent_path().filename() == "bin" && fs::is_directory(installed, ec))
      return installed.string();
  }
  return FAULTBENCH_SOURCE_DATA_DIR;
}

std::string data_path(const std::string& path) {
  std::error_code ec;
  if (path.empty() || fs::path(path).is_absolute() || fs::exists(path, ec)) return path;
  const fs::path shipped = fs::path(data_dir()) / path;
  return fs::exists(shipped, ec) ? shipped.string() : path;
}

CLI::Validator existing_data_file() {
  return CLI::Validator(
      [](std::string& path) {
        path = data_path(path);
        std::error_code ec;
        if (!fs::exists(path, ec)) return "File does not exist: " + path;
        if (fs::is_directory(path, ec)) return "File is actually a directory: " + path;
        return std::string();
      },
      "FILE");
}

}  // namespace faultbench::app
