#include "sim/nav/scan_matcher.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "base/check.h"

namespace faultbench::sim::nav {
namespace {

// Below this mean information per point (m^0 for x, y; m^2 for yaw) a direction of the pose is
// unconstrained by the scan, as along a corridor, and the match is refused.
constexpr double kMinInformationPerPoint = 1e-3;

bool finite_pose(const Pose2& X) {
  return std::isfinite(X.x) && std::isfinite(X.y) && std::isfinite(X.yaw);
}

// The normal equations of one Gauss-Newton iteration and the statistics of its residuals.
struct Linearisation {
  Eigen::Matrix3d H = Eigen::Matrix3d::Zero();  // sum of w J^T J
  Eigen::Vector3d g = Eigen::Vector3d::Zero();  // sum of w J^T r
  int inliers = 0;
  double sum_weight = 0.0;
  double sum_squared = 0.0;           // m^2, sum of r^2
  double sum_weighted_squared = 0.0;  // m^2, sum of w r^2
};

bool well_conditioned(const Linearisation& lin) {
  if (lin.inliers < 3) return false;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(lin.H, Eigen::EigenvaluesOnly);
  return eig.eigenvalues().minCoeff() > kMinInformationPerPoint * lin.sum_weight;
}

}  // namespace

ScanMatcher::ScanMatcher(const KnownMap& map, const ScanMatcherConfig& config) : config_(config) {
  FB_CHECK(config.max_iterations >= 1);
  FB_CHECK(config.association_gate > 0.0);
  FB_CHECK(config.min_inliers >= 3);
  FB_CHECK(config.point_stride >= 1);
  FB_CHECK(config.huber_threshold > 0.0);
  FB_CHECK(config.min_range_sigma > 0.0);

  const std::vector<Segment2> segments = map.segments();
  // segments() lists four edges per box, box by box; the box centre tells outside from inside.
  FB_CHECK(segments.size() == 4 * map.boxes.size());
  edges_.reserve(segments.size());
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const Segment2& s = segments[i];
    const MapBox& box = map.boxes[i / 4];
    Edge e;
    e.start = {s.x0, s.y0};
    const Eigen::Vector2d span(s.x1 - s.x0, s.y1 - s.y0);
    e.length = span.norm();
    if (e.length <= 0.0) continue;  // a degenerate box has no face to see
    e.direction = span / e.length;
    e.outward_normal = {e.direction.y(), -e.direction.x()};
    const Eigen::Vector2d midpoint = e.start + 0.5 * span;
    if (e.outward_normal.dot(midpoint - Eigen::Vector2d(box.center_x, box.center_y)) < 0.0) {
      e.outward_normal = -e.outward_normal;
    }
    edges_.push_back(e);
  }
}

ScanMatch ScanMatcher::match(const LaserScanView& scan, const Pose2& X_BL,
                             const Pose2& X_MB_guess) const {
  FB_CHECK(scan.ranges != nullptr);
  ScanMatch result;
  result.X_MB = X_MB_guess;
  if (!finite_pose(X_MB_guess) || !finite_pose(X_BL) || !std::isfinite(scan.angle_min) ||
      !std::isfinite(scan.angle_increment)) {
    return result;
  }

  // The scan's end points in the base frame, from every k-th valid beam (counting valid beams,
  // so that a regular pattern of dropped beams cannot remove all of them).
  const Eigen::Vector2d t_BL(X_BL.x, X_BL.y);
  const double c_BL = std::cos(X_BL.yaw), s_BL = std::sin(X_BL.yaw);
  std::vector<Eigen::Vector2d> points_B;
  points_B.reserve(scan.ranges->size() / config_.point_stride + 1);
  int valid = 0;
  for (std::size_t i = 0; i < scan.ranges->size(); ++i) {
    const double r = (*scan.ranges)[i];
    if (!std::isfinite(r) || r < scan.range_min || r > scan.range_max) continue;
    if (valid++ % config_.point_stride != 0) continue;
    const double a = scan.angle_min + static_cast<double>(i) * scan.angle_increment;
    const double lx = r * std::cos(a), ly = r * std::sin(a);
    points_B.emplace_back(t_BL.x() + c_BL * lx - s_BL * ly, t_BL.y() + s_BL * lx + c_BL * ly);
  }
  if (static_cast<int>(points_B.size()) < config_.min_inliers) return result;

  // Point-to-edge residuals at X_MB and their Jacobian with respect to (x, y, yaw).
  std::vector<const Edge*> visible;
  visible.reserve(edges_.size());
  const auto linearise = [&](const Pose2& X_MB) {
    Linearisation lin;
    const double c = std::cos(X_MB.yaw), s = std::sin(X_MB.yaw);
    const Eigen::Vector2d t_MB(X_MB.x, X_MB.y);
    const Eigen::Vector2d t_ML =
        t_MB + Eigen::Vector2d(c * t_BL.x() - s * t_BL.y(), s * t_BL.x() + c * t_BL.y());
    // Only faces turned towards the lidar can be seen: the far face of a thin wall never is.
    visible.clear();
    for (const Edge& e : edges_) {
      if (e.outward_normal.dot(t_ML - e.start) > 0.0) visible.push_back(&e);
    }
    const double gate2 = config_.association_gate * config_.association_gate;
    for (const Eigen::Vector2d& p_B : points_B) {
      const Eigen::Vector2d p_M(t_MB.x() + c * p_B.x() - s * p_B.y(),
                                t_MB.y() + s * p_B.x() + c * p_B.y());
      // The nearest visible edge within the gate.
      double best2 = gate2;
      Eigen::Vector2d normal = Eigen::Vector2d::Zero();
      double residual = 0.0;
      for (const Edge* e : visible) {
        const Eigen::Vector2d from_start = p_M - e->start;
        const double along = std::clamp(from_start.dot(e->direction), 0.0, e->length);
        const Eigen::Vector2d diff = from_start - along * e->direction;
        const double d2 = diff.squaredNorm();
        if (d2 >= best2) continue;
        best2 = d2;
        if (along > 0.0 && along < e->length) {
          // Point to line: signed distance along the face normal.
          normal = e->outward_normal;
          residual = e->outward_normal.dot(from_start);
        } else {
          // Past an end: point to the corner.
          const double d = std::sqrt(d2);
          normal = d > 0.0 ? Eigen::Vector2d(diff / d) : e->outward_normal;
          residual = d;
        }
      }
      if (best2 >= gate2) continue;
      // d p_M / d yaw is the lever arm from the base origin turned by +90 degrees.
      const Eigen::Vector2d lever = p_M - t_MB;
      const Eigen::Vector3d J(normal.x(), normal.y(),
                              normal.dot(Eigen::Vector2d(-lever.y(), lever.x())));
      const double abs_r = std::abs(residual);
      const double w = abs_r <= config_.huber_threshold ? 1.0 : config_.huber_threshold / abs_r;
      lin.H += w * J * J.transpose();
      lin.g += w * J * residual;
      ++lin.inliers;
      lin.sum_weight += w;
      lin.sum_squared += residual * residual;
      lin.sum_weighted_squared += w * residual * residual;
    }
    return lin;
  };

  Pose2 X = X_MB_guess;
  bool small_step = false;
  for (int iteration = 0; iteration < config_.max_iterations; ++iteration) {
    const Linearisation lin = linearise(X);
    if (!well_conditioned(lin)) break;
    const Eigen::Vector3d step = -lin.H.ldlt().solve(lin.g);
    X = {X.x + step.x(), X.y + step.y(), wrap_angle(X.yaw + step.z())};
    if (std::hypot(step.x(), step.y()) < config_.converged_step_xy &&
        std::abs(step.z()) < config_.converged_step_yaw) {
      small_step = true;
      break;
    }
  }

  // Statistics and covariance at the final pose, with its own associations.
  const Linearisation final_lin = linearise(X);
  result.X_MB = X;
  result.inliers = final_lin.inliers;
  if (final_lin.inliers > 0) {
    result.rms_residual = std::sqrt(final_lin.sum_squared / final_lin.inliers);
  }
  if (!small_step || final_lin.inliers < config_.min_inliers || !well_conditioned(final_lin)) {
    return result;
  }
  const double sigma2 =
      std::max(final_lin.sum_weighted_squared / std::max(final_lin.inliers - 3, 1),
               config_.min_range_sigma * config_.min_range_sigma);
  result.covariance = sigma2 * final_lin.H.inverse();
  result.converged = true;
  return result;
}

MapLocaliser::MapLocaliser(const KnownMap& map, const ScanMatcherConfig& config, const Pose2& X_MO0)
    : matcher_(map, config), X_MO_(X_MO0) {
  FB_CHECK(config.correction_gain > 0.0 && config.correction_gain <= 1.0);
  FB_CHECK(config.max_correction_xy >= 0.0 && config.max_correction_yaw >= 0.0);
}

bool MapLocaliser::update(const LaserScanView& scan, const Pose2& X_BL, const Pose2& X_OB) {
  const ScanMatcherConfig& config = matcher_.config();
  const Pose2 X_MB_guess = compose(X_MO_, X_OB);
  last_match_ = matcher_.match(scan, X_BL, X_MB_guess);
  const Pose2& X_MB = last_match_.X_MB;
  const bool plausible =
      last_match_.converged &&
      std::hypot(X_MB.x - X_MB_guess.x, X_MB.y - X_MB_guess.y) <= config.max_correction_xy &&
      std::abs(wrap_angle(X_MB.yaw - X_MB_guess.yaw)) <= config.max_correction_yaw;
  if (!plausible) {
    ++consecutive_failures_;
    return false;
  }
  // Blend towards the matched correction componentwise: for gain 1 it is the matched one.
  const Pose2 X_MO_matched = compose(X_MB, inverse(X_OB));
  const double k = config.correction_gain;
  X_MO_ = {X_MO_.x + k * (X_MO_matched.x - X_MO_.x), X_MO_.y + k * (X_MO_matched.y - X_MO_.y),
           wrap_angle(X_MO_.yaw + k * wrap_angle(X_MO_matched.yaw - X_MO_.yaw))};
  consecutive_failures_ = 0;
  return true;
}

}  // namespace faultbench::sim::nav
