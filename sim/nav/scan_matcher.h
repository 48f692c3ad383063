#pragma once
// Localisation against the known map, the bench's analogue of AMCL: point-to-line ICP of a 2D
// laser scan against the map's box edges, and the map->odom correction it maintains.

#include <Eigen/Core>
#include <vector>

#include "sim/nav/known_map.h"
#include "sim/nav/pose2.h"

namespace faultbench::sim::nav {

// A non-owning view of a sensor_msgs/LaserScan. Beam i points at angle_min + i * angle_increment
// (rad, counter-clockwise in the lidar frame). A range outside [range_min, range_max] (m) or not
// finite is no return and is skipped.
struct LaserScanView {
  double angle_min = 0.0;                      // rad, lidar frame
  double angle_increment = 0.0;                // rad
  double range_min = 0.0;                      // m
  double range_max = 0.0;                      // m
  const std::vector<float>* ranges = nullptr;  // m, one per beam; must not be null
};

// Tuning of the scan matcher and of the localiser built on it.
struct ScanMatcherConfig {
  int max_iterations = 15;        // Gauss-Newton iterations per match
  double association_gate = 0.3;  // m; points farther than this from every edge are outliers
  int min_inliers = 30;           // associated points needed to trust a match
  int point_stride = 2;           // use every k-th valid beam
  double huber_threshold = 0.05;  // m; residuals beyond it are down-weighted (Huber)
  // A Gauss-Newton step smaller than both of these ends the iteration as converged.
  double converged_step_xy = 1e-4;   // m
  double converged_step_yaw = 1e-4;  // rad
  double min_range_sigma = 0.01;     // m; floor of the residual sigma behind the covariance
  // MapLocaliser: a matched pose farther than these from the odometry-based guess is refused
  // as implausible (a wrong local minimum, or a jump AMCL would not make).
  double max_correction_xy = 0.5;   // m
  double max_correction_yaw = 0.4;  // rad
  // MapLocaliser: fraction in (0, 1] of each accepted correction applied to map->odom.
  double correction_gain = 1.0;
};

// The result of one match. When not converged, X_MB is the last iterate and must not be used.
struct ScanMatch {
  bool converged = false;
  Pose2 X_MB;                 // base_link in map
  int inliers = 0;            // points associated within the gate at the final pose
  double rms_residual = 0.0;  // m, of the inliers' point-to-edge distances
  // Of (x m, y m, yaw rad) of X_MB: sigma^2 (J^T W J)^-1 with sigma^2 the weighted residual
  // variance, floored at min_range_sigma^2. Zero when not converged.
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
};

// Matches scans against a fixed KnownMap. Stateless between calls; the map's edges and their
// outward normals are precomputed once.
class ScanMatcher {
 public:
  ScanMatcher(const KnownMap& map, const ScanMatcherConfig& config);

  // Refines X_MB_guess (base in map) so the scan, taken by a lidar at X_BL (lidar in base),
  // lies on the map's edges. Never fails loudly: empty or corrupt scans give converged = false.
  ScanMatch match(const LaserScanView& scan, const Pose2& X_BL, const Pose2& X_MB_guess) const;

  // The tuning this matcher was built with.
  const ScanMatcherConfig& config() const { return config_; }

 private:
  // A box edge with its unit direction and the normal pointing out of its box.
  struct Edge {
    Eigen::Vector2d start;
    Eigen::Vector2d direction;
    Eigen::Vector2d outward_normal;
    double length = 0.0;
  };

  ScanMatcherConfig config_;
  std::vector<Edge> edges_;
};

// Keeps the map->odom correction X_MO from scan matches, as AMCL publishes it: the EKF's odom
// pose stays continuous, and X_MO absorbs its drift.
class MapLocaliser {
 public:
  explicit MapLocaliser(const KnownMap& map, const ScanMatcherConfig& config,
                        const Pose2& X_MO0 = {});

  // Matches a scan taken when the EKF put the base at X_OB (base in odom) with the lidar at X_BL
  // (lidar in base), starting from X_MO * X_OB. On a converged, plausible match moves X_MO
  // towards X_MB_matched * inverse(X_OB) by correction_gain. True if X_MO was corrected.
  bool update(const LaserScanView& scan, const Pose2& X_BL, const Pose2& X_OB);

  // The odom frame in the map.
  Pose2 X_MO() const { return X_MO_; }
  // The base in the map for an EKF pose X_OB (base in odom).
  Pose2 X_MB(const Pose2& X_OB) const { return compose(X_MO_, X_OB); }
  // Updates in a row that did not correct X_MO; zero after a correction.
  int consecutive_failures() const { return consecutive_failures_; }
  // The result of the latest match, accepted or not.
  const ScanMatch& last_match() const { return last_match_; }

 private:
  ScanMatcher matcher_;
  Pose2 X_MO_;
  int consecutive_failures_ = 0;
  ScanMatch last_match_;
};

}  // namespace faultbench::sim::nav
