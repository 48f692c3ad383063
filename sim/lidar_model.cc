#include "sim/lidar_model.h"

#include <cmath>
#include <limits>
#include <numbers>

namespace faultbench::sim {

LidarModel::LidarModel(const robots::LidarParams& params, base::Rng rng)
    : params_(params), rng_(rng) {
  const double elevation = ring_elevation(params.scan_ring);
  const double increment = 2.0 * std::numbers::pi / params.columns;
  for (int c = 0; c < params.columns; ++c) {
    const double azimuth = -std::numbers::pi + c * increment;
    directions_L_.emplace_back(std::cos(elevation) * std::cos(azimuth),
                               std::cos(elevation) * std::sin(azimuth), std::sin(elevation));
  }
}

double LidarModel::ring_elevation(int ring) const {
  const double fov = params_.vertical_fov * std::numbers::pi / 180.0;
  if (params_.channels == 1) return 0.0;
  return -fov / 2.0 + ring * fov / (params_.channels - 1);
}

robots::LaserScan LidarModel::scan(const Eigen::Isometry3d& X_WL, const RayCaster& world) {
  robots::LaserScan m;
  const double increment = 2.0 * std::numbers::pi / params_.columns;
  m.angle_min = static_cast<float>(-std::numbers::pi);
  m.angle_increment = static_cast<float>(increment);
  m.angle_max = static_cast<float>(-std::numbers::pi + (params_.columns - 1) * increment);
  m.scan_time = static_cast<float>(1.0 / params_.rate);
  m.time_increment = static_cast<float>(1.0 / params_.rate / params_.columns);
  m.range_min = static_cast<float>(params_.range_min);
  m.range_max = static_cast<float>(params_.range_max);
  m.ranges.resize(directions_L_.size());
  const Eigen::Vector3d origin = X_WL.translation();
  beam_ends_W_.resize(directions_L_.size());
  for (std::size_t c = 0; c < directions_L_.size(); ++c) {
    beam_ends_W_[c] = origin + X_WL.linear() * directions_L_[c] * params_.range_max;
  }
  world.cast_all(origin, beam_ends_W_, distances_);
  for (std::size_t c = 0; c < directions_L_.size(); ++c) {
    const double d = distances_[c];
    float range = std::numeric_limits<float>::infinity();
    if (std::isfinite(d)) {
      const double noisy = d + rng_.normal(0.0, params_.range_noise);
      if (noisy < params_.range_min) {
        range = -std::numeric_limits<float>::infinity();
      } else if (noisy <= params_.range_max) {
        range = static_cast<float>(noisy);
      }
    }
    m.ranges[c] = range;
  }
  return m;
}

}  // namespace faultbench::sim
