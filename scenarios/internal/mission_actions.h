#pragma once
// How a diagnosis's recommended action becomes a command to the robot's mission.

#include "diagnosis/diagnosis_event.h"
#include "scenarios/scenario_spec.h"
#include "sim/nav/mission_command.h"

namespace faultbench::scenarios::internal {

// continue -> resume (full speed, the route, no hold); slow_down -> speed limits scaled by
// mission.slow_down_scale (a hold stays); change_plan -> replan the current goal now;
// return_to_emergency_waypoint -> go to mission.emergency_waypoint and stop there;
// stop -> hold zero cmd_drive until continue or return_to_emergency_waypoint.
sim::nav::MissionCommand mission_command(diagnosis::Action action, const MissionSpec& mission);

}  // namespace faultbench::scenarios::internal
