#include "robots/robot_params.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "base/error.h"
#include "tests/scratch.h"

namespace faultbench::robots {

using ::testing::HasSubstr;

TEST(RobotParams, TheJackalFileLoadsAndPointsAtItsUrdf) {
  const RobotParams p =
      load_robot_params(std::string(FAULTBENCH_SOURCE_DIR) + "/robots/jackal.yaml");
  EXPECT_TRUE(std::filesystem::exists(p.urdf_path));
  EXPECT_EQ(p.lidar.channels, 16);
  EXPECT_DOUBLE_EQ(p.lidar.range_min, 0.8);
  EXPECT_DOUBLE_EQ(p.imu.rate, 50.0);
  EXPECT_DOUBLE_EQ(p.power.rate, 1.0);
  EXPECT_EQ(p.drive.right_joints,
            (std::vector<std::string>{"front_right_wheel", "rear_right_wheel"}));
}

TEST(RobotParams, MisspeltSensorKeyFailsWithItsPath) {
  const std::string path = test_scratch::scratch_path("robot_bad.yaml");
  std::ofstream(path) << "urdf: jackal.urdf\nlidar:\n  colums: 1024\n";
  try {
    load_robot_params(path);
    FAIL() << "no error";
  } catch (const base::InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr(path + ":3:3: lidar.colums: unknown key 'colums'"));
  }
}

TEST(RobotParams, ScanRingMustExist) {
  const auto node = ConfigNode::load_string("channels: 16\nscan_ring: 16\n", "l.yaml");
  LidarParams p;
  try {
    read_lidar_params(node, p);
    FAIL() << "no error";
  } catch (const base::InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("scan_ring: must be below channels"));
  }
}

TEST(RobotParams, AnEmptyBatteryAboveAFullOneIsRefused) {
  const auto node =
      ConfigNode::load_string("open_circuit_full: 24\nopen_circuit_empty: 26\n", "p.yaml");
  PowerParams p;
  try {
    read_power_params(node, p);
    FAIL() << "no error";
  } catch (const base::InputError& e) {
    EXPECT_STREQ(e.what(),
                 "p.yaml:2:21: open_circuit_empty: open_circuit_empty must be below "
                 "open_circuit_full");
  }
}

}  // namespace faultbench::robots
