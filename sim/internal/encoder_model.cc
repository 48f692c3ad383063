#include "sim/internal/encoder_model.h"

#include <cmath>
#include <numbers>

namespace faultbench::sim::internal {

EncoderModel::EncoderModel(const robots::EncoderParams& params, base::Rng rng)
    : params_(params), rng_(rng) {}

void EncoderModel::integrate(const SidePair& true_travel_delta, double dt,
                             const SidePair& scale_error, const SidePair& bias) {
  for (int s = 0; s < 2; ++s) {
    measured_travel_[s] += (1.0 + scale_error[s]) * true_travel_delta[s] + bias[s] * dt;
  }
}

SidePair EncoderModel::travel() const {
  const double tick = 2.0 * std::numbers::pi / params_.ticks_per_revolution;
  return {std::floor(measured_travel_[0] / tick) * tick,
          std::floor(measured_travel_[1] / tick) * tick};
}

SidePair EncoderModel::velocity(const SidePair& true_velocity, const SidePair& scale_error,
                                const SidePair& bias) {
  SidePair out;
  for (int s = 0; s < 2; ++s) {
    out[s] = (1.0 + scale_error[s]) * true_velocity[s] + bias[s] +
             rng_.normal(0.0, params_.velocity_noise);
  }
  return out;
}

}  // namespace faultbench::sim::internal
