#pragma once
// One wheel's truth after a physics step, as the simulator knows it.

#include <string>

namespace faultbench::sim {

// Angles and speeds are about the axle, relative to the chassis, positive when the wheel drives
// the robot forward.
struct WheelTruth {
  std::string joint;
  bool left = true;
  double angular_velocity = 0.0;  // rad/s
  double travel = 0.0;            // rad, cumulative
  double radius = 0.0;            // m, rolling radius now
  double normal_force = 0.0;      // N, from the contact impulses of the last step
  double motor_torque = 0.0;      // N m, applied by the motor on the wheel
};

}  // namespace faultbench::sim
