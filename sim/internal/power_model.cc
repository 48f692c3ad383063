#include "sim/internal/power_model.h"

#include <algorithm>

namespace faultbench::sim::internal {

PowerModel::PowerModel(const robots::PowerParams& params)
    : params_(params), voltage_(params.open_circuit_full) {}

void PowerModel::update(double drive_current, double dt) {
  const robots::PowerParams& p = params_;
  drive_current_ = drive_current;
  const double total = drive_current + p.computer_current + p.user_current + p.mcu_current;
  const double used = std::min(consumed_wh_ / p.capacity, 1.0);
  const double open_circuit =
      p.open_circuit_full - (p.open_circuit_full - p.open_circuit_empty) * used;
  voltage_ = open_circuit - p.internal_resistance * total;
  consumed_wh_ += voltage_ * total * dt / 3600.0;
  peak_current_ = std::max(peak_current_, total);
}

robots::Status PowerModel::status(std::int64_t uptime_ns) const {
  const robots::PowerParams& p = params_;
  robots::Status s;
  s.hardware_id = "jackal";
  s.mcu_uptime_ns = uptime_ns;
  s.connection_uptime_ns = uptime_ns;
  s.drivers_active = true;
  s.measured_battery = static_cast<float>(voltage_);
  s.measured_12v = 12.0f;
  s.measured_5v = 5.0f;
  s.drive_current = static_cast<float>(drive_current_);
  s.user_current = static_cast<float>(p.user_current + p.mcu_current);
  s.computer_current = static_cast<float>(p.computer_current);
  s.total_current =
      static_cast<float>(drive_current_ + p.computer_current + p.user_current + p.mcu_current);
  s.total_current_peak = static_cast<float>(peak_current_);
  s.total_power_consumed = consumed_wh_;
  return s;
}

}  // namespace faultbench::sim::internal
