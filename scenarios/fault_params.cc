#include "scenarios/fault_params.h"

#include <nlohmann/json.hpp>

namespace faultbench::scenarios {

namespace {

const char* lidar_mode_name(sim::LidarLossMode mode) {
  switch (mode) {
    case sim::LidarLossMode::kNoMessages:
      return "no_messages";
    case sim::LidarLossMode::kInvalidRanges:
      return "invalid_ranges";
    case sim::LidarLossMode::kBlockedSector:
      return "blocked_sector";
    case sim::LidarLossMode::kFrozen:
      return "frozen";
  }
  return "unknown";
}

const char* imu_mode_name(sim::ImuLossMode mode) {
  switch (mode) {
    case sim::ImuLossMode::kNoMessages:
      return "no_messages";
    case sim::ImuLossMode::kFrozen:
      return "frozen";
    case sim::ImuLossMode::kBiasDrift:
      return "bias_drift";
  }
  return "unknown";
}

const char* side_name(sim::WheelSide side) {
  switch (side) {
    case sim::WheelSide::kLeft:
      return "left";
    case sim::WheelSide::kRight:
      return "right";
    case sim::WheelSide::kBoth:
      return "both";
  }
  return "unknown";
}

}  // namespace

std::vector<FaultParam> fault_params(const sim::FaultSpec& f) {
  using P = std::vector<FaultParam>;
  switch (f.type) {
    case sim::FaultType::kLidarLoss: {
      const sim::LidarLossParams& p = f.lidar_loss;
      return P{{"mode", lidar_mode_name(p.mode)},
               {"invalid_fraction", p.invalid_fraction},
               {"sector_start", p.sector_start},
               {"sector_end", p.sector_end},
               {"blocker_range", p.blocker_range}};
    }
    case sim::FaultType::kImuLoss: {
      const sim::ImuLossParams& p = f.imu_loss;
      return P{{"mode", imu_mode_name(p.mode)},
               {"gyro_bias_rate", p.gyro_bias_rate},
               {"accel_bias_rate", p.accel_bias_rate}};
    }
    case sim::FaultType::kOdometryDrift: {
      const sim::OdometryDriftParams& p = f.odometry_drift;
      return P{{"side", side_name(p.side)}, {"scale_rate", p.scale_rate}, {"bias", p.bias}};
    }
    case sim::FaultType::kDeflatedTyre: {
      const sim::DeflatedTyreParams& p = f.deflated_tyre;
      return P{{"joint", p.joint},
               {"radius_loss", p.radius_loss},
               {"deflation_time", p.deflation_time},
               {"rolling_resistance", p.rolling_resistance}};
    }
    case sim::FaultType::kUnseenObstacle: {
      const sim::UnseenObstacleParams& p = f.unseen_obstacle;
      P out;
      if (p.x) out.push_back({"x", *p.x});
      if (p.y) out.push_back({"y", *p.y});
      for (FaultParam q : P{{"yaw", p.yaw},
                            {"size_x", p.size_x},
                            {"size_y", p.size_y},
                            {"size_z", p.size_z},
                            {"mass", p.mass},
                            {"friction", p.friction}})
        out.push_back(std::move(q));
      return out;
    }
  }
  return {};
}

std::optional<double> numeric_fault_param(const sim::FaultSpec& fault, const std::string& name) {
  for (const FaultParam& p : fault_params(fault)) {
    if (p.name == name && std::holds_alternative<double>(p.value)) return std::get<double>(p.value);
  }
  return std::nullopt;
}

std::string fault_params_json(const sim::FaultSpec& fault) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (const FaultParam& p : fault_params(fault)) {
    if (std::holds_alternative<double>(p.value)) {
      j[p.name] = std::get<double>(p.value);
    } else {
      j[p.name] = std::get<std::string>(p.value);
    }
  }
  return j.dump();
}

}  // namespace faultbench::scenarios
