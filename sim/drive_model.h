#pragma once
// The electrics of one side's motor and driver: current from the torque the motor delivers,
// duty cycle from back-EMF and winding drop, and first-order thermal models of the winding and
// the H-bridge. Current rises with load, so a heavier robot or a flat tyre shows in it.

#include "robots/robot_params.h"

namespace faultbench::sim {

struct DriveElectrics {
  double current = 0.0;             // A, motor current (signed with torque)
  double duty_cycle = 0.0;          // -1..1
  double motor_temperature = 0.0;   // deg C
  double bridge_temperature = 0.0;  // deg C
  double battery_current = 0.0;     // A drawn from the battery
  bool driver_fault = false;        // held at the current limit for longer than 2 s
};

class DriveModel {
 public:
  explicit DriveModel(const robots::DriveParams& params);
  // Advances by dt (s) given the wheel torque the side delivers (N m, sum of its wheels), the
  // side's wheel speed (rad/s) and the battery voltage (V).
  const DriveElectrics& update(double wheel_torque, double wheel_speed, double battery_voltage,
                               double dt);
  const DriveElectrics& state() const { return state_; }
  // The wheel torque (N m per side) at the driver's current limit.
  double max_wheel_torque() const;

 private:
  robots::DriveParams params_;
  DriveElectrics state_;
  double time_at_limit_ = 0.0;  // s
};

}  // namespace faultbench::sim
