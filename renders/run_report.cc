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

void add_summary(const RunRecord& run, ReportDocument& doc) {
  if (!run.description.empty()) doc.paragraph(run.description);
  doc.bullets({"scenario file: " + (run.scenario_file.empty() ? "-" : run.scenario_file),
               "seed: " + std::to_string(run.seed),
               "duration: " + base::fixed(run.duration_s, 1) + " s",
               "laps completed: " + std::to_string(run.summary.laps) +
                   ", goals aborted: " + std::to_string(run.summary.goals_aborted),
               "localisation error: mean " + base::fixed(run.summary.localisation_error_mean_m, 3) +
                   " m, max " + base::fixed(run.summary.localisation_error_max_m, 3) + " m"});
}

void add_fault_schedule(const RunRecord& run, ReportDocument& doc) {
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
}

// One diagnoser's stretch of one fault class: the changes of component or action within it.
struct Episode {
  std::vector<const ReportDiagnosis*> changes;
  double end_s = 0;  // the next class's start, or the run's end
  bool to_the_end = false;
};

// The episodes of a fault class, per diagnoser in the order the diagnoses list them.
std::vector<Episode> fault_episodes(const std::vector<ReportDiagnosis>& diagnoses,
                                    double duration_s) {
  std::vector<Episode> out;
  for (std::size_t i = 0; i < diagnoses.size(); ++i) {
    const ReportDiagnosis& d = diagnoses[i];
    const bool continues = i > 0 && diagnoses[i - 1].diagnoser == d.diagnoser &&
                           diagnoses[i - 1].fault_class == d.fault_class;
    if (d.fault_class == "Normal") continue;
    if (!continues) out.push_back({{}, duration_s, true});
    out.back().changes.push_back(&d);
    const bool next_same_diagnoser =
        i + 1 < diagnoses.size() && diagnoses[i + 1].diagnoser == d.diagnoser;
    if (next_same_diagnoser && diagnoses[i + 1].fault_class != d.fault_class) {
      out.back().end_s = diagnoses[i + 1].time_s;
      out.back().to_the_end = false;
    }
  }
  return out;
}

// An episode's fold: each of its diagnoses with its rules and the facts they matched.
std::vector<std::string> episode_items(const Episode& e) {
  std::vector<std::string> items;
  for (const ReportDiagnosis* d : e.changes) {
    items.push_back("at " + base::fixed(d->time_s, 2) + " s: component " +
                    (d->component.empty() ? "-" : d->component) + ", action " + d->action +
                    "; rules: " + (d->rules.empty() ? "-" : base::join(d->rules, ", ")));
    for (const std::string& f : d->facts) items.push_back("fact: " + f);
  }
  return items;
}

std::string episode_summary(const Episode& e) {
  const ReportDiagnosis& first = *e.changes.front();
  const std::string end =
      e.to_the_end ? "the end (" + base::fixed(e.end_s, 2) + " s)" : base::fixed(e.end_s, 2) + " s";
  const std::size_t n = e.changes.size();
  return first.diagnoser + ": " + first.fault_class + " from " + base::fixed(first.time_s, 2) +
         " s to " + end + (n > 1 ? ", " + std::to_string(n) + " diagnoses" : std::string());
}

// Why each diagnosis of a fault was made, one fold per episode, so the report stays short.
void add_explanations(const std::vector<ReportDiagnosis>& diagnoses, double duration_s,
                      ReportDocument& doc) {
  const std::vector<Episode> episodes = fault_episodes(diagnoses, duration_s);
  if (episodes.empty()) return;
  doc.heading("Why each diagnosis was made");
  doc.paragraph(
      "One entry per episode (a diagnoser giving one fault class until it gives another); open "
      "it for the rules that concluded each of its diagnoses and the facts they matched.");
  for (const Episode& e : episodes) doc.details(episode_summary(e), episode_items(e));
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
  add_summary(run, doc);
  for (const TitledTable& t : inputs.tables) {
    doc.heading(t.title);
    doc.table(t.table);
  }
  if (!inputs.problems.empty()) {
    doc.heading("Problems of the diagnosers");
    doc.bullets(inputs.problems);
  }
  if (!inputs.timeline.empty()) {
    doc.heading("Timeline");
    doc.image(inputs.timeline,
              "timeline: the ground truth's class against each diagnoser's, actions marked",
              inputs.timeline_svg);
  }
  add_fault_schedule(run, doc);
  add_diagnoses(inputs.diagnoses, doc);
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
  add_explanations(inputs.diagnoses, run.duration_s, doc);
  add_provenance(run.provenance, doc);
  return write_report(doc, run_dir);
}

}  // namespace faultbench::renders
