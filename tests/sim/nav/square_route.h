#pragma once
// The 1.6 m square route the goal-manager tests drive, WP1..WP4 in the map frame.

#include <numbers>
#include <vector>

#include "sim/nav/goal_manager.h"

namespace faultbench::sim::nav {

inline const std::vector<Pose2> kSquare = {{0.0, 0.0, 0.0},
                                           {1.6, 0.0, std::numbers::pi / 2},
                                           {1.6, 1.6, std::numbers::pi},
                                           {0.0, 1.6, -std::numbers::pi / 2}};

}  // namespace faultbench::sim::nav
