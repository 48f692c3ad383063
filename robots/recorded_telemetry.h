#pragma once
// A recorded run's telemetry, from a directory of topic CSVs (robots/telemetry_csv_reader.h) or
// a ROS 1 bag (robots/telemetry_bag.h) alike: the messages in time order under faultbench's
// topic names, whichever form a run or a real robot's log came in.

#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "robots/messages.h"
#include "robots/telemetry_bag.h"

namespace faultbench::robots {

class TelemetryCsvReader;

class RecordedTelemetry {
 public:
  // A directory is read as CSVs, a file as a bag. `topics` (empty: all) limits what next()
  // gives; `remap` reads a topic under another recorded name. Throws base::InputError naming
  // the path when it is neither, or cannot be read.
  explicit RecordedTelemetry(const std::string& path, const std::set<std::string>& topics = {},
                             const TopicRemap& remap = {});
  ~RecordedTelemetry();
  RecordedTelemetry(const RecordedTelemetry&) = delete;
  RecordedTelemetry& operator=(const RecordedTelemetry&) = delete;

  std::optional<TopicMessage> next();
  // The telemetry topics the recording holds.
  std::vector<std::string> topics() const;
  // What was skipped, one line each.
  const std::vector<std::string>& notes() const;
  bool is_bag() const { return bag_ != nullptr; }
  // How the recording names a topic: its CSV file (imu-data.csv) or its bag topic (/imu/data).
  std::string recorded_name(const std::string& topic) const;

 private:
  std::unique_ptr<TelemetryCsvReader> csv_;
  std::unique_ptr<TelemetryBagReader> bag_;
  TopicRemap remap_;
};

}  // namespace faultbench::robots
