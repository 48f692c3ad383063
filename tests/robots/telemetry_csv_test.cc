#include "robots/telemetry_csv.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/scratch.h"

namespace faultbench::robots {

TEST(TelemetryCsv, TopicFileNamesFollowRosbagExport) {
  EXPECT_EQ(topic_csv_filename("odometry/filtered"), "odometry-filtered.csv");
  EXPECT_EQ(topic_csv_filename("/jackal_velocity_controller/odom"),
            "jackal_velocity_controller-odom.csv");
}

TEST(TelemetryCsv, DriveHeaderAndRowMatchRostopicEchoP) {
  Drive d;
  d.mode = Drive::kModeVelocity;
  d.drivers = {1.5f, -0.25f};
  EXPECT_EQ(csv_header(d), "%time,field.mode,field.drivers0,field.drivers1");
  EXPECT_EQ(csv_row(1234567890, d), "1234567890,0,1.5,-0.25");
}

TEST(TelemetryCsv, ZeroIsWrittenAsToCharsWritesIt) {
  Drive d;
  d.drivers = {0.0f, -0.0f};
  EXPECT_EQ(csv_row(0, d), "0,0,0,-0");
  Twist t;
  t.linear.y = -0.0;
  t.angular.z = 1e-300;
  EXPECT_EQ(csv_row(5, t), "5,0,-0,0,0,0,1e-300");
}

TEST(TelemetryCsv, OdometryColumnsAreNestedFieldPaths) {
  Odometry o;
  const std::string header = csv_header(o);
  EXPECT_EQ(header.rfind("%time,field.header.seq,field.header.stamp,field.header.frame_id,"
                         "field.child_frame_id,field.pose.pose.position.x,",
                         0),
            0u);
  EXPECT_NE(header.find(",field.pose.covariance35,field.twist.twist.linear.x,"), std::string::npos);
  // 1 time + 3 header + child + 7 pose + 36 + 6 twist + 36 columns.
  EXPECT_EQ(std::count(header.begin(), header.end(), ','), 89);
}

TEST(TelemetryCsv, FeedbackFlattensDriverArraysAndBools) {
  Feedback f;
  f.drivers[1].driver_fault = true;
  const std::string header = csv_header(f);
  EXPECT_NE(header.find("field.drivers0.current"), std::string::npos);
  EXPECT_NE(header.find("field.drivers1.driver_fault"), std::string::npos);
  const std::string row = csv_row(0, f);
  EXPECT_NE(row.find("False"), std::string::npos);
  EXPECT_NE(row.find("True"), std::string::npos);
}

TEST(TelemetryCsv, InvalidRangesAndTextAreWrittenAsRosDoes) {
  LaserScan s;
  s.ranges = {1.0f, std::numeric_limits<float>::infinity(), std::nanf("")};
  s.header.frame_id = "os1,sensor";
  const std::string row = csv_row(5, s);
  EXPECT_NE(row.find(",1,inf,nan"), std::string::npos);
  EXPECT_NE(row.find(",\"os1,sensor\","), std::string::npos);
}

TEST(TelemetryCsv, RecorderStreamsOneFilePerTopicWithOneHeader) {
  const std::string dir = test_scratch::scratch_path("recorder");
  std::filesystem::create_directories(dir);
  {
    TelemetryRecorder rec(dir);
    Twist t;
    for (int i = 0; i < 3; ++i) {
      t.linear.x = 0.1 * i;
      rec.record({"cmd_vel", i * 1000, t});
    }
    rec.close();
    EXPECT_EQ(rec.row_counts().at("cmd_vel"), 3u);
  }
  std::ifstream in(dir + "/cmd_vel.csv");
  std::string line;
  std::vector<std::string> lines;
  while (std::getline(in, line)) lines.push_back(line);
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_EQ(lines[0],
            "%time,field.linear.x,field.linear.y,field.linear.z,field.angular.x,field.angular.y,"
            "field.angular.z");
  EXPECT_EQ(lines[2], "1000,0.1,0,0,0,0,0");
}

}  // namespace faultbench::robots
