// A sweep run end to end (scenarios/sweep_small.yaml): every variant is evaluated and stored with
// its severity and coverage; the severity curves count its runs; and scoring the recorded ticks
// again gives, run by run, the figures the campaign scored live, so the operating curve's point
// at the campaign's own rule is the campaign's.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "diagnosis/results_database.h"
#include "diagnosis/sweep_curves.h"
#include "scenarios/campaign_runner.h"

namespace faultbench::scenarios {
namespace {

namespace fs = std::filesystem;

class SmallSweep : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(fs::path(::testing::TempDir()) /
                        ("sweep_small_" + std::to_string(::getpid())));
    fs::remove_all(*dir_);
    campaign_ =
        new CampaignSpec(load_campaign(FAULTBENCH_SOURCE_DIR "/scenarios/sweep_small.yaml"));
    CampaignOptions o;
    o.out = dir_->string();
    o.ontology_dir = FAULTBENCH_SOURCE_DIR "/kb/ontologies";
    o.render = false;
    result_ = new CampaignResult(run_campaign(*campaign_, o));
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete result_;
    delete campaign_;
    delete dir_;
  }

  static fs::path* dir_;
  static CampaignSpec* campaign_;
  static CampaignResult* result_;
};
fs::path* SmallSweep::dir_ = nullptr;
CampaignSpec* SmallSweep::campaign_ = nullptr;
CampaignResult* SmallSweep::result_ = nullptr;

// One test, not two: under the sanitizers the campaign costs a minute, and each test of a
// suite runs in a process of its own.
TEST_F(SmallSweep, EveryVariantIsStoredWithItsSeverityAndCoverageAndItsTicksReplayToItsScores) {
  EXPECT_EQ(result_->evaluation_runs, 20u);  // 3 x 2 as they are, (4 + 2 + 1) variants x 2
  std::map<std::pair<std::string, double>, std::string> coverage;
  std::map<std::string, int> runs_per_diagnoser;
  for (const diagnosis::SeverityPoint& p : result_->severity) {
    coverage[{p.severity_param, p.severity}] = p.coverage;
    EXPECT_EQ(p.figures.runs, 2) << p.severity_param << " " << p.severity;
    runs_per_diagnoser[p.diagnoser] += p.figures.runs;
  }
  EXPECT_EQ(coverage.size(), 6u);
  EXPECT_EQ(coverage.at({"scale_rate", 0.0005}), "outside");
  EXPECT_EQ(coverage.at({"scale_rate", 0.002}), "trained");
  EXPECT_EQ(coverage.at({"scale_rate", 0.003}), "inside");
  EXPECT_EQ(coverage.at({"scale_rate", 0.008}), "outside");
  // Training never ran a blocked sector at all.
  EXPECT_EQ(coverage.at({"sector_end", 0.0}), "outside");
  for (const auto& [diagnoser, runs] : runs_per_diagnoser) EXPECT_EQ(runs, 12) << diagnoser;

  const diagnosis::ResultsDatabase db(*dir_ / "results.sqlite");
  bool found = false;
  for (const diagnosis::RecordedTicks& t : db.load_ticks()) {
    if (t.key.variant != "scale_rate=0.0005") continue;
    found = true;
    EXPECT_NE(t.parameters.params_json.find("\"scale_rate\":0.0005"), std::string::npos)
        << t.parameters.params_json;
    EXPECT_EQ(t.truth.fault_class, "AbNormalOdomDrift");
  }
  EXPECT_TRUE(found);

  std::ifstream in(*dir_ / "sweep.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j.at("severity").size(), result_->severity.size());
  EXPECT_EQ(j.at("operating").size(), 4u * 8u);  // four diagnosers, eight rules

  // Scoring the recorded ticks again gives the live scores, run by run.
  const std::vector<diagnosis::RunScore> live = db.load_scores();
  const std::vector<diagnosis::RecordedTicks> ticks = db.load_ticks();
  ASSERT_EQ(live.size(), ticks.size());
  ASSERT_EQ(live.size(), 20u * 4u);
  int detected = 0;
  for (std::size_t i = 0; i < live.size(); ++i) {
    const diagnosis::RunScore& a = live[i];
    ASSERT_EQ(a.diagnoser, ticks[i].diagnoser);
    ASSERT_EQ(a.case_name, ticks[i].key.case_name);
    const diagnosis::RunScore b = diagnosis::score_run(
        ticks[i].truth, a.diagnoser, diagnosis::replay_events(a.diagnoser, ticks[i].segments), {},
        campaign_->persistence);
    const std::string at = a.case_name + " " + ticks[i].key.variant + " seed " +
                           std::to_string(ticks[i].key.seed) + " " + a.diagnoser;
    EXPECT_EQ(b.detected, a.detected) << at;
    EXPECT_NEAR(b.latency_s, a.latency_s, 1e-9) << at;
    EXPECT_NEAR(b.confirmed_latency_s, a.confirmed_latency_s, 1e-9) << at;
    EXPECT_EQ(b.isolated, a.isolated) << at;
    EXPECT_EQ(b.component_right, a.component_right) << at;
    EXPECT_EQ(b.diagnosed_class, a.diagnosed_class) << at;
    EXPECT_EQ(b.false_alarms, a.false_alarms) << at;
    EXPECT_EQ(b.spurious_ticks, a.spurious_ticks) << at;
    EXPECT_EQ(b.class_changes, a.class_changes) << at;
    detected += a.detected;
  }
  EXPECT_GT(detected, 0) << "a comparison of nothing";
  // The operating curve's point at the campaign's rule is the campaign's figure.
  for (const diagnosis::OperatingPoint& p : result_->operating) {
    if (p.rule.min_ticks != campaign_->persistence.min_ticks) continue;
    const diagnosis::Aggregate& all = result_->score.diagnosers.at(p.diagnoser).all;
    EXPECT_EQ(p.figures.detected, all.detected) << p.diagnoser;
    EXPECT_EQ(p.figures.false_alarms, all.false_alarms) << p.diagnoser;
  }
}

}  // namespace
}  // namespace faultbench::scenarios
