#pragma once
// Wheel encoders, one per side (the motor's), as the Jackal's MCU reads them: cumulative travel
// quantised to encoder ticks, and velocity with noise. An odometry-drift fault scales and
// biases what they report, and the error accumulates in the reported travel.

#include <array>

#include "base/random.h"
#include "robots/robot_params.h"

namespace faultbench::sim::internal {

// Per-side values, [0] left and [1] right.
using SidePair = std::array<double, 2>;

class EncoderModel {
 public:
  EncoderModel(const robots::EncoderParams& params, base::Rng rng);

  // Integrates one physics step: true travel increments (rad) over dt (s), with the encoder's
  // current scale error (fraction) and bias (rad/s) per side.
  void integrate(const SidePair& true_travel_delta, double dt, const SidePair& scale_error,
                 const SidePair& bias);
  // Reported cumulative travel (rad), quantised to ticks.
  SidePair travel() const;
  // Reported velocity (rad/s): the measured travel over the last interval, plus noise.
  SidePair velocity(const SidePair& true_velocity, const SidePair& scale_error,
                    const SidePair& bias);

 private:
  robots::EncoderParams params_;
  base::Rng rng_;
  SidePair measured_travel_{0.0, 0.0};
};

}  // namespace faultbench::sim::internal
