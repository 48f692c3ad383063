// Render time per frame at 1280x720 on Mesa's software rasteriser (target: under 50 ms), for
// docs/performance.md. The scene is a recorded 60 s unseen-obstacle run at its end: arena,
// route, obstacle, robot, 60 s of both trajectories and one scan's hits and rays.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>

#include "renders/internal/camera.h"
#include "renders/internal/offscreen_renderer.h"
#include "renders/internal/run_scene.h"
#include "renders/run_record.h"
#include "scenarios/runner.h"
#include "scenarios/scenario_loader.h"

namespace {

using namespace faultbench;
namespace fs = std::filesystem;

constexpr int kWidth = 1280, kHeight = 720;

struct Fixture {
  renders::RunRecord run;
  robots::RobotModel robot;
  renders::internal::Scene scene;
};

const Fixture& fixture() {
  static const Fixture f = [] {
    const fs::path dir = fs::temp_directory_path() / ("render_bench_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    scenarios::ScenarioSpec spec =
        scenarios::load_scenario(FAULTBENCH_SOURCE_DIR "/scenarios/unseenObstacle_jackal.yaml");
    spec.mission.duration = 60.0;
    scenarios::RunOptions options;
    options.output_dir = dir.string();
    scenarios::run_scenario(spec, options);
    Fixture out{renders::read_run_record(dir.string()), spec.world.robot, {}};
    out.scene = renders::internal::run_scene_at(out.run, out.robot, out.run.truth.back().time_s);
    fs::remove_all(dir);
    return out;
  }();
  return f;
}

void BM_RenderTopDown(benchmark::State& state) {
  const Fixture& f = fixture();
  renders::internal::OffscreenRenderer renderer(kWidth, kHeight);
  const renders::internal::PlanBounds b = renders::internal::plan_bounds(f.run);
  const renders::internal::Camera camera =
      renders::internal::top_down_camera(b.x_min, b.x_max, b.y_min, b.y_max, kWidth, kHeight);
  for (auto _ : state) benchmark::DoNotOptimize(renderer.render(f.scene, camera));
}
BENCHMARK(BM_RenderTopDown)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_RenderChase(benchmark::State& state) {
  const Fixture& f = fixture();
  renders::internal::OffscreenRenderer renderer(kWidth, kHeight);
  const renders::internal::Camera camera =
      renders::internal::chase_camera(f.run.truth.back().X_WB, kWidth, kHeight);
  for (auto _ : state) benchmark::DoNotOptimize(renderer.render(f.scene, camera));
}
BENCHMARK(BM_RenderChase)->Unit(benchmark::kMillisecond)->UseRealTime();

// Building the scene from the record: the other part of a frame's cost.
void BM_SceneOfRun(benchmark::State& state) {
  const Fixture& f = fixture();
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        renders::internal::run_scene_at(f.run, f.robot, f.run.truth.back().time_s));
  }
}
BENCHMARK(BM_SceneOfRun)->Unit(benchmark::kMillisecond);

void BM_WritePng(benchmark::State& state) {
  const Fixture& f = fixture();
  renders::internal::OffscreenRenderer renderer(kWidth, kHeight);
  const renders::internal::PlanBounds b = renders::internal::plan_bounds(f.run);
  const renders::internal::Image image = renderer.render(
      f.scene,
      renders::internal::top_down_camera(b.x_min, b.x_max, b.y_min, b.y_max, kWidth, kHeight));
  const std::string path = (fs::temp_directory_path() / "render_bench.png").string();
  for (auto _ : state) renders::internal::write_png(image, path);
  fs::remove(path);
}
BENCHMARK(BM_WritePng)->Unit(benchmark::kMillisecond);

}  // namespace
