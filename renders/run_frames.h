#pragma once
// The renders of one recorded run: the scene at the moments that matter (each fault's onset,
// the first diagnosis of a fault, the end of the run), each seen from above and from a chase
// camera behind the robot, written as PNG files.

#include <string>
#include <vector>

#include "renders/run_record.h"
#include "robots/robot_model.h"

namespace faultbench::renders {

struct RunFrameOptions {
  int width = 1280;  // px
  int height = 720;
};

// One moment rendered: NAME_top.png (top-down, orthographic) and NAME_chase.png (perspective).
struct RenderedMoment {
  std::string name;     // "onset", "first_diagnosis", "end"
  std::string caption;  // "onset of deflated_tyre at 38.66 s"
  double time_s = 0;
  std::vector<std::string> files;  // the paths written, top-down first
};

// Writes the moments of the run in `run_dir` into `out_dir` (created), in time order. The robot
// is `robot` or, when null, read from the URDF that run.json names. A second fault's onset is
// named onset_2, and so on. Throws base::InputError naming the file at fault.
std::vector<RenderedMoment> write_run_frames(const std::string& run_dir, const std::string& out_dir,
                                             const robots::RobotModel* robot = nullptr,
                                             const RunFrameOptions& options = {});
// The same from a run already read (read_run_record), so several renders share one reading.
std::vector<RenderedMoment> write_run_frames(const RunRecord& run, const robots::RobotModel& robot,
                                             const std::string& out_dir,
                                             const RunFrameOptions& options = {});

}  // namespace faultbench::renders
