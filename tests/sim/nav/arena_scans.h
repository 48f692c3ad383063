#pragma once
// Test support: the bench arena as a KnownMap, and exact lidar scans of it by analytic ray
// casting, written independently of the scan matcher so that it can serve as its reference.

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "sim/nav/known_map.h"
#include "sim/nav/pose2.h"
#include "sim/nav/scan_matcher.h"

namespace faultbench::sim::nav::test_support {

// A 2D lidar like the Jackal's: beams evenly over 360 degrees from angle_min.
struct LidarModel {
  int beams = 512;
  double angle_min = -std::numbers::pi;                                      // rad, lidar frame
  double range_min = 0.8;                                                    // m
  double range_max = 120.0;                                                  // m
  double angle_increment() const { return 2.0 * std::numbers::pi / beams; }  // rad
};

// The 4.4 m x 4.0 m arena (inner faces at x = +-2.2 m, y = +-2.0 m) walled by 0.1 m thick
// boxes, with 0.4 m crates centred at (1.7, 1.5) and (-1.7, -1.5).
inline KnownMap bench_arena() {
  KnownMap map;
  constexpr double kHalfThickness = 0.05;
  map.boxes = {
      {"wall_east", 2.2 + kHalfThickness, 0.0, kHalfThickness, 2.0 + 2 * kHalfThickness, 0.0},
      {"wall_west", -2.2 - kHalfThickness, 0.0, kHalfThickness, 2.0 + 2 * kHalfThickness, 0.0},
      {"wall_north", 0.0, 2.0 + kHalfThickness, 2.2 + 2 * kHalfThickness, kHalfThickness, 0.0},
      {"wall_south", 0.0, -2.0 - kHalfThickness, 2.2 + 2 * kHalfThickness, kHalfThickness, 0.0},
      {"crate_ne", 1.7, 1.5, 0.2, 0.2, 0.0},
      {"crate_sw", -1.7, -1.5, 0.2, 0.2, 0.0},
  };
  map.min_x = -2.3;
  map.max_x = 2.3;
  map.min_y = -2.1;
  map.max_y = 2.1;
  return map;
}

// Distance (m) from (ox, oy) along the unit ray at angle (rad, map frame) to the first segment
// it crosses; infinity if it crosses none. Solves o + t d = a + u (b - a) by 2D cross products.
inline double cast_ray(const std::vector<Segment2>& segments, double ox, double oy, double angle) {
  const double dx = std::cos(angle), dy = std::sin(angle);
  double nearest = std::numeric_limits<double>::infinity();
  for (const Segment2& s : segments) {
    const double ex = s.x1 - s.x0, ey = s.y1 - s.y0;
    const double denom = dx * ey - dy * ex;
    if (std::abs(denom) < 1e-15) continue;  // parallel
    const double ax = s.x0 - ox, ay = s.y0 - oy;
    const double t = (ax * ey - ay * ex) / denom;
    const double u = (ax * dy - ay * dx) / denom;
    if (t > 0.0 && u >= 0.0 && u <= 1.0) nearest = std::min(nearest, t);
  }
  return nearest;
}

// The exact ranges (m) a lidar at X_BL on a base at X_MB sees of the world's boxes.
inline std::vector<float> cast_scan(const KnownMap& world, const Pose2& X_MB, const Pose2& X_BL,
                                    const LidarModel& lidar) {
  const std::vector<Segment2> segments = world.segments();
  const Pose2 X_ML = compose(X_MB, X_BL);
  std::vector<float> ranges(lidar.beams);
  for (int i = 0; i < lidar.beams; ++i) {
    const double angle = X_ML.yaw + lidar.angle_min + i * lidar.angle_increment();
    ranges[i] = static_cast<float>(cast_ray(segments, X_ML.x, X_ML.y, angle));
  }
  return ranges;
}

// A LaserScanView of ranges as the lidar publishes them.
inline LaserScanView view_of(const LidarModel& lidar, const std::vector<float>& ranges) {
  return {lidar.angle_min, lidar.angle_increment(), lidar.range_min, lidar.range_max, &ranges};
}

}  // namespace faultbench::sim::nav::test_support
