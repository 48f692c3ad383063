// The online diagnoser against the targets, on a seed the training never saw: the model
// of regression_campaign.yaml (the reference campaign's training, J48 only), trained once by the
// ctest fixture scenario.DiagnosisRegressionModel with `faultbench train`; then each of the five
// faults on three held-out seeds, detected, isolated and held still by two_tier, its median
// latency within the bound and its ordered returns reached; the two fault-free
// scenarios without a false alarm over their full 300 s mission, and a recorded run diagnosed
// offline giving exactly the live run's events.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <map>

#include "base/sim_time.h"
#include "diagnosis/diagnosers.h"
#include "diagnosis/internal/two_tier_diagnoser.h"
#include "diagnosis/model_directory.h"
#include "diagnosis/scoring.h"
#include "robots/diagnoser_arrays.h"
#include "robots/telemetry_csv_reader.h"
#include "robots/topics.h"
#include "scenarios/campaign.h"
#include "scenarios/campaign_evaluation.h"
#include "scenarios/scenario_loader.h"

namespace faultbench::scenarios {
namespace {

namespace fs = std::filesystem;

const std::string kScenarios = FAULTBENCH_SOURCE_DIR "/scenarios";
constexpr std::uint64_t kHeldOutSeed = 201;  // neither a training seed here nor in paper.yaml
// The measured figures are asserted on the reference build only (tests/scenarios/CMakeLists.txt).
// The fault cases' latency targets are for the median over ten held-out seeds per case, as the
// reference campaign has them: the reference build asserts them on ten seeds of its own; the
// others fly three, for detection and isolation.
#ifdef FAULTBENCH_REFERENCE_BUILD
constexpr bool kReferenceBuild = true;
constexpr std::uint64_t kHeldOutSeeds[] = {201, 202, 203, 204, 205, 206, 207, 208, 209, 210};
#else
constexpr bool kReferenceBuild = false;
constexpr std::uint64_t kHeldOutSeeds[] = {201, 202, 203};
#endif

class DiagnosisRegression : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const fs::path model = FAULTBENCH_REGRESSION_MODEL_DIR;
    if (!fs::exists(model / "manifest.json")) return;  // SetUp says so
    campaign_ = new CampaignSpec(
        load_campaign(FAULTBENCH_SOURCE_DIR "/tests/scenarios/regression_campaign.yaml"));
    bundle_ = new diagnosis::ModelBundle(diagnosis::load_model_bundle(model.string()));
    dir_ = new fs::path(fs::temp_directory_path() /
                        ("faultbench_diagnosis_regression_" + std::to_string(::getpid())));
    fs::remove_all(*dir_);
    fs::create_directories(*dir_);
  }
  void SetUp() override {
    ASSERT_NE(bundle_, nullptr) << FAULTBENCH_REGRESSION_MODEL_DIR
                                << " is missing: ctest trains it (the fixture "
                                << "scenario.DiagnosisRegressionModel), or run faultbench train "
                                << "tests/scenarios/regression_campaign.yaml --out "
                                << FAULTBENCH_REGRESSION_MODEL_DIR;
  }
  static void TearDownTestSuite() {
    delete bundle_;
    delete campaign_;
    if (dir_) fs::remove_all(*dir_);
    delete dir_;
  }

  // One held-out run of a scenario, two_tier in the loop; with all_four, ml_only, kb_only and
  // the ROS baseline watching too (each two-tier instance costs about as much as the simulator).
  static EvaluatedRun held_out(const std::string& scenario, std::optional<double> duration,
                               bool all_four = false, const std::string& output_dir = "",
                               std::uint64_t seed = kHeldOutSeed) {
    ScenarioSpec spec = load_scenario(kScenarios + "/" + scenario + ".yaml");
    spec.world.seed = seed;
    if (duration) spec.mission.duration = *duration;
    std::vector<std::unique_ptr<diagnosis::Diagnoser>> diagnosers;
    if (all_four) {
      diagnosers = diagnosis::make_diagnosers(*bundle_);
    } else {
      diagnosers.push_back(std::make_unique<diagnosis::internal::TwoTierDiagnoser>(
          *bundle_, diagnosis::internal::DiagnoserMode::kTwoTier));
    }
    DiagnoserPanel panel(std::move(diagnosers));
    EvaluatedRun run = evaluate_run(spec, {scenario, seed, {}, seed, "", {}}, panel,
                                    campaign_->persistence, output_dir);
    for (const diagnosis::RunScore& s : run.scores) {
      std::cout << scenario << " seed " << seed << " " << s.diagnoser << ": detected " << s.detected
                << " latency " << s.latency_s << " s, isolated " << s.isolated << ", diagnosed "
                << s.diagnosed_class << " on " << s.diagnosed_component << ", false alarms "
                << s.false_alarms << ", correct time " << s.correct_time_fraction.value_or(-1.0)
                << ", class changes " << s.class_changes << ", actions after onset "
                << s.loop.actions_after_onset << ", return reached " << s.loop.return_reached
                << ", tick CPU p99 " << (s.tick_cpu ? s.tick_cpu->p99 * 1e3 : 0.0) << " ms\n";
    }
    return run;
  }

  static fs::path* dir_;
  static CampaignSpec* campaign_;
  static diagnosis::ModelBundle* bundle_;
};

fs::path* DiagnosisRegression::dir_ = nullptr;
CampaignSpec* DiagnosisRegression::campaign_ = nullptr;
diagnosis::ModelBundle* DiagnosisRegression::bundle_ = nullptr;

struct FaultCase {
  const char* scenario;
  double latency_bound_s;  // the target
};

void PrintTo(const FaultCase& c, std::ostream* os) {
  *os << c.scenario << " <= " << c.latency_bound_s << " s";
}

class FaultDetection : public DiagnosisRegression,
                       public ::testing::WithParamInterface<FaultCase> {};

// Each held-out run detected and isolated on the right component; the median latency within the
// target; and the diagnosis holding still with the robot's orders: right for at least 95 % of the
// time after the first declaration (the runs' mean), at most 0.5 class changes a minute (their
// median), and every ordered return to the emergency waypoint reached.
TEST_P(FaultDetection, TwoTierDetectsIsolatesHoldsStillAndActs) {
  const FaultCase c = GetParam();
  std::vector<double> latencies, change_rates;
  double correct_time = 0.0;
  for (std::uint64_t seed : kHeldOutSeeds) {
    SCOPED_TRACE(std::string(c.scenario) + " seed " + std::to_string(seed));
    const EvaluatedRun run = held_out(c.scenario, 60.0, false, "", seed);
    ASSERT_TRUE(run.truth.faulty());
    const diagnosis::RunScore& two_tier = run.scores[0];
    ASSERT_EQ(two_tier.diagnoser, "two_tier");
    ASSERT_TRUE(two_tier.detected);
    EXPECT_TRUE(two_tier.isolated) << "diagnosed " << two_tier.diagnosed_class;
    EXPECT_TRUE(two_tier.component_right) << "named " << two_tier.diagnosed_component;
    EXPECT_GE(two_tier.loop.actions_after_onset, 1);
    latencies.push_back(two_tier.latency_s);
    correct_time += two_tier.correct_time_fraction.value_or(0.0) / std::size(kHeldOutSeeds);
    change_rates.push_back(two_tier.class_changes_per_minute.value_or(0.0));
    if (kReferenceBuild) {
      EXPECT_EQ(two_tier.loop.return_ordered, two_tier.loop.return_reached);
    }
  }
  if (!kReferenceBuild) return;
  EXPECT_LE(diagnosis::median(latencies), c.latency_bound_s);
  EXPECT_GE(correct_time, 0.95);
  EXPECT_LE(diagnosis::median(change_rates), 0.5);
}

// The latency bounds are the targets for the median, with no slack. Measured on seeds 201
// to 203 (medians): lidar and IMU loss 0.40 s, odometry drift 2.70 s, the deflating tyre 2.65 s,
// the unseen obstacle 0.54 s from its first contact; every run right 100 % of the time after its
// first declaration, with no class change and one action.
INSTANTIATE_TEST_SUITE_P(HeldOutSeed, FaultDetection,
                         ::testing::Values(FaultCase{"lidarIntercept_jackal", 1.0},
                                           FaultCase{"imuIntercept_jackal", 1.0},
                                           FaultCase{"odomDrift_jackal", 3.0},
                                           FaultCase{"flatyre_jackal", 3.0},
                                           FaultCase{"unseenObstacle_jackal", 3.0}),
                         [](const auto& info) { return std::string(info.param.scenario); });

// The bound (no false alarm over a full mission) on the held-out seed: none on either
// 300 s mission, where the ML tier alone raises dozens. (The sanitizer build's own model and
// missions gave one, on the weighted baseline: docs/performance.md.)
TEST_F(DiagnosisRegression, TheTwoBaselinesGiveNoFalseAlarmOverAFullMission) {
  for (const char* scenario : {"baseline_jackal", "weightedbaseline_jackal"}) {
    const EvaluatedRun run = held_out(scenario, std::nullopt);  // the file's 300 s
    EXPECT_FALSE(run.truth.faulty());
    EXPECT_GE(run.truth.run_end_s, 300.0);
    if (!kReferenceBuild) continue;
    EXPECT_EQ(run.scores[0].false_alarms, 0) << scenario << " two_tier";
    EXPECT_EQ(run.scores[0].diagnosed_class, diagnosis::kNormal) << scenario;
  }
}

TEST_F(DiagnosisRegression, ARecordedRunDiagnosedOfflineGivesTheLiveEvents) {
  const std::string recorded = (*dir_ / "flatyre-recorded").string();
  const EvaluatedRun live = held_out("flatyre_jackal", 45.0, true, recorded);
  DiagnoserPanel offline(diagnosis::make_diagnosers(*bundle_), false);
  diagnose_recorded_run(recorded, offline);
  ASSERT_EQ(offline.size(), live.events.size());
  for (std::size_t d = 0; d < offline.size(); ++d) {
    const auto& a = live.events[d];
    const auto& b = offline.events(d);
    ASSERT_EQ(a.size(), b.size()) << offline.diagnoser(d).name();
    ASSERT_GT(a.size(), 40u);
    for (std::size_t i = 0; i < a.size(); ++i) {
      SCOPED_TRACE(std::string(offline.diagnoser(d).name()) + " tick " + std::to_string(i));
      EXPECT_EQ(a[i].time, b[i].time);
      EXPECT_EQ(a[i].fault_class, b[i].fault_class);
      EXPECT_EQ(a[i].component, b[i].component);
      EXPECT_EQ(a[i].action, b[i].action);
      EXPECT_EQ(a[i].confidence, b[i].confidence);
      EXPECT_EQ(a[i].intermittent, b[i].intermittent);
      EXPECT_EQ(a[i].cause_chain, b[i].cause_chain);
      EXPECT_EQ(a[i].rules, b[i].rules);
      EXPECT_EQ(a[i].facts, b[i].facts);
    }
  }
  // The live diagnosis reached the recording: two_tier's arrays are on `diagnostics`, beside the
  // robot's own, each with the class of the live event of its tick.
  std::map<std::int64_t, const diagnosis::DiagnosisEvent*> live_by_time;
  for (const auto& e : live.events[0]) live_by_time[base::nanoseconds(e.time)] = &e;
  robots::TelemetryCsvReader reader(recorded, {robots::topics::kDiagnostics});
  std::size_t robot = 0, diagnoser = 0;
  while (auto m = reader.next()) {
    if (!robots::is_diagnoser_array(*m)) {
      ++robot;
      continue;
    }
    ++diagnoser;
    const auto& status = std::get<robots::DiagnosticArray>(m->message).status.at(0);
    EXPECT_EQ(status.name, "faultbench/two_tier");
    ASSERT_TRUE(live_by_time.count(m->time_ns)) << m->time_ns;
    ASSERT_FALSE(status.values.empty());
    EXPECT_EQ(status.values[0].key, "class");
    EXPECT_EQ(status.values[0].value, live_by_time.at(m->time_ns)->fault_class);
  }
  EXPECT_GT(robot, 0u);
  EXPECT_GT(diagnoser, 40u);
}

}  // namespace
}  // namespace faultbench::scenarios
