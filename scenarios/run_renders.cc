#include "scenarios/run_renders.h"

#include <cstdio>
#include <filesystem>

#include "base/number_text.h"
#include "renders/run_frames.h"
#include "renders/run_plots.h"
#include "renders/run_report.h"
#include "renders/run_timeline.h"
#include "renders/run_video.h"
#include "scenarios/internal/output_directory.h"

namespace faultbench::scenarios {

using internal::write_whole_directory;

namespace {

namespace fs = std::filesystem;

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

std::vector<renders::ReportDiagnosis> changes(const RunDiagnoses& d) {
  std::vector<renders::ReportDiagnosis> out;
  for (const auto& events : d.events) {
    for (const diagnosis::DiagnosisEvent* e : diagnosis::diagnosis_changes(events)) {
      out.push_back(report_diagnosis(*e));
    }
  }
  return out;
}

// Each diagnoser's class changes, and the actions of the one in the loop, for the timeline.
std::vector<renders::DiagnoserTimeline> timelines(const RunDiagnoses& d) {
  std::vector<renders::DiagnoserTimeline> out;
  for (std::size_t i = 0; i < d.events.size(); ++i) {
    renders::DiagnoserTimeline t;
    for (const diagnosis::DiagnosisEvent* e : diagnosis::diagnosis_changes(d.events[i])) {
      t.diagnoser = e->diagnoser;
      if (t.changes.empty() || t.changes.back().fault_class != e->fault_class)
        t.changes.push_back({e->time, e->fault_class});
    }
    if (i < d.scores.size()) {
      if (t.diagnoser.empty()) t.diagnoser = d.scores[i].diagnoser;
      for (const diagnosis::ActionOutcome& a : d.scores[i].loop.actions)
        t.actions.push_back({a.time, a.action});
    }
    out.push_back(std::move(t));
  }
  return out;
}

}  // namespace

renders::ReportTable run_score_table(const std::vector<diagnosis::RunScore>& scores) {
  renders::ReportTable t{
      {"diagnoser", "result", "latency (s)", "isolated", "diagnosed", "correct time",
       "class changes / min", "wrong-class episodes", "false alarms", "tick CPU p99 (ms)"},
      {}};
  for (const diagnosis::RunScore& s : scores) {
    const std::string result = !s.faulty ? "fault-free run" : (s.detected ? "detected" : "missed");
    t.rows.push_back(
        {s.diagnoser, result, s.detected ? base::fixed(s.latency_s, 2) : "-",
         s.faulty ? (s.isolated ? "yes" : "no") : "-", s.diagnosed_class,
         s.correct_time_fraction ? base::fixed(*s.correct_time_fraction * 100.0, 1) + " %" : "-",
         s.class_changes_per_minute ? base::fixed(*s.class_changes_per_minute, 2) : "-",
         s.faulty ? std::to_string(s.wrong_class_episodes) : "-", std::to_string(s.false_alarms),
         s.tick_cpu ? base::fixed(s.tick_cpu->p99 * 1e3, 3) : "-"});
  }
  return t;
}

renders::ReportTable run_actions_table(const diagnosis::ClosedLoop& loop) {
  renders::ReportTable t{{"time (s)", "action", "episode", "achieved", "at (s)"}, {}};
  for (const diagnosis::ActionOutcome& a : loop.actions) {
    t.rows.push_back({base::fixed(a.time, 2), a.action, std::to_string(a.episode),
                      a.achieved ? "yes" : "no",
                      a.achieved_at ? base::fixed(*a.achieved_at, 2) : "-"});
  }
  t.rows.push_back({"end", "mission ended " + loop.end_state, "", "", ""});
  return t;
}

RunRenderFiles write_run_renders(const std::string& run_dir, const robots::RobotModel& robot,
                                 const RunDiagnoses& diagnoses, const RunRenderOptions& options) {
  RunRenderFiles out;
  renders::RunReportInputs report;
  write_whole_directory(run_dir, "plots", [&](const std::string& dir) {
    for (const std::string& f : renders::write_run_plots(run_dir, dir)) {
      report.plots.push_back(final_relative("plots", f));
    }
    if (diagnoses.events.empty()) return;
    const auto strip = renders::write_run_timeline(run_dir, timelines(diagnoses), dir);
    report.timeline = final_relative("plots", strip.at(0));
    report.timeline_svg = final_relative("plots", strip.at(1));
  });
  // One reading of the record for the frames and the video.
  const renders::RunRecord record = renders::read_run_record(run_dir);
  write_whole_directory(run_dir, "frames", [&](const std::string& dir) {
    report.moments = renders::write_run_frames(record, robot, dir);
    for (renders::RenderedMoment& m : report.moments) {
      for (std::string& f : m.files) f = final_relative("frames", f);
    }
  });
  if (options.video) {
    write_whole_directory(run_dir, "video", [&](const std::string& dir) {
      const renders::RunVideo v = renders::write_run_video(record, robot, dir);
      report.video = v.video.empty() ? "video/sequence" : "video/run.mp4";
      report.video_frames = v.frames;
    });
    out.video = (fs::path(run_dir) / report.video).string();
  }
  out.plots = report.plots.size() + (report.timeline.empty() ? 0 : 2);
  for (const renders::RenderedMoment& m : report.moments) out.frames += m.files.size();
  report.diagnoses = changes(diagnoses);
  report.problems = diagnoses.problems;
  if (!diagnoses.scores.empty()) {
    report.tables.push_back({"Scores against the ground truth", run_score_table(diagnoses.scores)});
    const diagnosis::RunScore& in_loop = diagnoses.scores.front();
    if (in_loop.loop.in_the_loop) {
      report.tables.push_back(
          {"Actions " + in_loop.diagnoser + " sent to the robot", run_actions_table(in_loop.loop)});
    }
  }
  out.reports = renders::write_run_report(run_dir, report);
  return out;
}

}  // namespace faultbench::scenarios
