#include "robots/telemetry_csv_reader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "base/error.h"
#include "robots/telemetry_csv.h"
#include "robots/topics.h"
#include "tests/robots/message_flatten.h"
#include "tests/scratch.h"

namespace faultbench::robots {

namespace {

namespace fs = std::filesystem;

std::string fresh_dir(const std::string& name) {
  const std::string dir = test_scratch::scratch_path("csv_reader_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void write_file(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

Drive drive(float left, float right) {
  Drive d;
  d.drivers = {left, right};
  return d;
}

// The error message of what f throws, or "" when it throws nothing.
template <class F>
std::string input_error(F f) {
  try {
    f();
  } catch (const base::InputError& e) {
    return e.what();
  }
  return "";
}

// Records `messages` into `dir` and returns `dir`.
std::string record_all(const std::string& dir, const std::vector<TopicMessage>& messages) {
  TelemetryRecorder recorder(dir);
  for (const auto& m : messages) recorder.record(m);
  recorder.close();
  return dir;
}

// The messages read back are those recorded, field by field, in order.
void expect_same_messages(const std::vector<TopicMessage>& got,
                          const std::vector<TopicMessage>& sent) {
  ASSERT_EQ(got.size(), sent.size());
  for (std::size_t i = 0; i < sent.size(); ++i) {
    EXPECT_EQ(got[i].topic, sent[i].topic) << i;
    EXPECT_EQ(got[i].time_ns, sent[i].time_ns) << i;
    EXPECT_EQ(flatten(got[i].message), flatten(sent[i].message)) << i << " " << sent[i].topic;
  }
}

std::vector<TopicMessage> read_all(TelemetryCsvReader& reader) {
  std::vector<TopicMessage> out;
  while (auto m = reader.next()) out.push_back(std::move(*m));
  return out;
}

}  // namespace

TEST(TelemetryCsvReader, ReadsBackWhatTheRecorderWroteFieldByField) {
  const std::string dir = fresh_dir("roundtrip");
  std::vector<TopicMessage> sent;
  LaserScan scan;
  scan.header.frame_id = "lidar, \"front\"";  // quoted on disk
  scan.ranges = {1.5f, std::numeric_limits<float>::infinity(),
                 -std::numeric_limits<float>::infinity(), std::nanf("")};
  scan.intensities = {1, 2, 3, 4};
  sent.push_back({topics::kScan, 100, scan});
  GoalStatusArray status;
  status.status_list.resize(2);
  status.status_list[1].status = GoalStatus::kAborted;
  status.status_list[1].text = "line one\nline two";
  sent.push_back({topics::kMoveBaseStatus, 200, status});
  DiagnosticArray diag;
  diag.status.resize(2);
  diag.status[0].values = {{"a", "1"}, {"b", "2"}};
  diag.status[1].values = {{"c", "3"}};
  sent.push_back({topics::kDiagnostics, 300, diag});
  Feedback fb;
  fb.drivers[1].driver_fault = true;
  fb.drivers[0].current = -0.0f;
  sent.push_back({topics::kFeedback, 400, fb});
  TelemetryCsvReader reader(record_all(dir, sent));
  expect_same_messages(read_all(reader), sent);
  EXPECT_TRUE(reader.notes().empty());
}

// The robot's and the diagnoser's arrays share `diagnostics` with other shapes, and move_base's
// goals come and go: each message reads back with its own arrays, empty strings kept.
TEST(TelemetryCsvReader, ReadsBackArraysWhoseLengthChangesOnOneTopic) {
  const std::string dir = fresh_dir("variable_shape");
  std::vector<TopicMessage> sent;
  DiagnosticArray robot;
  robot.status.resize(3);
  robot.status[0].name = "jackal_node: scan";
  robot.status[0].values = {{"rate_hz", "10"}, {"", ""}};  // a present pair of empty strings
  robot.status[2].level = DiagnosticStatus::kWarn;
  robot.status[2].values = {{"a", "1"}, {"b", ""}, {"c", "3"}};
  DiagnosticArray diagnoser;
  diagnoser.status.resize(1);
  diagnoser.status[0].name = "faultbench/two_tier";
  diagnoser.status[0].message = "AbNormalFlatyre -> slow_down";
  diagnoser.status[0].values = {{"class", "AbNormalFlatyre"}};
  DiagnosticArray none;
  sent.push_back({topics::kDiagnostics, 100, robot});
  sent.push_back({topics::kDiagnostics, 100, diagnoser});
  sent.push_back({topics::kDiagnostics, 200, none});
  sent.push_back({topics::kDiagnostics, 300, robot});
  GoalStatusArray idle;
  GoalStatusArray two;
  two.status_list.resize(2);
  two.status_list[1].status = GoalStatus::kActive;
  sent.push_back({topics::kMoveBaseStatus, 400, two});
  sent.push_back({topics::kMoveBaseStatus, 500, idle});
  TelemetryCsvReader reader(record_all(dir, sent));
  const auto got = read_all(reader);
  expect_same_messages(got, sent);
  EXPECT_EQ(std::get<DiagnosticArray>(got[0].message).status[0].values.size(), 2u);
  EXPECT_EQ(std::get<DiagnosticArray>(got[1].message).status.size(), 1u);
  EXPECT_TRUE(std::get<DiagnosticArray>(got[2].message).status.empty());
}

TEST(TelemetryCsvReader, RefusesAPaddedElementAfterAnAbsentOne) {
  const std::string dir = fresh_dir("padding_gap");
  write_file(dir + "/move_base-status.csv",
             "%time,field.header.seq,field.header.stamp,field.header.frame_id,"
             "field.status_list0.goal_id.stamp,field.status_list0.goal_id.id,"
             "field.status_list0.status,field.status_list0.text,"
             "field.status_list1.goal_id.stamp,field.status_list1.goal_id.id,"
             "field.status_list1.status,field.status_list1.text\n"
             "10,0,10,\"\",,,,,0,g1,1,\"\"\n");
  const std::string error = input_error([&] { TelemetryCsvReader reader(dir); });
  EXPECT_NE(error.find("move_base-status.csv:2: field.status_list1 is present after an absent "
                       "field.status_list0"),
            std::string::npos)
      << error;
}

TEST(TelemetryCsvReader, MergesTopicsInTimeOrderAndTiesInTopicOrder) {
  const std::string dir = fresh_dir("merge");
  TelemetryRecorder recorder(dir);
  Twist twist;
  recorder.record({topics::kCmdVel, 20, twist});
  recorder.record({topics::kCmdVel, 30, twist});
  recorder.record({topics::kCmdDrive, 10, drive(1, 1)});
  recorder.record({topics::kCmdDrive, 20, drive(2, 2)});
  recorder.record({topics::kCmdDrive, 20, drive(3, 3)});
  recorder.close();

  TelemetryCsvReader reader(dir);
  const auto got = read_all(reader);
  ASSERT_EQ(got.size(), 5u);
  const std::vector<std::pair<std::string, std::int64_t>> expected = {{topics::kCmdDrive, 10},
                                                                      {topics::kCmdDrive, 20},
                                                                      {topics::kCmdDrive, 20},
                                                                      {topics::kCmdVel, 20},
                                                                      {topics::kCmdVel, 30}};
  for (std::size_t i = 0; i < got.size(); ++i) {
    EXPECT_EQ(got[i].topic, expected[i].first) << i;
    EXPECT_EQ(got[i].time_ns, expected[i].second) << i;
  }
  // Equal stamps within a file keep the file's order.
  EXPECT_EQ(std::get<Drive>(got[1].message).drivers[0], 2.0f);
  EXPECT_EQ(std::get<Drive>(got[2].message).drivers[0], 3.0f);
}

TEST(TelemetryCsvReader, DeliversOutOfOrderStampsInFileOrder) {
  const std::string dir = fresh_dir("out_of_order");
  write_file(dir + "/cmd_drive.csv",
             "%time,field.mode,field.drivers0,field.drivers1\n"
             "100,0,1,1\n"
             "50,0,2,2\n"
             "150,0,3,3\n");
  write_file(dir + "/cmd_vel.csv",
             "%time,field.linear.x,field.linear.y,field.linear.z,field.angular.x,"
             "field.angular.y,field.angular.z\n"
             "120,1,0,0,0,0,0\n");
  TelemetryCsvReader reader(dir);
  std::vector<std::int64_t> times;
  for (const auto& m : read_all(reader)) times.push_back(m.time_ns);
  // The merge compares file heads: 100 < 120, then 50 (late, still in file order), 120, 150.
  EXPECT_EQ(times, (std::vector<std::int64_t>{100, 50, 120, 150}));
}

TEST(TelemetryCsvReader, NanAndInfinityAreReadAsValues) {
  const std::string dir = fresh_dir("nan");
  write_file(dir + "/cmd_drive.csv",
             "%time,field.mode,field.drivers0,field.drivers1\n"
             "1,0,nan,-inf\n");
  TelemetryCsvReader reader(dir);
  const auto m = reader.next();
  ASSERT_TRUE(m);
  const Drive& d = std::get<Drive>(m->message);
  EXPECT_TRUE(std::isnan(d.drivers[0]));
  EXPECT_TRUE(std::isinf(d.drivers[1]) && d.drivers[1] < 0);
}

TEST(TelemetryCsvReader, AMissingColumnNamesTheFileAndHeaderLine) {
  const std::string dir = fresh_dir("missing_column");
  write_file(dir + "/cmd_drive.csv", "%time,field.mode,field.drivers0\n1,0,1\n");
  const std::string error = input_error([&] { TelemetryCsvReader reader(dir); });
  EXPECT_NE(error.find("cmd_drive.csv:1"), std::string::npos) << error;
  EXPECT_NE(error.find("field.drivers1"), std::string::npos) << error;
}

TEST(TelemetryCsvReader, AMalformedNumberNamesTheFileLineAndColumn) {
  const std::string dir = fresh_dir("malformed");
  write_file(dir + "/cmd_drive.csv",
             "%time,field.mode,field.drivers0,field.drivers1\n"
             "1,0,1,1\n"
             "2,0,1.5x,1\n");
  // The reader looks one row ahead per file: the error comes while reading, whichever call.
  const std::string error = input_error([&] {
    TelemetryCsvReader reader(dir);
    read_all(reader);
  });
  EXPECT_NE(error.find("cmd_drive.csv:3"), std::string::npos) << error;
  EXPECT_NE(error.find("field.drivers0"), std::string::npos) << error;
  EXPECT_NE(error.find("1.5x"), std::string::npos) << error;
}

TEST(TelemetryCsvReader, AShortRowAndABadTimeAreErrors) {
  const std::string dir = fresh_dir("short_row");
  write_file(dir + "/cmd_drive.csv",
             "%time,field.mode,field.drivers0,field.drivers1\n"
             "1,0,1\n");
  EXPECT_NE(input_error([&] { TelemetryCsvReader reader(dir); }).find("cmd_drive.csv:2"),
            std::string::npos);
  write_file(dir + "/cmd_drive.csv",
             "%time,field.mode,field.drivers0,field.drivers1\n"
             "1.5,0,1,1\n");
  EXPECT_NE(input_error([&] { TelemetryCsvReader reader(dir); }).find("%time '1.5'"),
            std::string::npos);
  write_file(dir + "/cmd_drive.csv",
             "%time,field.mode,field.drivers0,field.drivers1\n"
             "1,300,1,1\n");  // mode is an int8
  EXPECT_NE(input_error([&] { TelemetryCsvReader reader(dir); }).find("field.mode"),
            std::string::npos);
}

TEST(TelemetryCsvReader, SkipsUnknownTopicsWithANoteAndReadsOnlyTheTopicsAsked) {
  const std::string dir = fresh_dir("unknown");
  write_file(dir + "/my_sensor.csv", "%time,field.value\n1,2\n");
  TelemetryRecorder recorder(dir);
  recorder.record({topics::kCmdDrive, 10, drive(1, 1)});
  recorder.record({topics::kCmdVel, 10, Twist{}});
  recorder.close();
  TelemetryCsvReader all(dir);
  ASSERT_EQ(all.notes().size(), 1u);
  EXPECT_NE(all.notes()[0].find("my_sensor.csv"), std::string::npos);
  EXPECT_EQ(read_all(all).size(), 2u);

  TelemetryCsvReader some(dir, {topics::kCmdVel});
  EXPECT_EQ(some.topics(), std::vector<std::string>{topics::kCmdVel});
  EXPECT_EQ(read_all(some).size(), 1u);
}

TEST(TelemetryCsvReader, IgnoresColumnsTheMessageDoesNotHaveInAnyOrder) {
  const std::string dir = fresh_dir("extra_columns");
  write_file(dir + "/cmd_drive.csv",
             "%time,field.drivers1,field.extra,field.mode,field.drivers0\n"
             "7,2.5,99,1,-1.5\n");
  TelemetryCsvReader reader(dir);
  const auto m = reader.next();
  ASSERT_TRUE(m);
  const Drive& d = std::get<Drive>(m->message);
  EXPECT_EQ(m->time_ns, 7);
  EXPECT_EQ(d.mode, 1);
  EXPECT_EQ(d.drivers[0], -1.5f);
  EXPECT_EQ(d.drivers[1], 2.5f);
}

TEST(TelemetryCsvReader, ANonDirectoryIsAnInputError) {
  EXPECT_NE(input_error([] { TelemetryCsvReader reader("/nonexistent/run"); }).find("/nonexistent"),
            std::string::npos);
}

}  // namespace faultbench::robots
