#include "renders/run_frames.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "base/error.h"
#include "renders/internal/camera.h"
#include "renders/internal/offscreen_renderer.h"
#include "renders/internal/run_scene.h"
#include "renders/run_record.h"

namespace faultbench::renders {

using internal::Camera;
using internal::chase_camera;
using internal::OffscreenRenderer;
using internal::plan_bounds;
using internal::PlanBounds;
using internal::run_scene_at;
using internal::Scene;
using internal::top_down_camera;
using internal::write_png;

namespace {

namespace fs = std::filesystem;

std::string caption(const std::string& what, double t) {
  char buf[32];
  std::snprintf(buf, sizeof buf, " at %.2f s", t);
  return what + buf;
}

std::vector<RenderedMoment> moments_of(const RunRecord& run) {
  std::vector<RenderedMoment> out;
  int onsets = 0;
  for (const RecordedFault& f : run.faults) {
    if (!f.onset_s) continue;  // never acted
    ++onsets;
    const std::string name = onsets == 1 ? "onset" : "onset_" + std::to_string(onsets);
    out.push_back({name, caption("onset of " + f.type, *f.onset_s), *f.onset_s, {}});
  }
  for (const DiagnosisChange& d : run.diagnoses) {
    if (d.fault_class == "Normal") continue;
    out.push_back(
        {"first_diagnosis", caption("first diagnosis, " + d.fault_class, d.time_s), d.time_s, {}});
    break;
  }
  const double end = run.truth.empty() ? run.duration_s : run.truth.back().time_s;
  out.push_back({"end", caption("end of the run", end), end, {}});
  std::stable_sort(out.begin(), out.end(), [](const RenderedMoment& a, const RenderedMoment& b) {
    return a.time_s < b.time_s;
  });
  return out;
}

}  // namespace

std::vector<RenderedMoment> write_run_frames(const std::string& run_dir, const std::string& out_dir,
                                             const robots::RobotModel* robot,
                                             const RunFrameOptions& options) {
  const RunRecord run = read_run_record(run_dir);
  if (robot != nullptr) return write_run_frames(run, *robot, out_dir, options);
  return write_run_frames(run, read_run_robot(run, run_dir), out_dir, options);
}

std::vector<RenderedMoment> write_run_frames(const RunRecord& run, const robots::RobotModel& robot,
                                             const std::string& out_dir,
                                             const RunFrameOptions& options) {
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec) throw base::InputError(out_dir + ": cannot create: " + ec.message());

  OffscreenRenderer renderer(options.width, options.height);
  const PlanBounds b = plan_bounds(run);
  const Camera top =
      top_down_camera(b.x_min, b.x_max, b.y_min, b.y_max, options.width, options.height);
  std::vector<RenderedMoment> moments = moments_of(run);
  for (RenderedMoment& m : moments) {
    const Scene scene = run_scene_at(run, robot, m.time_s);
    const std::string top_file = (fs::path(out_dir) / (m.name + "_top.png")).string();
    write_png(renderer.render(scene, top), top_file);
    m.files.push_back(top_file);
    if (const TimedPose* pose = pose_at(run.truth, m.time_s)) {
      const std::string chase_file = (fs::path(out_dir) / (m.name + "_chase.png")).string();
      write_png(renderer.render(scene, chase_camera(pose->X_WB, options.width, options.height)),
                chase_file);
      m.files.push_back(chase_file);
    }
  }
  return moments;
}

}  // namespace faultbench::renders
