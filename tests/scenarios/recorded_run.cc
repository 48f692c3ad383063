#include "recorded_run.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "base/file_bytes.h"
#include "base/sim_time.h"
#include "robots/telemetry_csv_reader.h"
#include "robots/topics.h"

namespace faultbench::scenarios {

namespace {

std::optional<double> optional_seconds(const nlohmann::json& j, const char* key) {
  if (!j.contains(key) || j[key].is_null()) return std::nullopt;
  return j[key].get<double>();
}

RunSummary summary_of(const nlohmann::json& j) {
  RunSummary s;
  s.scenario = j["scenario"]["name"].get<std::string>();
  s.seed = j["seed"].get<std::uint64_t>();
  s.simulated_seconds = j["duration_s"].get<double>();
  const nlohmann::json& summary = j["summary"];
  s.laps = summary["laps"].get<int>();
  s.goals_aborted = summary["goals_aborted"].get<int>();
  for (const nlohmann::json& a : summary["arrivals"]) {
    s.arrivals.push_back(
        {a["waypoint"].get<std::string>(), a["lap"].get<int>(), a["time_s"].get<double>()});
  }
  s.localisation_error_mean = summary["localisation_error_mean_m"].get<double>();
  s.localisation_error_max = summary["localisation_error_max_m"].get<double>();
  s.localisation_error_mean_before_fault =
      summary["localisation_error_mean_before_fault_m"].get<double>();
  s.localisation_error_mean_after_fault =
      summary["localisation_error_mean_after_fault_m"].get<double>();
  for (const nlohmann::json& f : j["faults"]) {
    FaultRecord r;
    r.type = f["type"].get<std::string>();
    r.label = f["label"].get<std::string>();
    r.onset = optional_seconds(f, "onset_s");
    r.injected = optional_seconds(f, "injected_s");
    r.end = optional_seconds(f, "end_s");
    s.faults.push_back(r);
  }
  return s;
}

}  // namespace

double RecordedRun::onset() const {
  if (summary.faults.empty() || !summary.faults[0].onset) {
    ADD_FAILURE() << "the fault never started";
    return 1e9;
  }
  return *summary.faults[0].onset;
}

RecordedRun read_recorded(const std::string& name) {
  const std::string dir = std::string(FAULTBENCH_MISSIONS_DIR) + "/" + name;
  RecordedRun run;
  run.summary = summary_of(nlohmann::json::parse(base::read_file_bytes(dir + "/run.json")));
  run.summary.output_dir = dir;
  namespace topics = robots::topics;
  robots::TelemetryCsvReader reader(dir);
  while (std::optional<robots::TopicMessage> m = reader.next()) {
    const double t = base::seconds(m->time_ns);
    if (m->topic == topics::kFeedback) {
      run.feedback.push_back({t, std::get<robots::Feedback>(m->message)});
    } else if (m->topic == topics::kCmdDrive) {
      run.cmd_drive.push_back({t, std::get<robots::Drive>(m->message)});
    } else if (m->topic == topics::kWheelOdom) {
      run.wheel_odom.push_back({t, std::get<robots::Odometry>(m->message)});
    } else if (m->topic == topics::kOdometryFiltered) {
      run.filtered.push_back({t, std::get<robots::Odometry>(m->message)});
    } else if (m->topic == topics::kGroundTruth) {
      run.ground_truth.push_back({t, std::get<robots::Odometry>(m->message)});
    } else if (m->topic == topics::kMoveBaseStatus) {
      run.status.push_back({t, std::get<robots::GoalStatusArray>(m->message)});
    } else if (m->topic == topics::kImu) {
      run.imu_times.push_back(t);
      run.imu.push_back({t, std::get<robots::Imu>(m->message)});
    } else if (m->topic == topics::kScan) {
      run.scan_times.push_back(t);
    }
  }
  for (sim::TruthState& s : read_truth_csv(dir + "/truth.csv")) {
    const double t = base::seconds(s.time_ns);
    run.truth.push_back({t, std::move(s)});
  }
  return run;
}

}  // namespace faultbench::scenarios
