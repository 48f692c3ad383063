#include "sim/world.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "base/sim_time.h"
#include "robots/topics.h"

namespace faultbench::sim {

namespace {

WorldSpec jackal_world(WheelModel wheels = PhysicsSpec{}.wheels) {
  WorldSpec spec;
  spec.physics.wheels = wheels;
  spec.params =
      robots::load_robot_params(std::string(FAULTBENCH_SOURCE_DIR) + "/robots/jackal.yaml");
  spec.robot = robots::RobotModel::from_urdf_file(spec.params.urdf_path);
  spec.waypoints = {{-0.8, -0.8}, {0.8, -0.8}, {0.8, 0.8}, {-0.8, 0.8}};
  return spec;
}

double yaw_of(const Eigen::Isometry3d& X) { return std::atan2(X.linear()(1, 0), X.linear()(0, 0)); }

// Drives constant wheel speeds for a time; returns the truth at the end.
TruthState drive(World& world, double left, double right, double seconds) {
  Inputs in;
  in.cmd_drive.drivers = {static_cast<float>(left), static_cast<float>(right)};
  const std::int64_t end = world.time_ns() + base::nanoseconds(seconds);
  while (world.time_ns() < end) world.step(in);
  return world.truth();
}

// Drives constant wheel speeds for a time; returns each side's mean motor current (A), left first.
std::array<double, 2> mean_side_currents(World& world, double left, double right, double seconds) {
  Inputs in;
  in.cmd_drive.drivers = {static_cast<float>(left), static_cast<float>(right)};
  const std::int64_t end = world.time_ns() + base::nanoseconds(seconds);
  std::array<double, 2> sum{};
  int n = 0;
  while (world.time_ns() < end) {
    world.step(in);
    for (int side = 0; side < 2; ++side) sum[side] += world.truth().drives[side].current;
    ++n;
  }
  return {sum[0] / n, sum[1] / n};
}

double mean_side_current(World& world, int side, double left, double right, double seconds) {
  return mean_side_currents(world, left, right, seconds)[side];
}

// Both sides' mean currents at constant wheel speeds, after 1.5 s to settle, over 2 s.
std::array<double, 2> settled_currents(WheelModel model, double left, double right) {
  World world(jackal_world(model));
  drive(world, left, right, 1.5);
  return mean_side_currents(world, left, right, 2.0);
}

// The physical behaviours below hold for either wheel model (docs/performance.md).
class WheelModels : public ::testing::TestWithParam<WheelModel> {};

}  // namespace

TEST_P(WheelModels, RestsOnItsWheelsAtTheUrdfHeight) {
  const WorldSpec spec = jackal_world(GetParam());
  World world(spec);
  const TruthState t = drive(world, 0, 0, 1.0);
  // The tyres deflect, by no more than one contact spring carrying a quarter of the weight.
  const double weight = (16.523 + 4 * 0.477) * 9.81;
  const double max_deflection = weight / 4 / spec.params.drive.tyre_stiffness;
  EXPECT_LT(t.X_WB.translation().z(), 0.0635);
  EXPECT_GT(t.X_WB.translation().z(), 0.0635 - max_deflection - 0.0005);
  double load = 0.0;
  for (const auto& w : t.wheels) load += w.normal_force;
  // The wheels carry the whole robot's weight through their contacts.
  EXPECT_NEAR(load, weight, 0.05 * weight);
}

TEST_P(WheelModels, EqualWheelSpeedsDriveStraightAtRadiusTimesSpeed) {
  World world(jackal_world(GetParam()));
  drive(world, 5, 5, 1.0);
  const double x0 = world.truth().X_WB.translation().x();
  const TruthState t = drive(world, 5, 5, 2.0);
  EXPECT_NEAR((t.X_WB.translation().x() - x0) / 2.0, 5 * 0.098, 0.02);
  EXPECT_NEAR(t.X_WB.translation().y(), -0.8, 0.02);
  EXPECT_NEAR(yaw_of(t.X_WB), 0.0, 0.02);
}

TEST_P(WheelModels, SkidSteerTurnsInPlaceSlowerThanAnIdealDifferentialDrive) {
  World world(jackal_world(GetParam()));
  drive(world, -4, 4, 0.5);
  const double yaw0 = yaw_of(world.truth().X_WB);
  const TruthState t = drive(world, -4, 4, 0.25);
  const double rate = std::remainder(yaw_of(t.X_WB) - yaw0, 2 * M_PI) / 0.25;
  const double ideal = 2 * 4 * 0.098 / 0.37559;
  // Tyres scrub sideways: the turn is slower than the ideal, by roughly the Jackal's 1.5.
  EXPECT_GT(rate, 0.3 * ideal);
  EXPECT_LT(rate, 0.9 * ideal);
  EXPECT_NEAR(t.X_WB.translation().x(), -0.8, 0.05);
}

TEST_P(WheelModels, MotorCurrentRisesWithLoad) {
  World light(jackal_world(GetParam()));
  WorldSpec heavy_spec = jackal_world(GetParam());
  heavy_spec.payloads.push_back(Payload{});
  World heavy(heavy_spec);
  drive(light, -4, 4, 0.5);
  drive(heavy, -4, 4, 0.5);
  // Turning in place scrubs the tyres: a heavier robot needs more torque, so more current.
  const double i_light = mean_side_current(light, 1, -4, 4, 1.0);
  const double i_heavy = mean_side_current(heavy, 1, -4, 4, 1.0);
  EXPECT_GT(i_light, 1.0);
  EXPECT_GT(i_heavy, 1.1 * i_light);
}

TEST(World, SensorsPublishAtTheirRates) {
  World world(jackal_world());
  std::map<std::string, int> counts;
  Inputs in;
  while (world.time_ns() < 2'000'000'000) {
    for (const auto& m : world.step(in).messages) ++counts[m.topic];
  }
  EXPECT_EQ(counts[robots::topics::kFeedback], 100);
  EXPECT_EQ(counts[robots::topics::kImu], 100);
  EXPECT_EQ(counts[robots::topics::kScan], 20);
  EXPECT_EQ(counts[robots::topics::kStatus], 2);
  EXPECT_EQ(counts[robots::topics::kGroundTruth], 100);
}

TEST(World, LidarSeesTheArenaWallsAtTheirDistance) {
  World world(jackal_world());
  Inputs in;
  robots::LaserScan scan;
  while (world.time_ns() < 200'000'000) {
    for (auto& m : world.step(in).messages) {
      if (m.topic == robots::topics::kScan) scan = std::get<robots::LaserScan>(m.message);
    }
  }
  ASSERT_EQ(scan.ranges.size(), 512u);
  // Beam at angle 0 (index 256) looks along +x from x = -0.8 at the east wall's face (x = 2.2),
  // through the ring's -1.1 deg elevation; beam at -pi/2 (index 128) looks at y = -2.0.
  EXPECT_NEAR(scan.ranges[256], 3.0 / std::cos(1.1067 * M_PI / 180), 0.12);
  EXPECT_NEAR(scan.ranges[128], 1.2 / std::cos(1.1067 * M_PI / 180), 0.12);
}

TEST_P(WheelModels, ADeflatedTyreShrinksTheWheelAndPullsTheRobotToTheRight) {
  WorldSpec spec = jackal_world(GetParam());
  FaultSpec f;
  f.type = FaultType::kDeflatedTyre;
  f.onset.time = 0.5;
  f.deflated_tyre.deflation_time = 1.0;
  spec.faults.push_back(f);
  World flat(spec);
  World nominal(jackal_world(GetParam()));
  const TruthState a = drive(flat, 5, 5, 4.0);
  const TruthState b = drive(nominal, 5, 5, 4.0);
  double fr_radius = 0.0;
  for (const auto& w : a.wheels) {
    if (w.joint == "front_right_wheel") fr_radius = w.radius;
  }
  EXPECT_NEAR(fr_radius, 0.098 * (1 - 0.06), 1e-9);
  // Heading turns clockwise (right) relative to the nominal run.
  EXPECT_LT(yaw_of(a.X_WB) - yaw_of(b.X_WB), -0.02);
  EXPECT_LT(a.X_WB.translation().y(), b.X_WB.translation().y());
}

TEST_P(WheelModels, AnUnseenObstacleStopsTheRobotWhileItsWheelsTurn) {
  WorldSpec spec = jackal_world(GetParam());
  spec.start = {-0.8, 0.8, -M_PI / 2};  // at WP4, facing WP1
  FaultSpec f;
  f.type = FaultType::kUnseenObstacle;
  f.onset.time = 0.0;
  spec.faults.push_back(f);
  World world(spec);
  const TruthState t = drive(world, 5, 5, 6.0);
  ASSERT_EQ(t.X_WO.size(), 1u);
  // Stalled before the bag's far side, near it, wheels still spinning.
  EXPECT_GT(t.X_WB.translation().y(), t.X_WO[0].translation().y());
  EXPECT_LT(t.X_WB.translation().y() - t.X_WO[0].translation().y(), 0.5);
  EXPECT_LT(std::abs(t.v_WB.y()), 0.05);
  EXPECT_GT(std::abs(t.wheels[0].angular_velocity), 2.0);
}

TEST_P(WheelModels, SameSeedGivesTheSameTrajectoryBitForBit) {
  World a(jackal_world(GetParam())), b(jackal_world(GetParam()));
  const TruthState ta = drive(a, 3, 5, 3.0);
  const TruthState tb = drive(b, 3, 5, 3.0);
  EXPECT_EQ(ta.X_WB.matrix(), tb.X_WB.matrix());
}

// The two formulations are different physics: each must move the robot, and differently.
TEST(WheelModel, ContactWheelsAreNotTheHingedBodies) {
  World bodies(jackal_world(WheelModel::kBodies)), contacts(jackal_world(WheelModel::kContacts));
  const TruthState a = drive(bodies, 3, 5, 2.0);
  const TruthState b = drive(contacts, 3, 5, 2.0);
  EXPECT_GT(a.X_WB.translation().x(), -0.5);
  EXPECT_GT(b.X_WB.translation().x(), -0.5);
  EXPECT_NE(a.X_WB.matrix(), b.X_WB.matrix());
}

// Driving straight, the two sides share the rolling resistance, and the contact wheels load the
// motors as the hinged bodies do: a tread's surface speed is its spin times the radius from the
// hub to the tread, as Bullet takes it for a wheel body, not to the floor under the compressed
// tyre (that lever changes with each wheel's load, and two wheels of a side then fought:
// 0.26 A left against 0.62 A right).
TEST(WheelModel, ContactWheelsDrawTheHingedBodiesCurrentsDrivingStraight) {
  const std::array<double, 2> current[2] = {settled_currents(WheelModel::kBodies, 5, 5),
                                            settled_currents(WheelModel::kContacts, 5, 5)};
  for (int model = 0; model < 2; ++model) {
    SCOPED_TRACE(model == 0 ? "bodies" : "contacts");
    EXPECT_GT(current[model][0], 0.2);
    EXPECT_NEAR(current[model][0], current[model][1], 0.05);
  }
  EXPECT_NEAR(current[1][0], current[0][0], 0.05);
  EXPECT_NEAR(current[1][1], current[0][1], 0.05);
}

// A skid-steer turn scrubs its tyres sideways. A compliant tyre's force grows with its slip
// before it saturates, so a gentle turn takes less current than a sharp one; contact wheels'
// friction rows get that from the robot file's tyre_slip_damping (with none they are at
// Coulomb's limit from any slip, and drew in the gentlest turn what the sharpest takes).
TEST(WheelModel, ContactWheelsScrubAGentleTurnAsTheHingedBodiesDo) {
  const auto outer_current = [](WheelModel m, double left, double right) {
    return settled_currents(m, left, right)[0];
  };
  for (WheelModel m : {WheelModel::kBodies, WheelModel::kContacts}) {
    SCOPED_TRACE(m == WheelModel::kBodies ? "bodies" : "contacts");
    EXPECT_LT(outer_current(m, 5, 4), 0.6 * outer_current(m, 6, 2));
  }
  EXPECT_NEAR(outer_current(WheelModel::kContacts, 5, 4), outer_current(WheelModel::kBodies, 5, 4),
              0.3);
}

INSTANTIATE_TEST_SUITE_P(Formulations, WheelModels,
                         ::testing::Values(WheelModel::kBodies, WheelModel::kContacts),
                         [](const ::testing::TestParamInfo<WheelModel>& info) {
                           return info.param == WheelModel::kBodies ? "bodies" : "contacts";
                         });

}  // namespace faultbench::sim

namespace faultbench::sim {

TEST(World, ConfiguredCloudRingsPublishAPointCloudWithEveryScan) {
  WorldSpec spec = jackal_world();
  spec.params.lidar.cloud_rings = {0, 7, 15};
  World world(spec);
  int scans = 0, clouds = 0;
  Inputs in;
  while (world.time_ns() < base::kNsPerSecond) {
    for (const auto& m : world.step(in).messages) {
      scans += m.topic == robots::topics::kScan;
      if (m.topic == robots::topics::kPoints) {
        ++clouds;
        EXPECT_EQ(std::get<robots::PointCloud2>(m.message).height, 3u);
      }
    }
  }
  EXPECT_EQ(scans, 10);
  EXPECT_EQ(clouds, 10);
}

}  // namespace faultbench::sim
