#pragma once
// The report of one run, report.md and report.html in its directory, what a reader wants first
// first: the mission's summary, the scoring tables the caller gives, the timeline strip, the
// fault schedule and the diagnoses; then the renders and plots; then, folded per diagnosis
// episode, the rules and facts behind each diagnosis; last, what made the run.

#include <string>
#include <vector>

#include "renders/report_document.h"
#include "renders/run_frames.h"

namespace faultbench::renders {

// A diagnosis as a diagnoser gave it (the report lists each change of class, component or
// action): the renders know no diagnoser, so the caller copies its events into these.
struct ReportDiagnosis {
  double time_s = 0;
  std::string diagnoser;  // two_tier, ml_only, kb_only, ros_baseline
  std::string fault_class;
  std::string component;
  std::string action;
  double confidence = 0;
  bool intermittent = false;
  std::vector<std::string> cause_chain, rules, facts;
};

struct TitledTable {
  std::string title;
  ReportTable table;
};

struct RunReportInputs {
  // Paths relative to the run's directory: frames/onset_top.png, plots/wheels.png, ...
  std::vector<RenderedMoment> moments;
  std::vector<std::string> plots;  // PNG and SVG files; each PNG links to its SVG when listed
  std::vector<ReportDiagnosis> diagnoses;
  std::vector<TitledTable> tables;    // the scores, as the caller words them
  std::vector<std::string> problems;  // of the diagnosers (one crashed, ...), after the scores
  // The timeline strip (plots/timeline.png, renders/run_timeline.h) and its SVG; empty: none.
  std::string timeline, timeline_svg;
  // The run's video (video/run.mp4) or, without ffmpeg, its frame sequence's directory; empty
  // when none was made.
  std::string video;
  std::size_t video_frames = 0;
};

// Writes report.md and report.html into run_dir; returns their paths. Throws base::InputError
// naming the file when run.json cannot be read or a listed file does not exist.
std::vector<std::string> write_run_report(const std::string& run_dir,
                                          const RunReportInputs& inputs);

}  // namespace faultbench::renders
