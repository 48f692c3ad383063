// One topic's rosbag-export CSV (a run's imu-data.csv, scan.csv ...) as `diagnose` reads a
// real robot's: the first line names the file (and so the topic), the next is the header, each
// line after it a row.

#include <sstream>

#include "robots/telemetry_csv.h"
#include "robots/telemetry_csv_reader.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace faultbench::robots;
  std::istringstream in(faultbench::fuzz::as_text(data, size));
  std::string file, line;
  if (!std::getline(in, file) || !std::getline(in, line)) return 0;
  for (const KnownTopic& topic : known_topics()) {
    if (topic_csv_filename(topic.topic) != file) continue;
    faultbench::fuzz::refused_or_done([&] {
      const TopicCsvParser parser(topic.prototype, split_csv_line(line, file + ":1"), file);
      for (std::size_t n = 2; std::getline(in, line); ++n) parser.parse(topic.topic, line, n);
    });
  }
  return 0;
}
