#pragma once
// What a sweep shows (docs/diagnosis.md#sweep-curves): for each case, severity parameter and
// diagnoser, detection probability against severity with Wilson 95 % intervals and latency
// against severity (median and interquartile range), each point marked trained, inside or
// outside the severities training saw; and each diagnoser's operating curve, detection rate
// against false alarms per hour as the persistence rule's min_ticks varies, computed by scoring
// the recorded ticks again (diagnosis/tick_segments.h), not by simulating again.

#include <optional>
#include <string>
#include <vector>

#include "diagnosis/intervals.h"
#include "diagnosis/results_database.h"
#include "diagnosis/scoring.h"

namespace faultbench::diagnosis {

// One severity of one sweep, for one diagnoser.
struct SeverityPoint {
  std::string case_name, severity_param, diagnoser;
  double severity = 0.0;
  std::string coverage;  // trained, inside or outside (of training's severities)
  int no_effect = 0;     // runs whose fault never acted (scored fault-free: in no share)
  // The point's runs aggregated as any group of runs (detection_rate and isolation_accuracy
  // over the runs whose fault acted, with their Wilson intervals; the latency's median).
  Aggregate figures;
  // Over the detected runs: the nearest-rank quartiles of the latency.
  std::optional<double> latency_q1_s, latency_q3_s;
};

// The points of every sweep in `scores` (runs with a severity), ordered by case, parameter,
// diagnoser and severity.
std::vector<SeverityPoint> severity_curves(const std::vector<RunScore>& scores);

// One persistence rule's figures for one diagnoser over every recorded run.
struct OperatingPoint {
  std::string diagnoser;
  PersistenceRule rule;
  Aggregate figures;  // detection_rate, false_alarms_per_hour and their intervals among them
};

// The persistence rules an operating curve tries: min_ticks 1, 2, 3, 5, 8, 13, 20, 30.
std::vector<PersistenceRule> operating_rules(double min_hold_s = 0.0);

// Each diagnoser's operating curve: every recorded run scored again under each rule.
std::vector<OperatingPoint> operating_curves(const std::vector<RecordedTicks>& ticks,
                                             const std::vector<PersistenceRule>& rules);

// DIR/sweep.json and DIR/sweep.md: the severity points and operating curves with their
// intervals and run counts. base::InputError naming the file when it cannot be written.
void write_sweep_results(const std::string& dir, const std::vector<SeverityPoint>& severity,
                         const std::vector<OperatingPoint>& operating);

}  // namespace faultbench::diagnosis
