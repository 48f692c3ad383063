#pragma once
// Telemetry as JSON lines, for a diagnoser that runs outside the bench: one object per message,
//   {"topic": "odometry/filtered", "time_ns": 12340000000, "stamp": 12.34,
//    "fields": {"header.seq": 617, "header.stamp": 12340000000, "pose.pose.position.x": 0.8,
//               ...}}
// its fields named as the topic's CSV columns are (rostopic echo -p's names without "field.":
// arrays flattened as ranges0, ranges1, ...), each cell as the CSV has it: one that reads as a
// number as a JSON number (a text field holding "27.5" too, as pandas reads the CSV), the ones
// JSON has no number for as the strings "nan", "inf" and "-inf", other text as strings, absent
// cells as null.

#include <string>

#include "robots/messages.h"

namespace faultbench::robots {

// One message as one line of JSON, without the newline.
std::string message_json_line(const TopicMessage& msg);

}  // namespace faultbench::robots
