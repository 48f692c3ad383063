#include "diagnosis/sweep_curves.h"

#include <algorithm>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <tuple>

#include "base/error.h"
#include "base/file_bytes.h"
#include "diagnosis/internal/figure_json.h"

namespace faultbench::diagnosis {

std::vector<SeverityPoint> severity_curves(const std::vector<RunScore>& scores) {
  using Key = std::tuple<std::string, std::string, std::string, double>;
  std::map<Key, std::vector<const RunScore*>> groups;
  for (const RunScore& s : scores)
    if (s.severity) groups[{s.case_name, s.severity_param, s.diagnoser, *s.severity}].push_back(&s);
  std::vector<SeverityPoint> out;
  for (const auto& [key, runs] : groups) {
    SeverityPoint p;
    std::tie(p.case_name, p.severity_param, p.diagnoser, p.severity) = key;
    p.coverage = runs.front()->coverage;
    p.figures = aggregate(runs);
    p.no_effect = p.figures.runs - p.figures.faulty_runs;
    std::vector<double> latencies;
    for (const RunScore* s : runs)
      if (s->faulty && s->detected) latencies.push_back(s->latency_s);
    if (!latencies.empty()) {
      p.latency_q1_s = percentile(latencies, 25.0);
      p.latency_q3_s = percentile(latencies, 75.0);
    }
    out.push_back(std::move(p));
  }
  return out;
}

std::vector<PersistenceRule> operating_rules(double min_hold_s) {
  std::vector<PersistenceRule> rules;
  for (int ticks : {1, 2, 3, 5, 8, 13, 20, 30}) rules.push_back({ticks, min_hold_s});
  return rules;
}

std::vector<OperatingPoint> operating_curves(const std::vector<RecordedTicks>& ticks,
                                             const std::vector<PersistenceRule>& rules) {
  std::map<std::string, std::vector<const RecordedTicks*>> by_diagnoser;
  for (const RecordedTicks& t : ticks) by_diagnoser[t.diagnoser].push_back(&t);
  std::vector<OperatingPoint> out;
  for (const auto& [diagnoser, runs] : by_diagnoser) {
    // One run's ticks replayed at a time: a thousand runs' events at once would be gigabytes.
    std::vector<std::vector<RunScore>> scored(rules.size());
    for (const RecordedTicks* t : runs) {
      const std::vector<DiagnosisEvent> events = replay_events(diagnoser, t->segments);
      for (std::size_t r = 0; r < rules.size(); ++r)
        scored[r].push_back(score_run(t->truth, diagnoser, events, {}, rules[r]));
    }
    for (std::size_t r = 0; r < rules.size(); ++r) {
      std::vector<const RunScore*> all;
      all.reserve(scored[r].size());
      for (const RunScore& s : scored[r]) all.push_back(&s);
      out.push_back({diagnoser, rules[r], aggregate(all)});
    }
  }
  return out;
}

namespace {

using internal::interval_json;
using internal::optional_json;

std::string sweep_json(const std::vector<SeverityPoint>& severity,
                       const std::vector<OperatingPoint>& operating) {
  nlohmann::ordered_json j;
  j["severity"] = nlohmann::ordered_json::array();
  for (const SeverityPoint& p : severity) {
    j["severity"].push_back(
        {{"case", p.case_name},
         {"parameter", p.severity_param},
         {"diagnoser", p.diagnoser},
         {"severity", p.severity},
         {"coverage", p.coverage},
         {"runs", p.figures.runs},
         {"no_effect", p.no_effect},
         {"faulty_runs", p.figures.faulty_runs},
         {"detected", p.figures.detected},
         {"detection_rate", optional_json(p.figures.detection_rate)},
         {"detection_rate_ci95", interval_json(p.figures.detection_interval)},
         {"isolated", p.figures.isolated},
         {"isolation_rate", optional_json(p.figures.isolation_accuracy)},
         {"isolation_rate_ci95", interval_json(p.figures.isolation_interval)},
         {"latency_median_s", optional_json(p.figures.latency_median_s)},
         {"latency_median_s_ci95", interval_json(p.figures.latency_median_interval)},
         {"latency_q1_s", optional_json(p.latency_q1_s)},
         {"latency_q3_s", optional_json(p.latency_q3_s)}});
  }
  j["operating"] = nlohmann::ordered_json::array();
  for (const OperatingPoint& p : operating) {
    const Aggregate& a = p.figures;
    j["operating"].push_back(
        {{"diagnoser", p.diagnoser},
         {"min_ticks", p.rule.min_ticks},
         {"min_hold_s", p.rule.min_hold_s},
         {"runs", a.runs},
         {"faulty_runs", a.faulty_runs},
         {"detected", a.detected},
         {"detection_rate", optional_json(a.detection_rate)},
         {"detection_rate_ci95", interval_json(a.detection_interval)},
         {"false_alarms", a.false_alarms},
         {"nominal_hours", a.nominal_hours},
         {"false_alarms_per_hour", optional_json(a.false_alarms_per_hour)},
         {"false_alarms_per_hour_ci95", interval_json(a.false_alarm_interval)}});
  }
  return j.dump(2) + "\n";
}

std::string sweep_markdown(const std::vector<SeverityPoint>& severity,
                           const std::vector<OperatingPoint>& operating) {
  std::ostringstream md;
  md << "# Sweep results\n\n"
     << "Detection and isolation: proportions of the runs whose fault acted, Wilson 95 % "
        "intervals in brackets; latency: median [first quartile, third quartile] over the "
        "detected runs. Coverage: whether training ran that severity (trained), one between "
        "its smallest and largest (inside), or beyond them (outside).\n";
  std::string heading;
  for (const SeverityPoint& p : severity) {
    const std::string h = p.case_name + ", " + p.severity_param + ", " + p.diagnoser;
    if (h != heading) {
      heading = h;
      md << "\n## " << h << "\n\n| " << p.severity_param
         << " | coverage | runs | no effect | detected | detection | isolation | latency (s) |\n"
         << "|---|---|---|---|---|---|---|---|\n";
    }
    std::ostringstream latency;
    if (p.figures.latency_median_s) {
      latency.setf(std::ios::fixed);
      latency.precision(2);
      latency << *p.figures.latency_median_s << " [" << *p.latency_q1_s << ", " << *p.latency_q3_s
              << "]";
    } else {
      latency << "–";
    }
    md << "| " << p.severity << " | " << p.coverage << " | " << p.figures.runs << " | "
       << p.no_effect << " | " << p.figures.detected << " / " << p.figures.faulty_runs << " | "
       << with_interval(p.figures.detection_rate, p.figures.detection_interval, 0, 100.0, " %")
       << " | "
       << with_interval(p.figures.isolation_accuracy, p.figures.isolation_interval, 0, 100.0, " %")
       << " | " << latency.str() << " |\n";
  }
  md << "\n## Operating curves\n\nEvery recorded run scored again under each persistence rule "
        "(min_ticks consecutive ticks): detection over the runs whose fault acted, false alarms "
        "per hour of nominal driving (Garwood 95 % intervals).\n\n"
     << "| diagnoser | min_ticks | detection | false alarms | per hour |\n"
     << "|---|---|---|---|---|\n";
  for (const OperatingPoint& p : operating) {
    const Aggregate& a = p.figures;
    md << "| " << p.diagnoser << " | " << p.rule.min_ticks << " | " << a.detected << " / "
       << a.faulty_runs << ", "
       << with_interval(a.detection_rate, a.detection_interval, 0, 100.0, " %") << " | "
       << a.false_alarms << " in " << with_interval(a.nominal_hours, std::nullopt, 2) << " h | "
       << with_interval(a.false_alarms_per_hour, a.false_alarm_interval, 2) << " |\n";
  }
  return md.str();
}

}  // namespace

void write_sweep_results(const std::string& dir, const std::vector<SeverityPoint>& severity,
                         const std::vector<OperatingPoint>& operating) {
  std::filesystem::create_directories(dir);
  base::write_file_bytes(dir + "/sweep.json", sweep_json(severity, operating));
  base::write_file_bytes(dir + "/sweep.md", sweep_markdown(severity, operating));
}

}  // namespace faultbench::diagnosis
