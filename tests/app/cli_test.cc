// The command line as a user meets it: help, exit codes, one-line errors, outputs.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>

namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

struct Result {
  int exit_code = -1;
  std::string output;  // stdout and stderr
};

Result faultbench(const std::string& args) {
  const std::string cmd = std::string(FAULTBENCH_BINARY) + " " + args + " 2>&1";
  Result r;
  FILE* pipe = popen(cmd.c_str(), "r");
  std::array<char, 4096> buf;
  std::size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), pipe)) > 0) r.output.append(buf.data(), n);
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

std::string write_file(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "/" + name;
  std::ofstream(path) << text;
  return path;
}

const std::string kRobot = std::string(FAULTBENCH_SOURCE_DIR) + "/robots/jackal.yaml";

}  // namespace

TEST(Cli, HelpListsTheRunCommandAndExitsZero) {
  const Result r = faultbench("--help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_THAT(r.output, HasSubstr("run"));
  const Result run = faultbench("run --help");
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_THAT(run.output, HasSubstr("--out"));
  EXPECT_THAT(run.output, HasSubstr("--seed"));
}

TEST(Cli, VersionPrintsTheVersion) {
  const Result r = faultbench("--version");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_THAT(r.output, HasSubstr("faultbench " FAULTBENCH_VERSION));
}

TEST(Cli, UsageErrorsExitWithTwo) {
  EXPECT_EQ(faultbench("").exit_code, 2);
  EXPECT_EQ(faultbench("fly").exit_code, 2);
  EXPECT_EQ(faultbench("run /nonexistent/scenario.yaml").exit_code, 2);
}

TEST(Cli, BadScenarioKeyIsOneLineNamingFileLineAndKeyAndWritesNothing) {
  const std::string path =
      write_file("typo.yaml", "name: typo\nrobot: " + kRobot +
                                  "\nfaults:\n  - type: imu_loss\n    onsett: {lap: 1}\n");
  const std::string out = ::testing::TempDir() + "/typo_out";
  fs::remove_all(out);
  const Result r = faultbench("run " + path + " --out " + out);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.output,
            "faultbench: error: " + path + ":5:5: faults[0].onsett: unknown key 'onsett'\n");
  EXPECT_FALSE(fs::exists(out));
  EXPECT_FALSE(fs::exists(out + ".partial"));
}

TEST(Cli, BrokenUrdfIsNamedWithExitTwo) {
  const std::string urdf = write_file("broken.urdf", "<robot name='x'><link name='a'>");
  const std::string robot = write_file("broken_robot.yaml", "urdf: " + urdf + "\n");
  const std::string path =
      write_file("broken_robot_scenario.yaml", "name: b\nrobot: " + robot + "\n");
  const Result r = faultbench("run " + path);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr(urdf + ": invalid URDF"));
}

TEST(Cli, RunWritesRosbagStyleCsvPerTopicAndRunJson) {
  const std::string out = ::testing::TempDir() + "/cli_run";
  fs::remove_all(out);
  const Result r = faultbench("run " + std::string(FAULTBENCH_SOURCE_DIR) +
                              "/scenarios/imuIntercept_jackal.yaml --duration 3 -q --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("scenario      imuIntercept_jackal"));
  EXPECT_THAT(r.output, HasSubstr("localisation  error mean"));
  for (const char* file :
       {"cmd_drive.csv", "cmd_vel.csv", "diagnostics.csv", "feedback.csv",
        "jackal_velocity_controller-cmd_vel.csv", "jackal_velocity_controller-odom.csv",
        "move_base-current_goal.csv", "move_base-feedback.csv", "move_base-status.csv",
        "odometry-filtered.csv", "status.csv", "imu-data.csv", "scan.csv", "ground_truth.csv",
        "run.json"}) {
    EXPECT_TRUE(fs::exists(fs::path(out) / file)) << file;
  }
  std::ifstream odom(fs::path(out) / "odometry-filtered.csv");
  std::string header;
  std::getline(odom, header);
  EXPECT_EQ(header.rfind("%time,field.header.seq,field.header.stamp,field.header.frame_id,", 0),
            0u);
}
