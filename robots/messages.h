#pragma once
// The robot's telemetry messages, field for field as the ROS messages a real Jackal logs
// (std_msgs, geometry_msgs, nav_msgs, sensor_msgs, actionlib_msgs, move_base_msgs,
// diagnostic_msgs, jackal_msgs). Times are int64 nanoseconds of simulated time.

#include <array>
#include <cstdint>
#include <string>
#include <variant>
#include <vector>

namespace faultbench::robots {

struct Header {
  std::uint32_t seq = 0;
  std::int64_t stamp_ns = 0;  // ns
  std::string frame_id;
};

struct Vector3 {
  double x = 0.0, y = 0.0, z = 0.0;
};

struct Quaternion {
  double x = 0.0, y = 0.0, z = 0.0, w = 1.0;
};

struct Pose {
  Vector3 position;  // m
  Quaternion orientation;
};

// geometry_msgs/Twist: linear (m/s) and angular (rad/s) velocity.
struct Twist {
  Vector3 linear;
  Vector3 angular;
};

struct PoseWithCovariance {
  Pose pose;
  std::array<double, 36> covariance{};  // row-major 6x6 over (x, y, z, roll, pitch, yaw)
};

struct TwistWithCovariance {
  Twist twist;
  std::array<double, 36> covariance{};
};

// nav_msgs/Odometry: pose in header.frame_id, twist in child_frame_id.
struct Odometry {
  Header header;
  std::string child_frame_id;
  PoseWithCovariance pose;
  TwistWithCovariance twist;
};

// geometry_msgs/PoseStamped.
struct PoseStamped {
  Header header;
  Pose pose;
};

// geometry_msgs/PoseWithCovarianceStamped (amcl_pose).
struct PoseWithCovarianceStamped {
  Header header;
  PoseWithCovariance pose;
};

// sensor_msgs/Imu.
struct Imu {
  Header header;
  Quaternion orientation;
  std::array<double, 9> orientation_covariance{};
  Vector3 angular_velocity;  // rad/s
  std::array<double, 9> angular_velocity_covariance{};
  Vector3 linear_acceleration;  // m/s^2
  std::array<double, 9> linear_acceleration_covariance{};
};

// sensor_msgs/LaserScan: invalid beams are NaN or +inf, as ROS drivers report them.
struct LaserScan {
  Header header;
  float angle_min = 0, angle_max = 0, angle_increment = 0;  // rad
  float time_increment = 0, scan_time = 0;                  // s
  float range_min = 0, range_max = 0;                       // m
  std::vector<float> ranges;
  std::vector<float> intensities;
};

// sensor_msgs/PointField: one field of a point cloud's points.
struct PointField {
  static constexpr std::uint8_t kUint16 = 4, kFloat32 = 7;
  std::string name;
  std::uint32_t offset = 0;  // bytes from the start of a point
  std::uint8_t datatype = kFloat32;
  std::uint32_t count = 1;
};

// sensor_msgs/PointCloud2: an organised cloud (height rings x width columns), little-endian.
struct PointCloud2 {
  Header header;
  std::uint32_t height = 0, width = 0;
  std::vector<PointField> fields;
  bool is_bigendian = false;
  std::uint32_t point_step = 0, row_step = 0;  // bytes
  std::vector<std::uint8_t> data;
  bool is_dense = false;  // false: no-return points are NaN
};

// jackal_msgs/Drive: wheel commands, MODE_VELOCITY in rad/s, drivers[0] left, [1] right.
struct Drive {
  static constexpr std::int8_t kModeNone = -1, kModeVelocity = 0, kModePwm = 1, kModeEffort = 2;
  std::int8_t mode = kModeVelocity;
  std::array<float, 2> drivers{};
};

// jackal_msgs/DriveFeedback: one motor driver.
struct DriveFeedback {
  float current = 0;             // A
  float duty_cycle = 0;          // -1..1
  float bridge_temperature = 0;  // deg C
  float motor_temperature = 0;   // deg C
  float measured_velocity = 0;   // rad/s at the wheel
  float measured_travel = 0;     // rad at the wheel, cumulative
  bool driver_fault = false;
};

// jackal_msgs/Feedback: drivers[0] left, [1] right.
struct Feedback {
  Header header;
  std::array<DriveFeedback, 2> drivers{};
  float pcb_temperature = 0;  // deg C
  float mcu_temperature = 0;  // deg C
  std::int8_t commanded_mode = Drive::kModeVelocity;
  std::int8_t actual_mode = Drive::kModeVelocity;
};

// jackal_msgs/Status: battery, rails and currents, at 1 Hz.
struct Status {
  Header header;
  std::string hardware_id;
  std::int64_t mcu_uptime_ns = 0;
  std::int64_t connection_uptime_ns = 0;
  bool drivers_active = false;
  bool driver_external_stop_present = false;
  bool driver_external_stop_stopped = false;
  float measured_battery = 0;       // V
  float measured_12v = 0;           // V
  float measured_5v = 0;            // V
  float drive_current = 0;          // A
  float user_current = 0;           // A
  float computer_current = 0;       // A
  float total_current = 0;          // A
  float total_current_peak = 0;     // A
  double total_power_consumed = 0;  // Wh
};

// actionlib_msgs/GoalID and GoalStatus (status codes as actionlib defines them).
struct GoalId {
  std::int64_t stamp_ns = 0;
  std::string id;
};

struct GoalStatus {
  static constexpr std::uint8_t kPending = 0, kActive = 1, kPreempted = 2, kSucceeded = 3,
                                kAborted = 4, kRejected = 5, kPreempting = 6, kRecalling = 7,
                                kRecalled = 8, kLost = 9;
  GoalId goal_id;
  std::uint8_t status = kPending;
  std::string text;
};

// actionlib_msgs/GoalStatusArray (move_base/status).
struct GoalStatusArray {
  Header header;
  std::vector<GoalStatus> status_list;
};

// move_base_msgs/MoveBaseActionFeedback (move_base/feedback).
struct MoveBaseActionFeedback {
  Header header;
  GoalStatus status;
  PoseStamped base_position;  // feedback.base_position
};

// move_base_msgs/MoveBaseActionResult (move_base/result).
struct MoveBaseActionResult {
  Header header;
  GoalStatus status;
};

// diagnostic_msgs/KeyValue, DiagnosticStatus and DiagnosticArray.
struct KeyValue {
  std::string key;
  std::string value;
};

struct DiagnosticStatus {
  static constexpr std::uint8_t kOk = 0, kWarn = 1, kError = 2, kStale = 3;
  std::uint8_t level = kOk;
  std::string name;
  std::string message;
  std::string hardware_id;
  std::vector<KeyValue> values;
};

struct DiagnosticArray {
  Header header;
  std::vector<DiagnosticStatus> status;
};

// The messages a run's bag holds besides the telemetry (robots/telemetry_bag.h): what ROS tools
// need to replay a robot. They are derived from the telemetry and the URDF, never on the bus.

// geometry_msgs/Transform and TransformStamped: child_frame_id's pose in header.frame_id.
struct Transform {
  Vector3 translation;  // m
  Quaternion rotation;
};

struct TransformStamped {
  Header header;
  std::string child_frame_id;
  Transform transform;
};

// tf2_msgs/TFMessage (/tf and /tf_static).
struct TFMessage {
  std::vector<TransformStamped> transforms;
};

// sensor_msgs/JointState: per joint name its position (rad), velocity (rad/s) and effort (N m).
struct JointState {
  Header header;
  std::vector<std::string> name;
  std::vector<double> position, velocity, effort;
};

// rosgraph_msgs/Clock: the simulated time.
struct Clock {
  std::int64_t clock_ns = 0;
};

// Any one telemetry message.
using AnyMessage = std::variant<Drive, Twist, Odometry, PoseStamped, PoseWithCovarianceStamped, Imu,
                                LaserScan, PointCloud2, Feedback, Status, GoalStatusArray,
                                MoveBaseActionFeedback, MoveBaseActionResult, DiagnosticArray>;

// A message as it travelled: its topic and the time it was published (ns).
struct TopicMessage {
  std::string topic;
  std::int64_t time_ns = 0;
  AnyMessage message;
};

}  // namespace faultbench::robots
