#include "base/build_info.h"

namespace faultbench::base {

std::string_view faultbench_version() { return FAULTBENCH_VERSION; }

}  // namespace faultbench::base
