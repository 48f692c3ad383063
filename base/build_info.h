#pragma once
// What built this faultbench, for the provenance of what it writes.

#include <string_view>

namespace faultbench::base {

// The project's version (CMake's PROJECT_VERSION).
std::string_view faultbench_version();
// The git commit of the sources it was built from, with "-dirty" after it when tracked files
// differed from that commit, or "unknown" when they were not a git checkout. Read at each build
// (cmake/source_commit.cmake), not only when CMake configured the build.
std::string_view source_commit();

}  // namespace faultbench::base
