#pragma once
// A run as the diagnosis tier sees it: its ground-truth fault schedule (from the runner live, or
// from a recorded run's run.json) and its messages replayed from the recorded CSVs or bag
// (robots/recorded_telemetry.h).

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "robots/messages.h"
#include "robots/telemetry_bag.h"

namespace faultbench::diagnosis {

// One injected fault as the ground truth gives it.
struct GroundTruthFault {
  std::string type;                           // lidar_loss, ... (docs/scenarios.md)
  std::string label;                          // AbNormalFlatyre, ...
  std::optional<std::int64_t> onset_ns;       // absent: the run ended first
  std::optional<std::int64_t> end_ns;         // absent: lasts to the end of the run
  std::optional<std::int64_t> on_ns, off_ns;  // intermittent: on for on_ns, off for off_ns
  // The components a correct isolation may name (the Jackal ontology's local names); empty in
  // a run.json of a faultbench that did not record them.
  std::vector<std::string> components;

  // Whether the fault acts at t (ns): from onset, before its end, in an `on` phase; the same
  // rule the simulator applies (sim::ScheduledFault::active).
  bool active(std::int64_t t_ns) const;
};

struct RunGroundTruth {
  std::string scenario;
  std::uint64_t seed = 0;
  std::int64_t duration_ns = 0;  // the mission's simulated duration
  std::vector<GroundTruthFault> faults;
};

// The label of a data row at t: the label of the first fault of the schedule active at t, else
// diagnosis::kNormal. Off phases of an intermittent fault are Normal: the fault is not acting.
std::string label_at(const RunGroundTruth& truth, std::int64_t t_ns);

// Reads run.json of a recorded run directory. Throws base::InputError naming the file and the
// key when it is missing or of the wrong type.
RunGroundTruth read_ground_truth(const std::string& run_directory);

// Where a recording's run.json would be: in a run directory, or beside a bag named run.bag (a
// faultbench run's); empty for any other bag (a real robot's has no ground truth).
std::string ground_truth_directory(const std::string& recording);

// The recording's run.json read, or nullopt where it has none (ground_truth_directory).
std::optional<RunGroundTruth> recorded_ground_truth(const std::string& recording);

// What a recorded run (a CSV directory or a bag) holds, read from its file names and headers or
// its bag's connections alone.
struct RecordedRunContents {
  std::set<std::string> topics;    // the known topics it holds
  std::vector<std::string> notes;  // what was skipped, one line each (the reader's notes)
  // How the recording names each known topic, held or not: its CSV file or its bag topic.
  std::map<std::string, std::string> recorded_names;
};

// Throws base::InputError when the recording cannot be read or a header or type is unusable.
RecordedRunContents inspect_recorded_run(const std::string& recording,
                                         const robots::TopicRemap& remap = {});

// The stamps of the messages replayed.
struct ReplayedSpan {
  std::size_t messages = 0;
  std::int64_t first_ns = 0;  // the first message's stamp (0 when there was none)
  std::int64_t last_ns = 0;   // the latest stamp
  // Messages left out as stamped too far after all before them (scenarios::kMaxClockJumpNs),
  // and the first such stamp.
  std::size_t skipped = 0;
  std::int64_t first_skipped_ns = 0;
};

// Replays the recorded messages of `topics` (every known topic when empty) in the reader's time
// order (robots/telemetry_csv_reader.h). Throws base::InputError on malformed files.
ReplayedSpan replay_recorded_run(const std::string& recording, const std::set<std::string>& topics,
                                 const std::function<void(const robots::TopicMessage&)>& handler,
                                 const robots::TopicRemap& remap = {});

}  // namespace faultbench::diagnosis
