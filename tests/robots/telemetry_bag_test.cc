// Bags written with robots/telemetry_bag.h and read back: the telemetry as it was, the frames
// and joints derived from it, and clear errors for what cannot be read.

#include "robots/telemetry_bag.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <iterator>
#include <map>
#include <random>

#include "base/error.h"
#include "robots/recorded_telemetry.h"
#include "robots/topics.h"
#include "tests/robots/message_flatten.h"
#include "tests/scratch.h"

namespace faultbench::robots {

namespace {

RobotModel jackal() {
  return RobotModel::from_urdf_file(std::string(FAULTBENCH_SOURCE_DIR) + "/robots/jackal.urdf");
}

std::vector<TopicMessage> telemetry() {
  std::vector<TopicMessage> out;
  Status status;
  status.header.frame_id = "base_link";
  status.mcu_uptime_ns = 12;
  status.measured_battery = 27.5f;
  out.push_back({topics::kStatus, 0, status});
  Odometry odom;
  odom.header = {0, 20'000'000, "odom"};
  odom.child_frame_id = "base_link";
  odom.pose.pose.position = {1.0, 2.0, 0.0};
  odom.pose.pose.orientation = {0.0, 0.0, std::sin(0.25), std::cos(0.25)};  // yaw 0.5 rad
  out.push_back({topics::kOdometryFiltered, 20'000'000, odom});
  Feedback feedback;
  feedback.header.stamp_ns = 20'000'000;
  feedback.drivers[0].measured_travel = 1.5f;
  feedback.drivers[1].measured_travel = -0.5f;
  out.push_back({topics::kFeedback, 20'000'000, feedback});
  PoseWithCovarianceStamped amcl;
  amcl.header = {0, 30'000'000, "map"};
  amcl.pose.pose.position = {1.5, 2.0, 0.0};
  amcl.pose.pose.orientation = odom.pose.pose.orientation;
  out.push_back({topics::kAmclPose, 30'000'000, amcl});
  return out;
}

std::string write_bag(const std::string& name) {
  const std::string path = test_scratch::scratch_path(name);
  TelemetryBagWriter writer(path, jackal());
  for (const TopicMessage& m : telemetry()) writer.record(m);
  writer.close();
  EXPECT_EQ(writer.message_counts().at("/clock"), 4u);  // 0, 10, 20 and 30 ms
  EXPECT_EQ(writer.message_counts().at(kBagTfStatic), 1u);
  EXPECT_EQ(writer.message_counts().at(kBagJointStates), 1u);
  // odom -> base_link, the wheels, map -> odom.
  EXPECT_EQ(writer.message_counts().at(kBagTf), 3u);
  return path;
}

}  // namespace

TEST(TelemetryBag, TheTelemetryReadsBackAsItWasWritten) {
  const std::string path = write_bag("back.bag");
  EXPECT_TRUE(is_ros1_bag(path));
  TelemetryBagReader reader(path);
  EXPECT_EQ(reader.topics(),
            (std::vector<std::string>{"amcl_pose", "feedback", "odometry/filtered", "status"}));
  ASSERT_EQ(reader.notes().size(), 1u);
  EXPECT_NE(reader.notes()[0].find("/tf"), std::string::npos) << reader.notes()[0];
  std::vector<TopicMessage> expected = telemetry();
  expected[0].time_ns = 1;  // ROS has no time 0
  for (const TopicMessage& e : expected) {
    const std::optional<TopicMessage> m = reader.next();
    ASSERT_TRUE(m);
    EXPECT_EQ(m->topic, e.topic);
    EXPECT_EQ(m->time_ns, e.time_ns);
    EXPECT_EQ(flatten(m->message), flatten(e.message)) << e.topic;
  }
  EXPECT_FALSE(reader.next());
}

TEST(TelemetryBag, ARemappedTopicIsReadUnderItsTelemetryName) {
  // A robot that logs its EKF's output as /odom.
  const std::string path = test_scratch::scratch_path("odom.bag");
  {
    TelemetryBagWriter writer(path, jackal());
    TopicMessage odom = telemetry()[1];
    odom.topic = "odom";
    writer.record(odom);
    writer.close();
  }
  const TopicRemap remap = parse_topic_remaps({"/odometry/filtered:=/odom"});
  EXPECT_EQ(remap.at("odometry/filtered"), "odom");
  RecordedTelemetry reader(path, {}, remap);
  EXPECT_TRUE(reader.is_bag());
  EXPECT_EQ(reader.topics(), std::vector<std::string>{"odometry/filtered"});
  EXPECT_EQ(reader.recorded_name("odometry/filtered"), "/odom");
  EXPECT_EQ(reader.recorded_name("imu/data"), "/imu/data");
  const auto m = reader.next();
  ASSERT_TRUE(m);
  EXPECT_EQ(m->topic, "odometry/filtered");
  EXPECT_EQ(std::get<Odometry>(m->message).pose.pose.position.x, 1.0);
  // Without the remap the bag holds nothing faultbench reads.
  EXPECT_TRUE(RecordedTelemetry(path).topics().empty());
}

TEST(TelemetryBag, ATopicOfAnotherTypeIsAnErrorNamingBothTypes) {
  const std::string path = write_bag("types.bag");
  try {
    TelemetryBagReader reader(path, {}, parse_topic_remaps({"amcl_pose:=status"}));
    FAIL() << "a jackal_msgs/Status was taken for a pose";
  } catch (const base::InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              path +
                  ": /status is jackal_msgs/Status (md5sum c851ebcf9a6e20b196bc7894e285b4f6); "
                  "faultbench reads amcl_pose as geometry_msgs/PoseWithCovarianceStamped "
                  "(md5sum 953b798c0f514ff060a53a3498ce6246)");
  }
}

TEST(TelemetryBag, BadRemapsAndFilesAreRefusedByName) {
  EXPECT_THROW(parse_topic_remaps({"/odometry/filtered"}), base::InputError);
  EXPECT_THROW(parse_topic_remaps({"/wheel_odom:=/odom"}), base::InputError);
  EXPECT_THROW(parse_topic_remaps({"scan:=a", "/scan:=b"}), base::InputError);
  const std::string text = test_scratch::scratch_path("not.bag");
  std::ofstream(text) << "#ROSBAG V2.0\nnot really\n";
  EXPECT_TRUE(is_ros1_bag(text));
  EXPECT_THROW(TelemetryBagReader{text}, base::InputError);
  const std::string other = test_scratch::scratch_path("other.txt");
  std::ofstream(other) << "hello\n";
  try {
    RecordedTelemetry{other};
    FAIL();
  } catch (const base::InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              other + ": neither a directory of topic CSVs nor a ROS 1 bag (format 2.0)");
  }
}

// rosbag_storage trusts a bag's index: corrupt bytes can crash it (three of 80 randomly
// corrupted run bags did, in readHeaderFromBuffer). Reading one is an error or a success, never
// a crash of this process: the bag is read in a child process first.
TEST(TelemetryBag, ACorruptBagIsAnErrorNeverACrash) {
  const std::string clean = test_scratch::scratch_path("clean.bag");
  {
    TelemetryBagWriter writer(clean, jackal());
    for (int second = 0; second < 20; ++second) {
      for (TopicMessage m : telemetry()) {
        m.time_ns += second * 1'000'000'000LL;
        writer.record(m);
      }
    }
    writer.close();
  }
  std::string bytes;
  {
    std::ifstream in(clean, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  ASSERT_GT(bytes.size(), 10'000u);
  std::mt19937 rng(3);
  std::map<std::string, int> outcomes;
  for (int trial = 0; trial < 20; ++trial) {
    std::string corrupt = bytes;
    for (int flips = 1 + static_cast<int>(rng() % 8); flips > 0; --flips)
      corrupt[13 + rng() % (corrupt.size() - 13)] = static_cast<char>(rng() % 256);
    const std::string path = test_scratch::scratch_path("corrupt.bag");
    std::ofstream(path, std::ios::binary) << corrupt;
    try {
      TelemetryBagReader reader(path);
      while (reader.next()) {
      }
      ++outcomes["read"];
    } catch (const base::InputError& e) {
      const std::string what = e.what();
      EXPECT_EQ(what.rfind(path + ": ", 0), 0u) << what;
      ++outcomes[what.find("crashed rosbag_storage") != std::string::npos ? "crash caught"
                                                                          : "error"];
    }
  }
  // Seeded: these 20 corruptions make each outcome at least once (3 crashes caught and 8 errors
  // in the Release build; 2 and 9 under AddressSanitizer, which stops one fault sooner).
  for (const auto& [outcome, count] : outcomes) std::cout << outcome << ": " << count << '\n';
  EXPECT_GT(outcomes["crash caught"], 0);
  EXPECT_GT(outcomes["error"], 0);
  EXPECT_GT(outcomes["read"], 0);
}

}  // namespace faultbench::robots
