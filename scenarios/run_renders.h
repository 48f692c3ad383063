#pragma once
// What a finished run leaves for people to look at, beside its telemetry: the plots
// (DIR/plots), the off-screen renders (DIR/frames) and the report (DIR/report.md and
// report.html) with the diagnoses and scores of the diagnosers that ran, if any.

#include <string>
#include <vector>

#include "diagnosis/diagnosis_event.h"
#include "diagnosis/scoring.h"
#include "renders/report_document.h"
#include "robots/robot_model.h"

namespace faultbench::scenarios {

// The diagnosers of a run: per diagnoser, its per-tick events and its score, in one order.
struct RunDiagnoses {
  std::vector<std::vector<diagnosis::DiagnosisEvent>> events;
  std::vector<diagnosis::RunScore> scores;
  // What went wrong with a diagnoser outside the bench (it crashed, hung, answered garbage),
  // one sentence each, for the report.
  std::vector<std::string> problems;
};

struct RunRenderOptions {
  bool video = false;  // also DIR/video: run.mp4 (ffmpeg) or the frame sequence
};

struct RunRenderFiles {
  std::size_t plots = 0;   // files in DIR/plots
  std::size_t frames = 0;  // files in DIR/frames
  std::string video;       // DIR/video/run.mp4 or DIR/video/sequence, if made
  std::vector<std::string> reports;
};

// Writes the renders of the run recorded in run_dir. plots/ and frames/ are each drawn into a
// NAME.partial directory renamed when whole, the reports written last; an earlier run's are
// replaced. Throws base::InputError naming the file at fault.
RunRenderFiles write_run_renders(const std::string& run_dir, const robots::RobotModel& robot,
                                 const RunDiagnoses& diagnoses = {},
                                 const RunRenderOptions& options = {});

// The scores of the diagnosers of one run as a table: diagnoser, result, latency, isolation,
// class, false alarms, tick p99.
renders::ReportTable run_score_table(const std::vector<diagnosis::RunScore>& scores);

// The actions the diagnoser in the loop sent, one row each: time, action, diagnosis episode,
// whether it achieved its goal and when (diagnosis::ActionOutcome), then the mission's end state.
renders::ReportTable run_actions_table(const diagnosis::ClosedLoop& loop);

}  // namespace faultbench::scenarios
