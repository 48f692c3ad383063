// The campaign file's strict loader: the reference campaign loads, defaults hold, and every
// mistake names the file, line and key.

#include "scenarios/campaign.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "base/error.h"
#include "diagnosis/results.h"
#include "scenarios/campaign_evaluation.h"
#include "scenarios/campaign_training.h"
#include "scenarios/scenario_loader.h"

namespace faultbench::scenarios {
namespace {

const std::string kDir = FAULTBENCH_SOURCE_DIR "/scenarios";

std::string refusal(const std::string& text) {
  try {
    load_campaign_text(text, "c.yaml", kDir);
  } catch (const base::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Campaign, TheReferenceCampaignLoads) {
  const CampaignSpec c = load_campaign(kDir + "/paper.yaml");
  EXPECT_EQ(c.name, "paper");
  EXPECT_EQ(c.scenarios.size(), 7u);
  EXPECT_FALSE(c.training.seeds.empty());
  // Ten held-out seeds per case, so a case's proportions carry intervals narrower than a coin's.
  EXPECT_GE(c.evaluation.seeds.size(), 10u);
  EXPECT_EQ(c.online_algorithm, "j48");
  EXPECT_EQ(c.training.row_stride.at("svm"), 5);
  EXPECT_EQ(c.training.row_stride.count("j48"), 0u);
  // Each diagnoser steers its own runs, so each closed loop is scored.
  EXPECT_TRUE(c.evaluation.each_diagnoser_steers);
  const auto runs = campaign_runs(c, c.evaluation);
  EXPECT_EQ(runs.size(), c.scenarios.size() * c.evaluation.seeds.size() *
                             c.evaluation.onsets.size() * diagnosis::kDiagnoserNames.size());
}

// A fault that acted is scored from when it acted; one that never did (the obstacle the robot
// never reached) leaves a nominal run, where any diagnosis is a false alarm.
TEST(CampaignEvaluation, AFaultThatNeverActedLeavesANominalRun) {
  const ScenarioSpec spec = load_scenario(kDir + "/unseenObstacle_jackal.yaml");
  RunSummary summary;
  summary.faults.push_back({"unseen_obstacle", "AbNormalUnseenObstacle", 38.6, 36.1, {}});
  const diagnosis::GroundTruth acted = run_ground_truth(spec, summary);
  EXPECT_EQ(acted.fault_class, "AbNormalUnseenObstacle");
  EXPECT_DOUBLE_EQ(acted.onset_s, 38.6);
  EXPECT_DOUBLE_EQ(acted.nominal_s(), 38.6);
  summary.faults[0].onset.reset();
  const diagnosis::GroundTruth never = run_ground_truth(spec, summary);
  EXPECT_FALSE(never.faulty());
  EXPECT_TRUE(never.components.empty());
  EXPECT_DOUBLE_EQ(never.nominal_s(), spec.mission.duration);
}

TEST(Campaign, DefaultsAndRunsInOrder) {
  const CampaignSpec c = load_campaign_text(
      "name: x\nscenarios: [flatyre_jackal, baseline_jackal]\nduration: 20\n"
      "training: {seeds: [1, 2], onsets: [{time: 5}, {lap: 1}]}\nevaluation: {seeds: [9]}\n",
      "c.yaml", kDir);
  EXPECT_EQ(c.jobs, 2);
  EXPECT_EQ(c.feature_sets.size(), 2u);
  EXPECT_EQ(c.algorithms.size(), 5u);
  EXPECT_EQ(c.persistence.min_ticks, 3);
  const auto runs = campaign_runs(c, c.training);
  ASSERT_EQ(runs.size(), 8u);
  EXPECT_EQ(runs[0].scenario, "flatyre_jackal");
  EXPECT_EQ(runs[0].onset.key(), "t5");
  EXPECT_EQ(runs[1].onset.key(), "lap1");
  EXPECT_EQ(runs[2].seed, 2u);
  EXPECT_EQ(campaign_runs(c, c.evaluation)[0].onset.key(), "default");
  const ScenarioSpec spec = campaign_run_spec(c, runs[1]);
  EXPECT_EQ(spec.world.seed, 1u);
  EXPECT_EQ(spec.mission.duration, 20.0);
  ASSERT_EQ(spec.world.faults.size(), 1u);
  EXPECT_EQ(spec.world.faults[0].onset.lap, 1);
  EXPECT_FALSE(spec.world.faults[0].onset.time.has_value());
}

// With seed_per_run, no two training runs share their fault-free driving: each scenario and onset
// of a seed simulates its own world seed, the same one every time.
TEST(Campaign, ASeedPerRunGivesEachTrainingRunItsOwnWorld) {
  const std::string text =
      "name: x\nscenarios: [flatyre_jackal, baseline_jackal]\nduration: 20\n"
      "training: {seeds: [1, 2], seed_per_run: true, onsets: [{time: 5}, {lap: 1}]}\n"
      "evaluation: {seeds: [9]}\nonline: {envelope_margin: 0.05}\n";
  const CampaignSpec c = load_campaign_text(text, "c.yaml", kDir);
  EXPECT_DOUBLE_EQ(c.envelope_margin, 0.05);
  const auto runs = campaign_runs(c, c.training);
  ASSERT_EQ(runs.size(), 8u);
  std::set<std::uint64_t> worlds;
  for (const CampaignRun& r : runs) {
    worlds.insert(r.world_seed);
    EXPECT_EQ(campaign_run_spec(c, r).world.seed, r.world_seed);
  }
  EXPECT_EQ(worlds.size(), runs.size());
  EXPECT_EQ(runs[2].seed, 2u);  // the campaign's seed is kept for the records
  EXPECT_EQ(runs[0].world_seed, run_world_seed(1, "flatyre_jackal", 0));
  EXPECT_EQ(campaign_runs(load_campaign_text(text, "c.yaml", kDir), c.training)[5].world_seed,
            runs[5].world_seed);
  EXPECT_EQ(campaign_runs(c, c.evaluation)[0].world_seed, 9u);  // evaluation drives its seeds
  EXPECT_NE(refusal("name: x\ntraining: {seeds: [1], seed_per_run: 2}\nevaluation: {seeds: [2]}\n")
                .find("seed_per_run"),
            std::string::npos);
  EXPECT_NE(refusal("name: x\ntraining: {seeds: [1]}\nevaluation: {seeds: [2]}\n"
                    "online: {envelope_margin: -1}\n")
                .find("online.envelope_margin"),
            std::string::npos);
}

// closed_loop: each gives every diagnoser a run of its own per scenario, seed and onset, in the
// same world; first (the default) one run for all four.
TEST(Campaign, EachDiagnoserSteersItsOwnRunsWhenAsked) {
  const std::string head = "name: x\nscenarios: [flatyre_jackal]\ntraining: {seeds: [1]}\n";
  const CampaignSpec shared =
      load_campaign_text(head + "evaluation: {seeds: [9]}\n", "c.yaml", kDir);
  ASSERT_EQ(campaign_runs(shared, shared.evaluation).size(), 1u);
  EXPECT_EQ(campaign_runs(shared, shared.evaluation)[0].steered_by, "");
  const CampaignSpec each =
      load_campaign_text(head + "evaluation: {seeds: [9], closed_loop: each}\n", "c.yaml", kDir);
  const auto runs = campaign_runs(each, each.evaluation);
  ASSERT_EQ(runs.size(), diagnosis::kDiagnoserNames.size());
  for (std::size_t i = 0; i < runs.size(); ++i) {
    EXPECT_EQ(runs[i].steered_by, diagnosis::kDiagnoserNames[i]);
    EXPECT_EQ(runs[i].world_seed, runs[0].world_seed);
  }
  EXPECT_EQ(campaign_runs(each, each.training)[0].steered_by, "");
  EXPECT_NE(
      refusal(head + "evaluation: {seeds: [9], closed_loop: all}\n").find("evaluation.closed_loop"),
      std::string::npos);
  EXPECT_NE(refusal("name: x\ntraining: {seeds: [1], closed_loop: each}\n"
                    "evaluation: {seeds: [9]}\n")
                .find("closed_loop"),
            std::string::npos);
}

TEST(Campaign, MistakesNameTheFileLineAndKey) {
  const std::string base = "name: x\ntraining: {seeds: [1]}\nevaluation: {seeds: [2]}\n";
  EXPECT_NE(refusal(base + "jobz: 2\n").find("c.yaml:4"), std::string::npos);
  EXPECT_NE(refusal(base + "jobz: 2\n").find("jobz"), std::string::npos);
  EXPECT_NE(refusal("name: x\ntraining: {seeds: [1]}\nevaluation: {seeds: [1]}\n").find("held-out"),
            std::string::npos);
  EXPECT_NE(refusal(base + "algorithms: [j48, c45]\n").find("unknown algorithm 'c45'"),
            std::string::npos);
  EXPECT_NE(refusal(base + "algorithms: [nb]\n").find("j48 is needed"), std::string::npos);
  EXPECT_NE(refusal(base + "scenarios: [nosuch]\n").find("no scenario file"), std::string::npos);
  EXPECT_NE(
      refusal(base + "online: {algorithm: mlp}\nalgorithms: [j48]\n").find("online.algorithm"),
      std::string::npos);
  EXPECT_NE(refusal("name: x\ntraining: {seeds: [1], onsets: [{time: 3, lap: 1}]}\n"
                    "evaluation: {seeds: [2]}\n")
                .find("exactly one"),
            std::string::npos);
  EXPECT_NE(refusal("name: x\ntraining: {seeds: [1.5]}\nevaluation: {seeds: [2]}\n")
                .find("training.seeds"),
            std::string::npos);
  EXPECT_NE(refusal("name: x\nevaluation: {seeds: [2]}\n").find("training"), std::string::npos);
  EXPECT_NE(refusal(base + "features: {sets: [paper, wide]}\n").find("features.sets"),
            std::string::npos);
  EXPECT_NE(refusal(base + "jobs: 0\n").find("jobs"), std::string::npos);
  EXPECT_NE(refusal("name: x\ntraining: {seeds: [1], row_stride: {c45: 2}}\n"
                    "evaluation: {seeds: [2]}\n")
                .find("training.row_stride.c45"),
            std::string::npos);
}

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Runs in parallel threads share nothing mutable: one thread or two, the same data set bytes
// and the same models.
TEST(Campaign, ParallelTrainingGivesTheBytesOfOneThread) {
  const CampaignSpec c = load_campaign_text(
      "name: x\nscenarios: [flatyre_jackal, lidarIntercept_jackal, baseline_jackal]\n"
      "duration: 8\ntraining: {seeds: [1, 2], onsets: [{time: 4}]}\nevaluation: {seeds: [9]}\n"
      "algorithms: [j48, nb]\n",
      "c.yaml", kDir);
  const std::filesystem::path root = std::filesystem::temp_directory_path() /
                                     ("faultbench_campaign_" + std::to_string(::getpid()));
  std::filesystem::remove_all(root);
  const TrainingOutcome one = train_campaign(c, (root / "one").string(), 1);
  const TrainingOutcome two = train_campaign(c, (root / "two").string(), 2);
  ASSERT_EQ(one.dataset_files.size(), 8u);
  for (const std::string& file : one.dataset_files) {
    const auto name = std::filesystem::path(file).filename();
    EXPECT_FALSE(slurp(file).empty()) << name;
    EXPECT_EQ(slurp(file), slurp(root / "two" / name)) << name;
  }
  one.bundle.classifiers.at("j48")->save((root / "one.model").string());
  two.bundle.classifiers.at("j48")->save((root / "two.model").string());
  EXPECT_EQ(slurp(root / "one.model"), slurp(root / "two.model"));
  std::filesystem::remove_all(root);
}

}  // namespace
}  // namespace faultbench::scenarios
