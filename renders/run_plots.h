#pragma once
// The plots of one recorded run, read from its directory (the topic CSVs and run.json that
// `faultbench run` writes): telemetry over time with the fault onset marked and the episodes of
// the published diagnosis shaded, and the path in the plane. A read-only consumer: it never runs
// a simulation.

#include <string>
#include <vector>

namespace faultbench::renders {

struct RunPlotOptions {
  int width = 1280;  // px (pt in SVG)
  int height = 720;
};

// Writes into `out_dir` (created), each as NAME.png and NAME.svg:
//   wheels      cmd_drive left and right against feedback's measured velocity (rad/s)
//   currents    feedback's motor currents, left and right (A)
//   ekf         odometry/filtered's position and yaw variance (m^2, rad^2)
//   scan        the fraction of each scan's beams with a valid range (1)
//   goal_status move_base/status of the current goal (actionlib code)
//   trajectory  x-y in the map frame of ground_truth (when recorded) and of the robot's own
//               estimate, amcl_pose (m; odometry/filtered is in the odom frame)
// A plot whose topics the run did not record is left out. Returns the files written, in that
// order. Throws base::InputError naming the file when the directory or run.json is unreadable.
std::vector<std::string> write_run_plots(const std::string& run_dir, const std::string& out_dir,
                                         const RunPlotOptions& options = {});

}  // namespace faultbench::renders
