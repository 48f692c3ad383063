// The campaign as a library call (scenarios/campaign_runner.h), on a small campaign: it trains,
// evaluates and stores every held-out run with every diagnoser scored; a resumed campaign
// redoes nothing and gives the same scores; a given model is evaluated without training.

#include "scenarios/campaign_runner.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "base/error.h"
#include "base/file_bytes.h"

namespace faultbench::scenarios {
namespace {

namespace fs = std::filesystem;

constexpr const char* kCampaign = R"(name: small
scenarios: [baseline_jackal, lidarIntercept_jackal, flatyre_jackal]
duration: 12
training: {seeds: [1], onsets: [{time: 6}]}
evaluation: {seeds: [2, 3], onsets: [{time: 6}]}
features: {sets: [extended]}
algorithms: [j48]
)";

class CampaignRunner : public ::testing::Test {
 protected:
  void SetUp() override {
    scratch_ = fs::path(::testing::TempDir()) / ("campaign_runner_" + std::to_string(::getpid()));
    fs::remove_all(scratch_);
    campaign_ = load_campaign_text(kCampaign, "small.yaml", FAULTBENCH_SOURCE_DIR "/scenarios");
  }
  void TearDown() override { fs::remove_all(scratch_); }

  CampaignOptions options(const std::string& out) const {
    CampaignOptions o;
    o.out = (scratch_ / out).string();
    o.ontology_dir = FAULTBENCH_SOURCE_DIR "/kb/ontologies";
    o.render = false;
    return o;
  }

  fs::path scratch_;
  CampaignSpec campaign_;
};

int scored_runs(const CampaignResult& r, const std::string& diagnoser) {
  return r.score.diagnosers.at(diagnoser).all.runs;
}

TEST_F(CampaignRunner, TrainsEvaluatesAndResumesWithoutRedoingARun) {
  std::size_t trained_calls = 0, evaluated = 0;
  CampaignOptions first = options("c");
  first.command_line = "faultbench campaign c.yaml";  // what main() would have recorded
  first.progress.trained = [&](const TrainedModel&) { ++trained_calls; };
  first.progress.evaluation = [&](std::size_t done, std::size_t) { evaluated = done; };
  const CampaignResult a = run_campaign(campaign_, first);
  ASSERT_TRUE(a.trained.has_value());
  EXPECT_EQ(trained_calls, 1u);
  EXPECT_TRUE(fs::exists(fs::path(a.model_dir) / "manifest.json"));
  EXPECT_EQ(a.evaluation_runs, 6u);  // three scenarios, two seeds
  EXPECT_EQ(a.evaluated_now, 6u);
  EXPECT_EQ(evaluated, 6u);
  for (const char* d : {"two_tier", "ml_only", "kb_only", "ros_baseline"}) {
    EXPECT_EQ(scored_runs(a, d), 6) << d;
  }
  EXPECT_TRUE(fs::exists(scratch_ / "c" / "results.json"));
  EXPECT_TRUE(fs::exists(scratch_ / "c" / "results.sqlite"));
  EXPECT_TRUE(a.report_files.empty()) << "render off";
  EXPECT_FALSE(fs::exists(scratch_ / "c" / "runs"));

  CampaignOptions again = options("c");
  again.resume = true;
  again.command_line = "faultbench campaign c.yaml --resume";
  const CampaignResult b = run_campaign(campaign_, again);
  // Each session is in the provenance, in order, with what built it; the campaign and model by
  // their digests.
  std::ifstream results_file(scratch_ / "c" / "results.json");
  const nlohmann::json provenance = nlohmann::json::parse(results_file)["provenance"];
  ASSERT_EQ(provenance["sessions"].size(), 2u) << provenance.dump(2);
  EXPECT_EQ(provenance["sessions"][0]["command_line"], "faultbench campaign c.yaml");
  EXPECT_EQ(provenance["sessions"][1]["command_line"], "faultbench campaign c.yaml --resume");
  EXPECT_EQ(provenance["sessions"][1]["faultbench_version"], FAULTBENCH_VERSION);
  EXPECT_FALSE(provenance["sessions"][1]["source_commit"].get<std::string>().empty());
  EXPECT_EQ(provenance["campaign_sha256"].get<std::string>().size(), 64u);
  EXPECT_EQ(provenance["model_sha256"].get<std::string>().size(), 64u);
  EXPECT_EQ(provenance["shard"], "1/1");
  EXPECT_NE(base::read_file_bytes((scratch_ / "c" / "results.md").string())
                .find("- session 2: faultbench " FAULTBENCH_VERSION " ("),
            std::string::npos);
  EXPECT_FALSE(b.trained.has_value()) << "the saved model is kept";
  EXPECT_EQ(b.evaluated_now, 0u);
  // The wall time is the sessions' sum: resuming a finished campaign adds its own, it does not
  // replace the training and six runs with a second of reading them back.
  EXPECT_GT(b.wall_seconds, a.wall_seconds);
  for (const char* d : {"two_tier", "ml_only", "kb_only", "ros_baseline"}) {
    const diagnosis::Aggregate &x = a.score.diagnosers.at(d).all, &y = b.score.diagnosers.at(d).all;
    EXPECT_EQ(x.runs, y.runs) << d;
    EXPECT_EQ(x.detected, y.detected) << d;
    EXPECT_EQ(x.false_alarms, y.false_alarms) << d;
    EXPECT_EQ(x.latency_median_s, y.latency_median_s) << d;
    EXPECT_EQ(x.isolation_accuracy, y.isolation_accuracy) << d;
    EXPECT_EQ(x.isolation_interval, y.isolation_interval) << d;
    EXPECT_EQ(x.latency_median_interval, y.latency_median_interval) << d;
    EXPECT_EQ(x.correct_time_mean, y.correct_time_mean) << d;
    EXPECT_EQ(x.class_changes_per_minute_median, y.class_changes_per_minute_median) << d;
    EXPECT_EQ(x.wrong_class_episodes, y.wrong_class_episodes) << d;
    EXPECT_EQ(x.loop_runs, y.loop_runs) << d;
    EXPECT_EQ(x.actions_after_onset, y.actions_after_onset) << d;
  }
  // Only two_tier's actions reach the robot; the others watch.
  EXPECT_EQ(a.score.diagnosers.at("two_tier").all.loop_runs, 6);
  EXPECT_EQ(a.score.diagnosers.at("ml_only").all.loop_runs, 0);
  // Four faulty runs, each with a correct-time share and an interval on the isolation.
  const diagnosis::Aggregate& two = a.score.diagnosers.at("two_tier").all;
  EXPECT_EQ(two.faulty_runs, 4);
  EXPECT_TRUE(two.correct_time_mean.has_value());
  EXPECT_TRUE(two.isolation_interval.has_value());
  EXPECT_TRUE(two.tick_cpu.has_value());

  // Run again without resuming, on one seed: the earlier campaign's runs are not scored with it.
  CampaignSpec fewer = campaign_;
  fewer.evaluation.seeds = {2};
  const CampaignResult c = run_campaign(fewer, options("c"));
  EXPECT_EQ(c.evaluation_runs, 3u);
  EXPECT_EQ(scored_runs(c, "two_tier"), 3);
}

TEST_F(CampaignRunner, AGivenModelIsEvaluatedWithoutTrainingAndABrokenOneBeforeAnyRun) {
  const CampaignResult trained = run_campaign(campaign_, options("a"));
  CampaignOptions given = options("b");
  given.model = trained.model_dir;
  const CampaignResult b = run_campaign(campaign_, given);
  EXPECT_FALSE(b.trained.has_value());
  EXPECT_FALSE(fs::exists(scratch_ / "b" / "model"));
  EXPECT_EQ(b.evaluated_now, 6u);
  EXPECT_EQ(b.score.diagnosers.at("two_tier").all.detected,
            trained.score.diagnosers.at("two_tier").all.detected);

  base::write_file_bytes(trained.model_dir + "/models/j48.model", "not a model\n");
  CampaignOptions broken = options("c");
  broken.model = trained.model_dir;
  EXPECT_THROW(run_campaign(campaign_, broken), base::InputError);
  EXPECT_FALSE(fs::exists(scratch_ / "c" / "results.sqlite")) << "no run was evaluated";
}

}  // namespace
}  // namespace faultbench::scenarios
