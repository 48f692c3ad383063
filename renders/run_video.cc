#include "renders/run_video.h"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <vector>

#include "base/error.h"
#include "renders/internal/camera.h"
#include "renders/internal/offscreen_renderer.h"
#include "renders/internal/run_scene.h"
#include "renders/run_record.h"

extern char** environ;

namespace faultbench::renders {

using internal::Camera;
using internal::OffscreenRenderer;
using internal::plan_bounds;
using internal::PlanBounds;
using internal::run_scene_at;
using internal::top_down_camera;
using internal::write_png;

namespace {

namespace fs = std::filesystem;

// Runs argv[0] (found on the PATH) and waits; its exit status, or -1 when it could not start.
int run_program(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  argv.reserve(args.size() + 1);
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawnp(&pid, argv[0], nullptr, nullptr, argv.data(), environ) != 0) return -1;
  int status = 0;
  if (waitpid(pid, &status, 0) != pid) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

std::string find_on_path(const std::string& program) {
  const char* path = std::getenv("PATH");
  if (path == nullptr) return {};
  std::string dirs = path;
  for (std::size_t begin = 0; begin <= dirs.size();) {
    std::size_t end = dirs.find(':', begin);
    if (end == std::string::npos) end = dirs.size();
    const fs::path candidate = fs::path(dirs.substr(begin, end - begin)) / program;
    if (end > begin && ::access(candidate.c_str(), X_OK) == 0) return candidate.string();
    begin = end + 1;
  }
  return {};
}

RunVideo write_run_video(const std::string& run_dir, const std::string& out_dir,
                         const robots::RobotModel* robot, const RunVideoOptions& options) {
  if (!(options.step_s > 0) || options.frames_per_second <= 0) {
    throw base::InputError("video: the step and the frame rate must be positive");
  }
  const RunRecord run = read_run_record(run_dir);
  if (robot != nullptr) return write_run_video(run, *robot, out_dir, options);
  return write_run_video(run, read_run_robot(run, run_dir), out_dir, options);
}

RunVideo write_run_video(const RunRecord& run, const robots::RobotModel& robot,
                         const std::string& out_dir, const RunVideoOptions& options) {
  if (!(options.step_s > 0) || options.frames_per_second <= 0) {
    throw base::InputError("video: the step and the frame rate must be positive");
  }
  const fs::path sequence = fs::path(out_dir) / "sequence";
  std::error_code ec;
  fs::create_directories(sequence, ec);
  if (ec) throw base::InputError(sequence.string() + ": cannot create: " + ec.message());

  OffscreenRenderer renderer(options.width, options.height);
  const PlanBounds b = plan_bounds(run);
  const Camera top =
      top_down_camera(b.x_min, b.x_max, b.y_min, b.y_max, options.width, options.height);
  const double end = run.truth.empty() ? run.duration_s : run.truth.back().time_s;
  RunVideo out;
  const auto count = static_cast<std::size_t>(std::floor(end / options.step_s)) + 1;
  for (std::size_t i = 0; i < count; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%05zu.png", i);
    const double t = static_cast<double>(i) * options.step_s;
    write_png(renderer.render(run_scene_at(run, robot, t), top), (sequence / name).string(),
              /*fast=*/true);
  }
  out.frames = count;
  const std::string ffmpeg = find_on_path("ffmpeg");
  if (ffmpeg.empty()) {
    out.sequence = sequence.string();
    return out;
  }
  const std::string video = (fs::path(out_dir) / "run.mp4").string();
  // yuv420p and even sizes: what every player decodes. veryfast: half the default preset's
  // time for a file 4 % larger (docs/performance.md).
  const int status =
      run_program({ffmpeg, "-nostdin", "-y", "-loglevel", "error", "-framerate",
                   std::to_string(options.frames_per_second), "-i",
                   (sequence / "frame_%05d.png").string(), "-c:v", "libx264", "-preset", "veryfast",
                   "-pix_fmt", "yuv420p", "-vf", "scale=trunc(iw/2)*2:trunc(ih/2)*2", video});
  if (status != 0) {
    throw base::InputError(video + ": ffmpeg (" + ffmpeg + ") failed with status " +
                           std::to_string(status) + "; the frames are in " + sequence.string());
  }
  fs::remove_all(sequence);
  out.video = video;
  return out;
}

}  // namespace faultbench::renders
