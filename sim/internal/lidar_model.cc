#include "sim/internal/lidar_model.h"

#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>

namespace faultbench::sim::internal {

LidarModel::LidarModel(const robots::LidarParams& params, base::Rng rng)
    : params_(params), rng_(rng) {
  for (int c = 0; c < params.columns; ++c) directions_L_.push_back(direction(params.scan_ring, c));
}

double LidarModel::ring_elevation(int ring) const {
  const double fov = params_.vertical_fov * std::numbers::pi / 180.0;
  if (params_.channels == 1) return 0.0;
  return -fov / 2.0 + ring * fov / (params_.channels - 1);
}

Eigen::Vector3d LidarModel::direction(int ring, int column) const {
  const double elevation = ring_elevation(ring);
  const double azimuth = -std::numbers::pi + column * 2.0 * std::numbers::pi / params_.columns;
  return {std::cos(elevation) * std::cos(azimuth), std::cos(elevation) * std::sin(azimuth),
          std::sin(elevation)};
}

float LidarModel::noisy_range(double distance) {
  if (!std::isfinite(distance)) return std::numeric_limits<float>::infinity();
  const double noisy = distance + rng_.normal(0.0, params_.range_noise);
  if (noisy < params_.range_min) return -std::numeric_limits<float>::infinity();
  if (noisy > params_.range_max) return std::numeric_limits<float>::infinity();
  return static_cast<float>(noisy);
}

void LidarModel::cast_ring(const Eigen::Isometry3d& X_WL,
                           const std::vector<Eigen::Vector3d>& dirs_L, const RayCaster& world) {
  const Eigen::Vector3d origin = X_WL.translation();
  beam_ends_W_.resize(dirs_L.size());
  for (std::size_t c = 0; c < dirs_L.size(); ++c) {
    beam_ends_W_[c] = origin + X_WL.linear() * dirs_L[c] * params_.range_max;
  }
  world.cast_all(origin, beam_ends_W_, distances_);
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
  cast_ring(X_WL, directions_L_, world);
  m.ranges.resize(directions_L_.size());
  for (std::size_t c = 0; c < directions_L_.size(); ++c) m.ranges[c] = noisy_range(distances_[c]);
  return m;
}

namespace {
void put(std::vector<std::uint8_t>& data, std::size_t at, const void* value, std::size_t bytes) {
  std::memcpy(data.data() + at, value, bytes);  // x86-64 and ARM64 are little-endian
}
}  // namespace

robots::PointCloud2 LidarModel::cloud(const Eigen::Isometry3d& X_WL, const RayCaster& world) {
  using robots::PointField;
  robots::PointCloud2 m;
  m.height = static_cast<std::uint32_t>(params_.cloud_rings.size());
  m.width = static_cast<std::uint32_t>(params_.columns);
  m.fields = {{"x", 0, PointField::kFloat32, 1},
              {"y", 4, PointField::kFloat32, 1},
              {"z", 8, PointField::kFloat32, 1},
              {"range", 12, PointField::kFloat32, 1},
              {"ring", 16, PointField::kUint16, 1}};
  m.point_step = 18;
  m.row_step = m.point_step * m.width;
  m.data.assign(static_cast<std::size_t>(m.row_step) * m.height, 0);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::vector<Eigen::Vector3d> dirs_L(params_.columns);
  for (std::size_t r = 0; r < params_.cloud_rings.size(); ++r) {
    const int ring = params_.cloud_rings[r];
    for (int c = 0; c < params_.columns; ++c) dirs_L[c] = direction(ring, c);
    cast_ring(X_WL, dirs_L, world);
    for (int c = 0; c < params_.columns; ++c) {
      const Eigen::Vector3d& dir = dirs_L[c];
      const float range = noisy_range(distances_[c]);
      const bool valid = std::isfinite(range);
      const float xyz[4] = {valid ? static_cast<float>(dir.x() * range) : nan,
                            valid ? static_cast<float>(dir.y() * range) : nan,
                            valid ? static_cast<float>(dir.z() * range) : nan, valid ? range : nan};
      const std::uint16_t ring16 = static_cast<std::uint16_t>(ring);
      const std::size_t at = r * m.row_step + static_cast<std::size_t>(c) * m.point_step;
      put(m.data, at, xyz, sizeof xyz);
      put(m.data, at + 16, &ring16, sizeof ring16);
    }
  }
  return m;
}

}  // namespace faultbench::sim::internal
