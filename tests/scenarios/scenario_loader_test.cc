#include "scenarios/scenario_loader.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "base/error.h"
#include "tests/scenarios/shipped_scenarios.h"
#include "tests/scratch.h"

namespace faultbench::scenarios {

using ::testing::HasSubstr;

namespace {

using test_files::kScenarioDir;

std::string error_of(const std::string& yaml) {
  try {
    load_scenario_text(yaml, "bad.yaml", kScenarioDir);
  } catch (const base::InputError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST(ScenarioLoader, LoadsTheSevenReferenceScenarios) {
  const std::map<std::string, std::vector<sim::FaultType>> expected = {
      {"baseline_jackal", {}},
      {"weightedbaseline_jackal", {}},
      {"flatyre_jackal", {sim::FaultType::kDeflatedTyre}},
      {"imuIntercept_jackal", {sim::FaultType::kImuLoss}},
      {"lidarIntercept_jackal", {sim::FaultType::kLidarLoss}},
      {"odomDrift_jackal", {sim::FaultType::kOdometryDrift}},
      {"unseenObstacle_jackal", {sim::FaultType::kUnseenObstacle}}};
  for (const auto& [name, faults] : expected) {
    const ScenarioSpec spec = load_scenario(kScenarioDir + "/" + name + ".yaml");
    EXPECT_EQ(spec.name, name);
    ASSERT_EQ(spec.world.faults.size(), faults.size()) << name;
    for (std::size_t i = 0; i < faults.size(); ++i) {
      EXPECT_EQ(spec.world.faults[i].type, faults[i]);
      EXPECT_EQ(spec.world.faults[i].onset.lap, 2) << name << ": the fault follows two laps";
    }
    EXPECT_EQ(spec.mission.waypoints.size(), 4u);
    EXPECT_DOUBLE_EQ(spec.mission.duration, 300.0);
    EXPECT_EQ(spec.source_sha256.size(), 64u);
  }
  EXPECT_EQ(load_scenario(kScenarioDir + "/weightedbaseline_jackal.yaml").world.payloads.at(0).mass,
            5.0);
}

TEST(ScenarioLoader, TheRouteIsTheSixteenDecimetreSquare) {
  const ScenarioSpec spec = load_scenario(kScenarioDir + "/baseline_jackal.yaml");
  const auto& w = spec.mission.waypoints;
  for (std::size_t i = 0; i < w.size(); ++i) {
    const auto& a = w[i];
    const auto& b = w[(i + 1) % w.size()];
    EXPECT_DOUBLE_EQ(std::hypot(b.x - a.x, b.y - a.y), 1.6);
  }
  EXPECT_DOUBLE_EQ(spec.world.start.x, w[0].x);
}

TEST(ScenarioLoader, UnknownTopLevelKeyNamesFileLineAndKey) {
  EXPECT_EQ(error_of("name: x\nsede: 3\n"), "bad.yaml:2:1: sede: unknown key 'sede'");
}

TEST(ScenarioLoader, MisspeltFaultParameterFailsInsteadOfRunningFaultFree) {
  const std::string yaml =
      "name: x\nfaults:\n  - type: deflated_tyre\n    params: {radius_los: 0.1}\n";
  EXPECT_THAT(error_of(yaml), HasSubstr("bad.yaml:4:14: faults[0].params.radius_los: unknown key"));
}

TEST(ScenarioLoader, UnknownFaultTypeListsTheKnownOnes) {
  EXPECT_THAT(error_of("name: x\nfaults:\n  - type: flat_tire\n"),
              HasSubstr("bad.yaml:3:11: faults[0].type: unknown fault type 'flat_tire'"));
}

TEST(ScenarioLoader, WrongTypeAndOutOfRangeAreErrorsAtTheirKey) {
  EXPECT_THAT(error_of("name: x\nmission:\n  duration: long\n"),
              HasSubstr("bad.yaml:3:13: mission.duration: expected a number"));
  EXPECT_THAT(error_of("name: x\nphysics:\n  rate: 5\n"),
              HasSubstr("bad.yaml:3:9: physics.rate: value 5 is out of range"));
  // Without weight the robot floats off its wheels.
  EXPECT_THAT(error_of("name: x\nphysics:\n  gravity: 0\n"),
              HasSubstr("bad.yaml:3:12: physics.gravity: value 0 is out of range [1, 100]"));
}

TEST(ScenarioLoader, TheWheelModelIsReadAndAnUnknownOneRefusedAtItsKey) {
  EXPECT_THAT(error_of("name: x\nphysics:\n  wheels: hinges\n"),
              HasSubstr("bad.yaml:3:11: physics.wheels: 'hinges' is not a wheel model"));
  const auto read = [](const std::string& yaml) {
    return load_scenario_text(yaml, "ok.yaml", kScenarioDir).world.physics.wheels;
  };
  EXPECT_EQ(read("name: x\n"), sim::WheelModel::kContacts);
  EXPECT_EQ(read("name: x\nphysics: {wheels: bodies}\n"), sim::WheelModel::kBodies);
}

TEST(ScenarioLoader, ATurnInPlaceThatWouldStopAboveWhereItStartsIsRefusedAtItsKey) {
  // Each value is in range; the pair would abort the path follower.
  EXPECT_THAT(error_of("name: x\nnavigation:\n  controller: {rotate_in_place_above: 0.1, "
                       "rotate_in_place_below: 3.0}\n"),
              HasSubstr("bad.yaml:3:67: navigation.controller.rotate_in_place_below: must not "
                        "exceed rotate_in_place_above (0.100 rad)"));
}

TEST(ScenarioLoader, AnInfiniteOrOverflowingEkfVarianceIsRefused) {
  for (const char* bad : {".inf", "1e308", ".nan", "-1"}) {
    for (const char* key : {"initial_covariance", "process_noise"}) {
      EXPECT_THAT(
          error_of(std::string("name: x\nnavigation:\n  ekf: {") + key + ": [" + bad +
                   ", 1, 1, 1, 1, 1]}\n"),
          HasSubstr(std::string("navigation.ekf.") + key + ": variances must lie in [0, 1000000]"))
          << key << " " << bad;
    }
  }
}

TEST(ScenarioLoader, ADuplicateKeyOrAValueForASectionIsRefusedNotDefaulted) {
  EXPECT_EQ(error_of("name: x\nseed: 1\nseed: 99\n"),
            "bad.yaml:3:1: seed: duplicate key 'seed' (first at line 2)");
  EXPECT_EQ(error_of("name: x\nmission: 42\n"),
            "bad.yaml:2:10: mission: expected a mapping of keys or a list, got '42'");
  EXPECT_THAT(error_of("name: x\nfaults:\n  - type: imu_loss\n    params: abc\n"),
              HasSubstr("faults[0].params: expected a mapping of keys or a list, got 'abc'"));
}

TEST(ScenarioLoader, TwoWaypointsAtOnePlaceAreRefused) {
  const std::string route =
      "name: x\nmission:\n  waypoints:\n    - {name: A, x: 0, y: 0}\n    - {name: B, x: 1, y: 0}\n";
  EXPECT_THAT(error_of(route + "    - {name: C, x: 1, y: 0}\n    - {name: D, x: 0, y: 1}\n"),
              HasSubstr("bad.yaml:6:7: mission.waypoints[2]: at the same place as waypoint 'B'"));
  EXPECT_THAT(error_of(route + "    - {name: C, x: 1, y: 1}\n    - {name: D, x: 0, y: 0}\n"),
              HasSubstr("mission.waypoints: the last waypoint 'D' is at the first, 'A'"));
}

TEST(ScenarioLoader, ANameThatIsNotOneFileNameIsRefused) {
  // A scenario's name is its output subdirectory: `../x` wrote outside --out.
  for (const char* name : {"../x", "a/b", ".hidden", "two words"}) {
    EXPECT_THAT(error_of(std::string("name: '") + name + "'\n"),
                HasSubstr(std::string("bad.yaml:1:7: name: '") + name + "' cannot name a file"))
        << name;
  }
}

TEST(ScenarioLoader, MissingNameIsAnError) {
  EXPECT_THAT(error_of("seed: 3\n"), HasSubstr("missing required key 'name'"));
}

TEST(ScenarioLoader, SensorFasterThanPhysicsIsRejected) {
  EXPECT_THAT(error_of("name: x\nphysics: {rate: 100}\nsensors:\n  imu: {rate: 200}\n"),
              HasSubstr("every sensor rate must be at most the physics rate"));
}

TEST(ScenarioLoader, OnsetTakesExactlyOneOfTimeOrLap) {
  EXPECT_THAT(error_of("name: x\nfaults:\n  - type: imu_loss\n    onset: {time: 3, lap: 1}\n"),
              HasSubstr("faults[0].onset: give exactly one of 'time' or 'lap'"));
}

TEST(ScenarioLoader, PhysicalFaultsCannotBeIntermittent) {
  EXPECT_THAT(
      error_of("name: x\nfaults:\n  - type: unseen_obstacle\n    intermittent: {on: 1, off: 1}\n"),
      HasSubstr("only sensor faults are intermittent"));
}

TEST(ScenarioLoader, DeflatedTyreMustNameAWheelJoint) {
  EXPECT_THAT(
      error_of(
          "name: x\nfaults:\n  - type: deflated_tyre\n    params: {joint: os1_sensor_joint}\n"),
      HasSubstr("'os1_sensor_joint' is not one of the robot's wheel joints"));
}

TEST(ScenarioLoader, BadRobotFileIsNamedThroughTheRobotKey) {
  EXPECT_THAT(error_of("name: x\nrobot: missing.yaml\n"), HasSubstr("robot: "));
  EXPECT_THAT(error_of("name: x\nrobot: missing.yaml\n"),
              HasSubstr("missing.yaml: cannot open YAML file"));
}

TEST(ScenarioLoader, ARobotStartingInAWallIsRefused) {
  // 5 cm from the west wall's inner face (x = -2.2): the footprint reaches into it.
  EXPECT_THAT(error_of("name: x\nmission:\n  waypoints:\n    - {name: A, x: -2.15, y: 0}\n"
                       "    - {name: B, x: 0, y: 0}\n    - {name: C, x: 0, y: 1}\n"),
              HasSubstr("bad.yaml:3:3: mission: the robot (0.46 m x 0.42 m) would start at A "
                        "reaching into the arena's walls"));
  EXPECT_THAT(error_of("name: x\nmission:\n  waypoints:\n    - {name: A, x: 1.5, y: 1.5}\n"
                       "    - {name: B, x: 0, y: 0}\n    - {name: C, x: 0, y: 1}\n"),
              HasSubstr("reaching into obstacle crate_ne"));
}

TEST(ScenarioLoader, AnUnseenObstacleInAWallOrACrateIsRefused) {
  const std::string fault = "name: x\nfaults:\n  - type: unseen_obstacle\n    params: ";
  EXPECT_THAT(error_of(fault + "{x: 0, y: -0.8, size_x: 10, size_y: 10, mass: 10000}\n"),
              HasSubstr("bad.yaml:3:5: faults[0]: unseen_obstacle: the obstacle at (0.00, "
                        "-0.80) m, 10.00 m x 10.00 m, reaches into the arena's walls"));
  EXPECT_THAT(error_of(fault + "{x: 1.9, y: 1.3}\n"), HasSubstr("reaches into obstacle crate_ne"));
  EXPECT_EQ(error_of(fault + "{x: 0, y: -0.8}\n"), "(no error)");
}

TEST(ScenarioLoader, APayloadOnAnotherLinkIsRefusedAtItsLine) {
  EXPECT_THAT(error_of("name: x\npayloads:\n  - {link: front_left_wheel_link, mass: 2}\n"),
              HasSubstr("bad.yaml:3:12: payloads[0].link: 'front_left_wheel_link': only the root "
                        "link 'base_link' can carry a payload"));
}

TEST(ScenarioLoader, ASensorFrameThatIsNoLinkIsRefusedAtItsLine) {
  EXPECT_THAT(error_of("name: x\nsensors:\n  lidar: {frame: laser}\n"),
              HasSubstr("bad.yaml:3:18: sensors.lidar.frame: 'laser' is not a link of "));
}

TEST(ScenarioLoader, ARobotWhoseWheelsTheUrdfLacksIsRefusedAtTheRobotFilesLine) {
  const std::string dir = test_scratch::scratch_path("loader_robot");
  std::filesystem::create_directories(dir);
  std::ifstream in(FAULTBENCH_SOURCE_DIR "/robots/jackal.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  text.replace(text.find("urdf: "), 6, "urdf: " FAULTBENCH_SOURCE_DIR "/robots/");
  const auto write_robot = [&](const std::string& from, const std::string& to) {
    std::string t = text;
    t.replace(t.find(from), from.size(), to);
    std::ofstream(dir + "/robot.yaml") << t;
  };
  const std::string scenario = "name: x\nrobot: " + dir + "/robot.yaml\n";
  write_robot("front_left_wheel,", "front_left_whee,");
  EXPECT_THAT(error_of(scenario), HasSubstr("robot.yaml:8:16: drive.left_joints: "
                                            "'front_left_whee' is not a joint of "));
  write_robot("front_left_wheel,", "imu_joint,");
  EXPECT_THAT(error_of(scenario),
              HasSubstr("drive.left_joints: wheel joint 'imu_joint' must be continuous"));
  write_robot("frame: imu_link", "frame: imu");
  EXPECT_THAT(error_of(scenario), HasSubstr("imu.frame: 'imu' is not a link of "));
}

TEST(ScenarioLoader, IntermittentSensorFaultAndTimedOnsetAreRead) {
  const ScenarioSpec spec = load_scenario_text(
      "name: x\nfaults:\n  - type: lidar_loss\n    onset: {time: 12.5}\n    duration: 30\n"
      "    intermittent: {on: 2, off: 1}\n    params: {mode: invalid_ranges, invalid_fraction: "
      "0.5}\n",
      "ok.yaml", kScenarioDir);
  const sim::FaultSpec& f = spec.world.faults.at(0);
  EXPECT_EQ(f.onset.time, 12.5);
  EXPECT_EQ(f.duration, 30.0);
  EXPECT_EQ(f.intermittent_on, 2.0);
  EXPECT_EQ(f.lidar_loss.mode, sim::LidarLossMode::kInvalidRanges);
  EXPECT_DOUBLE_EQ(f.lidar_loss.invalid_fraction, 0.5);
}

}  // namespace faultbench::scenarios

namespace faultbench::scenarios {

TEST(ScenarioLoaderEmergencyWaypoint, DefaultsToTheRouteStartNamedEmergency) {
  const ScenarioSpec spec = load_scenario_text(
      "name: x\nmission:\n  waypoints:\n    - {name: A, x: 0.5, y: -1.0}\n"
      "    - {name: B, x: 1.0, y: 1.0}\n",
      "ok.yaml", kScenarioDir);
  EXPECT_EQ(spec.mission.emergency_waypoint.name, "emergency");
  EXPECT_EQ(spec.mission.emergency_waypoint.x, 0.5);
  EXPECT_EQ(spec.mission.emergency_waypoint.y, -1.0);
  EXPECT_EQ(spec.mission.slow_down_scale, 0.5);
  const ScenarioSpec shipped = load_scenario(kScenarioDir + "/baseline_jackal.yaml");
  EXPECT_EQ(shipped.mission.emergency_waypoint.x, shipped.mission.waypoints[0].x);
  EXPECT_EQ(shipped.mission.emergency_waypoint.y, shipped.mission.waypoints[0].y);
}

TEST(ScenarioLoaderEmergencyWaypoint, IsReadWithTheSlowDownScale) {
  const ScenarioSpec spec = load_scenario_text(
      "name: x\nmission:\n  emergency_waypoint: {name: dock, x: 1.2, y: -0.4}\n"
      "  slow_down_scale: 0.3\n",
      "ok.yaml", kScenarioDir);
  EXPECT_EQ(spec.mission.emergency_waypoint.name, "dock");
  EXPECT_EQ(spec.mission.emergency_waypoint.x, 1.2);
  EXPECT_EQ(spec.mission.emergency_waypoint.y, -0.4);
  EXPECT_EQ(spec.mission.slow_down_scale, 0.3);
}

TEST(ScenarioLoaderEmergencyWaypoint, BadInputNamesFileLineAndKey) {
  EXPECT_THAT(error_of("name: x\nmission:\n  emergency_waypoint: {name: E, x: 0, y: 0, z: 1}\n"),
              HasSubstr("bad.yaml:3:45: mission.emergency_waypoint.z: unknown key 'z'"));
  EXPECT_THAT(error_of("name: x\nmission:\n  emergency_waypoint: {name: E, x: 0}\n"),
              HasSubstr("bad.yaml:3:23: mission.emergency_waypoint: missing required key 'y'"));
  EXPECT_THAT(error_of("name: x\nmission:\n  emergency_waypoint: {name: E, x: far, y: 0}\n"),
              HasSubstr("bad.yaml:3:36: mission.emergency_waypoint.x: expected a number"));
  EXPECT_THAT(error_of("name: x\nmission:\n  emergency_waypoint: {name: '', x: 0, y: 0}\n"),
              HasSubstr("mission.emergency_waypoint.name: the name must not be empty"));
  EXPECT_THAT(error_of("name: x\nmission:\n  emergency_waypoint: {name: E, x: 2.5, y: 0}\n"),
              HasSubstr("bad.yaml:3:23: mission.emergency_waypoint: emergency waypoint E lies "
                        "outside the arena"));
  EXPECT_THAT(error_of("name: x\nmission:\n  emergency_waypoint: [0, 0]\n"),
              HasSubstr("mission.emergency_waypoint"));
  EXPECT_THAT(error_of("name: x\nmission:\n  slow_down_scale: 0\n"),
              HasSubstr("bad.yaml:3:20: mission.slow_down_scale: value 0 is out of range"));
  EXPECT_THAT(error_of("name: x\nmission:\n  slow_down_scale: 1.5\n"),
              HasSubstr("mission.slow_down_scale: value 1.5 is out of range"));
}

}  // namespace faultbench::scenarios
