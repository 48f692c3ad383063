#include "renders/run_report.h"

#include <cstdio>
#include <filesystem>

#include "base/number_text.h"
#include "base/strings.h"
#include "renders/run_record.h"

namespace faultbench::renders {

namespace {

namespace fs = std::filesystem;

std::string seconds_or(const std::optional<double>& t, const std::string& otherwise) {
  return t ? base::fixed(*t, 3) : otherwise;
}

void add_scenario(const RunRecord& run, ReportDocument& doc) {
  if (!run.description.empty()) doc.paragraph(run.description);
  doc.bullets({"scenario file: " + (run.scenario_file.empty() ? "-" : run.scenario_file),
               "seed: " + std::to_string(run.seed),
               "duration: " + base::fixed(run.duration_s, 1) + " s",
               "laps completed: " + std::to_string(run.summary.laps) +
                   ", goals aborted: " + std::to_string(run.summary.goals_aborted),
               "localisation error: mean " + base::fixed(run.summary.localisation_error_mean_m, 3) +
                   " m, max " + base::fixed(run.summary.localisation_error_max_m, 3) + " m"});
  doc.heading("Fault schedule");
  if (run.faults.empty()) {
    doc.paragraph("None: a fault-free run.");
    return;
  }
  ReportTable t{{"fault", "label", "injected (s)", "onset (s)", "end (s)"}, {}};
  for (const RecordedFault& f : run.faults) {
    t.rows.push_back({f.type, f.label, seconds_or(f.injected_s, "-"),
                      seconds_or(f.onset_s, "never acted"), seconds_or(f.end_s, "-")});
  }
  doc.table(t);
  doc.paragraph(
      "The onset is when the fault first acted on the robot (for the unseen obstacle, its first "
      "contact): what data rows are labelled and diagnoses scored against.");
}

void add_renders(const std::vector<RenderedMoment>& moments, ReportDocument& doc) {
  if (moments.empty()) return;
  doc.heading("Renders");
  for (const RenderedMoment& m : moments) {
    for (const std::string& f : m.files) {
      const bool top = f.find("_top.") != std::string::npos;
      doc.image(f, m.caption + (top ? ", from above" : ", from the chase camera"));
    }
  }
}

// What each plot of renders/run_plots.h shows, for its caption.
std::string plot_caption(const std::string& name) {
  static const std::pair<const char*, const char*> kCaptions[] = {
      {"wheels", "wheels: cmd_drive left and right against the measured wheel velocity (rad/s)"},
      {"currents", "currents: the left and right motor currents (A)"},
      {"ekf", "ekf: odometry/filtered's position and yaw variance (m^2, rad^2)"},
      {"scan", "scan: the fraction of each scan's beams with a valid range"},
      {"goal_status", "goal_status: move_base/status of the current goal (actionlib code)"},
      {"trajectory", "trajectory: ground truth against amcl_pose in the map frame (m)"},
  };
  for (const auto& [plot, caption] : kCaptions) {
    if (name == plot) return caption;
  }
  return name;
}

void add_plots(const std::vector<std::string>& plots, ReportDocument& doc) {
  if (plots.empty()) return;
  doc.heading("Plots");
  for (const std::string& p : plots) {
    const fs::path path(p);
    if (path.extension() != ".png") continue;
    const std::string svg = fs::path(path).replace_extension(".svg").string();
    bool has_svg = false;
    for (const std::string& q : plots) has_svg = has_svg || q == svg;
    doc.image(p, plot_caption(path.stem().string()), has_svg ? svg : std::string());
  }
}

void add_diagnoses(const std::vector<ReportDiagnosis>& diagnoses, ReportDocument& doc) {
  doc.heading("Diagnoses");
  if (diagnoses.empty()) {
    doc.paragraph("No diagnoser ran (faultbench run --model MODELDIR runs them).");
    return;
  }
  ReportTable t{
      {"time (s)", "diagnoser", "class", "component", "action", "confidence", "cause chain"}, {}};
  for (const ReportDiagnosis& d : diagnoses) {
    t.rows.push_back({base::fixed(d.time_s, 2), d.diagnoser,
                      d.fault_class + (d.intermittent ? " (intermittent)" : ""),
                      d.component.empty() ? "-" : d.component, d.action,
                      base::fixed(d.confidence, 3), base::join(d.cause_chain, " -> ")});
  }
  doc.paragraph("Each change of class, component or action, per diagnoser.");
  doc.table(t);
  for (const ReportDiagnosis& d : diagnoses) {
    if (d.fault_class == "Normal") continue;
    doc.heading("Why " + d.diagnoser + " said " + d.fault_class + " at " +
                base::fixed(d.time_s, 2) + " s");
    std::vector<std::string> why;
    why.push_back("rules: " + (d.rules.empty() ? "-" : base::join(d.rules, ", ")));
    for (const std::string& f : d.facts) why.push_back("fact: " + f);
    doc.bullets(why);
  }
}

// What made the run, as run.json records it; nothing for a run.json from before it did.
void add_provenance(const RecordedProvenance& p, ReportDocument& doc) {
  if (p.faultbench_version.empty()) return;
  const auto or_none = [](const std::string& s) { return s.empty() ? std::string("-") : s; };
  std::vector<std::string> lines = {
      "faultbench " + p.faultbench_version + " (source " + p.source_commit + ")",
      "command line: " + or_none(p.command_line)};
  if (!p.campaign.empty()) lines.push_back("campaign: " + p.campaign);
  lines.push_back(p.model_dir.empty()
                      ? std::string("model: none in the loop")
                      : "model: " + p.model_dir + " (fingerprint: SHA-256 of its manifest " +
                            p.model_sha256 + ")");
  doc.heading("Provenance");
  doc.bullets(lines);
}

}  // namespace

std::vector<std::string> write_run_report(const std::string& run_dir,
                                          const RunReportInputs& inputs) {
  const RunRecord run = read_run_json(run_dir);
  ReportDocument doc("Run report: " + run.scenario + " (seed " + std::to_string(run.seed) + ")");
  add_scenario(run, doc);
  add_renders(inputs.moments, doc);
  if (!inputs.video.empty()) {
    doc.heading("Video");
    const bool mp4 = fs::path(inputs.video).extension() == ".mp4";
    doc.links({{inputs.video,
                mp4 ? "the run from above, " + std::to_string(inputs.video_frames) + " frames"
                    : "the run from above as " + std::to_string(inputs.video_frames) +
                          " PNG frames (ffmpeg was not found to encode them)"}});
  }
  add_plots(inputs.plots, doc);
  add_diagnoses(inputs.diagnoses, doc);
  for (const TitledTable& t : inputs.tables) {
    doc.heading(t.title);
    doc.table(t.table);
  }
  add_provenance(run.provenance, doc);
  return write_report(doc, run_dir);
}

}  // namespace faultbench::renders
