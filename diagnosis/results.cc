#include "diagnosis/results.h"

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "base/error.h"

namespace faultbench::diagnosis {

const std::vector<std::string> kDiagnoserNames = {"two_tier", "ml_only", "kb_only", "ros_baseline"};

namespace {

using nlohmann::json;

json optional_number(const std::optional<double>& value) {
  return value ? json(*value) : json(nullptr);
}

json aggregate_json(const Aggregate& a) {
  return json{{"runs", a.runs},
              {"detected", a.detected},
              {"missed", a.missed},
              {"latency_median_s", optional_number(a.latency_median_s)},
              {"latency_max_s", optional_number(a.latency_max_s)},
              {"isolation_accuracy", optional_number(a.isolation_accuracy)},
              {"false_alarms_per_hour", optional_number(a.false_alarms_per_hour)},
              {"tick_seconds_p99", optional_number(a.tick_seconds_p99)}};
}

// The diagnosers to list: the four standard ones, then any other that ran.
std::vector<std::string> diagnosers_of(const CampaignScore& score) {
  std::vector<std::string> names = kDiagnoserNames;
  for (const auto& [name, unused] : score.diagnosers) {
    if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
  }
  return names;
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

std::string percent(const std::optional<double>& value) {
  if (!value) return "–";
  return fixed(*value * 100.0, "%.1f").append(" %");
}

std::string milliseconds(const std::optional<double>& value) {
  if (!value) return "–";
  return fixed(*value * 1e3, "%.3f");
}

void aggregate_row(std::ostringstream& out, const std::string& label, const Aggregate& a) {
  out << "| " << label << " | " << a.runs << " | " << a.detected << " | " << a.missed << " | "
      << fixed(a.latency_median_s) << " | " << fixed(a.latency_max_s) << " | "
      << percent(a.isolation_accuracy) << " | " << fixed(a.false_alarms_per_hour) << " | "
      << milliseconds(a.tick_seconds_p99) << " |\n";
}

}  // namespace

std::string results_json(const CampaignScore& score, double wall_time_s) {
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
    diagnosers[name] = std::move(entry);
  }
  const json root{
      {"wall_time_s", wall_time_s},
      {"persistence", {{"min_ticks", score.rule.min_ticks}, {"min_hold_s", score.rule.min_hold_s}}},
      {"diagnosers", std::move(diagnosers)}};
  return root.dump(2).append("\n");
}

std::string results_markdown(const CampaignScore& score, double wall_time_s) {
  std::ostringstream out;
  const std::vector<std::string> diagnosers = diagnosers_of(score);
  const std::vector<std::string> cases = cases_of(score);
  out << "# Campaign results\n\n"
      << "Wall time " << fixed(wall_time_s, "%.1f") << " s. A diagnosis counts once the same class "
      << "is held on " << score.rule.min_ticks << " consecutive ticks spanning at least "
      << fixed(score.rule.min_hold_s) << " s; latency runs from the onset to the first of "
      << "those ticks.\n";

  for (const std::string& name : diagnosers) {
    const DiagnoserScore& d = diagnoser_or_empty(score, name);
    out << "\n## " << name << "\n\n"
        << "| case | runs | detected | missed | latency median (s) | latency max (s) | "
           "isolation accuracy | false alarms / h | tick p99 (ms) |\n"
        << "|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    for (const std::string& case_name : cases)
      aggregate_row(out, case_name, case_or_empty(d, case_name));
    aggregate_row(out, "**all**", d.all);
  }

  out << "\n## The diagnosers side by side\n\n"
      << "Each cell: detected / runs, median latency (s), isolation accuracy.\n\n| case |";
  for (const std::string& name : diagnosers) out << " " << name << " |";
  out << "\n|---|";
  for (std::size_t i = 0; i < diagnosers.size(); ++i) out << "---|";
  out << "\n";
  for (const std::string& case_name : cases) {
    out << "| " << case_name << " |";
    for (const std::string& name : diagnosers) {
      const Aggregate& a = case_or_empty(diagnoser_or_empty(score, name), case_name);
      out << " " << a.detected << " / " << a.runs << ", " << fixed(a.latency_median_s) << ", "
          << percent(a.isolation_accuracy) << " |";
    }
    out << "\n";
  }
  for (const auto& [label, field] :
       {std::pair{"false alarms / h", &Aggregate::false_alarms_per_hour},
        std::pair{"tick p99 (ms)", &Aggregate::tick_seconds_p99}}) {
    out << "| **" << label << "** |";
    for (const std::string& name : diagnosers) {
      const std::optional<double>& value = diagnoser_or_empty(score, name).all.*field;
      out << " " << (field == &Aggregate::tick_seconds_p99 ? milliseconds(value) : fixed(value))
          << " |";
    }
    out << "\n";
  }

  for (const std::string& name : diagnosers) {
    const ConfusionMatrix& m = diagnoser_or_empty(score, name).confusion;
    if (m.cases.empty()) continue;
    out << "\n## Confusion: " << name << "\n\nRows: the case run; columns: the class diagnosed "
        << "(the first persistent non-Normal class after the onset).\n\n| case |";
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
  return out.str();
}

void write_results(const std::filesystem::path& dir, const CampaignScore& score,
                   double wall_time_s) {
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  for (const auto& [file, text] :
       {std::pair{dir / "results.json", results_json(score, wall_time_s)},
        std::pair{dir / "results.md", results_markdown(score, wall_time_s)}}) {
    std::ofstream out(file, std::ios::binary);
    out << text;
    out.close();
    if (!out) throw base::InputError(std::string("cannot write ").append(file.string()));
  }
}

}  // namespace faultbench::diagnosis
