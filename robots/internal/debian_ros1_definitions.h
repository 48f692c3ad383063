#pragma once
// The ROS 1 message types that Debian's message packages generate (libstd-msgs-dev,
// libgeometry-msgs-dev, libsensor-msgs-dev, libnav-msgs-dev, libactionlib-msgs-dev,
// libdiagnostic-msgs-dev, libtf2-msgs-dev, libros-rosgraph-msgs-dev), as their generated headers
// define them. Those headers need C++17 (std::allocator<void>::rebind), so the one source that
// includes them is built as C++17 and this header includes nothing of ROS.

#include <string>
#include <vector>

namespace faultbench::robots::internal {

struct DebianRos1Definition {
  std::string datatype;    // "sensor_msgs/Imu"
  std::string md5sum;      // ros::message_traits::MD5Sum
  std::string definition;  // ros::message_traits::Definition: the full text, dependencies after
};

// Every type faultbench takes from them.
std::vector<DebianRos1Definition> debian_ros1_definitions();

}  // namespace faultbench::robots::internal
