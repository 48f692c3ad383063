#include "scenarios/run_renders.h"

#include <cstdio>
#include <filesystem>

#include "renders/run_frames.h"
#include "renders/run_plots.h"
#include "renders/run_report.h"

namespace faultbench::scenarios {

namespace {

namespace fs = std::filesystem;

std::string decimals(double v, int places) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", places, v);
  return buf;
}

// Fills DIR/NAME whole or not at all: `write` draws into NAME.partial, renamed when done.
template <class Write>
void write_whole(const std::string& run_dir, const std::string& name, Write write) {
  const fs::path partial = fs::path(run_dir) / (name + ".partial"), done = fs::path(run_dir) / name;
  fs::remove_all(partial);
  write(partial.string());
  fs::remove_all(done);
  fs::rename(partial, done);
}

// A path under run_dir/NAME.partial as it will be once renamed, relative to run_dir.
std::string final_relative(const std::string& name, const std::string& path) {
  return (fs::path(name) / fs::path(path).filename()).string();
}

renders::ReportDiagnosis report_diagnosis(const diagnosis::DiagnosisEvent& e) {
  return {e.time,
          e.diagnoser,
          e.fault_class,
          e.component,
          std::string(diagnosis::action_name(e.action)),
          e.confidence,
          e.intermittent,
          e.cause_chain,
          e.rules,
          e.facts};
}

// Each diagnoser's events where its class, component or action changes, the first included.
std::vector<renders::ReportDiagnosis> changes(const RunDiagnoses& d) {
  std::vector<renders::ReportDiagnosis> out;
  for (const auto& events : d.events) {
    const diagnosis::DiagnosisEvent* last = nullptr;
    for (const diagnosis::DiagnosisEvent& e : events) {
      if (last == nullptr || e.fault_class != last->fault_class || e.component != last->component ||
          e.action != last->action) {
        out.push_back(report_diagnosis(e));
      }
      last = &e;
    }
  }
  return out;
}

}  // namespace

renders::ReportTable run_score_table(const std::vector<diagnosis::RunScore>& scores) {
  renders::ReportTable t{{"diagnoser", "result", "latency (s)", "isolated", "diagnosed",
                          "false alarms", "tick p99 (ms)"},
                         {}};
  for (const diagnosis::RunScore& s : scores) {
    const std::string result = !s.faulty ? "fault-free run" : (s.detected ? "detected" : "missed");
    t.rows.push_back({s.diagnoser, result, s.detected ? decimals(s.latency_s, 2) : "-",
                      s.faulty ? (s.isolated ? "yes" : "no") : "-", s.diagnosed_class,
                      std::to_string(s.false_alarms), decimals(s.tick_seconds_p99 * 1e3, 3)});
  }
  return t;
}

RunRenderFiles write_run_renders(const std::string& run_dir, const robots::RobotModel& robot,
                                 const RunDiagnoses& diagnoses) {
  RunRenderFiles out;
  renders::RunReportInputs report;
  write_whole(run_dir, "plots", [&](const std::string& dir) {
    for (const std::string& f : renders::write_run_plots(run_dir, dir)) {
      report.plots.push_back(final_relative("plots", f));
    }
  });
  write_whole(run_dir, "frames", [&](const std::string& dir) {
    report.moments = renders::write_run_frames(run_dir, dir, &robot);
    for (renders::RenderedMoment& m : report.moments) {
      for (std::string& f : m.files) f = final_relative("frames", f);
    }
  });
  out.plots = report.plots.size();
  for (const renders::RenderedMoment& m : report.moments) out.frames += m.files.size();
  report.diagnoses = changes(diagnoses);
  if (!diagnoses.scores.empty()) {
    report.tables.push_back({"Scores against the ground truth", run_score_table(diagnoses.scores)});
  }
  out.reports = renders::write_run_report(run_dir, report);
  return out;
}

}  // namespace faultbench::scenarios
