#pragma once
// Topic names, as a real Jackal's rosbag records them (without the leading slash).

namespace faultbench::robots::topics {

inline constexpr const char* kCmdDrive = "cmd_drive";
inline constexpr const char* kCmdVel = "cmd_vel";
inline constexpr const char* kVelocityControllerCmdVel = "jackal_velocity_controller/cmd_vel";
inline constexpr const char* kWheelOdom = "jackal_velocity_controller/odom";
inline constexpr const char* kOdometryFiltered = "odometry/filtered";
inline constexpr const char* kFeedback = "feedback";
inline constexpr const char* kStatus = "status";
inline constexpr const char* kImu = "imu/data";
inline constexpr const char* kScan = "scan";
// The lidar's 3D rings, when configured (robots/jackal.yaml lidar.cloud_rings).
inline constexpr const char* kPoints = "os1_cloud_node/points";
inline constexpr const char* kAmclPose = "amcl_pose";
inline constexpr const char* kMoveBaseStatus = "move_base/status";
inline constexpr const char* kMoveBaseCurrentGoal = "move_base/current_goal";
inline constexpr const char* kMoveBaseFeedback = "move_base/feedback";
inline constexpr const char* kMoveBaseResult = "move_base/result";
inline constexpr const char* kDiagnostics = "diagnostics";
// Simulator truth: only the scorer and the renders may read it.
inline constexpr const char* kGroundTruth = "ground_truth";

}  // namespace faultbench::robots::topics
