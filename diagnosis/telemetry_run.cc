#include "diagnosis/telemetry_run.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <system_error>

#include "base/error.h"
#include "base/sim_time.h"
#include "diagnosis/diagnosis_event.h"
#include "robots/recorded_telemetry.h"
#include "robots/telemetry_csv_reader.h"

namespace faultbench::diagnosis {

namespace {

// The value at key of a JSON object, or an InputError naming the file and the key path.
const nlohmann::json& required(const nlohmann::json& j, const std::string& key,
                               const std::string& file, const std::string& path) {
  if (!j.is_object() || !j.contains(key)) {
    throw base::InputError(file + ": missing key " + path + key);
  }
  return j.at(key);
}

template <class T>
T typed(const nlohmann::json& j, const std::string& file, const std::string& key_path) {
  try {
    return j.get<T>();
  } catch (const nlohmann::json::exception&) {
    throw base::InputError(file + ": key " + key_path + " has the wrong type");
  }
}

}  // namespace

bool GroundTruthFault::active(std::int64_t t_ns) const {
  if (!onset_ns || t_ns < *onset_ns) return false;
  if (end_ns && t_ns >= *end_ns) return false;
  if (on_ns && off_ns && *on_ns + *off_ns > 0)
    return (t_ns - *onset_ns) % (*on_ns + *off_ns) < *on_ns;
  return true;
}

std::string label_at(const RunGroundTruth& truth, std::int64_t t_ns) {
  for (const GroundTruthFault& f : truth.faults) {
    if (f.active(t_ns)) return f.label;
  }
  return kNormal;
}

RunGroundTruth read_ground_truth(const std::string& run_directory) {
  const std::string file = run_directory + "/run.json";
  std::ifstream in(file);
  if (!in) throw base::InputError(file + ": cannot open");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::parse_error& e) {
    throw base::InputError(file + ": not JSON: " + e.what());
  }
  RunGroundTruth out;
  const auto& scenario = required(j, "scenario", file, "");
  out.scenario =
      typed<std::string>(required(scenario, "name", file, "scenario."), file, "scenario.name");
  out.seed = typed<std::uint64_t>(required(j, "seed", file, ""), file, "seed");
  out.duration_ns =
      base::nanoseconds(typed<double>(required(j, "duration_s", file, ""), file, "duration_s"));
  const auto& faults = required(j, "faults", file, "");
  if (!faults.is_array()) throw base::InputError(file + ": key faults is not a list");
  for (std::size_t i = 0; i < faults.size(); ++i) {
    const std::string at = std::string("faults[").append(std::to_string(i)).append("].");
    const auto& f = faults[i];
    GroundTruthFault g;
    g.type = typed<std::string>(required(f, "type", file, at), file, at + "type");
    g.label = typed<std::string>(required(f, "label", file, at), file, at + "label");
    const auto& onset = required(f, "onset_ns", file, at);
    if (!onset.is_null()) g.onset_ns = typed<std::int64_t>(onset, file, at + "onset_ns");
    if (f.contains("end_s")) {
      g.end_ns = base::nanoseconds(typed<double>(f.at("end_s"), file, at + "end_s"));
    }
    if (f.contains("intermittent")) {
      const auto& p = f.at("intermittent");
      const std::string ip = at + "intermittent.";
      g.on_ns = base::nanoseconds(typed<double>(required(p, "on_s", file, ip), file, ip + "on_s"));
      g.off_ns =
          base::nanoseconds(typed<double>(required(p, "off_s", file, ip), file, ip + "off_s"));
    }
    if (f.contains("components")) {
      for (const auto& c : f.at("components"))
        g.components.push_back(typed<std::string>(c, file, at + "components"));
    }
    out.faults.push_back(g);
  }
  return out;
}

std::string ground_truth_directory(const std::string& recording) {
  const std::filesystem::path path(recording);
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) return recording;
  if (path.filename() != "run.bag") return "";
  return path.has_parent_path() ? path.parent_path().string() : ".";
}

std::optional<RunGroundTruth> recorded_ground_truth(const std::string& recording) {
  const std::string dir = ground_truth_directory(recording);
  std::error_code unreadable;  // a path the file system refuses (too long) has no run.json
  if (dir.empty() || !std::filesystem::exists(std::filesystem::path(dir) / "run.json", unreadable))
    return std::nullopt;
  return read_ground_truth(dir);
}

RecordedRunContents inspect_recorded_run(const std::string& recording,
                                         const robots::TopicRemap& remap) {
  const robots::RecordedTelemetry reader(recording, {}, remap);
  const std::vector<std::string> topics = reader.topics();
  RecordedRunContents out{{topics.begin(), topics.end()}, reader.notes(), {}};
  for (const robots::KnownTopic& k : robots::known_topics())
    out.recorded_names[k.topic] = reader.recorded_name(k.topic);
  return out;
}

ReplayedSpan replay_recorded_run(const std::string& recording, const std::set<std::string>& topics,
                                 const std::function<void(const robots::TopicMessage&)>& handler,
                                 const robots::TopicRemap& remap) {
  robots::RecordedTelemetry reader(recording, topics, remap);
  ReplayedSpan span;
  while (auto msg = reader.next()) {
    if (span.messages++ == 0) span.first_ns = span.last_ns = msg->time_ns;
    span.last_ns = std::max(span.last_ns, msg->time_ns);
    handler(*msg);
  }
  return span;
}

}  // namespace faultbench::diagnosis
