#include "scenarios/internal/campaign_renders.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <limits>

#include "base/number_text.h"
#include "diagnosis/results.h"
#include "renders/campaign_plots.h"
#include "renders/report_document.h"
#include "scenarios/internal/output_directory.h"

namespace faultbench::scenarios::internal {

namespace {

namespace fs = std::filesystem;

std::vector<std::string> fault_cases() {
  std::vector<std::string> out;
  for (const std::string& c : diagnosis::kCaseNames) {
    if (diagnosis::latency_target_s(c)) out.push_back(c);
  }
  return out;
}

renders::CampaignPlotData plot_data(const CampaignRenderInputs& in) {
  renders::CampaignPlotData d;
  d.fault_cases = fault_cases();
  for (const std::string& c : d.fault_cases)
    d.latency_targets_s.push_back(*diagnosis::latency_target_s(c));
  for (const std::string& name : diagnosis::diagnosers_of(in.score)) {
    const auto it = in.score.diagnosers.find(name);
    if (it == in.score.diagnosers.end()) continue;  // it did not run
    const diagnosis::ConfusionMatrix& m = it->second.confusion;
    d.confusions.push_back({name, m.cases, m.classes, m.counts});
    renders::CampaignPlotData::Latencies latencies{name, {}, {}, {}, {}};
    for (const std::string& c : d.fault_cases) {
      std::vector<double> detected;
      for (const diagnosis::RunScore& s : in.run_scores) {
        if (s.diagnoser == name && s.case_name == c && s.detected) detected.push_back(s.latency_s);
      }
      latencies.per_fault.push_back(std::move(detected));
      const auto found = it->second.cases.find(c);
      const diagnosis::Aggregate* a = found == it->second.cases.end() ? nullptr : &found->second;
      const double nan = std::numeric_limits<double>::quiet_NaN();
      const bool has = a && a->latency_median_s && a->latency_median_interval;
      latencies.median.push_back(has ? *a->latency_median_s : nan);
      latencies.median_lower.push_back(has ? a->latency_median_interval->lower : nan);
      latencies.median_upper.push_back(has ? a->latency_median_interval->upper : nan);
    }
    d.latencies.push_back(std::move(latencies));
    renders::CampaignPlotData::TickTimes ticks{name, {}};
    for (const diagnosis::RunScore& s : in.run_scores) {
      if (s.diagnoser != name) continue;
      for (const diagnosis::TickTime& t : s.tick_times) ticks.seconds.push_back(t.cpu);
    }
    d.tick_times.push_back(std::move(ticks));
  }
  for (const experiments::KbScaleRow& r : in.kb_scale) {
    d.kb_scale.push_back({r.ontology_mb, r.materialise_seconds, r.incremental_sample_seconds});
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const auto value = [&](const std::optional<double>& v) { return v.value_or(nan); };
  for (const diagnosis::SeverityPoint& p : in.severity) {
    if (d.severity_curves.empty() || d.severity_curves.back().case_name != p.case_name ||
        d.severity_curves.back().parameter != p.severity_param ||
        d.severity_curves.back().diagnoser != p.diagnoser) {
      renders::CampaignPlotData::SeverityCurve curve;
      curve.case_name = p.case_name;
      curve.parameter = p.severity_param;
      curve.diagnoser = p.diagnoser;
      d.severity_curves.push_back(std::move(curve));
    }
    auto& c = d.severity_curves.back();
    c.severity.push_back(p.severity);
    c.detection.push_back(value(p.figures.detection_rate));
    c.detection_lower.push_back(p.figures.detection_interval ? p.figures.detection_interval->lower
                                                             : nan);
    c.detection_upper.push_back(p.figures.detection_interval ? p.figures.detection_interval->upper
                                                             : nan);
    c.latency_median.push_back(value(p.figures.latency_median_s));
    c.latency_q1.push_back(value(p.latency_q1_s));
    c.latency_q3.push_back(value(p.latency_q3_s));
    c.held_out.push_back(p.coverage != "trained");
  }
  for (const diagnosis::OperatingPoint& p : in.operating) {
    if (d.operating_curves.empty() || d.operating_curves.back().diagnoser != p.diagnoser)
      d.operating_curves.push_back({p.diagnoser, {}, {}});
    d.operating_curves.back().false_alarms_per_hour.push_back(
        value(p.figures.false_alarms_per_hour));
    d.operating_curves.back().detection.push_back(value(p.figures.detection_rate));
  }
  return d;
}

// The cases scored: the shipped ones first, then others (a sweep's or a new scenario's) in
// name order.
std::vector<std::string> scored_cases(const diagnosis::CampaignScore& score) {
  std::vector<std::string> cases = diagnosis::kCaseNames;
  std::vector<std::string> others;
  for (const auto& [name, d] : score.diagnosers)
    for (const auto& [c, a] : d.cases)
      if (std::find(cases.begin(), cases.end(), c) == cases.end() &&
          std::find(others.begin(), others.end(), c) == others.end())
        others.push_back(c);
  std::sort(others.begin(), others.end());
  cases.insert(cases.end(), others.begin(), others.end());
  return cases;
}

void add_sweep_tables(const CampaignRenderInputs& in, renders::ReportDocument& doc) {
  if (!in.severity.empty()) {
    doc.heading("Sweeps: detection and latency against severity");
    doc.paragraph(
        "Per case, severity parameter, diagnoser and severity: the runs, those whose fault never "
        "acted (left out of the shares), detection and isolation over the others with Wilson "
        "95 % intervals, and the latency's median and quartiles over the detected runs. "
        "Coverage says whether training ran that severity (trained), one between its smallest "
        "and largest (inside) or beyond them (outside); sweep.json and sweep.md hold the same.");
    renders::ReportTable t{{"case", "parameter", "diagnoser", "severity", "coverage", "runs",
                            "no effect", "detection", "isolation", "latency (s), median [q1, q3]"},
                           {}};
    for (const diagnosis::SeverityPoint& p : in.severity) {
      const std::string latency = p.figures.latency_median_s
                                      ? base::fixed(*p.figures.latency_median_s, 2) + " [" +
                                            base::fixed(*p.latency_q1_s, 2) + ", " +
                                            base::fixed(*p.latency_q3_s, 2) + "]"
                                      : "–";
      t.rows.push_back({p.case_name, p.severity_param, p.diagnoser, base::fixed(p.severity, 4),
                        p.coverage, std::to_string(p.figures.runs), std::to_string(p.no_effect),
                        std::to_string(p.figures.detected) + " / " +
                            std::to_string(p.figures.faulty_runs) + ", " +
                            diagnosis::with_interval(p.figures.detection_rate,
                                                     p.figures.detection_interval, 0, 100.0, " %"),
                        diagnosis::with_interval(p.figures.isolation_accuracy,
                                                 p.figures.isolation_interval, 0, 100.0, " %"),
                        latency});
    }
    doc.table(t);
  }
  if (!in.operating.empty()) {
    doc.heading("Operating curves");
    doc.paragraph(
        "Every run's recorded ticks scored again under persistence rules of 1 to 30 ticks, "
        "without simulating again: detection over the runs whose fault acted (Wilson 95 %) "
        "against false alarms per hour of nominal driving (Garwood 95 %).");
    renders::ReportTable t{{"diagnoser", "min_ticks", "detection", "false alarms per hour"}, {}};
    for (const diagnosis::OperatingPoint& p : in.operating) {
      const diagnosis::Aggregate& a = p.figures;
      t.rows.push_back(
          {p.diagnoser, std::to_string(p.rule.min_ticks),
           std::to_string(a.detected) + " / " + std::to_string(a.faulty_runs) + ", " +
               diagnosis::with_interval(a.detection_rate, a.detection_interval, 0, 100.0, " %"),
           std::to_string(a.false_alarms) + " in " + base::fixed(a.nominal_hours, 2) + " h, " +
               diagnosis::with_interval(a.false_alarms_per_hour, a.false_alarm_interval, 2)});
    }
    doc.table(t);
  }
}

// The runs of several faults at once: each fault of each case per diagnoser, and the runs whole.
void add_multi_fault_tables(const diagnosis::CampaignScore& score, renders::ReportDocument& doc) {
  const diagnosis::TextTable faults = diagnosis::multi_fault_fault_table(score);
  if (faults.rows.empty()) return;
  const diagnosis::TextTable runs = diagnosis::multi_fault_run_table(score);
  doc.heading("Two faults at once");
  doc.paragraph(
      "The runs in which several faults acted, each fault scored on its own: detected when a "
      "hold of its class that starts at or after its own onset persists, its latency from its "
      "own onset; named first when detected at an earlier tick than the run's other faults "
      "(faults detected at one tick are each named first, and the run counts as named "
      "together). A tick naming a fault active at its time is no wrong class; one naming a "
      "class not active then is. A run counts as detected only when every fault is. Wilson 95 % "
      "intervals for shares, a seeded bootstrap for medians; definitions in "
      "docs/diagnosis.md#several-faults-in-one-run.");
  doc.table(renders::ReportTable{faults.header, faults.rows});
  doc.table(renders::ReportTable{runs.header, runs.rows});
}

void add_tables(const diagnosis::CampaignScore& score, renders::ReportDocument& doc) {
  renders::ReportTable overall{{"diagnoser"}, {}};
  overall.header.insert(overall.header.end(), diagnosis::aggregate_columns().begin(),
                        diagnosis::aggregate_columns().end());
  renders::ReportTable per_case{{"case", "diagnoser"}, {}};
  per_case.header.insert(per_case.header.end(), diagnosis::aggregate_columns().begin(),
                         diagnosis::aggregate_columns().end());
  for (const std::string& name : diagnosis::diagnosers_of(score)) {
    const auto it = score.diagnosers.find(name);
    if (it == score.diagnosers.end()) continue;
    std::vector<std::string> row{name};
    for (std::string& c : diagnosis::aggregate_cells(it->second.all)) row.push_back(std::move(c));
    overall.rows.push_back(std::move(row));
  }
  for (const std::string& c : scored_cases(score)) {
    for (const std::string& name : diagnosis::diagnosers_of(score)) {
      const auto it = score.diagnosers.find(name);
      if (it == score.diagnosers.end()) continue;
      const auto found = it->second.cases.find(c);
      if (found == it->second.cases.end()) continue;
      std::vector<std::string> row{c, name};
      for (std::string& cell : diagnosis::aggregate_cells(found->second))
        row.push_back(std::move(cell));
      per_case.rows.push_back(std::move(row));
    }
  }
  doc.heading("Each diagnoser over all runs");
  doc.table(overall);
  doc.heading("Each case and diagnoser");
  doc.paragraph(
      "Intervals in brackets are 95 %: Wilson for shares, Garwood for rates, a seeded bootstrap "
      "for medians and means. A diagnosis counts once its class holds on the campaign's "
      "persistence rule (consecutive ticks); definitions in full in docs/diagnosis.md#scoring.");
  doc.table(per_case);
  renders::ReportTable columns{{"column", "what it counts"}, {}};
  for (std::size_t c = 0; c < diagnosis::aggregate_columns().size(); ++c) {
    columns.rows.push_back(
        {diagnosis::aggregate_columns()[c], diagnosis::aggregate_column_definitions()[c]});
  }
  doc.heading("What each column counts");
  doc.table(columns);
  const diagnosis::TextTable targets = diagnosis::latency_target_table(score);
  if (!targets.rows.empty()) {
    doc.heading("Latency targets");
    doc.paragraph(
        "Each fault case's target for the median latency (1 s for a lost sensor, 3 s for the "
        "other faults) beside each diagnoser's median over its detected runs, its bootstrap 95 % "
        "interval and the runs behind it.");
    doc.table(renders::ReportTable{targets.header, targets.rows});
  }
}

std::string plot_caption(const std::string& name) {
  if (name.rfind("confusion_", 0) == 0) {
    return name.substr(10) + ": confusion matrix, runs of each case by the class diagnosed";
  }
  if (name == "latency") {
    return "latency: onset to diagnosis of each detected run, per fault, with each median and "
           "its 95 % bootstrap interval";
  }
  if (name == "tick_time") {
    return "tick_time: the distribution of each diagnoser's thread CPU time per tick";
  }
  if (name == "kb_scale") return "kb_scale: reasoning time against ontology size, and Pellet's";
  if (name.rfind("detection_", 0) == 0) {
    return name.substr(10) +
           ": detected share against severity per diagnoser, Wilson 95 % "
           "dashed, severities training never ran as dots";
  }
  if (name.rfind("latency_", 0) == 0) {
    return name.substr(8) + ": latency against severity, median with the quartiles dashed";
  }
  if (name == "operating_curve") {
    return "operating_curve: detection against false alarms per hour as min_ticks varies";
  }
  return name;
}

// The render a run's report leads with: its first diagnosis, else its onset, else its end.
std::string lead_frame(const fs::path& dir, const std::string& run) {
  for (const char* name : {"first_diagnosis_top.png", "onset_top.png", "end_top.png"}) {
    const fs::path p = fs::path(run) / "frames" / name;
    if (fs::exists(dir / p)) return p.string();
  }
  return {};
}

}  // namespace

std::vector<std::string> write_campaign_renders(const std::string& dir,
                                                const CampaignRenderInputs& inputs) {
  std::vector<std::string> plots;
  write_whole_directory(dir, "plots", [&](const std::string& staging) {
    for (const std::string& f : renders::write_campaign_plots(plot_data(inputs), staging)) {
      plots.push_back((fs::path("plots") / fs::path(f).filename()).string());
    }
  });
  renders::ReportDocument doc("Campaign report: " + inputs.campaign_name);
  std::size_t runs = 0;
  for (const auto& [name, s] : inputs.score.diagnosers)
    runs = std::max<std::size_t>(runs, s.all.runs);
  doc.bullets({"campaign file: " + inputs.campaign_file,
               "evaluation runs: " + std::to_string(runs) + ", each scored for every diagnoser",
               "wall time, training and evaluation: " + base::fixed(inputs.wall_time_s, 1) + " s",
               "the same figures as results.json and results.md; every run in results.sqlite"});
  add_tables(inputs.score, doc);
  add_multi_fault_tables(inputs.score, doc);
  add_sweep_tables(inputs, doc);
  if (!inputs.kb_scale.empty()) {
    doc.heading("Reasoning time against ontology size");
    doc.paragraph(
        "The model's Jackal ontology populated with telemetry samples to each Turtle "
        "size, materialised in full, then one more sample added and reasoned on "
        "incrementally (faultbench kb scale); the reference experiment's Pellet took "
        "2 s at 0.343 MB and 30 s at 4 MB.");
    renders::ReportTable t{
        {"ontology (MB)", "triples", "inferred", "materialise (s)", "one sample, incremental (s)"},
        {}};
    for (const experiments::KbScaleRow& r : inputs.kb_scale) {
      t.rows.push_back({base::fixed(r.ontology_mb, 3), std::to_string(r.triples),
                        std::to_string(r.inferred), base::fixed(r.materialise_seconds, 4),
                        base::fixed(r.incremental_sample_seconds, 6)});
    }
    doc.table(t);
  }
  doc.heading("Plots");
  for (const std::string& p : plots) {
    if (fs::path(p).extension() != ".png") continue;
    doc.image(p, plot_caption(fs::path(p).stem().string()),
              fs::path(p).replace_extension(".svg").string());
  }
  if (!inputs.rendered_runs.empty()) {
    doc.heading("Runs rendered");
    doc.paragraph("The first evaluation run of each case, recorded whole, with its own report.");
    std::vector<std::pair<std::string, std::string>> links;
    for (const std::string& run : inputs.rendered_runs) {
      links.emplace_back((fs::path(run) / "report.html").string(), run + ": report");
    }
    doc.links(links);
    for (const std::string& run : inputs.rendered_runs) {
      const std::string frame = lead_frame(dir, run);
      if (!frame.empty())
        doc.image(frame, run + ", from above", (fs::path(run) / "report.html").string());
    }
  }
  if (!inputs.provenance.campaign_name.empty()) {
    doc.heading("Provenance");
    doc.bullets(diagnosis::provenance_lines(inputs.provenance));
  }
  return renders::write_report(doc, dir);
}

}  // namespace faultbench::scenarios::internal
