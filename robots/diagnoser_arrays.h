#pragma once
// How a diagnoser's DiagnosticArrays are told from the robot's own on `diagnostics`: ROS nodes
// share the topic, and the bench's diagnosers name their statuses "faultbench/<diagnoser>"
// where the robot's read "jackal_node: ...". Readers of a recorded run (the diagnosers on a
// replay, the plots) use it alike.

#include <string_view>

#include "robots/messages.h"

namespace faultbench::robots {

// The prefix of the DiagnosticStatus names a diagnoser publishes ("faultbench/two_tier").
inline constexpr std::string_view kDiagnoserStatusPrefix = "faultbench/";

// True for a DiagnosticArray on `diagnostics` with at least one status, all of them named with
// kDiagnoserStatusPrefix: a diagnoser's output, not the robot's telemetry.
bool is_diagnoser_array(const TopicMessage& msg);

}  // namespace faultbench::robots
