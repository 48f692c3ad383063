#include "sim/drive_model.h"

#include <algorithm>
#include <cmath>

namespace faultbench::sim {

namespace {
constexpr double kFaultAfterSecondsAtLimit = 2.0;
constexpr double kAtLimitFraction = 0.98;
constexpr double kNoLoadSpeedScale = 10.0;  // rad/s at the motor: smooths the friction sign
}  // namespace

DriveModel::DriveModel(const robots::DriveParams& params) : params_(params) {
  state_.motor_temperature = params.ambient_temperature;
  state_.bridge_temperature = params.ambient_temperature;
}

double DriveModel::max_wheel_torque() const {
  return params_.max_current * params_.torque_constant * params_.gear_ratio *
         params_.gearbox_efficiency;
}

const DriveElectrics& DriveModel::update(double wheel_torque, double wheel_speed,
                                         double battery_voltage, double dt) {
  const robots::DriveParams& p = params_;
  const double motor_speed = wheel_speed * p.gear_ratio;  // rad/s
  const double motor_torque = wheel_torque / (p.gear_ratio * p.gearbox_efficiency);
  double current = motor_torque / p.torque_constant +
                   p.no_load_current * std::tanh(motor_speed / kNoLoadSpeedScale);
  current = std::clamp(current, -p.max_current, p.max_current);
  const double voltage = p.torque_constant * motor_speed + current * p.winding_resistance;
  state_.current = current;
  state_.duty_cycle =
      battery_voltage > 0.0 ? std::clamp(voltage / battery_voltage, -1.0, 1.0) : 0.0;
  // Power drawn from the battery: the motor's electrical power plus the bridge's losses.
  const double bridge_loss = current * current * p.bridge_resistance;
  const double electrical = voltage * current + bridge_loss;
  state_.battery_current =
      battery_voltage > 0.0 ? std::max(0.0, electrical) / battery_voltage : 0.0;

  const double winding_loss = current * current * p.winding_resistance;
  state_.motor_temperature += dt / p.motor_thermal_capacity *
                              (winding_loss - (state_.motor_temperature - p.ambient_temperature) /
                                                  p.motor_thermal_resistance);
  state_.bridge_temperature += dt / p.bridge_thermal_capacity *
                               (bridge_loss - (state_.bridge_temperature - p.ambient_temperature) /
                                                  p.bridge_thermal_resistance);
  time_at_limit_ =
      std::abs(current) >= kAtLimitFraction * p.max_current ? time_at_limit_ + dt : 0.0;
  state_.driver_fault = time_at_limit_ > kFaultAfterSecondsAtLimit;
  return state_;
}

}  // namespace faultbench::sim
