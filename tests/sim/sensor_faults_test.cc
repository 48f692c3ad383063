// Sensor faults act after the sensor models: they drop, freeze or corrupt messages, only while
// the fault is active.

#include <gtest/gtest.h>

#include <cmath>

#include "base/sim_time.h"
#include "robots/topics.h"
#include "sim/world.h"

namespace faultbench::sim {

namespace {

WorldSpec world_with(std::vector<FaultSpec> faults) {
  WorldSpec spec;
  spec.params =
      robots::load_robot_params(std::string(FAULTBENCH_SOURCE_DIR) + "/robots/jackal.yaml");
  spec.robot = robots::RobotModel::from_urdf_file(spec.params.urdf_path);
  spec.faults = std::move(faults);
  return spec;
}

FaultSpec fault(FaultType type, double onset) {
  FaultSpec f;
  f.type = type;
  f.onset.time = onset;
  return f;
}

// Every message of the given topic published until `seconds`, with its time (s).
template <class M>
std::vector<std::pair<double, M>> collect(World& world, const char* topic, double seconds) {
  std::vector<std::pair<double, M>> out;
  Inputs in;
  in.cmd_drive.drivers = {2.0f, 3.0f};  // a gentle curve, so the IMU sees motion
  while (world.time_ns() < base::nanoseconds(seconds)) {
    for (const auto& m : world.step(in).messages) {
      if (m.topic == topic) out.emplace_back(base::seconds(m.time_ns), std::get<M>(m.message));
    }
  }
  return out;
}

}  // namespace

TEST(ImuLoss, FrozenModeRepeatsTheLastGoodValuesWithNewStamps) {
  FaultSpec f = fault(FaultType::kImuLoss, 1.0);
  f.imu_loss.mode = ImuLossMode::kFrozen;
  World world(world_with({f}));
  const auto imu = collect<robots::Imu>(world, robots::topics::kImu, 2.0);
  ASSERT_EQ(imu.size(), 100u);  // still 50 Hz
  const robots::Imu* last_good = nullptr;
  for (const auto& [t, m] : imu) {
    if (t < 1.0) {
      last_good = &m;
      continue;
    }
    EXPECT_EQ(m.angular_velocity.z, last_good->angular_velocity.z);
    EXPECT_EQ(m.orientation.z, last_good->orientation.z);
    EXPECT_EQ(m.header.stamp_ns, base::nanoseconds(t));
  }
}

TEST(LidarLoss, InvalidRangesModeTurnsTheGivenFractionOfBeamsNan) {
  FaultSpec f = fault(FaultType::kLidarLoss, 1.0);
  f.lidar_loss.mode = LidarLossMode::kInvalidRanges;
  f.lidar_loss.invalid_fraction = 0.5;
  World world(world_with({f}));
  const auto scans = collect<robots::LaserScan>(world, robots::topics::kScan, 3.0);
  ASSERT_EQ(scans.size(), 30u);
  int nan_before = 0, nan_after = 0, beams_after = 0;
  for (const auto& [t, m] : scans) {
    for (float r : m.ranges) {
      if (t < 1.0) {
        nan_before += std::isnan(r);
      } else {
        nan_after += std::isnan(r);
        ++beams_after;
      }
    }
  }
  EXPECT_EQ(nan_before, 0);
  // 20 scans x 512 beams at p = 0.5: the binomial's standard deviation is 51 beams.
  EXPECT_NEAR(nan_after, beams_after / 2, 400);
}

// A blocked sector: its beams read the blocker at the window, below range_min, and every other
// beam reads what a fault-free lidar reads in the same world.
TEST(LidarLoss, BlockedSectorModeShortensExactlyTheSectorsBeams) {
  FaultSpec f = fault(FaultType::kLidarLoss, 1.0);
  f.lidar_loss.mode = LidarLossMode::kBlockedSector;
  f.lidar_loss.sector_start = -0.5;
  f.lidar_loss.sector_end = 0.25;
  World world(world_with({f}));
  World clean(world_with({}));
  const auto scans = collect<robots::LaserScan>(world, robots::topics::kScan, 2.0);
  const auto reference = collect<robots::LaserScan>(clean, robots::topics::kScan, 2.0);
  ASSERT_EQ(scans.size(), reference.size());
  int blocked = 0, scans_after = 0;
  for (std::size_t k = 0; k < scans.size(); ++k) {
    const auto& [t, m] = scans[k];
    scans_after += t >= 1.0;
    const robots::LaserScan& free = reference[k].second;
    ASSERT_EQ(m.ranges.size(), free.ranges.size());
    for (std::size_t i = 0; i < m.ranges.size(); ++i) {
      const double angle = m.angle_min + static_cast<double>(i) * m.angle_increment;
      const bool in_sector = t >= 1.0 && angle >= -0.5 && angle <= 0.25;
      if (in_sector) {
        ++blocked;
        EXPECT_FLOAT_EQ(m.ranges[i], 0.02f);
        EXPECT_LT(m.ranges[i], m.range_min);
      } else if (std::isnan(free.ranges[i])) {
        EXPECT_TRUE(std::isnan(m.ranges[i]));
      } else {
        EXPECT_EQ(m.ranges[i], free.ranges[i]) << "beam " << i << " at " << t << " s";
      }
    }
  }
  // Each scan after onset has the beams of a 0.75 rad sector: 0.75 / increment, give or take
  // the one at an edge.
  ASSERT_GT(scans_after, 5);
  const double per_scan = 0.75 / scans.front().second.angle_increment;
  EXPECT_NEAR(static_cast<double>(blocked) / scans_after, per_scan, 1.0);
}

TEST(LidarLoss, FrozenModeRepeatsTheLastGoodScanWithNewStamps) {
  FaultSpec f = fault(FaultType::kLidarLoss, 1.0);
  f.lidar_loss.mode = LidarLossMode::kFrozen;
  World world(world_with({f}));
  const auto scans = collect<robots::LaserScan>(world, robots::topics::kScan, 3.0);
  ASSERT_EQ(scans.size(), 30u);  // still 10 Hz
  const robots::LaserScan* last_good = nullptr;
  int frozen = 0;
  for (const auto& [t, m] : scans) {
    if (t < 1.0) {
      if (last_good != nullptr) {
        EXPECT_NE(m.ranges, last_good->ranges) << "the robot moves";
      }
      last_good = &m;
      continue;
    }
    ++frozen;
    ASSERT_EQ(m.ranges.size(), last_good->ranges.size());
    for (std::size_t i = 0; i < m.ranges.size(); ++i) {
      if (std::isnan(last_good->ranges[i])) {
        EXPECT_TRUE(std::isnan(m.ranges[i]));
      } else {
        EXPECT_EQ(m.ranges[i], last_good->ranges[i]);
      }
    }
    EXPECT_EQ(m.header.stamp_ns, base::nanoseconds(t));
  }
  EXPECT_EQ(frozen, 21);
}

// A drifting IMU reads the fault-free IMU plus rate x time since onset on the gyro's z axis and
// the accelerometer's x axis, and nothing else changes.
TEST(ImuLoss, BiasDriftModeAddsBiasesThatGrowFromTheOnset) {
  FaultSpec f = fault(FaultType::kImuLoss, 1.0);
  f.imu_loss.mode = ImuLossMode::kBiasDrift;
  f.imu_loss.gyro_bias_rate = 0.01;
  f.imu_loss.accel_bias_rate = 0.2;
  World world(world_with({f}));
  World clean(world_with({}));
  const auto imu = collect<robots::Imu>(world, robots::topics::kImu, 3.0);
  const auto reference = collect<robots::Imu>(clean, robots::topics::kImu, 3.0);
  ASSERT_EQ(imu.size(), reference.size());
  for (std::size_t k = 0; k < imu.size(); ++k) {
    const auto& [t, m] = imu[k];
    const robots::Imu& free = reference[k].second;
    // The onset is the first step at or after 1 s: the bias counts from it.
    const double since = std::max(0.0, t - 1.0);
    EXPECT_NEAR(m.angular_velocity.z - free.angular_velocity.z, 0.01 * since, 1e-9) << t;
    EXPECT_NEAR(m.linear_acceleration.x - free.linear_acceleration.x, 0.2 * since, 1e-9) << t;
    EXPECT_EQ(m.angular_velocity.x, free.angular_velocity.x);
    EXPECT_EQ(m.linear_acceleration.z, free.linear_acceleration.z);
    EXPECT_EQ(m.orientation.z, free.orientation.z);
  }
}

TEST(LidarLoss, IntermittentLossComesAndGoesOnItsPattern) {
  FaultSpec f = fault(FaultType::kLidarLoss, 1.0);
  f.intermittent_on = 0.5;
  f.intermittent_off = 0.5;
  World world(world_with({f}));
  const auto scans = collect<robots::LaserScan>(world, robots::topics::kScan, 3.0);
  for (const auto& [t, m] : scans) {
    const bool on = t >= 1.0 && std::fmod(t - 1.0 + 1e-9, 1.0) < 0.5;
    EXPECT_FALSE(on) << "a scan at " << t << " s, while the loss was on";
  }
  // 0.1 .. 0.9 s before onset (9), then the off phases 1.5 .. 1.9 and 2.5 .. 2.9 s (5 each).
  EXPECT_EQ(scans.size(), 19u);
}

TEST(Faults, CombinedFaultsEachActOnTheirOwnTopic) {
  FaultSpec imu = fault(FaultType::kImuLoss, 0.5);
  FaultSpec lidar = fault(FaultType::kLidarLoss, 1.0);
  lidar.duration = 0.5;
  World world(world_with({imu, lidar}));
  std::map<std::string, int> after_imu_onset;
  int scans_in_loss = 0, scans_after_loss = 0;
  Inputs in;
  while (world.time_ns() < 2'000'000'000) {
    for (const auto& m : world.step(in).messages) {
      const double t = base::seconds(m.time_ns);
      if (t > 0.5) ++after_imu_onset[m.topic];
      if (m.topic == robots::topics::kScan) {
        (t >= 1.0 && t < 1.5 ? scans_in_loss : scans_after_loss) += t >= 1.0;
      }
    }
  }
  EXPECT_EQ(after_imu_onset[robots::topics::kImu], 0);
  EXPECT_EQ(after_imu_onset[robots::topics::kFeedback], 75);
  EXPECT_EQ(scans_in_loss, 0);
  EXPECT_EQ(scans_after_loss, 6);  // 1.5 .. 2.0 s inclusive at 10 Hz
}

TEST(OdometryDrift, ReportedTravelOfTheFaultySideGrowsFasterThanTheTruth) {
  FaultSpec f = fault(FaultType::kOdometryDrift, 0.0);
  f.odometry_drift.side = WheelSide::kRight;
  f.odometry_drift.scale_rate = 0.05;
  World world(world_with({f}));
  const auto fb = collect<robots::Feedback>(world, robots::topics::kFeedback, 4.0);
  double true_left = 0.0, true_right = 0.0;
  int n = 0;
  for (const auto& w : world.truth().wheels) {
    (w.left ? true_left : true_right) += w.travel;
    ++n;
  }
  true_left /= n / 2;
  true_right /= n / 2;
  const auto& last = fb.back().second;
  EXPECT_NEAR(last.drivers[0].measured_travel, true_left, 0.01);
  // Scale error 0.05 t: the travel over 4 s reads about 1 + 0.05 * 4 / 2 = 1.1 times the truth.
  EXPECT_NEAR(last.drivers[1].measured_travel / true_right, 1.1, 0.02);
}

}  // namespace faultbench::sim
