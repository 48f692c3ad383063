#include "renders/run_plots.h"

#include <cmath>
#include <filesystem>
#include <map>

#include "base/error.h"
#include "base/sim_time.h"
#include "renders/internal/class_colours.h"
#include "renders/internal/plot.h"
#include "renders/run_record.h"
#include "robots/telemetry_csv_reader.h"
#include "robots/topics.h"

namespace faultbench::renders {

using internal::Band;
using internal::Colour;
using internal::Marker;
using internal::PlotSpec;
using internal::Series;
using internal::write_plot;

namespace {

namespace fs = std::filesystem;
namespace topics = robots::topics;

constexpr Colour kBlue{31, 119, 180}, kOrange{255, 127, 14}, kRed{214, 39, 40};

// What the plots need of a run, gathered in one pass over its files.
struct RunData {
  Series cmd_left{"cmd_drive left", {}, {}, kBlue, true},
      cmd_right{"cmd_drive right", {}, {}, kOrange, true};
  Series fb_left{"measured left", {}, {}, kBlue}, fb_right{"measured right", {}, {}, kOrange};
  Series cur_left{"current left", {}, {}, kBlue}, cur_right{"current right", {}, {}, kOrange};
  Series pos_var{"position variance (m^2)", {}, {}, kBlue},
      yaw_var{"yaw variance (rad^2)", {}, {}, kOrange};
  Series scan_valid{"valid beams", {}, {}, kBlue};
  Series goal{"current goal", {}, {}, kBlue};
  // The truth a wide pale line, the estimate a thin dark one over it: where they part shows.
  Series truth{"ground truth", {}, {}, {175, 175, 175}, false, false, 6.0},
      amcl{"estimate (amcl_pose)", {}, {}, kBlue, false, false, 1.2};
  std::vector<Marker> markers;  // fault onsets
  std::vector<Band> bands;      // the episodes of a published fault class
};

// An episode of the class published on `diagnostics`, from `start` on, as a band.
void close_episode(const std::string& cls, double start, double end, RunData& d) {
  if (cls == "Normal" || !(end > start)) return;
  d.bands.push_back(
      {start, end, "diagnosis: " + cls, internal::tint(internal::class_colour(cls), 0.35)});
}

void add(Series& s, double x, double y) {
  s.x.push_back(x);
  s.y.push_back(y);
}

void read_telemetry(const std::string& run_dir, double duration_s, RunData& d) {
  // Only the topics the plots draw: the run's other files are not read at all.
  robots::TelemetryCsvReader reader(
      run_dir,
      {topics::kCmdDrive, topics::kFeedback, topics::kOdometryFiltered, topics::kGroundTruth,
       topics::kAmclPose, topics::kScan, topics::kMoveBaseStatus, topics::kDiagnostics});
  std::string last_class = "Normal";
  double since = 0.0;
  while (auto m = reader.next()) {
    const double t = base::seconds(m->time_ns);
    if (const auto* drive = std::get_if<robots::Drive>(&m->message);
        drive && m->topic == topics::kCmdDrive) {
      add(d.cmd_left, t, drive->drivers[0]);
      add(d.cmd_right, t, drive->drivers[1]);
    } else if (const auto* fb = std::get_if<robots::Feedback>(&m->message)) {
      add(d.fb_left, t, fb->drivers[0].measured_velocity);
      add(d.fb_right, t, fb->drivers[1].measured_velocity);
      add(d.cur_left, t, fb->drivers[0].current);
      add(d.cur_right, t, fb->drivers[1].current);
    } else if (const auto* odom = std::get_if<robots::Odometry>(&m->message)) {
      const auto& p = odom->pose.pose.position;
      if (m->topic == topics::kOdometryFiltered) {
        add(d.pos_var, t, odom->pose.covariance[0] + odom->pose.covariance[7]);
        add(d.yaw_var, t, odom->pose.covariance[35]);
      } else if (m->topic == topics::kGroundTruth) {
        add(d.truth, p.x, p.y);
      }
    } else if (const auto* pose = std::get_if<robots::PoseWithCovarianceStamped>(&m->message)) {
      add(d.amcl, pose->pose.pose.position.x, pose->pose.pose.position.y);
    } else if (const auto* scan = std::get_if<robots::LaserScan>(&m->message)) {
      std::size_t valid = 0;
      for (float r : scan->ranges) valid += std::isfinite(r) && r >= scan->range_min ? 1 : 0;
      add(d.scan_valid, t,
          scan->ranges.empty() ? 0.0 : double(valid) / double(scan->ranges.size()));
    } else if (const auto* status = std::get_if<robots::GoalStatusArray>(&m->message)) {
      if (!status->status_list.empty()) add(d.goal, t, status->status_list.back().status);
    } else if (auto published = published_class(*m)) {
      // The published class's episodes: the diagnosis a user would have seen.
      if (*published != last_class) {
        close_episode(last_class, since, t, d);
        last_class = *published;
        since = t;
      }
    }
  }
  close_episode(last_class, since, duration_s, d);
}

double read_onsets(const std::string& run_dir, RunData& d) {
  const RunRecord run = read_run_json(run_dir);
  for (const RecordedFault& f : run.faults) {
    if (f.onset_s) d.markers.push_back({*f.onset_s, "onset: " + f.type, kRed});  // else never acted
  }
  return run.duration_s;
}

}  // namespace

std::vector<std::string> write_run_plots(const std::string& run_dir, const std::string& out_dir,
                                         const RunPlotOptions& options) {
  RunData d;
  const double duration_s = read_onsets(run_dir, d);
  read_telemetry(run_dir, duration_s, d);
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec) throw base::InputError(out_dir + ": cannot create: " + ec.message());
  const std::string time = "time (s)";
  std::vector<std::pair<std::string, PlotSpec>> plots = {
      {"wheels",
       {"Wheel commands and measured velocity",
        time,
        "wheel velocity (rad/s)",
        {d.cmd_left, d.cmd_right, d.fb_left, d.fb_right},
        d.markers}},
      {"currents", {"Motor currents", time, "current (A)", {d.cur_left, d.cur_right}, d.markers}},
      {"ekf",
       {"EKF covariance (odometry/filtered)",
        time,
        "variance (m^2, rad^2)",
        {d.pos_var, d.yaw_var},
        d.markers}},
      {"scan", {"Scan validity", time, "valid beams (fraction)", {d.scan_valid}, d.markers}},
      {"goal_status",
       {"move_base goal status (1 active, 3 succeeded, 4 aborted)",
        time,
        "status (actionlib code)",
        {d.goal},
        d.markers}},
      {"trajectory",
       {"Trajectory in the map frame", "x (m)", "y (m)", {d.truth, d.amcl}, {}, true}},
  };
  std::vector<std::string> written;
  for (auto& [name, spec] : plots) {
    if (!spec.equal_axes) spec.bands = d.bands;  // the time plots
    std::erase_if(spec.series, [](const Series& s) { return s.x.empty(); });
    if (spec.series.empty()) continue;  // none of its topics was recorded
    for (const char* ext : {".png", ".svg"}) {
      const std::string path = (fs::path(out_dir) / (name + ext)).string();
      write_plot(spec, path, options.width, options.height);
      written.push_back(path);
    }
  }
  return written;
}

}  // namespace faultbench::renders
