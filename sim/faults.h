#pragma once
// The faults the bench injects and their ground-truth schedule. Each fault has an onset (a
// time, or the end of a lap, resolved while the run goes), an optional duration and an optional
// on/off pattern, and parameters of its own. Physical faults change the Bullet world before a
// step; sensor faults change or drop messages after the sensor models.

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace faultbench::sim {

enum class FaultType { kLidarLoss, kImuLoss, kOdometryDrift, kDeflatedTyre, kUnseenObstacle };

// Scenario spelling: lidar_loss, imu_loss, odometry_drift, deflated_tyre, unseen_obstacle.
const char* fault_type_name(FaultType type);
// The reference experiment's label suffix: Lidar, Imu, OdomDrift, Flatyre, UnseenObstacle.
const char* fault_label(FaultType type);
// nullopt for an unknown name.
std::optional<FaultType> parse_fault_type(const std::string& name);

// What a lidar fault does to `scan` (and `points`): no messages; a fraction of the beams NaN;
// a sector of the field of view blocked, its beams reading the blocker at the window; or the
// last good scan repeated with new stamps (a hung driver).
enum class LidarLossMode { kNoMessages, kInvalidRanges, kBlockedSector, kFrozen };
// What an IMU fault does to `imu/data`: no messages; the last good sample repeated; or biases
// that grow from the onset (a heating or ageing sensor).
enum class ImuLossMode { kNoMessages, kFrozen, kBiasDrift };
enum class WheelSide { kLeft, kRight, kBoth };

struct LidarLossParams {
  LidarLossMode mode = LidarLossMode::kNoMessages;
  double invalid_fraction = 1.0;  // 0..1, beams turned NaN in kInvalidRanges mode
  // kBlockedSector: the beams whose angle (rad, lidar frame, as LaserScan's) lies in
  // [sector_start, sector_end] read blocker_range (m), below the lidar's range_min.
  double sector_start = -0.5, sector_end = 0.5;
  double blocker_range = 0.02;
};

struct ImuLossParams {
  ImuLossMode mode = ImuLossMode::kNoMessages;
  // kBiasDrift: t s after onset, the gyro reads gyro_bias_rate * t (rad/s) more about z and the
  // accelerometer accel_bias_rate * t (m/s^2) more along x.
  double gyro_bias_rate = 0.002;  // rad/s per s
  double accel_bias_rate = 0.0;   // m/s^2 per s
};

// The encoder of `side` reads (1 + scale_rate * t) times its true travel plus bias * t,
// t being the time since onset: an error that grows, as a slipping or failing encoder gives.
struct OdometryDriftParams {
  WheelSide side = WheelSide::kLeft;
  double scale_rate = 0.002;  // 1/s
  double bias = 0.0;          // rad/s added to the measured wheel velocity
};

// A tyre loses pressure: its rolling radius falls linearly over deflation_time and its rolling
// resistance rises, a physical change of the wheel's collision shape and torque.
struct DeflatedTyreParams {
  std::string joint = "front_right_wheel";
  double radius_loss = 0.06;         // fraction of the radius lost when flat (0..0.5)
  double deflation_time = 10.0;      // s from onset to flat
  double rolling_resistance = 0.08;  // coefficient when flat (force / load)
};

// A heavy low object dropped on the route, absent from the map and below the lidar's beams.
struct UnseenObstacleParams {
  std::optional<double> x, y;  // m, world frame; default the midpoint of WP4 -> WP1
  double yaw = 0.0;            // rad; default across the leg
  double size_x = 0.40, size_y = 0.30, size_z = 0.10;  // m, a bag of stone chippings
  double mass = 25.0;                                  // kg
  double friction = 0.9;
};

// Where an unseen obstacle is dropped (world frame): its x, y and yaw, or by default across the
// middle of the last leg, WPn -> WP1, of `waypoints`.
struct ObstaclePlacement {
  double x = 0.0, y = 0.0;  // m
  double yaw = 0.0;         // rad
};
ObstaclePlacement unseen_obstacle_placement(
    const UnseenObstacleParams& params, const std::vector<std::pair<double, double>>& waypoints);

// How a fault's onset is given: at a time, or when the robot completes a lap, or when it next
// reaches a route waypoint once that many laps are completed (a place on the route).
struct FaultOnset {
  std::optional<double> time;           // s of simulated time
  std::optional<int> lap;               // after this many completed laps
  std::optional<std::string> waypoint;  // with lap: at the next arrival at this waypoint
};

struct FaultSpec {
  FaultType type = FaultType::kLidarLoss;
  FaultOnset onset;
  std::optional<double> duration;  // s; absent: until the end of the run
  // Intermittent: active for `on` s, then inactive for `off` s, repeating from onset.
  std::optional<double> intermittent_on, intermittent_off;
  LidarLossParams lidar_loss;
  ImuLossParams imu_loss;
  OdometryDriftParams odometry_drift;
  DeflatedTyreParams deflated_tyre;
  UnseenObstacleParams unseen_obstacle;
};

// A fault with its resolved onset: the ground truth the scorer compares against.
class ScheduledFault {
 public:
  explicit ScheduledFault(FaultSpec spec);
  const FaultSpec& spec() const { return spec_; }
  // The onset once known (ns of simulated time).
  std::optional<std::int64_t> onset_ns() const { return onset_ns_; }
  void set_onset(std::int64_t onset_ns) { onset_ns_ = onset_ns; }
  // When the fault first acts on the robot (ns), the ground truth a diagnosis is scored and
  // labelled against: the onset for every fault but the unseen obstacle, which acts from its
  // first contact with the robot (the simulator sets it); absent until then.
  std::optional<std::int64_t> effect_onset_ns() const;
  void set_effect_onset(std::int64_t t_ns) { effect_onset_ns_ = t_ns; }
  // Whether the fault acts at time t (ns): after onset, within the duration, in an `on` phase.
  bool active(std::int64_t t_ns) const;
  // Seconds since onset at t (0 before onset).
  double seconds_since_onset(std::int64_t t_ns) const;
  // The end of the fault (ns), if it has a duration and a known onset.
  std::optional<std::int64_t> end_ns() const;

 private:
  FaultSpec spec_;
  std::optional<std::int64_t> onset_ns_;
  std::optional<std::int64_t> effect_onset_ns_;
};

}  // namespace faultbench::sim
