#include "sim/faults.h"

#include <cmath>
#include <numbers>

#include "base/sim_time.h"

namespace faultbench::sim {

ObstaclePlacement unseen_obstacle_placement(
    const UnseenObstacleParams& params, const std::vector<std::pair<double, double>>& waypoints) {
  ObstaclePlacement out{params.x.value_or(0.0), params.y.value_or(0.0), params.yaw};
  if ((!params.x || !params.y) && waypoints.size() >= 2) {
    const auto& a = waypoints.back();
    const auto& b = waypoints.front();
    out.x = params.x.value_or((a.first + b.first) / 2);
    out.y = params.y.value_or((a.second + b.second) / 2);
    out.yaw = std::atan2(b.second - a.second, b.first - a.first) + std::numbers::pi / 2;
  }
  return out;
}

const char* fault_type_name(FaultType type) {
  switch (type) {
    case FaultType::kLidarLoss:
      return "lidar_loss";
    case FaultType::kImuLoss:
      return "imu_loss";
    case FaultType::kOdometryDrift:
      return "odometry_drift";
    case FaultType::kDeflatedTyre:
      return "deflated_tyre";
    case FaultType::kUnseenObstacle:
      return "unseen_obstacle";
  }
  return "unknown";
}

const char* fault_label(FaultType type) {
  switch (type) {
    case FaultType::kLidarLoss:
      return "LidarIntercept";
    case FaultType::kImuLoss:
      return "ImuIntercept";
    case FaultType::kOdometryDrift:
      return "OdomDrift";
    case FaultType::kDeflatedTyre:
      return "Flatyre";
    case FaultType::kUnseenObstacle:
      return "UnseenObstacle";
  }
  return "Unknown";
}

std::optional<FaultType> parse_fault_type(const std::string& name) {
  for (FaultType t : {FaultType::kLidarLoss, FaultType::kImuLoss, FaultType::kOdometryDrift,
                      FaultType::kDeflatedTyre, FaultType::kUnseenObstacle}) {
    if (name == fault_type_name(t)) return t;
  }
  return std::nullopt;
}

ScheduledFault::ScheduledFault(FaultSpec spec) : spec_(std::move(spec)) {
  if (spec_.onset.time) onset_ns_ = base::nanoseconds(*spec_.onset.time);
}

std::optional<std::int64_t> ScheduledFault::effect_onset_ns() const {
  if (spec_.type == FaultType::kUnseenObstacle) return effect_onset_ns_;
  return onset_ns_;
}

bool ScheduledFault::active(std::int64_t t_ns) const {
  if (!onset_ns_ || t_ns < *onset_ns_) return false;
  if (const auto end = end_ns(); end && t_ns >= *end) return false;
  if (spec_.intermittent_on && spec_.intermittent_off) {
    const std::int64_t on = base::nanoseconds(*spec_.intermittent_on);
    const std::int64_t period = on + base::nanoseconds(*spec_.intermittent_off);
    return (t_ns - *onset_ns_) % period < on;
  }
  return true;
}

double ScheduledFault::seconds_since_onset(std::int64_t t_ns) const {
  if (!onset_ns_ || t_ns < *onset_ns_) return 0.0;
  return base::seconds(t_ns - *onset_ns_);
}

std::optional<std::int64_t> ScheduledFault::end_ns() const {
  if (!onset_ns_ || !spec_.duration) return std::nullopt;
  return *onset_ns_ + base::nanoseconds(*spec_.duration);
}

}  // namespace faultbench::sim
