#pragma once
// Every parameter of every fault type, declared once: its key in a scenario file's `params`
// (docs/scenarios.md), the field it sets, its range, and for a choice its names. The loader
// visits them to read a file, fault_params() to write run.json and the results database, so a
// parameter cannot be read under one name and recorded under another.
//
// A visitor has
//   void number(const char* key, double& field, double min, double max);
//   void optional_number(const char* key, std::optional<double>& field, double min, double max);
//   void text(const char* key, std::string& field);
//   template <class E> void choice(const char* key, const char* what, E& field,
//                                  std::initializer_list<std::pair<const char*, E>> names);
// where `what` names the choice in an error ("lidar_loss mode", "side").

#include <initializer_list>
#include <utility>

#include "sim/faults.h"

namespace faultbench::scenarios::internal {

template <class Visitor>
void visit_fault_params(sim::FaultSpec& f, Visitor& v) {
  switch (f.type) {
    case sim::FaultType::kLidarLoss: {
      sim::LidarLossParams& p = f.lidar_loss;
      using M = sim::LidarLossMode;
      v.choice(
          "mode", "lidar_loss mode", p.mode,
          {std::pair{"no_messages", M::kNoMessages}, std::pair{"invalid_ranges", M::kInvalidRanges},
           std::pair{"blocked_sector", M::kBlockedSector}, std::pair{"frozen", M::kFrozen}});
      v.number("invalid_fraction", p.invalid_fraction, 0.0, 1.0);
      v.number("sector_start", p.sector_start, -7.0, 7.0);
      v.number("sector_end", p.sector_end, -7.0, 7.0);
      v.number("blocker_range", p.blocker_range, 0.0, 100.0);
      return;
    }
    case sim::FaultType::kImuLoss: {
      sim::ImuLossParams& p = f.imu_loss;
      using M = sim::ImuLossMode;
      v.choice("mode", "imu_loss mode", p.mode,
               {std::pair{"no_messages", M::kNoMessages}, std::pair{"frozen", M::kFrozen},
                std::pair{"bias_drift", M::kBiasDrift}});
      v.number("gyro_bias_rate", p.gyro_bias_rate, -10.0, 10.0);
      v.number("accel_bias_rate", p.accel_bias_rate, -100.0, 100.0);
      return;
    }
    case sim::FaultType::kOdometryDrift: {
      sim::OdometryDriftParams& p = f.odometry_drift;
      using S = sim::WheelSide;
      v.choice("side", "side", p.side,
               {std::pair{"left", S::kLeft}, std::pair{"right", S::kRight},
                std::pair{"both", S::kBoth}});
      v.number("scale_rate", p.scale_rate, -1.0, 1.0);
      v.number("bias", p.bias, -100.0, 100.0);
      return;
    }
    case sim::FaultType::kDeflatedTyre: {
      sim::DeflatedTyreParams& p = f.deflated_tyre;
      v.text("joint", p.joint);
      v.number("radius_loss", p.radius_loss, 0.0, 0.5);
      v.number("deflation_time", p.deflation_time, 0.001, 1e5);
      v.number("rolling_resistance", p.rolling_resistance, 0.0, 1.0);
      return;
    }
    case sim::FaultType::kUnseenObstacle: {
      sim::UnseenObstacleParams& p = f.unseen_obstacle;
      v.optional_number("x", p.x, -100.0, 100.0);
      v.optional_number("y", p.y, -100.0, 100.0);
      v.number("yaw", p.yaw, -10.0, 10.0);
      v.number("size_x", p.size_x, 0.01, 10.0);
      v.number("size_y", p.size_y, 0.01, 10.0);
      v.number("size_z", p.size_z, 0.01, 10.0);
      v.number("mass", p.mass, 0.01, 10000.0);
      v.number("friction", p.friction, 0.0, 10.0);
      return;
    }
  }
}

}  // namespace faultbench::scenarios::internal
