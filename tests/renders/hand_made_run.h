#pragma once
// Recorded runs for the renders' tests. A hand-made one: run.json with an arena, two waypoints and
// a fault (by default an unseen obstacle dropped at 1 s that acts at 2 s); ground truth at 10 Hz
// along y = -0.8; a diagnosis of the obstacle at 3 s and its end at 4 s.

#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/Core>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "base/sim_time.h"
#include "robots/diagnoser_arrays.h"
#include "robots/telemetry_csv.h"
#include "robots/topics.h"
#include "scenarios/internal/training_datasets.h"
#include "scenarios/runner.h"
#include "scenarios/scenario_loader.h"
#include "tests/scratch.h"

namespace faultbench::renders::test_runs {

namespace fs = std::filesystem;
namespace topics = robots::topics;

inline constexpr const char* kUrdf = FAULTBENCH_SOURCE_DIR "/robots/jackal.urdf";

inline std::string fresh_dir(const std::string& name) {
  const fs::path dir = fs::path(test_scratch::scratch_path("renders_" + name));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

// The robot's ground truth in the hand-made run: along y = -0.8 at 0.25 m/s from x = -0.5.
inline Eigen::Vector2d truth_xy(double t) { return {-0.5 + 0.25 * t, -0.8}; }

// The run's fault: an unseen obstacle dropped at 1 s that acts at 2 s.
inline constexpr const char* kObstacleFault =
    R"({"type": "unseen_obstacle", "label": "AbNormalUnseenObstacle",
        "onset_s": 2.0, "injected_s": 1.0,
        "obstacle": {"x": 0.8, "y": -0.8, "z": 0.05, "yaw": 1.5708,
                     "size_x": 0.4, "size_y": 0.3, "size_z": 0.1}})";

inline void write_run_json(const std::string& dir, const std::string& urdf,
                           const std::string& fault) {
  std::ofstream(fs::path(dir) / "run.json") << R"({"scenario": {"name": "made_up", "urdf": ")"
                                            << urdf << R"("}, "seed": 1, "duration_s": 6.0,
    "faults": [)" << fault << R"(],
    "world": {"arena": {"size_x": 4.4, "size_y": 4.0, "wall_height": 0.6,
                        "wall_thickness": 0.1,
                        "boxes": [{"name": "crate", "x": 1.7, "y": 1.5, "z": 0.25, "yaw": 0,
                                   "size_x": 0.4, "size_y": 0.4, "size_z": 0.5}]},
              "waypoints": [{"name": "WP1", "x": -0.8, "y": -0.8}, {"name": "WP2", "x": 0.8,
                             "y": -0.8}],
              "payloads": []}})";
}

// two_tier's DiagnosticArray on `diagnostics` publishing each class at its time (s).
inline void record_published_classes(robots::TelemetryRecorder& recorder,
                                     const std::vector<std::pair<int, std::string>>& classes) {
  for (const auto& [t, cls] : classes) {
    robots::DiagnosticArray a;
    robots::DiagnosticStatus s;
    s.name = std::string(robots::kDiagnoserStatusPrefix).append("two_tier");
    s.values = {{"class", cls}};
    a.status.push_back(s);
    recorder.record({topics::kDiagnostics, base::nanoseconds(t), a});
  }
}

// A shipped scenario simulated into dir: seed, duration and fault onset as given (s).
inline void simulate_run(const std::string& scenario_file, const std::string& dir,
                         std::uint64_t seed, double duration, double onset) {
  scenarios::internal::DatasetRunOptions o;
  o.seed = seed;
  o.duration = duration;
  o.onset_time = onset;
  const auto spec = scenarios::internal::with_options(scenarios::load_scenario(scenario_file), o);
  scenarios::RunOptions options;
  options.output_dir = dir;
  scenarios::run_scenario(spec, options);
}

// Ground truth at 10 Hz for 6 s, a diagnosis at 3 s and its end at 4 s.
inline std::string hand_made_run(const std::string& urdf = kUrdf,
                                 const std::string& fault = kObstacleFault) {
  const std::string dir = fresh_dir("hand_made");
  robots::TelemetryRecorder recorder(dir);
  for (int i = 0; i <= 60; ++i) {
    robots::Odometry o;
    o.header.frame_id = "map";
    o.child_frame_id = "base_link";
    const Eigen::Vector2d p = truth_xy(i * 0.1);
    o.pose.pose.position = {p.x(), p.y(), 0.06};
    o.pose.pose.orientation = {0, 0, 0, 1};
    recorder.record({topics::kGroundTruth, i * 100'000'000LL, o});
  }
  record_published_classes(recorder, {{3, "AbNormalUnseenObstacle"}, {4, "Normal"}});
  recorder.close();
  write_run_json(dir, urdf, fault);
  return dir;
}

}  // namespace faultbench::renders::test_runs
