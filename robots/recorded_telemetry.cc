#include "robots/recorded_telemetry.h"

#include <filesystem>

#include "base/error.h"
#include "robots/telemetry_csv.h"
#include "robots/telemetry_csv_reader.h"

namespace faultbench::robots {

RecordedTelemetry::RecordedTelemetry(const std::string& path, const std::set<std::string>& topics,
                                     const TopicRemap& remap)
    : remap_(remap) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    csv_ = std::make_unique<TelemetryCsvReader>(path, topics, remap);
  } else if (std::filesystem::is_regular_file(path, ec) && is_ros1_bag(path)) {
    bag_ = std::make_unique<TelemetryBagReader>(path, topics, remap);
  } else if (std::filesystem::exists(path, ec)) {
    throw base::InputError(path +
                           ": neither a directory of topic CSVs nor a ROS 1 bag (format 2.0)");
  } else {
    throw base::InputError(path + ": no such file or directory");
  }
}

RecordedTelemetry::~RecordedTelemetry() = default;

std::optional<TopicMessage> RecordedTelemetry::next() { return csv_ ? csv_->next() : bag_->next(); }

std::vector<std::string> RecordedTelemetry::topics() const {
  return csv_ ? csv_->topics() : bag_->topics();
}

const std::vector<std::string>& RecordedTelemetry::notes() const {
  return csv_ ? csv_->notes() : bag_->notes();
}

std::string RecordedTelemetry::recorded_name(const std::string& topic) const {
  const auto it = remap_.find(topic);
  const std::string recorded = it == remap_.end() ? topic : it->second;
  return csv_ ? topic_csv_filename(recorded) : "/" + recorded;
}

}  // namespace faultbench::robots
