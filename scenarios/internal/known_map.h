#pragma once
// The map the robot is given of an arena: its walls and planned obstacles (never the faults).

#include "sim/nav/known_map.h"
#include "sim/world_spec.h"

namespace faultbench::scenarios::internal {

sim::nav::KnownMap known_map(const sim::ArenaSpec& arena);

}  // namespace faultbench::scenarios::internal
