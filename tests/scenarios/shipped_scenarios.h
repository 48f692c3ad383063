#pragma once
// The folder of the shipped scenario files that the scenario tests load.

#include <string>

namespace faultbench::scenarios::test_files {

inline const std::string kScenarioDir = std::string(FAULTBENCH_SOURCE_DIR) + "/scenarios";

}  // namespace faultbench::scenarios::test_files
