// The plots of a campaign from plain data: each diagnoser's confusion matrix, the latency of
// each detected run, the time per tick and the reasoning time against ontology size, each a PNG
// and an SVG of the size asked for, drawn in their colours; nothing to draw gives no file; a
// ragged matrix is refused by name.
#include "renders/campaign_plots.h"

#include <gtest/gtest.h>

#include <unistd.h>
#include <limits>

#include <filesystem>

#include "base/error.h"
#include "renders/internal/plot.h"
#include "tests/renders/png_file.h"
#include "tests/scratch.h"

namespace faultbench::renders {

using internal::MatrixPlotSpec;
using internal::write_matrix_plot;

namespace {

namespace fs = std::filesystem;

std::string empty_plot_dir(const std::string& name) {
  const fs::path dir = test_scratch::scratch_path("campaign_plots_" + name);
  fs::remove_all(dir);
  return dir.string();
}

CampaignPlotData two_diagnosers() {
  CampaignPlotData d;
  d.confusions = {
      {"two_tier", {"baseline", "flatyre"}, {"Normal", "AbNormalFlatyre"}, {{2, 0}, {0, 2}}},
      {"ml_only", {"baseline", "flatyre"}, {"Normal", "AbNormalFlatyre"}, {{1, 1}, {0, 2}}}};
  d.fault_cases = {"flatyre_jackal"};
  d.latency_targets_s = {3.0};
  d.latencies = {{"two_tier", {{2.5, 5.0}}, {3.75}, {2.5}, {5.0}},
                 {"ml_only", {{1.0}}, {1.0}, {1.0}, {1.0}}};
  d.tick_times = {{"two_tier", {0.0005, 0.0007, 0.0009}}, {"ml_only", {0.00001, 0.00002}}};
  d.kb_scale = {{0.343, 0.005, 0.00002}, {4.0, 0.05, 0.00003}};
  return d;
}

std::vector<std::string> names(const std::vector<std::string>& paths) {
  std::vector<std::string> out;
  for (const std::string& p : paths) out.push_back(fs::path(p).filename().string());
  return out;
}

TEST(CampaignPlots, EachPlotIsWrittenAsPngAndSvgInItsColours) {
  const std::string dir = empty_plot_dir("all");
  const auto files = write_campaign_plots(two_diagnosers(), dir);
  EXPECT_EQ(names(files),
            (std::vector<std::string>{"confusion_two_tier.png", "confusion_two_tier.svg",
                                      "confusion_ml_only.png", "confusion_ml_only.svg",
                                      "latency.png", "latency.svg", "tick_time.png",
                                      "tick_time.svg", "kb_scale.png", "kb_scale.svg"}));
  for (const std::string& f : files) {
    if (fs::path(f).extension() != ".png") {
      EXPECT_GT(fs::file_size(f), 1000u) << f;
      continue;
    }
    const PngImage png = read_png(f);
    ASSERT_TRUE(png.ok) << f;
    EXPECT_EQ(png.width, 1280) << f;
    EXPECT_EQ(png.height, 720) << f;
    EXPECT_LT(png.count(255, 255, 255), 1280u * 720u) << f << " is blank";
  }
  // A full row is the matrix's full shade; a half row half of it.
  const PngImage two_tier = read_png(dir + "/confusion_two_tier.png");
  EXPECT_GT(two_tier.count(31, 119, 180, 2), 10000u);
  EXPECT_EQ(two_tier.count(143, 187, 218, 2), 0u);
  EXPECT_GT(read_png(dir + "/confusion_ml_only.png").count(143, 187, 218, 2), 10000u);
  // The first diagnoser's dots, and Pellet's two points in red.
  EXPECT_GT(read_png(dir + "/latency.png").count(31, 119, 180, 30), 50u);
  EXPECT_GT(read_png(dir + "/kb_scale.png").count(214, 39, 40, 30), 50u);
}

// A sweep's curves: one detection and one latency plot per case and parameter with each
// diagnoser's line in its colour, and the operating curve.
TEST(CampaignPlots, ASweepGivesSeverityCurvesAndTheOperatingCurve) {
  const std::string dir = empty_plot_dir("sweep");
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CampaignPlotData d;
  for (const char* diagnoser : {"two_tier", "ml_only"}) {
    // Curves apart, so that neither line hides the other.
    const double shift = std::string(diagnoser) == "ml_only" ? -0.15 : 0.0;
    CampaignPlotData::SeverityCurve c;
    c.case_name = "odomDrift_jackal";
    c.parameter = "scale_rate";
    c.diagnoser = diagnoser;
    c.severity = {0.0005, 0.002, 0.008};
    c.detection = {0.2 + shift, 0.9 + shift, 1.0 + shift};
    c.detection_lower = {0.05, 0.6 + shift, 0.7 + shift};
    c.detection_upper = {0.5 + shift, 1.0 + shift, 1.0 + shift};
    c.latency_median = {nan, 2.7, 1.2};
    c.latency_q1 = {nan, 2.5, 1.1};
    c.latency_q3 = {nan, 3.0, 1.4};
    c.held_out = {true, false, true};
    d.severity_curves.push_back(c);
  }
  d.operating_curves = {{"two_tier", {0.0, 0.0, 1.5, 4.0}, {0.7, 0.8, 0.9, 0.95}},
                        {"ml_only", {2.0, 10.0, 40.0, 150.0}, {0.5, 0.7, 0.9, 1.0}}};
  const auto files = write_campaign_plots(d, dir);
  std::vector<std::string> names;
  for (const auto& f : files) names.push_back(fs::path(f).filename().string());
  EXPECT_EQ(names, (std::vector<std::string>{
                       "detection_odomDrift_scale_rate.png", "detection_odomDrift_scale_rate.svg",
                       "latency_odomDrift_scale_rate.png", "latency_odomDrift_scale_rate.svg",
                       "operating_curve.png", "operating_curve.svg"}));
  for (const char* png : {"detection_odomDrift_scale_rate.png", "operating_curve.png"}) {
    const PngImage image = read_png(dir + "/" + png);
    ASSERT_TRUE(image.ok) << png;
    EXPECT_GT(image.count(31, 119, 180, 30), 50u) << png << ": two_tier's line";
    EXPECT_GT(image.count(255, 127, 14, 30), 50u) << png << ": ml_only's line";
  }
}

TEST(CampaignPlots, NothingToDrawGivesNoFile) {
  const std::string dir = empty_plot_dir("none");
  CampaignPlotData d;
  d.fault_cases = {"flatyre_jackal"};
  const double nan = std::numeric_limits<double>::quiet_NaN();
  d.latencies = {{"two_tier", {{}}, {nan}, {nan}, {nan}}};  // no detected run
  d.tick_times = {{"two_tier", {}}};
  EXPECT_TRUE(write_campaign_plots(d, dir).empty());
}

TEST(CampaignPlots, ARaggedMatrixIsRefusedByName) {
  const std::string dir = empty_plot_dir("ragged");
  fs::create_directories(dir);
  MatrixPlotSpec spec{"m", "rows", "columns", {"a", "b"}, {"x", "y"}, {{1, 2}, {3}}};
  try {
    write_matrix_plot(spec, dir + "/m.png", 640, 360);
    FAIL() << "no error";
  } catch (const base::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("m.png: 'm' is not a rows x columns table"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace faultbench::renders
