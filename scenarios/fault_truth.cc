#include "scenarios/fault_truth.h"

namespace faultbench::scenarios {

FaultTruth fault_truth(const sim::FaultSpec& fault) {
  FaultTruth t;
  t.fault_class = std::string("AbNormal") + sim::fault_label(fault.type);
  switch (fault.type) {
    case sim::FaultType::kLidarLoss:
      t.components = {"lidar"};
      break;
    case sim::FaultType::kImuLoss:
      t.components = {"imu"};
      break;
    case sim::FaultType::kOdometryDrift:
      switch (fault.odometry_drift.side) {
        case sim::WheelSide::kLeft:
          t.components = {"left_encoder"};
          break;
        case sim::WheelSide::kRight:
          t.components = {"right_encoder"};
          break;
        case sim::WheelSide::kBoth:
          t.components = {"left_encoder", "right_encoder"};
          break;
      }
      break;
    case sim::FaultType::kDeflatedTyre: {
      // front_right_wheel -> front_right_tyre: the ontology names each wheel's tyre so.
      const std::string& joint = fault.deflated_tyre.joint;
      std::string tyre = joint;
      const std::string wheel = "_wheel";
      if (tyre.size() > wheel.size() &&
          tyre.compare(tyre.size() - wheel.size(), wheel.size(), wheel) == 0)
        tyre.replace(tyre.size() - wheel.size(), wheel.size(), "_tyre");
      t.components = {joint, tyre};
      break;
    }
    case sim::FaultType::kUnseenObstacle:
      t.components = {"node_move_base"};
      break;
  }
  return t;
}

}  // namespace faultbench::scenarios
