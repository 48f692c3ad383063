// The plots of a recorded run: every plot whose topics were recorded, as PNG and SVG of the
// size asked for, with the fault onset from run.json marked and the published diagnosis's
// episodes shaded in their class's colour; the timeline strip of the diagnosers' classes.
#include "renders/run_plots.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "base/error.h"
#include "renders/internal/class_colours.h"
#include "renders/run_timeline.h"
#include "robots/telemetry_csv.h"
#include "robots/topics.h"
#include "tests/renders/hand_made_run.h"
#include "tests/renders/png_file.h"

namespace faultbench::renders {
namespace {

namespace fs = std::filesystem;
namespace topics = robots::topics;

using test_runs::fresh_dir;

std::vector<std::string> names_of(const std::vector<std::string>& paths) {
  std::vector<std::string> out;
  for (const std::string& p : paths) out.push_back(fs::path(p).filename().string());
  return out;
}

// A hand-made run: wheel commands only, a fault at 2 s, a diagnosis at 3 s and its end at 4 s.
std::string small_run() {
  const std::string dir = fresh_dir("small");
  robots::TelemetryRecorder recorder(dir);
  for (int i = 0; i <= 60; ++i) {
    robots::Drive d;
    d.drivers = {float(i) * 0.1f, float(60 - i) * 0.1f};
    recorder.record({topics::kCmdDrive, i * 100'000'000LL, d});
  }
  test_runs::record_published_classes(recorder,
                                      {{2, "Normal"}, {3, "AbNormalFlatyre"}, {4, "Normal"}});
  recorder.close();
  std::ofstream(fs::path(dir) / "run.json")
      << R"({"scenario": {"name": "made_up", "urdf": "robots/jackal.urdf"}, "seed": 1,)"
         R"( "duration_s": 6.0, "faults": [{"type": "deflated_tyre", "onset_s": 2.0},)"
         R"( {"type": "imu_loss", "onset_s": null}]})";
  return dir;
}

TEST(RunPlots, OnlyThePlotsOfRecordedTopicsWithTheOnsetMarkedAndTheDiagnosisShaded) {
  const std::string run = small_run();
  const auto files = write_run_plots(run, run + "/plots", {640, 360});
  EXPECT_EQ(names_of(files), (std::vector<std::string>{"wheels.png", "wheels.svg"}));
  const PngImage png = read_png(run + "/plots/wheels.png");
  ASSERT_TRUE(png.ok);
  EXPECT_EQ(png.width, 640);
  EXPECT_EQ(png.height, 360);
  EXPECT_GT(png.count(214, 39, 40, 40), 50u) << "the onset marker (red)";
  // The episode from 3 s to 4 s, a sixth of the time axis, in the tyre's tint.
  const internal::Colour band = internal::tint(internal::class_colour("AbNormalFlatyre"), 0.35);
  EXPECT_GT(png.count(band.r, band.g, band.b, 6), 640u * 360u / 40) << "the diagnosis band";
  EXPECT_LT(png.count(band.r, band.g, band.b, 6), 640u * 360u / 6) << "only its episode";
}

// One row per diagnoser under the ground truth's, each span in its class's colour; the strip's
// height grows with its rows.
TEST(RunPlots, TheTimelineShowsTheTruthAndEachDiagnosersClassOverTime) {
  const std::string run = small_run();
  const std::vector<DiagnoserTimeline> diagnosers = {
      {"two_tier", {{0.1, "Normal"}, {3.0, "AbNormalFlatyre"}}, {{3.0, "stop"}}},
      {"ml_only", {{0.1, "AbNormalOdomDrift"}}, {}}};
  const auto files = write_run_timeline(run, diagnosers, run + "/plots");
  EXPECT_EQ(names_of(files), (std::vector<std::string>{"timeline.png", "timeline.svg"}));
  const PngImage png = read_png(files[0]);
  ASSERT_TRUE(png.ok);
  EXPECT_EQ(png.width, 1280);
  EXPECT_EQ(png.height, 130 + 46 * 3);
  for (const char* cls : {"Normal", "AbNormalFlatyre", "AbNormalOdomDrift"}) {
    const internal::Colour c = internal::class_colour(cls);
    EXPECT_GT(png.count(c.r, c.g, c.b, 4), 2000u) << cls;
  }
  EXPECT_THROW(write_run_timeline(fresh_dir("timeline_no_run"), diagnosers, run + "/x"),
               base::InputError);
}

TEST(RunPlots, ASimulatedRunGivesEveryPlot) {
  const std::string dir = fresh_dir("simulated");
  test_runs::simulate_run(FAULTBENCH_SOURCE_DIR "/scenarios/lidarIntercept_jackal.yaml",
                          dir + "/run", 3, 12.0, 4.0);
  const auto files = write_run_plots(dir + "/run", dir + "/plots");
  EXPECT_EQ(names_of(files), (std::vector<std::string>{
                                 "wheels.png", "wheels.svg", "currents.png", "currents.svg",
                                 "ekf.png", "ekf.svg", "scan.png", "scan.svg", "goal_status.png",
                                 "goal_status.svg", "trajectory.png", "trajectory.svg"}));
  for (const std::string& f : files) {
    if (fs::path(f).extension() != ".png") continue;
    const PngImage png = read_png(f);
    ASSERT_TRUE(png.ok) << f;
    EXPECT_EQ(png.width, 1280) << f;
    EXPECT_EQ(png.height, 720) << f;
    EXPECT_LT(png.count(255, 255, 255), 1280u * 720u) << f << " is blank";
  }
  // The lidar's loss shows in the scan plot: the onset marker is drawn there.
  EXPECT_GT(read_png(dir + "/plots/scan.png").count(214, 39, 40, 40), 50u);
}

TEST(RunPlots, ADirectoryWithoutRunJsonIsRefusedByName) {
  const std::string dir = fresh_dir("no_run_json");
  try {
    write_run_plots(dir, dir + "/plots");
    FAIL() << "no error";
  } catch (const base::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("run.json: cannot open"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace faultbench::renders
