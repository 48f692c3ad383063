#pragma once
// The simulated world of one run: a fresh Bullet world with the arena and the robot, the robot's
// MCU and sensors, and the fault schedule. One call advances one fixed physics step:
//   actuator and physical faults -> Bullet step -> sensor models -> sensor faults -> messages.

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "base/random.h"
#include "robots/messages.h"
#include "sim/drive_model.h"
#include "sim/faults.h"
#include "sim/floor_footprint.h"
#include "sim/wheel_truth.h"
#include "sim/world_spec.h"

namespace faultbench::sim {

namespace internal {
class BulletScene;
class EncoderModel;
class ImuModel;
class LidarModel;
class PowerModel;
}  // namespace internal

// What the robot's software commands for a step: jackal_msgs/Drive (MODE_VELOCITY, rad/s).
struct Inputs {
  robots::Drive cmd_drive;
};

// The simulator's truth after a step. Only the scorer and the renders may read it.
struct TruthState {
  std::int64_t time_ns = 0;
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();  // base_link in the world (= map)
  Eigen::Vector3d v_WB = Eigen::Vector3d::Zero();          // m/s, world frame
  Eigen::Vector3d w_WB = Eigen::Vector3d::Zero();          // rad/s, world frame
  std::vector<WheelTruth> wheels;
  std::array<DriveElectrics, 2> drives{};  // [0] left, [1] right
  double battery_voltage = 0.0;            // V
  std::vector<Eigen::Isometry3d> X_WO;     // dropped obstacles
};

// The messages a step produced (sensor topics and ground_truth), in publication order.
struct StepRecord {
  std::int64_t time_ns = 0;
  std::vector<robots::TopicMessage> messages;
};

class World {
 public:
  // Builds the Bullet world; throws base::InputError when the robot cannot be built.
  explicit World(WorldSpec spec);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  StepRecord step(const Inputs& inputs);
  // Sets the onset of fault `index` to the next step, if it has none yet (lap-triggered).
  void trigger_fault(std::size_t index);

  std::int64_t time_ns() const { return time_ns_; }
  std::int64_t dt_ns() const { return dt_ns_; }
  const TruthState& truth() const { return truth_; }
  const WorldSpec& spec() const { return spec_; }
  const std::vector<ScheduledFault>& faults() const { return faults_; }
  // The lidar's mount in base_link (from the URDF), for the robot's software.
  const Eigen::Isometry3d& X_BL() const { return X_BL_; }
  // What the run should say of its faults, one sentence each: an unseen obstacle held back
  // because it would have landed on the robot, or one that never touched it.
  std::vector<std::string> notes() const;

 private:
  void apply_physical_faults();
  // Sets the effect onset of a dropped obstacle at its first contact with the robot.
  void record_obstacle_contacts();
  void update_truth_and_models(double dt);
  void emit_sensors(StepRecord& record);
  void emit_feedback(StepRecord& record);
  void emit_imu(StepRecord& record);
  void emit_scan(StepRecord& record);
  void emit_status(StepRecord& record);
  void emit_ground_truth(StepRecord& record);
  robots::Header header(std::uint32_t& seq, const char* frame_id) const;
  void publish(StepRecord& record, const char* topic, robots::AnyMessage message) const;
  // Per-side encoder scale error and bias from active odometry-drift faults.
  void drift_errors(std::array<double, 2>& scale, std::array<double, 2>& bias) const;
  bool sensor_fault_active(FaultType type, const ScheduledFault** fault) const;

  WorldSpec spec_;
  std::int64_t time_ns_ = 0;
  std::int64_t dt_ns_ = 0;
  std::unique_ptr<internal::BulletScene> scene_;
  std::unique_ptr<internal::EncoderModel> encoders_;
  std::unique_ptr<internal::ImuModel> imu_;
  std::unique_ptr<internal::LidarModel> lidar_;
  std::unique_ptr<internal::PowerModel> power_;
  std::array<DriveModel, 2> drives_;
  std::vector<ScheduledFault> faults_;
  std::vector<std::optional<std::size_t>> obstacle_box_;  // per fault: its dropped box
  // Per fault: since when an unseen obstacle waits for the robot to leave its place, and for
  // how long it waited once dropped.
  std::vector<std::optional<std::int64_t>> obstacle_held_since_;
  std::vector<std::int64_t> obstacle_held_ns_;
  FootprintBounds footprint_;             // the robot's, in base_link
  std::vector<std::size_t> fault_wheel_;  // per fault: the wheel a deflated tyre acts on
  base::Rng lidar_fault_rng_;
  TruthState truth_;
  Eigen::Isometry3d X_BL_ = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d X_BI_ = Eigen::Isometry3d::Identity();
  std::array<double, 2> previous_side_travel_{0.0, 0.0};
  std::array<double, 2> side_speed_{0.0, 0.0};
  // Motor current summed over the physics steps since the last feedback: the MCU reports
  // each period's mean, as its current sense averages.
  std::array<double, 2> current_sum_{0.0, 0.0};
  int current_samples_ = 0;

  // Sample clocks (ns) and header sequence numbers per topic.
  std::int64_t next_feedback_ns_ = 0, next_imu_ns_ = 0, next_scan_ns_ = 0, next_status_ns_ = 0,
               next_truth_ns_ = 0;
  std::uint32_t feedback_seq_ = 0, imu_seq_ = 0, scan_seq_ = 0, cloud_seq_ = 0, status_seq_ = 0,
                truth_seq_ = 0;
  std::int64_t last_imu_ns_ = 0;
  Eigen::Vector3d last_imu_velocity_W_ = Eigen::Vector3d::Zero();
  // The last scan (and cloud) out before a lidar fault: what a frozen lidar repeats.
  std::optional<std::pair<robots::LaserScan, std::optional<robots::PointCloud2>>> last_good_scan_;
  bool keeps_last_scan_ = false;  // a frozen-lidar fault is scheduled
  robots::Imu last_good_imu_;
  bool have_good_imu_ = false;
};

}  // namespace faultbench::sim
