#pragma once
// The timeline strip of a run: one row for the ground truth's class over time (run.json's
// faults) and one for each diagnoser's, spans coloured by class, and the actions the diagnoser
// in the loop sent marked on its row. What each diagnoser said, when, against what happened.

#include <string>
#include <vector>

#include "renders/run_plots.h"

namespace faultbench::renders {

// The class a diagnoser gave from time_s on (each change of it, in time order).
struct ClassChange {
  double time_s = 0;
  std::string fault_class;  // Normal or AbNormal<Label>
};

struct SentAction {
  double time_s = 0;
  std::string action;  // diagnosis::action_name: stop, return_to_emergency_waypoint, ...
};

struct DiagnoserTimeline {
  std::string diagnoser;
  std::vector<ClassChange> changes;  // before the first, the diagnoser had said nothing yet
  std::vector<SentAction> actions;   // the diagnoser in the loop's only
};

// Writes out_dir/timeline.png and timeline.svg (out_dir created) for the run in run_dir, the
// ground truth on top: Normal where no fault acted, each fault's label from its onset to its
// end. Returns the two files. Throws base::InputError naming the file when run.json is
// unreadable or a file cannot be written.
std::vector<std::string> write_run_timeline(const std::string& run_dir,
                                            const std::vector<DiagnoserTimeline>& diagnosers,
                                            const std::string& out_dir,
                                            const RunPlotOptions& options = {1280, 0});

}  // namespace faultbench::renders
