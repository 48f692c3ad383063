#pragma once
// The battery and power rails: open-circuit voltage falling with the energy used, a drop over
// the internal resistance, and the currents the MCU reports on `status`.

#include "robots/messages.h"
#include "robots/robot_params.h"

namespace faultbench::sim::internal {

class PowerModel {
 public:
  explicit PowerModel(const robots::PowerParams& params);
  // Advances by dt (s) with the drive train's battery current (A, both sides).
  void update(double drive_current, double dt);
  double battery_voltage() const { return voltage_; }
  // The status message (all but the header) at the given uptime (ns).
  robots::Status status(std::int64_t uptime_ns) const;

 private:
  robots::PowerParams params_;
  double voltage_ = 0.0;        // V
  double drive_current_ = 0.0;  // A
  double peak_current_ = 0.0;   // A
  double consumed_wh_ = 0.0;    // Wh
};

}  // namespace faultbench::sim::internal
