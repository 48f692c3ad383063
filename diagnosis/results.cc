#include "diagnosis/results.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <tuple>

#include "base/error.h"
#include "diagnosis/internal/figure_json.h"
#include "diagnosis/intervals.h"

namespace faultbench::diagnosis {

const std::vector<std::string> kDiagnoserNames = {"two_tier", "ml_only", "kb_only", "ros_baseline"};

namespace {

using internal::interval_json;
using internal::optional_json;
using nlohmann::json;

json tick_json(const std::optional<TickTimeStats>& t) {
  return t ? json{{"p50", t->p50}, {"p99", t->p99}, {"max", t->max}} : json(nullptr);
}

json aggregate_json(const Aggregate& a) {
  return json{
      {"runs", a.runs},
      {"faulty_runs", a.faulty_runs},
      {"detected", a.detected},
      {"missed", a.missed},
      {"detection_rate", optional_json(a.detection_rate)},
      {"detection_rate_ci95", interval_json(a.detection_interval)},
      {"latency_median_s", optional_json(a.latency_median_s)},
      {"latency_median_s_ci95", interval_json(a.latency_median_interval)},
      {"latency_max_s", optional_json(a.latency_max_s)},
      {"isolated", a.isolated},
      {"isolation_accuracy", optional_json(a.isolation_accuracy)},
      {"isolation_accuracy_ci95", interval_json(a.isolation_interval)},
      {"component_right", a.component_right},
      {"correct_time_mean", optional_json(a.correct_time_mean)},
      {"correct_time_mean_ci95", interval_json(a.correct_time_interval)},
      {"class_change_runs", a.class_change_runs},
      {"class_changes_per_minute_median", optional_json(a.class_changes_per_minute_median)},
      {"class_changes_per_minute_median_ci95", interval_json(a.class_changes_per_minute_interval)},
      {"wrong_class_episodes", a.wrong_class_episodes},
      {"wrong_class_s", a.wrong_class_s},
      {"normal_lapses", a.normal_lapses},
      {"normal_lapse_s", a.normal_lapse_s},
      {"false_alarms", a.false_alarms},
      {"nominal_hours", a.nominal_hours},
      {"false_alarms_per_hour", optional_json(a.false_alarms_per_hour)},
      {"false_alarms_per_hour_ci95", interval_json(a.false_alarm_interval)},
      {"loop_runs", a.loop_runs},
      {"actions_after_onset", a.actions_after_onset},
      {"returns_ordered", a.returns_ordered},
      {"returns_reached", a.returns_reached},
      {"return_reached_share", optional_json(a.return_reached_share)},
      {"return_reached_share_ci95", interval_json(a.return_reached_interval)},
      {"tick_cpu_s", tick_json(a.tick_cpu)},
      {"tick_wall_s", tick_json(a.tick_wall)}};
}

json multi_fault_json(const MultiFaultAggregate& m) {
  json faults = json::array();
  for (const FaultAggregate& f : m.faults) {
    faults.push_back(json{{"index", f.index},
                          {"fault_class", f.fault_class},
                          {"runs", f.runs},
                          {"detected", f.detected},
                          {"missed", f.missed},
                          {"detection_rate", optional_json(f.detection_rate)},
                          {"detection_rate_ci95", interval_json(f.detection_interval)},
                          {"latency_median_s", optional_json(f.latency_median_s)},
                          {"latency_median_s_ci95", interval_json(f.latency_median_interval)},
                          {"latency_max_s", optional_json(f.latency_max_s)},
                          {"named_first", f.named_first},
                          {"named_first_share", optional_json(f.named_first_share)},
                          {"named_first_share_ci95", interval_json(f.named_first_interval)}});
  }
  return json{{"runs", m.runs},
              {"all_detected", m.all_detected},
              {"all_detected_rate", optional_json(m.all_detected_rate)},
              {"all_detected_rate_ci95", interval_json(m.all_detected_interval)},
              {"named_together", m.named_together},
              {"none_detected", m.none_detected},
              {"faults", std::move(faults)}};
}

bool has_multi_fault(const CampaignScore& score) {
  return std::any_of(score.diagnosers.begin(), score.diagnosers.end(),
                     [](const auto& d) { return !d.second.multi_fault.empty(); });
}

// The cases to list: the seven, then any other that ran.
std::vector<std::string> cases_of(const CampaignScore& score) {
  std::vector<std::string> names = kCaseNames;
  for (const auto& [unused, diagnoser] : score.diagnosers) {
    for (const auto& [name, unused_aggregate] : diagnoser.cases) {
      if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
    }
  }
  return names;
}

const DiagnoserScore& diagnoser_or_empty(const CampaignScore& score, const std::string& name) {
  static const DiagnoserScore kEmpty;
  const auto it = score.diagnosers.find(name);
  return it == score.diagnosers.end() ? kEmpty : it->second;
}

const Aggregate& case_or_empty(const DiagnoserScore& score, const std::string& name) {
  static const Aggregate kEmpty;
  const auto it = score.cases.find(name);
  return it == score.cases.end() ? kEmpty : it->second;
}

std::string fixed(const std::optional<double>& value, const char* format = "%.2f") {
  if (!value) return "–";
  char text[32];
  std::snprintf(text, sizeof text, format, *value);
  return text;
}

std::string milliseconds(const std::optional<TickTimeStats>& t) {
  if (!t) return "–";
  return fixed(t->p99 * 1e3, "%.3f");
}

std::string count_of(int k, int n) {
  return n > 0 ? std::to_string(k) + " / " + std::to_string(n) : std::string("–");
}

void aggregate_row(std::ostringstream& out, const std::string& label, const Aggregate& a) {
  out << "| " << label << " |";
  for (const std::string& cell : aggregate_cells(a)) out << " " << cell << " |";
  out << "\n";
}

std::string fault_name(const FaultAggregate& f) {
  return std::string("faults[") + std::to_string(f.index) + "] " + f.fault_class;
}

// "k / n, 80 % [55 %, 93 %]"
std::string share_of(int k, int n, const std::optional<double>& share,
                     const std::optional<Interval>& interval) {
  return count_of(k, n) + ", " + with_interval(share, interval, 1, 100.0, " %");
}

// The (case, diagnoser, aggregate) of every case of several faults, cases in name order and
// diagnosers in the results' order.
std::vector<std::tuple<std::string, std::string, const MultiFaultAggregate*>> multi_fault_cases(
    const CampaignScore& score, const std::vector<std::string>& diagnosers) {
  std::vector<std::string> cases;
  for (const auto& [unused, d] : score.diagnosers)
    for (const auto& [c, unused_m] : d.multi_fault)
      if (std::find(cases.begin(), cases.end(), c) == cases.end()) cases.push_back(c);
  std::sort(cases.begin(), cases.end());
  std::vector<std::tuple<std::string, std::string, const MultiFaultAggregate*>> out;
  for (const std::string& c : cases)
    for (const std::string& name : diagnosers) {
      const auto d = score.diagnosers.find(name);
      if (d == score.diagnosers.end()) continue;
      const auto m = d->second.multi_fault.find(c);
      if (m != d->second.multi_fault.end()) out.emplace_back(c, name, &m->second);
    }
  return out;
}

void markdown_table(std::ostringstream& out, const TextTable& t) {
  out << "|";
  for (const std::string& h : t.header) out << " " << h << " |";
  out << "\n|";
  for (std::size_t i = 0; i < t.header.size(); ++i) out << (i < 2 ? "---|" : "---:|");
  out << "\n";
  for (const auto& row : t.rows) {
    out << "|";
    for (const std::string& cell : row) out << " " << cell << " |";
    out << "\n";
  }
}

// Each column of an Aggregate's row with what it counts, together so that neither drifts.
struct AggregateColumn {
  const char* name;
  const char* definition;
};

const std::vector<AggregateColumn>& aggregate_table() {
  static const std::vector<AggregateColumn> kColumns = {
      {"runs", "evaluation runs scored, faulty and fault-free"},
      {"detected",
       "faulty runs in which a hold of the injected class, starting at or after the onset, "
       "persisted / faulty runs"},
      {"latency median (s)",
       "onset to the first tick of that hold, the median over the detected runs [bootstrap]"},
      {"latency max (s)", "the longest of those latencies"},
      {"isolation",
       "faulty runs whose first persistent fault class after the onset is the injected one, share "
       "of the faulty runs [Wilson]"},
      {"correct time",
       "per faulty run, the share of the time from the first diagnosis to the end in which the "
       "tick's class is the injected one (0 for a missed fault); their mean [bootstrap]"},
      {"class changes / min",
       "changes of the tick's class per minute after the first diagnosis, every flicker counted; "
       "the median over the runs with a diagnosis [bootstrap]"},
      {"wrong-class episodes",
       "runs of ticks after the first diagnosis naming a fault that was not injected: how many "
       "(their total time)"},
      {"false alarms / h",
       "persistent diagnoses of a fault in nominal driving (before the onset, or a whole "
       "fault-free run), per hour of it [Garwood]"},
      {"actions after onset / runs in the loop",
       "actions the diagnoser sent after the onset, summed over the runs it steered / those runs"},
      {"emergency waypoint reached",
       "runs it steered in which a return to the emergency waypoint, ordered after the onset, "
       "reached it / runs that ordered one"},
      {"tick CPU p99 (ms)",
       "the 99th percentile of the diagnoser's thread CPU time per tick: its cost"},
      {"tick wall p99 (ms)",
       "the same in wall time: what a real-time caller waits, the machine's load included"},
  };
  return kColumns;
}

}  // namespace

std::vector<std::string> diagnosers_of(const CampaignScore& score) {
  std::vector<std::string> names = kDiagnoserNames;
  for (const auto& [name, unused] : score.diagnosers) {
    if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
  }
  return names;
}

const std::vector<std::string>& aggregate_columns() {
  static const std::vector<std::string> kNames = [] {
    std::vector<std::string> out;
    for (const AggregateColumn& c : aggregate_table()) out.emplace_back(c.name);
    return out;
  }();
  return kNames;
}

const std::vector<std::string>& aggregate_column_definitions() {
  static const std::vector<std::string> kDefinitions = [] {
    std::vector<std::string> out;
    for (const AggregateColumn& c : aggregate_table()) out.emplace_back(c.definition);
    return out;
  }();
  return kDefinitions;
}

TextTable latency_target_table(const CampaignScore& score) {
  const std::vector<std::string> diagnosers = diagnosers_of(score);
  TextTable t{{"case", "target median latency (s)"}, {}};
  for (const std::string& name : diagnosers) t.header.push_back(name + ": median (s), runs");
  for (const std::string& case_name : kCaseNames) {
    const std::optional<double> target = latency_target_s(case_name);
    bool ran = false;
    for (const auto& [unused, d] : score.diagnosers) ran = ran || d.cases.count(case_name) > 0;
    if (!target || !ran) continue;
    std::vector<std::string> row{case_name, "<= " + fixed(target, "%.1f")};
    for (const std::string& name : diagnosers) {
      const Aggregate& a = case_or_empty(diagnoser_or_empty(score, name), case_name);
      row.push_back(with_interval(a.latency_median_s, a.latency_median_interval, 2) + ", " +
                    count_of(a.detected, a.faulty_runs) + " detected");
    }
    t.rows.push_back(std::move(row));
  }
  return t;
}

std::vector<std::string> aggregate_cells(const Aggregate& a) {
  return {std::to_string(a.runs),
          count_of(a.detected, a.faulty_runs),
          with_interval(a.latency_median_s, a.latency_median_interval, 2),
          fixed(a.latency_max_s),
          with_interval(a.isolation_accuracy, a.isolation_interval, 1, 100.0, " %"),
          with_interval(a.correct_time_mean, a.correct_time_interval, 1, 100.0, " %"),
          with_interval(a.class_changes_per_minute_median, a.class_changes_per_minute_interval, 2),
          std::to_string(a.wrong_class_episodes) + " (" + fixed(a.wrong_class_s, "%.1f") + " s)",
          with_interval(a.false_alarms_per_hour, a.false_alarm_interval, 2),
          count_of(a.actions_after_onset, a.loop_runs),
          count_of(a.returns_reached, a.returns_ordered),
          milliseconds(a.tick_cpu),
          milliseconds(a.tick_wall)};
}

TextTable multi_fault_fault_table(const CampaignScore& score) {
  TextTable t{{"case", "diagnoser", "fault", "runs", "detected", "latency median (s)",
               "latency max (s)", "named first"},
              {}};
  for (const auto& [case_name, diagnoser, m] : multi_fault_cases(score, diagnosers_of(score))) {
    for (const FaultAggregate& f : m->faults) {
      t.rows.push_back(
          {case_name, diagnoser, fault_name(f), std::to_string(f.runs),
           share_of(f.detected, f.runs, f.detection_rate, f.detection_interval),
           with_interval(f.latency_median_s, f.latency_median_interval, 2), fixed(f.latency_max_s),
           share_of(f.named_first, f.runs, f.named_first_share, f.named_first_interval)});
    }
  }
  return t;
}

TextTable multi_fault_run_table(const CampaignScore& score) {
  TextTable t{{"case", "diagnoser", "runs", "every fault detected", "named first", "named together",
               "none detected"},
              {}};
  for (const auto& [case_name, diagnoser, m] : multi_fault_cases(score, diagnosers_of(score))) {
    std::string first;
    for (const FaultAggregate& f : m->faults)
      first.append(first.empty() ? "" : ", ")
          .append(f.fault_class)
          .append(" ")
          .append(std::to_string(f.named_first));
    t.rows.push_back(
        {case_name, diagnoser, std::to_string(m->runs),
         share_of(m->all_detected, m->runs, m->all_detected_rate, m->all_detected_interval), first,
         std::to_string(m->named_together), std::to_string(m->none_detected)});
  }
  return t;
}

std::string sessions_json(const std::vector<ResultsSession>& sessions) {
  json out = json::array();
  for (const ResultsSession& s : sessions) {
    out.push_back({{"faultbench_version", s.faultbench_version},
                   {"source_commit", s.source_commit},
                   {"command_line", s.command_line}});
  }
  return out.dump();
}

std::vector<ResultsSession> sessions_from_json(const std::string& text, const std::string& where) {
  std::vector<ResultsSession> out;
  try {
    const json j = json::parse(text);
    if (!j.is_array()) throw base::InputError(where + ": sessions: not a JSON array");
    for (const json& s : j) {
      out.push_back({s.at("faultbench_version").get<std::string>(),
                     s.at("source_commit").get<std::string>(),
                     s.at("command_line").get<std::string>()});
    }
  } catch (const json::exception& e) {
    throw base::InputError(where + ": sessions: " + e.what());
  }
  return out;
}

std::vector<std::string> provenance_lines(const ResultsProvenance& p) {
  std::vector<std::string> lines = {
      "campaign: " + p.campaign_name + ", " + p.campaign_file + " (SHA-256 " + p.campaign_sha256 +
          ")",
      "model: " + p.model_dir + " (fingerprint: SHA-256 of its manifest " + p.model_sha256 + ")",
      "shard: " + p.shard};
  for (std::size_t i = 0; i < p.sessions.size(); ++i) {
    const ResultsSession& s = p.sessions[i];
    lines.push_back("session " + std::to_string(i + 1) + ": faultbench " + s.faultbench_version +
                    " (" + s.source_commit + "): " + s.command_line);
  }
  return lines;
}

std::string results_json(const CampaignScore& score, double wall_time_s,
                         const ResultsProvenance& provenance) {
  json diagnosers = json::object();
  for (const std::string& name : diagnosers_of(score)) {
    const DiagnoserScore& d = diagnoser_or_empty(score, name);
    json entry = aggregate_json(d.all);
    json cases = json::object();
    for (const std::string& case_name : cases_of(score)) {
      cases[case_name] = aggregate_json(case_or_empty(d, case_name));
    }
    entry["cases"] = std::move(cases);
    json rows = json::object();
    for (std::size_t r = 0; r < d.confusion.cases.size(); ++r) {
      rows[d.confusion.cases[r]] = d.confusion.counts[r];
    }
    entry["confusion"] =
        json{{"classes", d.confusion.classes.empty() ? kDiagnosedClasses : d.confusion.classes},
             {"cases", std::move(rows)}};
    // Only a campaign with runs of several faults at once has the key: the others' results
    // read as they always have.
    if (has_multi_fault(score)) {
      json at_once = json::object();
      for (const auto& [case_name, m] : d.multi_fault) at_once[case_name] = multi_fault_json(m);
      entry["faults_at_once"] = std::move(at_once);
    }
    diagnosers[name] = std::move(entry);
  }
  json root{
      {"wall_time_s", wall_time_s},
      {"persistence", {{"min_ticks", score.rule.min_ticks}, {"min_hold_s", score.rule.min_hold_s}}},
      {"diagnosers", std::move(diagnosers)}};
  if (!provenance.campaign_name.empty()) {
    root["provenance"] = {{"campaign_name", provenance.campaign_name},
                          {"campaign_file", provenance.campaign_file},
                          {"campaign_sha256", provenance.campaign_sha256},
                          {"model_dir", provenance.model_dir},
                          {"model_sha256", provenance.model_sha256},
                          {"shard", provenance.shard},
                          {"sessions", json::parse(sessions_json(provenance.sessions))}};
  }
  return root.dump(2).append("\n");
}

std::string results_markdown(const CampaignScore& score, double wall_time_s,
                             const ResultsProvenance& provenance) {
  std::ostringstream out;
  const std::vector<std::string> diagnosers = diagnosers_of(score);
  const std::vector<std::string> cases = cases_of(score);
  out << "# Campaign results\n\n"
      << "Wall time " << fixed(wall_time_s, "%.1f") << " s. A diagnosis counts once the same class "
      << "is held on " << score.rule.min_ticks << " consecutive ticks spanning at least "
      << fixed(score.rule.min_hold_s) << " s; latency runs from the onset to the first of "
      << "those ticks. Isolation: the first such fault class after the onset is the injected one. "
      << "Correct time: the share of the time from that first diagnosis to the end in which the "
      << "diagnosed class is the injected one. Emergency waypoint: reached / runs in which the "
      << "diagnoser in the loop ordered the return; a diagnoser is in the loop on the runs it "
      << "steered (all of its runs when each steers its own, else the first diagnoser's). Tick "
      << "times are thread CPU and wall p99. "
      << "Brackets: 95 % intervals (Wilson for shares, Garwood for rates, a seeded bootstrap for "
      << "medians and means). Definitions: docs/diagnosis.md#scoring.\n\n"
      << "The columns of each diagnoser's table:\n\n";
  for (std::size_t c = 0; c < aggregate_columns().size(); ++c)
    out << "- **" << aggregate_columns()[c] << "**: " << aggregate_column_definitions()[c] << "\n";
  const TextTable targets = latency_target_table(score);
  if (!targets.rows.empty()) {
    out << "\n## Latency targets\n\n"
        << "Each fault case's target for the median latency (1 s for a lost sensor, 3 s for the "
        << "other faults) beside each diagnoser's median over its detected runs, its bootstrap "
        << "95 % interval and the runs behind it.\n\n";
    markdown_table(out, targets);
  }

  for (const std::string& name : diagnosers) {
    const DiagnoserScore& d = diagnoser_or_empty(score, name);
    out << "\n## " << name << "\n\n| case |";
    for (const std::string& column : aggregate_columns()) out << " " << column << " |";
    out << "\n|---|";
    for (std::size_t c = 0; c < aggregate_columns().size(); ++c) out << "---:|";
    out << "\n";
    for (const std::string& case_name : cases)
      aggregate_row(out, case_name, case_or_empty(d, case_name));
    aggregate_row(out, "**all**", d.all);
  }

  out << "\n## The diagnosers side by side\n\n"
      << "Each cell: detected / faulty runs, median latency (s), isolation, correct time.\n\n"
      << "| case |";
  for (const std::string& name : diagnosers) out << " " << name << " |";
  out << "\n|---|";
  for (std::size_t i = 0; i < diagnosers.size(); ++i) out << "---|";
  out << "\n";
  for (const std::string& case_name : cases) {
    out << "| " << case_name << " |";
    for (const std::string& name : diagnosers) {
      const Aggregate& a = case_or_empty(diagnoser_or_empty(score, name), case_name);
      out << " " << count_of(a.detected, a.faulty_runs) << ", " << fixed(a.latency_median_s) << ", "
          << with_interval(a.isolation_accuracy, std::nullopt, 1, 100.0, " %") << ", "
          << with_interval(a.correct_time_mean, std::nullopt, 1, 100.0, " %") << " |";
    }
    out << "\n";
  }
  out << "| **false alarms / h** |";
  for (const std::string& name : diagnosers) {
    const Aggregate& a = diagnoser_or_empty(score, name).all;
    out << " " << with_interval(a.false_alarms_per_hour, a.false_alarm_interval, 2) << " |";
  }
  out << "\n| **tick CPU p99 (ms)** |";
  for (const std::string& name : diagnosers) {
    out << " " << milliseconds(diagnoser_or_empty(score, name).all.tick_cpu) << " |";
  }
  out << "\n";

  for (const std::string& name : diagnosers) {
    const ConfusionMatrix& m = diagnoser_or_empty(score, name).confusion;
    if (m.cases.empty()) continue;
    out << "\n## Confusion: " << name << "\n\nRows: the case run; columns: the class diagnosed "
        << "(the first persistent non-Normal class after the onset), so a row's diagonal count "
        << "is its isolated runs.\n\n| case |";
    for (const std::string& c : m.classes) out << " " << c << " |";
    out << "\n|---|";
    for (std::size_t i = 0; i < m.classes.size(); ++i) out << "---:|";
    out << "\n";
    for (std::size_t r = 0; r < m.cases.size(); ++r) {
      out << "| " << m.cases[r] << " |";
      for (int count : m.counts[r]) out << " " << count << " |";
      out << "\n";
    }
  }
  if (has_multi_fault(score)) {
    out << "\n## Two faults at once\n\n"
        << "The runs in which several faults acted, each fault scored on its own: detected when a "
        << "hold of its class that starts at or after its own onset persists, latency from its "
        << "own onset; named first: detected at an earlier tick than the run's other faults "
        << "(faults detected at the same tick are each named first, and the run is counted as "
        << "named together). A run is detected only when every fault is. Brackets: Wilson 95 % "
        << "intervals for shares, a seeded bootstrap for medians. Definitions: "
        << "docs/diagnosis.md#several-faults-in-one-run.\n\n";
    markdown_table(out, multi_fault_fault_table(score));
    out << "\n";
    markdown_table(out, multi_fault_run_table(score));
  }
  if (!provenance.campaign_name.empty()) {
    out << "\n## Provenance\n\n";
    for (const std::string& line : provenance_lines(provenance)) out << "- " << line << "\n";
  }
  return out.str();
}

void write_results(const std::filesystem::path& dir, const CampaignScore& score, double wall_time_s,
                   const ResultsProvenance& provenance) {
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  for (const auto& [file, text] :
       {std::pair{dir / "results.json", results_json(score, wall_time_s, provenance)},
        std::pair{dir / "results.md", results_markdown(score, wall_time_s, provenance)}}) {
    std::ofstream out(file, std::ios::binary);
    out << text;
    out.close();
    if (!out) throw base::InputError(std::string("cannot write ").append(file.string()));
  }
}

}  // namespace faultbench::diagnosis
