#pragma once
// Reading recorded telemetry back: the inverse of robots/telemetry_csv.h. A run directory holds
// one rosbag-export CSV per topic; the reader streams every known topic's rows as TopicMessage
// values merged in %time order, one row per file in memory at a time.
//
// Order: each file's rows are delivered in file order. The merge takes the file whose next row
// has the smallest %time; equal times go in the order of known_topics() (a fixed order, since
// the files cannot say which message was published first). A file whose stamps go backwards is
// still delivered in file order, so a consumer sees time go back: out-of-order stamps are data.

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <unordered_map>
#include <vector>

#include "robots/messages.h"

namespace faultbench::robots {

// The topics the reader knows, with an empty message of each one's type.
struct KnownTopic {
  std::string topic;
  AnyMessage prototype;
};
const std::vector<KnownTopic>& known_topics();

// The message type of a known topic, or nullopt.
std::optional<AnyMessage> topic_prototype(const std::string& topic);

// Parses one CSV row of a topic's file; `columns` is the file's header. Throws base::InputError
// naming `where` (file:line) for a missing column, a short row or a malformed value. A padded
// row (robots/telemetry_csv.h) gives a message with the arrays its cells fill.
class TopicCsvParser {
 public:
  TopicCsvParser(const AnyMessage& prototype, const std::vector<std::string>& columns,
                 const std::string& file);
  // The message of one row; `line` is its 1-based line number.
  TopicMessage parse(const std::string& topic, const std::string& row, std::size_t line) const;

 private:
  struct Shape {
    AnyMessage prototype;
    std::vector<std::size_t> plan;
  };
  // The prototype and plan of a padded row, by the arrays its cells fill (kept per shape).
  const Shape& row_shape(const std::vector<std::string>& cells, const std::vector<bool>& quoted,
                         const std::string& where) const;

  AnyMessage prototype_;              // sized as the header says (arrays, message arrays)
  std::vector<std::size_t> plan_;     // the column of each scalar field, in visitor order
  std::vector<std::string> columns_;  // the header's names
  std::unordered_map<std::string, std::size_t> index_;  // column name -> position
  mutable std::map<std::string, Shape> shapes_;
  std::string file_;
};

// Streams the messages of a run directory in time order.
class TelemetryCsvReader {
 public:
  // Opens every *.csv of `directory` whose name is a known topic's (an empty `topics` reads all
  // known topics, otherwise only those). Other CSV files are skipped and listed in notes().
  // `remap` reads a topic from another topic's file (odometry/filtered from odom.csv for
  // {"odometry/filtered", "odom"}). Throws base::InputError when the directory cannot be read or
  // a header is unusable.
  explicit TelemetryCsvReader(const std::string& directory,
                              const std::set<std::string>& topics = {},
                              const std::map<std::string, std::string>& remap = {});
  ~TelemetryCsvReader();
  TelemetryCsvReader(const TelemetryCsvReader&) = delete;
  TelemetryCsvReader& operator=(const TelemetryCsvReader&) = delete;

  // The next message, or nullopt at the end of every file. Throws base::InputError naming the
  // file and line of a malformed row.
  std::optional<TopicMessage> next();
  // The topics being read, in tie-break order.
  std::vector<std::string> topics() const;
  // Files skipped, one line each ("scan-extra.csv: unknown topic, skipped").
  const std::vector<std::string>& notes() const { return notes_; }

 private:
  struct TopicFile;
  std::vector<std::unique_ptr<TopicFile>> files_;
  std::vector<std::string> notes_;
};

// Splits one CSV line into cells (RFC 4180 quotes). Throws base::InputError naming `where` for
// an unterminated quote. `was_quoted`, when given, says per cell whether it had quotes (`""` is
// an empty string, an empty cell nothing).
std::vector<std::string> split_csv_line(const std::string& line, const std::string& where,
                                        std::vector<bool>* was_quoted = nullptr);

}  // namespace faultbench::robots
