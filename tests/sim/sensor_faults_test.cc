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
