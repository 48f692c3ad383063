#pragma once
// Scoring a diagnoser against the ground truth of its runs: detection latency, isolation,
// false alarms, missed faults, the confusion of cases with diagnosed classes, and the time the
// diagnoser spends per tick. The rules (docs/diagnosis.md#scoring):
// - A diagnoser emits its events tick by tick; a tick is the set of events of one time.
// - A class *holds* over consecutive ticks that each carry it; a hold *persists* once it spans
//   at least PersistenceRule::min_ticks ticks and min_hold_s seconds.
// - A fault is detected when a hold of its class that starts at or after the onset (and not
//   after the fault's end) persists; the latency is onset to the hold's first tick. Holds are
//   cut at the onset, so a diagnosis made before it counts from the first tick after it.
// - A false alarm is an episode (maximal run of ticks with some non-Normal class) before the
//   onset, or anywhere in a fault-free run, in which some class persists: one per episode.

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "diagnosis/diagnosis_event.h"
#include "diagnosis/telemetry_run.h"

namespace faultbench::diagnosis {

// When a diagnosis counts: held on at least min_ticks consecutive ticks spanning at least
// min_hold_s seconds (first to last tick). Default: three ticks, which filters single-tick
// flickers at any tick rate.
struct PersistenceRule {
  int min_ticks = 3;
  double min_hold_s = 0.0;  // s
};

// What was injected in one run, from its fault schedule (run.json).
struct GroundTruth {
  std::string case_name;    // the scenario: flatyre_jackal, baseline_jackal, ...
  std::string fault_class;  // AbNormal<Label>; empty for a fault-free run
  // The components a correct isolation may name (the Jackal ontology's local names).
  std::vector<std::string> components;
  double onset_s = 0.0;         // s of simulated time
  std::optional<double> end_s;  // s; none: the fault lasts to the end of the run
  double run_start_s = 0.0;     // s: when nominal driving starts
  double run_end_s = 0.0;       // s: when the run ends

  bool faulty() const { return !fault_class.empty(); }
  // s of nominal driving: start to onset, or the whole run when fault-free.
  double nominal_s() const;
};

// The seven shipped scenarios, fault-free first, and the classes a run may be diagnosed as.
extern const std::vector<std::string> kCaseNames;
extern const std::vector<std::string> kDiagnosedClasses;  // Normal, the five AbNormal*, Other
inline constexpr const char* kOtherClass = "Other";

// The ground truth of a shipped case: its fault class and the components the Jackal ontology's
// fault mode affects (jackal:affects); odometry drift names the configured encoder side
// ("left" or "right"). Unknown cases are fault-free with an empty class.
GroundTruth case_ground_truth(std::string_view case_name, double onset_s,
                              std::optional<double> end_s, double run_start_s, double run_end_s,
                              std::string_view drift_side = "left");
// The ground truth of a recorded run (its run.json): the case of its scenario, its first fault's
// onset and end, the run from 0 s to its duration.
GroundTruth case_ground_truth(const RunGroundTruth& recorded);

// The score of one diagnoser on one run.
struct RunScore {
  std::string case_name;
  std::string diagnoser;
  bool faulty = false;
  bool detected = false;
  bool missed = false;               // faulty and not detected
  double latency_s = 0.0;            // onset to the first tick of the persistent hold (if detected)
  double confirmed_latency_s = 0.0;  // onset to the tick the hold became persistent
  bool isolated = false;             // detected, and the hold's first event names a right component
  std::string diagnosed_class = kNormal;  // the first persistent non-Normal class after onset
  std::string diagnosed_component;
  int false_alarms = 0;              // persistent episodes before onset / in a fault-free run
  int spurious_ticks = 0;            // ticks with a non-Normal class before onset / fault-free
  double nominal_s = 0.0;            // s of nominal driving the false alarms are counted over
  std::vector<double> tick_seconds;  // s the diagnoser spent on each tick
  double tick_seconds_mean = 0.0;
  double tick_seconds_p99 = 0.0;
};

// Scores one run. events: the diagnoser's per-tick output in time order (ties: the same tick).
RunScore score_run(const GroundTruth& truth, std::string_view diagnoser,
                   const std::vector<DiagnosisEvent>& events,
                   const std::vector<double>& tick_seconds, const PersistenceRule& rule = {});

// The nearest-rank percentile (0 < p <= 100) of values; 0 when empty.
double percentile(std::vector<double> values, double p);
// The median (the mean of the two middle values of an even count); 0 when empty.
double median(std::vector<double> values);

// The target for a case's median detection latency (docs/performance.md): 1 s for lidar and
// IMU loss, 3 s for the other faults; none for a fault-free or unknown case.
std::optional<double> latency_target_s(std::string_view case_name);

// A group of runs summarised (one diagnoser, all or one case). Latencies and isolation are
// absent (nullopt) when no run qualifies for them.
struct Aggregate {
  int runs = 0;
  int faulty_runs = 0;
  int detected = 0;
  int missed = 0;
  std::optional<double> latency_median_s, latency_max_s;  // over detected runs
  std::optional<double> isolation_accuracy;               // isolated / faulty runs
  int false_alarms = 0;
  double nominal_hours = 0.0;
  std::optional<double> false_alarms_per_hour;                // false_alarms / nominal_hours
  std::optional<double> tick_seconds_mean, tick_seconds_p99;  // over every tick of the runs
};

Aggregate aggregate(const std::vector<const RunScore*>& runs);

// Rows: cases (kCaseNames first, then others in order of appearance); columns:
// kDiagnosedClasses, a class outside them counting as Other. counts[row][column] = runs.
struct ConfusionMatrix {
  std::vector<std::string> cases;
  std::vector<std::string> classes;
  std::vector<std::vector<int>> counts;
  int at(std::string_view case_name, std::string_view diagnosed_class) const;
};

// Per diagnoser: all its runs, each case, and the confusion matrix.
struct DiagnoserScore {
  Aggregate all;
  std::map<std::string, Aggregate> cases;
  ConfusionMatrix confusion;
};

struct CampaignScore {
  std::map<std::string, DiagnoserScore> diagnosers;
  PersistenceRule rule;
};

// Aggregates scored runs; rule is the one they were scored with, recorded with the results.
CampaignScore score_campaign(const std::vector<RunScore>& runs, const PersistenceRule& rule = {});

}  // namespace faultbench::diagnosis
