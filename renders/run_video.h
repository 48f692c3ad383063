#pragma once
// A run as a moving picture: the top-down render at a fixed step of simulated time, written as
// a PNG sequence and, when ffmpeg is on the PATH, encoded into an H.264 MP4 that any player
// opens (the sequence is then removed).

#include <string>

#include "renders/run_record.h"
#include "robots/robot_model.h"

namespace faultbench::renders {

struct RunVideoOptions {
  int width = 1280;  // px
  int height = 720;
  double step_s = 0.25;        // s of simulated time between frames
  int frames_per_second = 20;  // playback: 20 frames a second plays 5 s of the run a second
};

struct RunVideo {
  std::size_t frames = 0;
  std::string video;     // the MP4, if ffmpeg made one
  std::string sequence;  // the directory of frame_00000.png, ... when it did not
};

// Renders the run in run_dir into out_dir (created). The robot as write_run_frames takes it.
// Throws base::InputError naming the file at fault, or ffmpeg's exit status when it fails.
RunVideo write_run_video(const std::string& run_dir, const std::string& out_dir,
                         const robots::RobotModel* robot = nullptr,
                         const RunVideoOptions& options = {});
// The same from a run already read (read_run_record).
RunVideo write_run_video(const RunRecord& run, const robots::RobotModel& robot,
                         const std::string& out_dir, const RunVideoOptions& options = {});

// The path of `program` on the PATH, or empty when it is not there.
std::string find_on_path(const std::string& program);

}  // namespace faultbench::renders
