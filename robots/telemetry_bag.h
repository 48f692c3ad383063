#pragma once
// A run's telemetry as a ROS 1 bag (format 2.0, written and read with Debian's rosbag_storage),
// which rosbag, rqt_bag, PlotJuggler, Foxglove Studio and RViz open as a robot's own: every topic
// of the run's CSVs under its ROS name (imu/data as /imu/data), with the message types and MD5
// sums of robots/ros1_types.h, the diagnosers' DiagnosticArrays on /diagnostics beside the
// robot's, and what a replay needs besides (docs/telemetry.md):
//   /tf           odom -> base_link from each odometry/filtered (the EKF's pose), map -> odom
//                 from each amcl_pose and the latest EKF pose, and base_link -> each wheel link
//                 at each joint state (robot_state_publisher's part);
//   /tf_static    the URDF's fixed joints, once;
//   /joint_states the four wheels at each feedback: a wheel's position and velocity are its
//                 side's measured travel and velocity (the Jackal has one encoder per side);
//   /clock        the simulated time every 10 ms, as a simulator publishes it.
// A message's bag time is its %time, but ROS has no time 0 (ros::TIME_MIN is 1 ns): what the
// CSVs hold at %time 0 the bag holds at 1 ns. Stamps in the messages are the CSVs'.

#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "robots/messages.h"
#include "robots/robot_model.h"

namespace faultbench::robots {

// The bag topics a writer adds to the telemetry's.
inline constexpr const char* kBagTf = "/tf";
inline constexpr const char* kBagTfStatic = "/tf_static";
inline constexpr const char* kBagJointStates = "/joint_states";
inline constexpr const char* kBagClock = "/clock";
inline constexpr std::int64_t kBagClockPeriodNs = 10'000'000;

// Writes a run's messages, in the order they come, to a bag.
class TelemetryBagWriter {
 public:
  // Creates (truncates) path and writes /tf_static; throws base::InputError when it cannot.
  TelemetryBagWriter(const std::string& path, const RobotModel& robot);
  ~TelemetryBagWriter();
  TelemetryBagWriter(const TelemetryBagWriter&) = delete;
  TelemetryBagWriter& operator=(const TelemetryBagWriter&) = delete;

  void record(const TopicMessage& msg);
  // Writes the index and closes; throws base::InputError on a write error.
  void close();
  // Messages written per bag topic ("/imu/data", "/tf", ...).
  const std::map<std::string, std::uint64_t>& message_counts() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Which recorded topic a telemetry topic is read from: ROS remapping `from:=to` (the bench's
// odometry/filtered read from a robot's /odom is {"odometry/filtered", "odom"}), names without
// the leading slash.
using TopicRemap = std::map<std::string, std::string>;

// Parses "--remap FROM:=TO" values; FROM must be a topic faultbench reads. Throws
// base::InputError naming the value.
TopicRemap parse_topic_remaps(const std::vector<std::string>& values);

// Streams the telemetry messages of a bag in time order; equal times in the order of
// known_topics(), as robots/telemetry_csv_reader.h gives them, so that a run's bag replays as its
// CSV directory does.
class TelemetryBagReader {
 public:
  // Opens the bag and checks each telemetry topic's type against faultbench's (name and MD5 sum):
  // a topic of another type is an error naming it. `topics` (empty: all) limits what next()
  // gives. Topics faultbench does not read are listed in notes(). Throws base::InputError naming
  // the file when it is no readable bag.
  explicit TelemetryBagReader(const std::string& path, const std::set<std::string>& topics = {},
                              const TopicRemap& remap = {});
  ~TelemetryBagReader();
  TelemetryBagReader(const TelemetryBagReader&) = delete;
  TelemetryBagReader& operator=(const TelemetryBagReader&) = delete;

  // The next message under its telemetry topic name, or nullopt at the end. Throws
  // base::InputError naming the bag, the topic and the time of a message that cannot be read.
  std::optional<TopicMessage> next();
  // The telemetry topics the bag holds (faultbench's names, after remapping).
  std::vector<std::string> topics() const;
  const std::vector<std::string>& notes() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// True when a file starts as a ROS 1 bag of format 2.0 ("#ROSBAG V2.0").
bool is_ros1_bag(const std::string& path);

// rosbag_storage trusts a bag's index and record lengths: a corrupt bag can crash it or make it
// loop. Before a TelemetryBagReader reads a bag in this process, a child process reads every
// message of it; its crash, its error or its running past `deadline` becomes a
// base::InputError naming the file ("a corrupt bag: reading it crashed rosbag_storage (signal
// 11)"). Not to be called while other threads of this process open bags (it forks).
void check_bag_in_child_process(const std::string& path, std::chrono::milliseconds deadline);
// 10 s and a second for each 10 MB of the file.
std::chrono::milliseconds bag_check_deadline(const std::string& path);

}  // namespace faultbench::robots
