#pragma once
// Reads a scenario's `navigation:` section (docs/scenarios.md) into NavigationConfig.

#include "robots/config_node.h"
#include "sim/nav/navigation_config.h"

namespace faultbench::scenarios::internal {

void read_navigation(const robots::ConfigNode& node, sim::nav::NavigationConfig& config);

}  // namespace faultbench::scenarios::internal
