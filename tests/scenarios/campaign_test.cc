// The campaign file's strict loader: the reference campaign loads, defaults hold, and every
// mistake names the file, line and key.

#include "scenarios/campaign.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <set>
#include <sstream>

#include "base/error.h"
#include "base/sim_time.h"
#include "diagnosis/diagnoser.h"
#include "diagnosis/results.h"
#include "diagnosis/scoring.h"
#include "diagnosis/telemetry_run.h"
#include "scenarios/campaign_evaluation.h"
#include "scenarios/campaign_training.h"
#include "scenarios/fault_truth.h"
#include "scenarios/runner.h"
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

// A diagnoser that says what a script says: one event per class the script names at each tick
// (10 Hz on the message clock), Normal when it names none.
class ScriptedDiagnoser : public diagnosis::Diagnoser {
 public:
  explicit ScriptedDiagnoser(std::function<std::vector<std::string>(double)> classes_at)
      : classes_at_(std::move(classes_at)) {}
  std::string_view name() const override { return "two_tier"; }
  std::vector<diagnosis::DiagnosisEvent> on_message(const robots::TopicMessage& msg) override {
    return advance_to(msg.time_ns);
  }
  std::vector<diagnosis::DiagnosisEvent> advance_to(std::int64_t time_ns) override {
    std::vector<diagnosis::DiagnosisEvent> out;
    for (; next_ns_ <= time_ns; next_ns_ += kTickNs) {
      std::vector<std::string> classes = classes_at_(base::seconds(next_ns_));
      if (classes.empty()) classes.push_back(diagnosis::kNormal);
      for (const std::string& c : classes) {
        diagnosis::DiagnosisEvent e;
        e.time = base::seconds(next_ns_);
        e.diagnoser = "two_tier";
        e.fault_class = c;
        out.push_back(std::move(e));
      }
      tick_times_.push_back({});
    }
    return out;
  }
  std::vector<robots::TopicMessage> take_published() override { return {}; }
  const std::vector<base::CpuWallSeconds>& tick_times() const override { return tick_times_; }

 private:
  static constexpr std::int64_t kTickNs = 100'000'000;
  std::function<std::vector<std::string>(double)> classes_at_;
  std::int64_t next_ns_ = 0;
  std::vector<base::CpuWallSeconds> tick_times_;
};

// The shipped two-fault scenario, live over 36 s: the tyre deflates after lap 1 and the drift
// starts at 24 s, while it does. A scripted diagnoser names the tyre from 26 s, a lidar loss
// (never injected) for 30-30.4 s and the drift beside the tyre from 32 s: each fault is scored
// from the onset the simulator gave it.
TEST(CampaignEvaluation, TwoFaultsAtOnceAreEachScoredFromTheirOwnOnsetOnALiveRun) {
  ScenarioSpec spec = load_scenario(kDir + "/drift_during_deflation_jackal.yaml");
  spec.mission.duration = 36.0;
  std::vector<std::unique_ptr<diagnosis::Diagnoser>> diagnosers;
  diagnosers.push_back(std::make_unique<ScriptedDiagnoser>([](double t) {
    std::vector<std::string> c;
    if (t >= 26.0) c.push_back("AbNormalFlatyre");
    if (t >= 30.0 && t < 30.45) c.push_back("AbNormalLidarIntercept");
    if (t >= 32.0) c.push_back("AbNormalOdomDrift");
    return c;
  }));
  DiagnoserPanel panel(std::move(diagnosers), false);
  const CampaignRun run{spec.name, 1, {}, 1, "", {}};
  const EvaluatedRun done = evaluate_run(spec, run, panel, {});

  ASSERT_EQ(done.summary.faults.size(), 2u);
  ASSERT_TRUE(done.summary.faults[0].onset && done.summary.faults[1].onset);
  const double tyre_onset = *done.summary.faults[0].onset;
  const double drift_onset = *done.summary.faults[1].onset;
  EXPECT_LT(tyre_onset, drift_onset);
  EXPECT_GT(tyre_onset + 10.0, drift_onset) << "the drift starts while the tyre deflates";
  ASSERT_LT(tyre_onset, 26.0);
  ASSERT_LT(drift_onset, 32.0);

  const diagnosis::GroundTruth& truth = done.truth;
  ASSERT_EQ(truth.faults.size(), 2u);
  EXPECT_EQ(truth.fault_class, "AbNormalFlatyre");
  EXPECT_DOUBLE_EQ(truth.onset_s, tyre_onset);
  EXPECT_EQ(truth.faults[0].components,
            (std::vector<std::string>{"front_right_wheel", "front_right_tyre"}));
  EXPECT_EQ(truth.faults[1].fault_class, "AbNormalOdomDrift");
  EXPECT_EQ(truth.faults[1].components, std::vector<std::string>{"left_encoder"});
  EXPECT_DOUBLE_EQ(truth.faults[1].onset_s, drift_onset);

  ASSERT_EQ(done.scores.size(), 1u);
  const diagnosis::RunScore& s = done.scores[0];
  ASSERT_EQ(s.faults.size(), 2u);
  EXPECT_TRUE(s.faults[0].detected);
  EXPECT_NEAR(s.faults[0].latency_s, 26.0 - tyre_onset, 1e-9);
  EXPECT_TRUE(s.faults[0].named_first);
  EXPECT_TRUE(s.faults[1].detected);
  EXPECT_NEAR(s.faults[1].latency_s, 32.0 - drift_onset, 1e-9);
  EXPECT_FALSE(s.faults[1].named_first);
  EXPECT_TRUE(s.detected);
  EXPECT_NEAR(s.latency_s, std::max(26.0 - tyre_onset, 32.0 - drift_onset), 1e-9);
  EXPECT_TRUE(s.isolated);
  EXPECT_EQ(s.false_alarms, 0);
  EXPECT_EQ(s.wrong_class_episodes, 1);  // the lidar; the drift beside the tyre is right
  EXPECT_NEAR(s.wrong_class_s, 0.5, 1e-9);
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

// A sweep expands into its variants in the file's order, each applied to the scenario's fault;
// training's severities (its sweeps' and the scenario file's own) mark each evaluation
// variant trained, inside or outside.
TEST(CampaignSweep, AGridExpandsIntoVariantsJudgedAgainstTrainingsSeverities) {
  const CampaignSpec c = load_campaign_text(R"(name: s
scenarios: [baseline_jackal, odomDrift_jackal]
training:
  seeds: [1]
  sweeps:
    - {scenario: odomDrift_jackal, severity: scale_rate, grid: {scale_rate: [0.001, 0.004]}}
evaluation:
  seeds: [2, 3]
  sweeps:
    - scenario: odomDrift_jackal
      severity: scale_rate
      grid: {scale_rate: [0.0005, 0.002, 0.003, 0.008], side: [left, right]}
)",
                                            "s.yaml", kDir);
  const std::vector<CampaignRun> runs = campaign_runs(c, c.evaluation);
  ASSERT_EQ(runs.size(), 2u * 2 + 8u * 2);  // the two scenarios as they are, then 8 variants
  EXPECT_EQ(runs[4].variant.key(), "scale_rate=0.0005,side=left");
  EXPECT_EQ(runs[6].variant.key(), "scale_rate=0.0005,side=right");
  std::map<std::string, Coverage> coverage;
  for (const CampaignRun& r : runs)
    if (r.variant.severity) coverage[r.variant.key()] = r.variant.coverage;
  EXPECT_EQ(coverage.at("scale_rate=0.0005,side=left"), Coverage::kOutside);
  EXPECT_EQ(coverage.at("scale_rate=0.002,side=left"), Coverage::kTrained);  // the file's own
  EXPECT_EQ(coverage.at("scale_rate=0.003,side=left"), Coverage::kInside);
  EXPECT_EQ(coverage.at("scale_rate=0.008,side=left"), Coverage::kOutside);
  // Training drifted the left encoder only: no right-side severity is one it ran.
  EXPECT_EQ(coverage.at("scale_rate=0.002,side=right"), Coverage::kOutside);
  EXPECT_EQ(coverage.at("scale_rate=0.003,side=right"), Coverage::kOutside);
  // Applied: the run's fault has the variant's parameters, its world the seed's.
  ASSERT_EQ(runs[10].variant.key(), "scale_rate=0.002,side=right");
  const ScenarioSpec spec = campaign_run_spec(c, runs[10]);
  EXPECT_DOUBLE_EQ(spec.world.faults[0].odometry_drift.scale_rate, 0.002);
  EXPECT_EQ(spec.world.faults[0].odometry_drift.side, sim::WheelSide::kRight);
  // Every variant drives the worlds of the scenario as it is: the curves compare severities on
  // the same missions.
  EXPECT_EQ(runs[10].world_seed, runs[2].world_seed);
  // A training run of a variant learns from it too.
  const std::vector<CampaignRun> training = campaign_runs(c, c.training);
  ASSERT_EQ(training.size(), 4u);
  EXPECT_DOUBLE_EQ(campaign_run_spec(c, training[3]).world.faults[0].odometry_drift.scale_rate,
                   0.004);
}

TEST(CampaignSweep, SamplesWindowsAndPlacesAreSeededAndReproducible) {
  const std::string text = R"(name: s
scenarios: [flatyre_jackal]
training: {seeds: [1]}
evaluation:
  seeds: [2]
  onsets: [{window: [30, 50], draws: 3, seed: 7}, {lap: 2, waypoint: WP3}]
  sweeps:
    - scenario: flatyre_jackal
      severity: radius_loss
      sample: {count: 4, seed: 11, ranges: {radius_loss: [0.01, 0.1], deflation_time: [1, 30]}}
    - scenario: lidarIntercept_jackal
      grid: {mode: [frozen]}
      onsets: [{time: 40}]
    - scenario: imuIntercept_jackal
      severity: intermittent.on
      grid: {intermittent.on: [0.5, 2], intermittent.off: [2]}
)";
  const CampaignSpec a = load_campaign_text(text, "s.yaml", kDir);
  const CampaignSpec b = load_campaign_text(text, "s.yaml", kDir);
  const std::vector<CampaignRun> runs = campaign_runs(a, a.evaluation);
  ASSERT_EQ(runs.size(), 4u + 4u * 4 + 1u + 2u * 4);
  std::set<std::string> onsets;
  for (std::size_t k = 0; k < 4; ++k) {
    onsets.insert(runs[k].onset.key());
    EXPECT_EQ(runs[k].onset.key(), campaign_runs(b, b.evaluation)[k].onset.key());
  }
  EXPECT_EQ(onsets.size(), 4u);
  EXPECT_TRUE(onsets.count("lap2@WP3"));
  for (const CampaignRun& r : runs) {
    if (!r.onset.time) continue;
    EXPECT_GE(*r.onset.time, 30.0);
    EXPECT_LE(*r.onset.time, 50.0);
  }
  for (std::size_t k = 4; k < 20; ++k) {
    ASSERT_TRUE(runs[k].variant.severity.has_value());
    EXPECT_GE(*runs[k].variant.severity, 0.01);
    EXPECT_LE(*runs[k].variant.severity, 0.1);
    const ScenarioSpec spec = campaign_run_spec(a, runs[k]);
    EXPECT_NEAR(spec.world.faults[0].deflated_tyre.radius_loss, *runs[k].variant.severity, 1e-12);
  }
  const CampaignRun& frozen = runs[20];
  EXPECT_EQ(frozen.onset.key(), "t40");
  EXPECT_FALSE(frozen.variant.severity.has_value());
  EXPECT_EQ(campaign_run_spec(a, frozen).world.faults[0].lidar_loss.mode,
            sim::LidarLossMode::kFrozen);
  const ScenarioSpec intermittent = campaign_run_spec(a, runs.back());
  EXPECT_EQ(intermittent.world.faults[0].intermittent_on, 2.0);
  EXPECT_EQ(intermittent.world.faults[0].intermittent_off, 2.0);
  ASSERT_EQ(runs[3].onset.key(), "lap2@WP3");
  EXPECT_EQ(campaign_run_spec(a, runs[3]).world.faults[0].onset.waypoint, "WP3");
}

// A place on the route: the fault begins at the first arrival at WP3 once a lap is done, the
// step after the arrival, and not at the lap's end.
TEST(CampaignSweep, AWaypointOnsetFiresAtTheArrivalThere) {
  ScenarioSpec spec = load_scenario(kDir + "/odomDrift_jackal.yaml");
  spec.mission.duration = 32.0;
  spec.world.faults[0].onset = sim::FaultOnset{std::nullopt, 1, "WP3"};
  const RunSummary summary = run_scenario(spec, {});
  ASSERT_EQ(summary.faults.size(), 1u);
  ASSERT_TRUE(summary.faults[0].onset.has_value());
  const auto arrival =
      std::find_if(summary.arrivals.begin(), summary.arrivals.end(),
                   [](const WaypointArrival& a) { return a.waypoint == "WP3" && a.lap == 2; });
  ASSERT_NE(arrival, summary.arrivals.end());
  EXPECT_GT(*summary.faults[0].onset, arrival->time);
  EXPECT_LT(*summary.faults[0].onset, arrival->time + 0.05);
}

// The shipped sweep loads (every variant of it checked), holds at least 1,000 evaluation runs
// and sweeps every fault type in modes beyond the five cases.
TEST(CampaignSweep, TheShippedSweepHasAThousandRunsOverEveryFault) {
  const CampaignSpec c = load_campaign(kDir + "/sweep.yaml");
  const std::vector<CampaignRun> runs = campaign_runs(c, c.evaluation);
  EXPECT_GE(runs.size(), 1000u);
  std::set<std::string> swept, modes, coverages;
  for (const CampaignRun& r : runs) {
    if (r.variant.params.empty()) continue;
    swept.insert(r.scenario);
    for (const SweepParam& p : r.variant.params)
      if (p.name == "mode" || p.name.rfind("intermittent", 0) == 0)
        modes.insert(r.scenario + " " + p.name + " " + p.value);
    coverages.insert(coverage_name(r.variant.coverage));
  }
  EXPECT_EQ(swept.size(), 5u);
  EXPECT_TRUE(modes.count("lidarIntercept_jackal mode blocked_sector"));
  EXPECT_TRUE(modes.count("lidarIntercept_jackal mode frozen"));
  EXPECT_TRUE(modes.count("imuIntercept_jackal mode bias_drift"));
  EXPECT_TRUE(modes.count("imuIntercept_jackal intermittent.on 2"));
  EXPECT_EQ(coverages, (std::set<std::string>{"", "trained", "inside", "outside"}));
}

// The ground truth comes from the fault, whatever the scenario is called; a recorded run's
// run.json says the same, and an older one without components falls back to the case's.
TEST(FaultTruth, EachFaultNamesItsClassAndComponents) {
  sim::FaultSpec drift;
  drift.type = sim::FaultType::kOdometryDrift;
  drift.odometry_drift.side = sim::WheelSide::kBoth;
  EXPECT_EQ(fault_truth(drift).fault_class, "AbNormalOdomDrift");
  EXPECT_EQ(fault_truth(drift).components,
            (std::vector<std::string>{"left_encoder", "right_encoder"}));
  sim::FaultSpec tyre;
  tyre.type = sim::FaultType::kDeflatedTyre;
  tyre.deflated_tyre.joint = "rear_left_wheel";
  EXPECT_EQ(fault_truth(tyre).components,
            (std::vector<std::string>{"rear_left_wheel", "rear_left_tyre"}));
  sim::FaultSpec sector;
  sector.type = sim::FaultType::kLidarLoss;
  sector.lidar_loss.mode = sim::LidarLossMode::kBlockedSector;
  EXPECT_EQ(fault_truth(sector).fault_class, "AbNormalLidarIntercept");
  EXPECT_EQ(fault_truth(sector).components, std::vector<std::string>{"lidar"});

  diagnosis::RunGroundTruth recorded;
  recorded.scenario = "my_own_drift";
  recorded.duration_ns = 60'000'000'000;
  diagnosis::GroundTruthFault f;
  f.type = "odometry_drift";
  f.label = "AbNormalOdomDrift";
  f.onset_ns = 36'000'000'000;
  f.components = {"right_encoder"};
  recorded.faults = {f};
  const diagnosis::GroundTruth truth = diagnosis::case_ground_truth(recorded);
  EXPECT_EQ(truth.fault_class, "AbNormalOdomDrift");
  EXPECT_EQ(truth.components, std::vector<std::string>{"right_encoder"});
  EXPECT_DOUBLE_EQ(truth.onset_s, 36.0);
  recorded.faults[0].onset_ns.reset();  // the fault never acted: a fault-free run
  EXPECT_FALSE(diagnosis::case_ground_truth(recorded).faulty());
}

TEST(CampaignSweep, MistakesNameTheSweepsKey) {
  const std::string head = "name: x\ntraining: {seeds: [1]}\nevaluation:\n  seeds: [2]\n";
  const auto sweep = [&](const std::string& item) {
    return refusal(head + "  sweeps:\n    - " + item + "\n");
  };
  std::string e =
      sweep("{scenario: flatyre_jackal, severity: radius_loss, grid: {radius_loss: [0.9]}}");
  EXPECT_NE(e.find("evaluation.sweeps[0].grid"), std::string::npos) << e;
  EXPECT_NE(e.find("radius_loss"), std::string::npos) << e;
  e = sweep("{scenario: flatyre_jackal, severity: radius_loss, grid: {radius_los: [0.01]}}");
  EXPECT_NE(e.find("radius_los"), std::string::npos) << e;
  e = sweep("{scenario: flatyre_jackal, severity: mass, grid: {radius_loss: [0.01]}}");
  EXPECT_NE(e.find("'mass' is not a parameter of the grid"), std::string::npos) << e;
  e = sweep("{scenario: nosuch, grid: {x: [1]}}");
  EXPECT_NE(e.find("no scenario file"), std::string::npos) << e;
  // A name longer than the file system allows: found by the campaign fuzzer, where
  // std::filesystem's ENAMETOOLONG escaped as an uncaught filesystem_error and aborted.
  const std::string long_name(5000, 'x');
  e = sweep("{scenario: " + long_name + ", grid: {x: [1]}}");
  EXPECT_NE(e.find("evaluation.sweeps[0].scenario"), std::string::npos) << e.substr(0, 200);
  EXPECT_NE(e.find("no scenario file"), std::string::npos) << e.substr(0, 200);
  e = refusal("name: x\nscenarios: [" + long_name + "]\ntraining: {seeds: [1]}\n" +
              "evaluation: {seeds: [2]}\n");
  EXPECT_NE(e.find("no scenario file"), std::string::npos) << e.substr(0, 200);
  e = sweep("{scenario: flatyre_jackal, grid: {radius_loss: [0.01]}, sample: {count: 1}}");
  EXPECT_NE(e.find("exactly one of grid or sample"), std::string::npos) << e;
  // A grid value is the scalar it was, even when it reads as YAML: found by the campaign fuzzer,
  // which made '"\4' abort the process with yaml-cpp's escape error.
  e = sweep("{scenario: lidarIntercept_jackal, grid: {mode: ['\"\\4', '{a: 1}']}}");
  EXPECT_NE(e.find("evaluation.sweeps[0]"), std::string::npos) << e;
  EXPECT_NE(e.find("mode"), std::string::npos) << e;
  e = sweep("{scenario: flatyre_jackal, grid: {radius_loss: [0.01, 0.01]}}");
  EXPECT_NE(e.find("listed twice"), std::string::npos) << e;
  e = refusal(head +
              "  sweeps:\n    - {scenario: flatyre_jackal, grid: {radius_loss: [0.01]}}\n"
              "    - {scenario: flatyre_jackal, grid: {radius_loss: [0.01]}}\n");
  EXPECT_NE(e.find("swept twice"), std::string::npos) << e;
  e = refusal(
      "name: x\nscenarios: [flatyre_jackal]\ntraining: {seeds: [1]}\n"
      "evaluation: {seeds: [2], onsets: [{lap: 2, waypoint: WP9}]}\n");
  EXPECT_NE(e.find("WP9 is not on the route of flatyre_jackal"), std::string::npos) << e;
  e = refusal(
      "name: x\ntraining: {seeds: [1]}\n"
      "evaluation: {seeds: [2], onsets: [{window: [50, 30], draws: 2, seed: 1}]}\n");
  EXPECT_NE(e.find("evaluation.onsets[0].window"), std::string::npos) << e;
}

// A sweep without grid or sample runs a scenario as it is in one run set only, and {own: true}
// keeps each of its faults at the file's own onset; the shipped sweep evaluates the two-fault
// scenario so and never trains on it.
TEST(CampaignSweep, AScenarioAsItIsRunsInOneRunSetAtItsOwnOnsets) {
  const CampaignSpec c = load_campaign_text(R"(name: s
scenarios: [flatyre_jackal]
training: {seeds: [1], onsets: [{lap: 2}]}
evaluation:
  seeds: [2, 3]
  onsets: [{lap: 2}]
  sweeps:
    - {scenario: drift_during_deflation_jackal, onsets: [{own: true}]}
)",
                                            "s.yaml", kDir);
  EXPECT_EQ(campaign_runs(c, c.training).size(), 1u);
  const std::vector<CampaignRun> runs = campaign_runs(c, c.evaluation);
  ASSERT_EQ(runs.size(), 4u);
  EXPECT_EQ(runs[2].scenario, "drift_during_deflation_jackal");
  EXPECT_EQ(runs[2].variant.key(), "");
  EXPECT_EQ(runs[2].onset.key(), "default");
  const ScenarioSpec spec = campaign_run_spec(c, runs[2]);
  ASSERT_EQ(spec.world.faults.size(), 2u);
  EXPECT_EQ(spec.world.faults[0].onset.lap, 1);
  EXPECT_EQ(spec.world.faults[1].onset.time, 24.0);
  EXPECT_EQ(campaign_run_spec(c, runs[0]).world.faults[0].onset.lap, 2);

  const std::string head = "name: x\nscenarios: [flatyre_jackal]\ntraining: {seeds: [1]}\n";
  std::string e =
      refusal(head + "evaluation: {seeds: [2], sweeps: [{scenario: flatyre_jackal}]}\n");
  EXPECT_NE(e.find("flatyre_jackal runs as it is among scenarios already"), std::string::npos) << e;
  e = refusal(head +
              "evaluation: {seeds: [2], sweeps: [{scenario: odomDrift_jackal, severity: bias}]}\n");
  EXPECT_NE(e.find("evaluation.sweeps[0].severity"), std::string::npos) << e;
  e = refusal(head + "evaluation: {seeds: [2], onsets: [{own: false}]}\n");
  EXPECT_NE(e.find("evaluation.onsets[0].own"), std::string::npos) << e;

  const CampaignSpec sweep = load_campaign(kDir + "/sweep.yaml");
  std::size_t at_once = 0;
  for (const CampaignRun& r : campaign_runs(sweep, sweep.evaluation))
    if (r.scenario == "drift_during_deflation_jackal") {
      ++at_once;
      EXPECT_EQ(r.onset.key(), "default");
    }
  EXPECT_EQ(at_once, sweep.evaluation.seeds.size());
  for (const CampaignRun& r : campaign_runs(sweep, sweep.training))
    EXPECT_NE(r.scenario, "drift_during_deflation_jackal");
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
