#pragma once
// What a fault is, in the diagnoser's words: its class (AbNormal<Label>, the Jackal ontology's
// fault mode) and the components a correct isolation may name (the local names that the fault
// mode jackal:affects in kb/ontologies/jackal.ttl). The ground truth of every run is taken from
// its fault, not from the scenario's name, so a scenario of any name, or a sweep's variant of
// one, is scored for what it injects.

#include <string>
#include <vector>

#include "sim/faults.h"

namespace faultbench::scenarios {

struct FaultTruth {
  std::string fault_class;              // AbNormalFlatyre, ...
  std::vector<std::string> components;  // front_right_wheel, front_right_tyre, ...
};

// lidar_loss: the lidar; imu_loss: the IMU; odometry_drift: the drifting side's encoder (both
// encoders for side both); deflated_tyre: the joint's wheel and its tyre; unseen_obstacle:
// move_base, the node whose map lacks it.
FaultTruth fault_truth(const sim::FaultSpec& fault);

}  // namespace faultbench::scenarios
