#pragma once
// A spinning multi-beam lidar (Ouster OS1-16) cast by ray tests against the world. The 2D
// `scan` is its ring nearest the horizon, a sensor_msgs/LaserScan over 360 degrees with
// REP 117 values: +inf for no return, -inf for a return nearer than range_min.

#include <Eigen/Geometry>
#include <vector>

#include "base/random.h"
#include "robots/messages.h"
#include "robots/robot_params.h"

namespace faultbench::sim::internal {

// Casts rays in the world frame: the distance (m) to the first surface or +inf.
class RayCaster {
 public:
  virtual ~RayCaster() = default;
  virtual double cast(const Eigen::Vector3d& from, const Eigen::Vector3d& to) const = 0;
  // distances[i] = cast(from, to[i]) for every i (resized to match); one origin, as a scan has,
  // lets a caster do its per-origin work once.
  virtual void cast_all(const Eigen::Vector3d& from, const std::vector<Eigen::Vector3d>& to,
                        std::vector<double>& distances) const {
    distances.resize(to.size());
    for (std::size_t i = 0; i < to.size(); ++i) distances[i] = cast(from, to[i]);
  }
};

class LidarModel {
 public:
  LidarModel(const robots::LidarParams& params, base::Rng rng);
  // One turn of the scan ring from the lidar pose X_WL; fills everything but the header.
  // The turn is cast at one instant (motion during the 0.1 s turn is neglected).
  robots::LaserScan scan(const Eigen::Isometry3d& X_WL, const RayCaster& world);
  // One turn of the configured cloud rings as an organised cloud (rings x columns) of
  // little-endian float32 x, y, z, range (m, lidar frame) and uint16 ring; NaN for no return.
  robots::PointCloud2 cloud(const Eigen::Isometry3d& X_WL, const RayCaster& world);
  // A ring's elevation (rad above the horizon).
  double ring_elevation(int ring) const;
  // The beam direction of a ring and column, lidar frame.
  Eigen::Vector3d direction(int ring, int column) const;

 private:
  // A return's measured range (m) with noise, or +inf (none) / -inf (nearer than range_min).
  float noisy_range(double distance);
  // Casts the beams dirs_L (lidar frame) from X_WL into distances_.
  void cast_ring(const Eigen::Isometry3d& X_WL, const std::vector<Eigen::Vector3d>& dirs_L,
                 const RayCaster& world);

  robots::LidarParams params_;
  base::Rng rng_;
  std::vector<Eigen::Vector3d> directions_L_;  // unit beam directions of the scan ring
  std::vector<Eigen::Vector3d> beam_ends_W_;   // scratch: beam ends of the scan being cast
  std::vector<double> distances_;              // scratch: their distances (m)
};

}  // namespace faultbench::sim::internal
