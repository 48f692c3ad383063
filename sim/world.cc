#include "sim/world.h"

#include <cmath>
#include <cstring>
#include <optional>

#include "base/check.h"
#include "base/error.h"
#include "base/number_text.h"
#include "base/sim_time.h"
#include "robots/topics.h"
#include "sim/internal/bullet_scene.h"
#include "sim/internal/encoder_model.h"
#include "sim/internal/imu_model.h"
#include "sim/internal/lidar_model.h"
#include "sim/internal/power_model.h"
#include "sim/internal/scene_ray_caster.h"

namespace faultbench::sim {

using internal::EncoderModel;
using internal::ImuModel;
using internal::ImuTruth;
using internal::LidarModel;
using internal::PowerModel;
using internal::SidePair;

namespace {

using base::period_ns;

// m around the robot's footprint that an unseen obstacle is never dropped into.
constexpr double kDropClearance = 0.02;
constexpr double kBoardTemperatureRise = 10.0;  // deg C above ambient, PCB and MCU

robots::Pose to_pose(const Eigen::Isometry3d& X) {
  const Eigen::Quaterniond q(X.linear());
  return {{X.translation().x(), X.translation().y(), X.translation().z()},
          {q.x(), q.y(), q.z(), q.w()}};
}

}  // namespace

World::World(WorldSpec spec)
    : spec_(std::move(spec)),
      dt_ns_(period_ns(spec_.physics.rate)),
      drives_{DriveModel(spec_.params.drive), DriveModel(spec_.params.drive)},
      lidar_fault_rng_(base::Rng(spec_.seed).child("lidar_fault")) {
  const base::Rng rng(spec_.seed);
  scene_ = std::make_unique<internal::BulletScene>(spec_);
  encoders_ = std::make_unique<EncoderModel>(spec_.params.encoders, rng.child("encoders"));
  imu_ = std::make_unique<ImuModel>(spec_.params.imu, rng.child("imu"));
  lidar_ = std::make_unique<LidarModel>(spec_.params.lidar, rng.child("lidar"));
  power_ = std::make_unique<PowerModel>(spec_.params.power);
  X_BL_ = spec_.robot.X_RootL(spec_.params.lidar.frame);
  X_BI_ = spec_.robot.X_RootL(spec_.params.imu.frame);
  for (const FaultSpec& f : spec_.faults) {
    faults_.emplace_back(f);
    keeps_last_scan_ |=
        f.type == FaultType::kLidarLoss && f.lidar_loss.mode == LidarLossMode::kFrozen;
  }
  obstacle_box_.assign(faults_.size(), std::nullopt);
  obstacle_held_since_.assign(faults_.size(), std::nullopt);
  obstacle_held_ns_.assign(faults_.size(), 0);
  footprint_ = footprint_bounds(spec_.robot);
  fault_wheel_.assign(faults_.size(), 0);
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    if (faults_[i].spec().type != FaultType::kDeflatedTyre) continue;
    const auto& wheels = scene_->wheels();
    std::size_t w = 0;
    while (w < wheels.size() && wheels[w].joint != faults_[i].spec().deflated_tyre.joint) ++w;
    if (w == wheels.size()) {
      throw base::InputError("deflated_tyre: '" + faults_[i].spec().deflated_tyre.joint +
                             "' is not one of the robot's wheel joints");
    }
    fault_wheel_[i] = w;
  }
  update_truth_and_models(0.0);
  last_imu_velocity_W_ =
      truth_.v_WB + truth_.w_WB.cross(truth_.X_WB.linear() * X_BI_.translation());
  // First samples one period after the start, as a driver that has just come up.
  next_feedback_ns_ = period_ns(spec_.params.drive.feedback_rate);
  next_imu_ns_ = period_ns(spec_.params.imu.rate);
  next_scan_ns_ = period_ns(spec_.params.lidar.rate);
  next_status_ns_ = period_ns(spec_.params.power.rate);
  next_truth_ns_ = period_ns(spec_.params.encoders.rate);
}

World::~World() = default;

void World::trigger_fault(std::size_t index) {
  FB_CHECK(index < faults_.size());
  // This step's messages are already out: the fault acts from the next step on, so every
  // message stamped before the onset is nominal and every one from it on is not.
  if (!faults_[index].onset_ns()) faults_[index].set_onset(time_ns_ + dt_ns_);
}

StepRecord World::step(const Inputs& inputs) {
  apply_physical_faults();
  const double max_torque = drives_[0].max_wheel_torque();
  const bool velocity_mode = inputs.cmd_drive.mode == robots::Drive::kModeVelocity;
  scene_->set_drive(velocity_mode ? inputs.cmd_drive.drivers[0] : 0.0,
                    velocity_mode ? inputs.cmd_drive.drivers[1] : 0.0, max_torque);
  scene_->step();
  time_ns_ += dt_ns_;
  record_obstacle_contacts();
  update_truth_and_models(base::seconds(dt_ns_));
  StepRecord record;
  record.time_ns = time_ns_;
  emit_sensors(record);
  return record;
}

void World::apply_physical_faults() {
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    const ScheduledFault& f = faults_[i];
    const bool active = f.active(time_ns_);
    if (f.spec().type == FaultType::kDeflatedTyre) {
      const DeflatedTyreParams& p = f.spec().deflated_tyre;
      const std::size_t wheel = fault_wheel_[i];
      const double progress =
          active ? std::min(1.0, f.seconds_since_onset(time_ns_) / p.deflation_time) : 0.0;
      scene_->set_wheel_radius_scale(wheel, 1.0 - p.radius_loss * progress);
      const double base = spec_.params.drive.rolling_resistance;
      scene_->set_rolling_resistance(wheel, base + (p.rolling_resistance - base) * progress);
    } else if (f.spec().type == FaultType::kUnseenObstacle && active && !obstacle_box_[i]) {
      const UnseenObstacleParams& p = f.spec().unseen_obstacle;
      const ObstaclePlacement at = unseen_obstacle_placement(p, spec_.waypoints);
      // Dropped onto the robot it would throw the robot over: it lands once the robot has left.
      const Eigen::Isometry3d& X_WB = truth_.X_WB;
      const FloorRect robot =
          placed_footprint(footprint_, X_WB.translation().x(), X_WB.translation().y(),
                           std::atan2(X_WB.linear()(1, 0), X_WB.linear()(0, 0)), kDropClearance);
      if (rects_overlap(robot, {at.x, at.y, at.yaw, p.size_x / 2, p.size_y / 2})) {
        if (!obstacle_held_since_[i]) obstacle_held_since_[i] = time_ns_;
        continue;
      }
      if (obstacle_held_since_[i]) obstacle_held_ns_[i] = time_ns_ - *obstacle_held_since_[i];
      internal::DroppedBox box;
      box.name = "unseen_obstacle";
      box.X_WO.translation() = Eigen::Vector3d(at.x, at.y, p.size_z / 2 + 0.001);
      box.X_WO.linear() = Eigen::AngleAxisd(at.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
      box.size = Eigen::Vector3d(p.size_x, p.size_y, p.size_z);
      box.mass = p.mass;
      box.friction = p.friction;
      obstacle_box_[i] = scene_->dropped_box_count();
      scene_->drop_box(box);
    }
  }
}

std::vector<std::string> World::notes() const {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    const ScheduledFault& f = faults_[i];
    if (f.spec().type != FaultType::kUnseenObstacle || !f.onset_ns()) continue;
    const std::string onset = base::fixed(base::seconds(*f.onset_ns()), 3) + " s";
    if (!obstacle_box_[i]) {
      out.push_back("unseen_obstacle: due at " + onset +
                    ", never dropped: the robot stood on its place to the end of the run");
      continue;
    }
    if (obstacle_held_ns_[i] > 0) {
      out.push_back("unseen_obstacle: due at " + onset + ", dropped " +
                    base::fixed(base::seconds(obstacle_held_ns_[i]), 3) +
                    " s later, once the robot had left its place");
    }
    if (!f.effect_onset_ns()) {
      out.push_back("unseen_obstacle: dropped after " + onset +
                    ", it never touched the robot: no fault acted in this run");
    }
  }
  return out;
}

void World::record_obstacle_contacts() {
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    if (obstacle_box_[i] && !faults_[i].effect_onset_ns() &&
        scene_->dropped_box_touches_robot(*obstacle_box_[i])) {
      faults_[i].set_effect_onset(time_ns_);
    }
  }
}

void World::update_truth_and_models(double dt) {
  const internal::BaseState& base = scene_->base();
  truth_.time_ns = time_ns_;
  truth_.X_WB = base.X_WB;
  truth_.v_WB = base.v_WB;
  truth_.w_WB = base.w_WB;
  const auto& wheels = scene_->wheels();
  truth_.wheels = wheels;
  std::array<double, 2> torque{0.0, 0.0}, speed{0.0, 0.0}, travel{0.0, 0.0};
  std::array<int, 2> count{0, 0};
  for (const WheelTruth& w : wheels) {
    const int side = w.left ? 0 : 1;
    torque[side] += w.motor_torque;
    speed[side] += w.angular_velocity;
    travel[side] += w.travel;
    ++count[side];
  }
  for (int s = 0; s < 2; ++s) {
    speed[s] /= count[s];
    travel[s] /= count[s];
  }
  side_speed_ = speed;
  if (dt > 0.0) {
    std::array<double, 2> scale, bias;
    drift_errors(scale, bias);
    encoders_->integrate(
        {travel[0] - previous_side_travel_[0], travel[1] - previous_side_travel_[1]}, dt, scale,
        bias);
    double drive_current = 0.0;
    for (int s = 0; s < 2; ++s) {
      const DriveElectrics& e =
          drives_[s].update(torque[s], speed[s], power_->battery_voltage(), dt);
      drive_current += e.battery_current;
      current_sum_[s] += e.current;
    }
    ++current_samples_;
    power_->update(drive_current, dt);
  }
  previous_side_travel_ = travel;
  truth_.drives = {drives_[0].state(), drives_[1].state()};
  truth_.battery_voltage = power_->battery_voltage();
  truth_.X_WO.clear();
  for (std::size_t i = 0; i < scene_->dropped_box_count(); ++i) {
    truth_.X_WO.push_back(scene_->dropped_box_pose(i));
  }
}

void World::drift_errors(std::array<double, 2>& scale, std::array<double, 2>& bias) const {
  scale = {0.0, 0.0};
  bias = {0.0, 0.0};
  for (const ScheduledFault& f : faults_) {
    if (f.spec().type != FaultType::kOdometryDrift || !f.active(time_ns_)) continue;
    const OdometryDriftParams& p = f.spec().odometry_drift;
    const double t = f.seconds_since_onset(time_ns_);
    for (int s = 0; s < 2; ++s) {
      const bool hit = p.side == WheelSide::kBoth || (s == 0) == (p.side == WheelSide::kLeft);
      if (hit) {
        scale[s] += p.scale_rate * t;
        bias[s] += p.bias;
      }
    }
  }
}

bool World::sensor_fault_active(FaultType type, const ScheduledFault** fault) const {
  for (const ScheduledFault& f : faults_) {
    if (f.spec().type == type && f.active(time_ns_)) {
      *fault = &f;
      return true;
    }
  }
  return false;
}

robots::Header World::header(std::uint32_t& seq, const char* frame_id) const {
  return {seq++, time_ns_, frame_id};
}

void World::publish(StepRecord& record, const char* topic, robots::AnyMessage message) const {
  record.messages.push_back({topic, time_ns_, std::move(message)});
}

void World::emit_sensors(StepRecord& record) {
  if (time_ns_ >= next_feedback_ns_) {
    emit_feedback(record);
    next_feedback_ns_ += period_ns(spec_.params.drive.feedback_rate);
  }
  if (time_ns_ >= next_imu_ns_) {
    emit_imu(record);
    next_imu_ns_ += period_ns(spec_.params.imu.rate);
  }
  if (time_ns_ >= next_scan_ns_) {
    emit_scan(record);
    next_scan_ns_ += period_ns(spec_.params.lidar.rate);
  }
  if (time_ns_ >= next_status_ns_) {
    emit_status(record);
    next_status_ns_ += period_ns(spec_.params.power.rate);
  }
  if (time_ns_ >= next_truth_ns_) {
    emit_ground_truth(record);
    next_truth_ns_ += period_ns(spec_.params.encoders.rate);
  }
}

void World::emit_feedback(StepRecord& record) {
  std::array<double, 2> scale, bias;
  drift_errors(scale, bias);
  const SidePair travel = encoders_->travel();
  const SidePair velocity = encoders_->velocity(side_speed_, scale, bias);
  robots::Feedback m;
  m.header = header(feedback_seq_, "");
  for (int s = 0; s < 2; ++s) {
    const DriveElectrics& e = drives_[s].state();
    robots::DriveFeedback& d = m.drivers[s];
    d.current =
        static_cast<float>(current_samples_ > 0 ? current_sum_[s] / current_samples_ : e.current);
    d.duty_cycle = static_cast<float>(e.duty_cycle);
    d.bridge_temperature = static_cast<float>(e.bridge_temperature);
    d.motor_temperature = static_cast<float>(e.motor_temperature);
    d.measured_velocity = static_cast<float>(velocity[s]);
    d.measured_travel = static_cast<float>(travel[s]);
    d.driver_fault = e.driver_fault;
  }
  current_sum_ = {0.0, 0.0};
  current_samples_ = 0;
  m.pcb_temperature =
      static_cast<float>(spec_.params.drive.ambient_temperature + kBoardTemperatureRise);
  m.mcu_temperature = m.pcb_temperature;
  publish(record, robots::topics::kFeedback, std::move(m));
}

void World::emit_imu(StepRecord& record) {
  const Eigen::Isometry3d X_WI = truth_.X_WB * X_BI_;
  const Eigen::Vector3d v_W =
      truth_.v_WB + truth_.w_WB.cross(truth_.X_WB.linear() * X_BI_.translation());
  const double dt = base::seconds(time_ns_ - last_imu_ns_);
  // The mean acceleration over the sample period, as an IMU's anti-alias filter gives it.
  const Eigen::Vector3d a_W = (v_W - last_imu_velocity_W_) / dt;
  last_imu_velocity_W_ = v_W;
  last_imu_ns_ = time_ns_;
  ImuTruth truth;
  truth.q_WI = Eigen::Quaterniond(X_WI.linear());
  truth.w_I = X_WI.linear().transpose() * truth_.w_WB;
  truth.f_I = X_WI.linear().transpose() * (a_W + Eigen::Vector3d(0, 0, spec_.physics.gravity));
  robots::Imu m = imu_->sample(truth, dt);
  const ScheduledFault* fault = nullptr;
  if (sensor_fault_active(FaultType::kImuLoss, &fault) &&
      fault->spec().imu_loss.mode == ImuLossMode::kBiasDrift) {
    const ImuLossParams& p = fault->spec().imu_loss;
    const double t = fault->seconds_since_onset(time_ns_);
    m.angular_velocity.z += p.gyro_bias_rate * t;
    m.linear_acceleration.x += p.accel_bias_rate * t;
  } else if (fault != nullptr) {
    if (fault->spec().imu_loss.mode == ImuLossMode::kNoMessages || !have_good_imu_) return;
    m = last_good_imu_;  // frozen: the last good values, newly stamped
  } else {
    last_good_imu_ = m;
    have_good_imu_ = true;
  }
  m.header = header(imu_seq_, spec_.params.imu.frame.c_str());
  publish(record, robots::topics::kImu, std::move(m));
}

void World::emit_scan(StepRecord& record) {
  const internal::SceneRayCaster caster(*scene_);
  const Eigen::Isometry3d X_WL = truth_.X_WB * X_BL_;
  robots::LaserScan scan = lidar_->scan(X_WL, caster);
  std::optional<robots::PointCloud2> cloud;
  if (!spec_.params.lidar.cloud_rings.empty()) cloud = lidar_->cloud(X_WL, caster);
  const ScheduledFault* fault = nullptr;
  if (sensor_fault_active(FaultType::kLidarLoss, &fault)) {
    const LidarLossParams& p = fault->spec().lidar_loss;
    if (p.mode == LidarLossMode::kNoMessages) return;
    if (p.mode == LidarLossMode::kFrozen) {
      if (!last_good_scan_) return;
      scan = last_good_scan_->first;  // the last good scan, newly stamped
      cloud = last_good_scan_->second;
    } else if (p.mode == LidarLossMode::kBlockedSector) {
      for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
        const double angle = scan.angle_min + static_cast<double>(i) * scan.angle_increment;
        if (angle >= p.sector_start && angle <= p.sector_end)
          scan.ranges[i] = static_cast<float>(p.blocker_range);
      }
    } else {
      for (float& r : scan.ranges) {
        if (lidar_fault_rng_.uniform() < p.invalid_fraction) r = std::nanf("");
      }
    }
    if (cloud && p.mode == LidarLossMode::kInvalidRanges) {
      const float nan[4] = {std::nanf(""), std::nanf(""), std::nanf(""), std::nanf("")};
      for (std::size_t at = 0; at < cloud->data.size(); at += cloud->point_step) {
        if (lidar_fault_rng_.uniform() < p.invalid_fraction) {
          std::memcpy(cloud->data.data() + at, nan, sizeof nan);  // x, y, z, range
        }
      }
    }
  } else if (keeps_last_scan_) {
    last_good_scan_ = std::make_pair(scan, cloud);
  }
  scan.header = header(scan_seq_, spec_.params.lidar.frame.c_str());
  publish(record, robots::topics::kScan, std::move(scan));
  if (cloud) {
    cloud->header = header(cloud_seq_, spec_.params.lidar.frame.c_str());
    publish(record, robots::topics::kPoints, std::move(*cloud));
  }
}

void World::emit_status(StepRecord& record) {
  robots::Status m = power_->status(time_ns_);
  m.header = header(status_seq_, "");
  publish(record, robots::topics::kStatus, std::move(m));
}

void World::emit_ground_truth(StepRecord& record) {
  robots::Odometry m;
  m.header = header(truth_seq_, "map");
  m.child_frame_id = spec_.params.base_link;
  m.pose.pose = to_pose(truth_.X_WB);
  const Eigen::Matrix3d R_BW = truth_.X_WB.linear().transpose();
  const Eigen::Vector3d v_B = R_BW * truth_.v_WB, w_B = R_BW * truth_.w_WB;
  m.twist.twist.linear = {v_B.x(), v_B.y(), v_B.z()};
  m.twist.twist.angular = {w_B.x(), w_B.y(), w_B.z()};
  publish(record, robots::topics::kGroundTruth, std::move(m));
}

}  // namespace faultbench::sim
