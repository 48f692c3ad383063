#pragma once
// The ROS 1 type of each message faultbench writes to a bag or reads from one: its name, its MD5
// sum and its full definition, as a bag's connection records carry them and as every ROS 1 tool
// checks them.
//
// The types of Debian's message packages are theirs, read from their generated headers
// (robots/internal/debian_ros1_definitions.h). jackal_msgs and move_base_msgs are not packaged
// by Debian: their fields are written here as jackal_msgs 0.8 (ROS Noetic) and move_base_msgs
// 1.17 (navigation, generated from MoveBase.action) define them, and their MD5 sums and full
// definitions are computed from those fields as genmsg computes them (genmsg.gentools:
// compute_md5_text, compute_full_text). tests/robots/ros1_types_test.cc checks that the same
// computation gives every Debian type's own sum and definition, and jackal_msgs' published sums.

#include <string>
#include <string_view>
#include <vector>

#include "robots/messages.h"

namespace faultbench::robots {

struct Ros1Type {
  std::string datatype;    // "sensor_msgs/Imu"
  std::string md5sum;      // 32 lower-case hex digits
  std::string definition;  // the full text: the type's own, then each dependency's
};

// The type of message M (robots/messages.h, a telemetry message or one of the bag's own).
template <class M>
const Ros1Type& ros1_type();

// The type of the message a variant holds.
const Ros1Type& ros1_type_of(const AnyMessage& message);

// For the checks: the MD5 sum and the full definition that genmsg computes for a type known
// here (any of Debian's above or of jackal_msgs and move_base_msgs), from its own text and
// those of its dependencies. Throws base::InputError for a type it does not know.
std::string genmsg_md5sum(std::string_view datatype);
std::string genmsg_full_definition(std::string_view datatype);

// Every type name known here.
std::vector<std::string> known_ros1_datatypes();

}  // namespace faultbench::robots
