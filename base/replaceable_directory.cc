#include "base/replaceable_directory.h"

#include <system_error>

#include "base/error.h"

namespace faultbench::base {

void check_replaceable_directory(const std::filesystem::path& dir, const std::string& marker,
                                 const std::string& what) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(dir, ec)) return;
  if (!fs::is_directory(dir, ec))
    throw InputError(dir.string() + ": exists and is not a directory");
  if (fs::is_empty(dir, ec) || fs::exists(dir / marker, ec)) return;
  throw InputError(dir.string() + ": exists and is not " + what + " (no " + marker +
                   "); refusing to replace it");
}

}  // namespace faultbench::base
