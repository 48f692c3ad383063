#pragma once
// Telemetry as rosbag-export CSV: one file per topic, laid out as `rostopic echo -p` writes it
// (first column %time in ns, then field.<path> columns; arrays flattened as name0, name1...).
//
// Messages whose arrays of messages change length on one topic (DiagnosticArray: the robot's and
// the diagnoser's arrays share `diagnostics`; GoalStatusArray: move_base's goals come and go)
// are written as padded rows: the header has the columns of the longest array seen at each
// index, a message's absent elements are empty cells, and its present empty strings are written
// `""` so that the reader tells the two apart (docs/telemetry.md).

#include <cstdint>
#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "robots/messages.h"

namespace faultbench::robots {

// The CSV file name of a topic: "odometry/filtered" -> "odometry-filtered.csv".
std::string topic_csv_filename(std::string_view topic);

// The header row for a message (without the trailing newline).
std::string csv_header(const AnyMessage& msg);
// One CSV row for a message received at time_ns (without the trailing newline).
std::string csv_row(std::int64_t time_ns, const AnyMessage& msg);

// True for the message types written as padded rows.
bool has_variable_shape(const AnyMessage& msg);

// Streams one topic to its CSV file; the header comes from the first message. A topic of a
// variable-shape type is held in memory and written, padded, at close (its messages are small:
// a few hundred bytes, at most 10 Hz).
class TopicCsvWriter {
 public:
  // Opens (truncates) path; throws base::InputError when it cannot.
  explicit TopicCsvWriter(const std::string& path);
  ~TopicCsvWriter();
  TopicCsvWriter(const TopicCsvWriter&) = delete;
  TopicCsvWriter& operator=(const TopicCsvWriter&) = delete;

  void write(std::int64_t time_ns, const AnyMessage& msg);
  // Flushes and closes; throws base::InputError on a write error.
  void close();
  std::uint64_t rows() const { return rows_; }

 private:
  void flush();
  void write_held();

  std::string path_;
  std::FILE* file_ = nullptr;
  std::string buffer_;
  std::size_t columns_ = 0;
  std::uint64_t rows_ = 0;
  std::vector<TopicMessage> held_;  // variable-shape messages, written at close
};

// Records every message it is given into a directory, one CSV per topic, streamed to disk.
class TelemetryRecorder {
 public:
  explicit TelemetryRecorder(std::string directory) : directory_(std::move(directory)) {}
  void record(const TopicMessage& msg);
  // Closes every file; throws base::InputError on a write error.
  void close();
  // Rows written per topic.
  std::map<std::string, std::uint64_t> row_counts() const;

 private:
  std::string directory_;
  std::map<std::string, std::unique_ptr<TopicCsvWriter>> writers_;
};

}  // namespace faultbench::robots
