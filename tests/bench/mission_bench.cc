// The simulator's speed, for docs/performance.md: the whole 300 s baseline mission (Bullet at
// 500 Hz, every sensor at its default rate, the navigation stack, telemetry CSV streamed to
// disk) as a real-time factor and peak memory; one lidar scan against the real Bullet scene;
// one physics step of the Jackal driving on the arena floor.

#include <benchmark/benchmark.h>
#include <malloc.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include "base/random.h"
#include "scenarios/runner.h"
#include "scenarios/scenario_loader.h"
#include "sim/drive_model.h"
#include "sim/internal/bullet_scene.h"
#include "sim/internal/lidar_model.h"
#include "sim/internal/scene_ray_caster.h"

namespace faultbench {
namespace {

constexpr double kMiB = 1024.0 * 1024.0;

const scenarios::ScenarioSpec& baseline() {
  static const scenarios::ScenarioSpec spec = scenarios::load_scenario(
      std::string(FAULTBENCH_SOURCE_DIR) + "/scenarios/baseline_jackal.yaml");
  return spec;
}

// A "VmHWM:  1234 kB" style field of /proc/self/status, in bytes; 0 if absent.
double proc_status_bytes(const std::string& field) {
  std::ifstream in("/proc/self/status");
  std::string key;
  while (in >> key) {
    if (key == field + ":") {
      double kib = 0.0;
      in >> kib;
      return kib * 1024.0;
    }
    in.ignore(4096, '\n');
  }
  return 0.0;
}

// Returns freed heap to the system and resets the process's peak resident set size to its
// current size (Linux >= 4.0), so that the peak read after a run is the run's own and not an
// earlier run's.
void reset_peak_rss() {
  ::malloc_trim(0);
  std::ofstream("/proc/self/clear_refs") << "5\n";
}

std::uintmax_t directory_bytes(const std::filesystem::path& dir) {
  std::uintmax_t total = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.is_regular_file()) total += entry.file_size();
  }
  return total;
}

enum class Recording { kNone, kCsv, kCsvAndBag };

// The full baseline mission, once per iteration. real_time_factor is simulated seconds over
// wall seconds of the run (one thread, but for the bag's writer thread with kCsvAndBag);
// peak_rss_MiB is VmHWM after the run.
void BM_BaselineMission(benchmark::State& state, Recording recording) {
  const bool telemetry = recording != Recording::kNone;
  scenarios::ScenarioSpec spec = baseline();
  spec.outputs.bag = recording == Recording::kCsvAndBag;
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("faultbench_bench_mission_" + std::to_string(::getpid()));
  for (auto _ : state) {
    state.PauseTiming();
    std::filesystem::remove_all(dir);
    reset_peak_rss();
    const double rss_before = proc_status_bytes("VmRSS");
    state.ResumeTiming();

    scenarios::RunOptions options;
    if (telemetry) options.output_dir = dir.string();
    const scenarios::RunSummary summary = scenarios::run_scenario(spec, options);

    state.PauseTiming();
    state.counters["simulated_s"] = summary.simulated_seconds;
    state.counters["real_time_factor"] = summary.real_time_factor();
    state.counters["peak_rss_MiB"] = proc_status_bytes("VmHWM") / kMiB;
    state.counters["rss_before_MiB"] = rss_before / kMiB;
    if (telemetry)
      state.counters["telemetry_MiB"] = static_cast<double>(directory_bytes(dir)) / kMiB;
    std::filesystem::remove_all(dir);
    state.ResumeTiming();
  }
}
BENCHMARK_CAPTURE(BM_BaselineMission, telemetry, Recording::kCsv)
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->Repetitions(3)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_BaselineMission, telemetry_and_bag, Recording::kCsvAndBag)
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->Repetitions(3)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_BaselineMission, no_telemetry, Recording::kNone)
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->Repetitions(3)
    ->UseRealTime();

// One 512-beam scan of the lidar's scan ring from the start pose, cast against the baseline's
// Bullet scene (walls, crates, floor; the robot's own bodies ignored) exactly as World does.
void BM_LidarScan(benchmark::State& state) {
  const sim::WorldSpec& spec = baseline().world;
  const sim::internal::BulletScene scene(spec);
  const sim::internal::SceneRayCaster caster(scene);
  sim::internal::LidarModel lidar(spec.params.lidar, base::Rng(spec.seed).child("lidar"));
  const Eigen::Isometry3d X_WL = scene.base().X_WB * spec.robot.X_RootL(spec.params.lidar.frame);
  for (auto _ : state) {
    robots::LaserScan scan = lidar.scan(X_WL, caster);
    benchmark::DoNotOptimize(scan.ranges.data());
  }
  // Seconds per beam: the scan's time divided by its beam count.
  state.counters["per_beam"] =
      benchmark::Counter(spec.params.lidar.columns, benchmark::Counter::kIsIterationInvariantRate |
                                                        benchmark::Counter::kInvert);
}
BENCHMARK(BM_LidarScan)->Unit(benchmark::kMicrosecond);

// One fixed 2 ms Bullet step (wheel torques, stepSimulation, state read-back) of the Jackal
// driving a circle about 1.6 m across from its start pose, on the floor and clear of the walls
// and crates. A fresh scene every 10 s of simulated time (not timed) keeps it there. The
// argument is the wheel model: 0 hinged wheel bodies (the default), 1 contact wheels.
void BM_PhysicsStep(benchmark::State& state) {
  sim::WorldSpec spec = baseline().world;
  spec.physics.wheels = state.range(0) == 0 ? sim::WheelModel::kBodies : sim::WheelModel::kContacts;
  const double max_torque = sim::DriveModel(spec.params.drive).max_wheel_torque();
  const int steps_per_scene = static_cast<int>(10.0 * spec.physics.rate);
  std::unique_ptr<sim::internal::BulletScene> scene;
  int steps = steps_per_scene;
  for (auto _ : state) {
    if (steps == steps_per_scene) {
      state.PauseTiming();
      scene = std::make_unique<sim::internal::BulletScene>(spec);
      steps = 0;
      state.ResumeTiming();
    }
    scene->set_drive(3.0, 6.0, max_torque);
    scene->step();
    ++steps;
  }
  state.counters["rate_Hz"] = spec.physics.rate;
}
BENCHMARK(BM_PhysicsStep)->ArgName("contact_wheels")->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace faultbench
