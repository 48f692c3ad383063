// Short runs of two shipped scenarios turned into the reference experiment's data sets: labels
// switch at the recorded onset tick, each label block splits 80/20, the ARFF files load back,
// and the live and recorded-CSV paths give identical rows.

#include "scenarios/internal/training_datasets.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "base/sim_time.h"
#include "diagnosis/diagnosis_event.h"
#include "ml/arff.h"
#include "scenarios/scenario_loader.h"
#include "tests/scratch.h"

namespace faultbench::scenarios {

using internal::build_reference_datasets;
using internal::DatasetRunOptions;
using internal::labelled_live_run;
using internal::reference_scenarios;
using internal::with_options;
using internal::write_reference_datasets;

namespace {

namespace fs = std::filesystem;
using diagnosis::FeatureSetKind;
using diagnosis::LabelledRun;

constexpr double kOnset = 4.03;     // s: between two ticks
constexpr double kDuration = 12.0;  // s

ScenarioSpec shipped(const std::string& name, const DatasetRunOptions& options) {
  return with_options(
      load_scenario(std::string(FAULTBENCH_SOURCE_DIR) + "/scenarios/" + name + ".yaml"), options);
}

void expect_same_rows(const LabelledRun& a, const LabelledRun& b) {
  ASSERT_EQ(a.rows.size(), b.rows.size());
  EXPECT_EQ(a.labels, b.labels);
  EXPECT_EQ(a.fingerprint, b.fingerprint);
  for (std::size_t r = 0; r < a.rows.size(); ++r) {
    ASSERT_EQ(a.rows[r].time_ns, b.rows[r].time_ns) << r;
    for (std::size_t c = 0; c < a.rows[r].values.size(); ++c) {
      const double x = a.rows[r].values[c], y = b.rows[r].values[c];
      ASSERT_TRUE((std::isnan(x) && std::isnan(y)) || x == y)
          << "row " << r << " feature " << c << ": live " << x << ", recorded " << y;
    }
  }
}

// The two runs, made once per process on first use (in the test body, so that an exception
// fails the test; ctest runs each test in its own process, hence the process id in the path).
struct TwoRuns {
  std::string root;
  std::map<std::string, std::vector<LabelledRun>> live;  // [paper, extended] per scenario
};

const TwoRuns& two_runs() {
  static const TwoRuns runs = [] {
    TwoRuns r;
    r.root = test_scratch::scratch_path("training_datasets");
    fs::remove_all(r.root);
    DatasetRunOptions options;
    options.seed = 5;
    options.duration = kDuration;
    options.onset_time = kOnset;
    for (const std::string name : {"flatyre_jackal", "baseline_jackal"}) {
      r.live[name] = labelled_live_run(shipped(name, options), options, r.root + "/" + name);
    }
    return r;
  }();
  return runs;
}

struct TwoScenarios : ::testing::Test {
  void SetUp() override {
    root = two_runs().root;
    live = two_runs().live;
  }
  std::string root;
  std::map<std::string, std::vector<LabelledRun>> live;
};

}  // namespace

TEST_F(TwoScenarios, LabelsSwitchAtTheFirstTickAtOrAfterTheRecordedOnset) {
  const diagnosis::RunGroundTruth truth = diagnosis::read_ground_truth(root + "/flatyre_jackal");
  ASSERT_EQ(truth.faults.size(), 1u);
  ASSERT_TRUE(truth.faults[0].onset_ns);
  const std::int64_t onset = *truth.faults[0].onset_ns;
  EXPECT_EQ(onset, base::nanoseconds(kOnset));
  for (const LabelledRun& run : live.at("flatyre_jackal")) {
    // The first messages come after the first physics step: ticks 0.1, 0.2, ... 12 s.
    ASSERT_EQ(run.rows.size(), 120u);
    EXPECT_EQ(run.rows.front().time_ns, 100'000'000);
    std::size_t switched = 0;
    for (std::size_t r = 0; r < run.rows.size(); ++r) {
      const bool faulty = run.rows[r].time_ns >= onset;
      EXPECT_EQ(run.labels[r], faulty ? "AbNormalFlatyre" : diagnosis::kNormal) << r;
      if (!faulty) switched = r + 1;
    }
    EXPECT_EQ(run.rows[switched].time_ns, 4'100'000'000);
  }
  for (const LabelledRun& run : live.at("baseline_jackal")) {
    for (const std::string& label : run.labels) EXPECT_EQ(label, diagnosis::kNormal);
  }
}

TEST_F(TwoScenarios, TheRecordedCsvsGiveTheRowsOfTheLiveRun) {
  for (const auto& [name, runs] : live) {
    expect_same_rows(runs[0],
                     diagnosis::labelled_recorded_run(root + "/" + name, FeatureSetKind::kPaper));
    expect_same_rows(
        runs[1], diagnosis::labelled_recorded_run(root + "/" + name, FeatureSetKind::kExtended));
  }
}

TEST_F(TwoScenarios, TheFeaturesSeeTheRunsTelemetry) {
  const LabelledRun& extended = live.at("flatyre_jackal")[1];
  const auto defs = diagnosis::feature_definitions(FeatureSetKind::kExtended);
  auto column = [&](const std::string& name) {
    for (std::size_t i = 0; i < defs.size(); ++i) {
      if (defs[i].name == name) return i;
    }
    return defs.size();
  };
  const auto& last = extended.rows.back().values;
  EXPECT_NEAR(last[column("imu_rate_hz")], 50.0, 1.0);
  EXPECT_NEAR(last[column("scan_rate_hz")], 10.0, 1.0);
  EXPECT_LT(last[column("cmd_drive_age_s")], 0.05);
  EXPECT_GT(last[column("scan_valid_fraction")], 0.5);
  EXPECT_FALSE(std::isnan(last[column("move_base_status")]));
}

TEST_F(TwoScenarios, GroupedDataSetsSplitEightyTwentyAndLoadBackFromArff) {
  std::map<FeatureSetKind, std::vector<LabelledRun>> runs;
  for (const auto& [name, by_kind] : live) {
    runs[FeatureSetKind::kPaper].push_back(by_kind[0]);
    runs[FeatureSetKind::kExtended].push_back(by_kind[1]);
  }
  const auto paths = write_reference_datasets(runs, root + "/datasets");
  ASSERT_EQ(paths.size(), 8u);
  for (const auto& [kind, set_runs] : runs) {
    std::size_t train = 0, test = 0;
    for (const LabelledRun& run : set_runs) {
      const auto split = diagnosis::split_run(run);
      train += split.train.size();
      test += split.test.size();
    }
    // Baseline: 120 Normal rows -> 96 / 24. Flatyre: 40 Normal -> 32 / 8, 80 faulty -> 64 / 16.
    EXPECT_EQ(train, 96u + 32u + 64u);
    EXPECT_EQ(test, 24u + 8u + 16u);
    const std::string stem = root + "/datasets/" + diagnosis::feature_set_name(kind);
    const ml::Dataset train_set = ml::read_arff(stem + "-train.arff");
    const ml::Dataset test_set = ml::read_arff(stem + "-test.arff");
    EXPECT_EQ(train_set.num_rows(), train);
    EXPECT_EQ(test_set.num_rows(), test);
    EXPECT_EQ(train_set.num_attributes(), diagnosis::feature_definitions(kind).size() + 1);
    EXPECT_EQ(train_set.class_attribute().values, diagnosis::dataset_class_labels());
    const auto flatyre = *train_set.class_attribute().index_of("AbNormalFlatyre");
    std::size_t faulty = 0;
    for (std::size_t r = 0; r < train_set.num_rows(); ++r) {
      faulty += static_cast<std::size_t>(train_set.class_of(r)) == flatyre ? 1 : 0;
    }
    EXPECT_EQ(faulty, 64u);
  }
}

// The seven reference scenarios, 6 s each with the fault at 3 s: each faulty run's rows carry its
// own case's label from the onset on, the baselines none. The obstacle lands behind the robot
// here, so it never acts and its rows stay Normal: labels follow what the fault did.
TEST(ReferenceDatasets, TheSevenScenariosGiveTheirOwnLabels) {
  DatasetRunOptions options;
  options.seed = 3;
  options.duration = 6.0;
  options.onset_time = 3.0;
  options.record_root = test_scratch::scratch_path("reference");
  fs::remove_all(options.record_root);
  const auto runs =
      build_reference_datasets(std::string(FAULTBENCH_SOURCE_DIR) + "/scenarios", options);
  ASSERT_EQ(runs.size(), 2u);
  const std::map<std::string, std::string> expected = {
      {"baseline_jackal", diagnosis::kNormal},
      {"weightedbaseline_jackal", diagnosis::kNormal},
      {"lidarIntercept_jackal", "AbNormalLidarIntercept"},
      {"imuIntercept_jackal", "AbNormalImuIntercept"},
      {"odomDrift_jackal", "AbNormalOdomDrift"},
      {"flatyre_jackal", "AbNormalFlatyre"},
      {"unseenObstacle_jackal", "AbNormalUnseenObstacle"}};
  for (const auto& [kind, set_runs] : runs) {
    ASSERT_EQ(set_runs.size(), reference_scenarios().size());
    for (std::size_t i = 0; i < set_runs.size(); ++i) {
      const LabelledRun& run = set_runs[i];
      EXPECT_EQ(run.scenario, reference_scenarios()[i]);
      EXPECT_EQ(run.seed, 3u);
      EXPECT_EQ(run.kind, kind);
      ASSERT_EQ(run.rows.size(), 60u) << run.scenario;
      const bool acts = run.scenario != "unseenObstacle_jackal";
      for (std::size_t r = 0; r < run.rows.size(); ++r) {
        const bool after = acts && run.rows[r].time_ns >= 3'000'000'000;
        EXPECT_EQ(run.labels[r], after ? expected.at(run.scenario) : diagnosis::kNormal)
            << run.scenario << " row " << r;
      }
      EXPECT_TRUE(fs::exists(options.record_root + "/" + run.scenario + "-seed3/run.json"));
    }
  }
  const auto paths = write_reference_datasets(runs, options.record_root + "/datasets");
  ASSERT_EQ(paths.size(), 8u);
  for (const std::string& path : paths) EXPECT_TRUE(fs::exists(path)) << path;
  EXPECT_EQ(ml::read_arff(paths[0]).num_rows() + ml::read_arff(paths[1]).num_rows(), 7u * 60u);
}

// An intermittent fault with a duration: the ground truth the runner gives live is the one its
// run.json records, and only the fault's on phases are labelled with it.
TEST(IntermittentFault, LabelsOnlyItsOnPhasesLiveAndRecorded) {
  DatasetRunOptions options;
  options.duration = 8.0;
  options.onset_time = 2.0;
  options.kinds = {FeatureSetKind::kExtended};
  ScenarioSpec spec = shipped("lidarIntercept_jackal", options);
  ASSERT_EQ(spec.world.faults.size(), 1u);
  spec.world.faults[0].intermittent_on = 1.0;
  spec.world.faults[0].intermittent_off = 0.5;
  spec.world.faults[0].duration = 4.0;
  const std::string dir = test_scratch::scratch_path("training_datasets_intermittent");
  fs::remove_all(dir);
  const LabelledRun live = labelled_live_run(spec, options, dir).at(0);
  const diagnosis::RunGroundTruth truth = diagnosis::read_ground_truth(dir);
  ASSERT_EQ(truth.faults.size(), 1u);
  EXPECT_EQ(truth.faults[0].onset_ns, 2'000'000'000);
  EXPECT_EQ(truth.faults[0].end_ns, 6'000'000'000);
  EXPECT_EQ(truth.faults[0].on_ns, base::kNsPerSecond);
  EXPECT_EQ(truth.faults[0].off_ns, 500'000'000);
  EXPECT_EQ(truth.faults[0].label, "AbNormalLidarIntercept");
  // On [2, 3) and [3.5, 4.5) and [5, 6): Normal elsewhere, after the end included.
  for (std::size_t r = 0; r < live.rows.size(); ++r) {
    const double t = base::seconds(live.rows[r].time_ns);
    const bool on = (t >= 2.0 - 1e-9 && t < 3.0 - 1e-9) || (t >= 3.5 - 1e-9 && t < 4.5 - 1e-9) ||
                    (t >= 5.0 - 1e-9 && t < 6.0 - 1e-9);
    EXPECT_EQ(live.labels[r], on ? "AbNormalLidarIntercept" : diagnosis::kNormal) << t;
  }
  // The scan stops in an on phase and resumes in an off phase.
  const auto defs = diagnosis::feature_definitions(FeatureSetKind::kExtended);
  std::size_t scan_age = 0;
  while (defs[scan_age].name != "scan_age_s") ++scan_age;
  auto age_at = [&](std::int64_t t_ms) {
    for (const auto& row : live.rows) {
      if (row.time_ns == t_ms * 1'000'000) return row.values[scan_age];
    }
    return std::nan("");
  };
  EXPECT_GE(age_at(2900), 0.8);
  EXPECT_LE(age_at(3400), 0.1);
  EXPECT_GE(age_at(4400), 0.8);
  expect_same_rows(live, diagnosis::labelled_recorded_run(dir, FeatureSetKind::kExtended));
}

// Weka itself reads the files, when it is installed (Debian's `weka` package).
TEST_F(TwoScenarios, WekaReadsTheArffFiles) {
  const std::string jar = "/usr/share/java/weka.jar";
  if (!fs::exists(jar) || std::system("java -version > /dev/null 2>&1") != 0) {
    GTEST_SKIP() << "Weka or Java is not installed";
  }
  std::map<FeatureSetKind, std::vector<LabelledRun>> runs;
  runs[FeatureSetKind::kExtended] = {live.at("flatyre_jackal")[1], live.at("baseline_jackal")[1]};
  const auto paths = write_reference_datasets(runs, root + "/weka");
  // Weka exits 0 even on a file it cannot parse: its summary must give the row count.
  for (const std::string& arff : {paths[0], paths[1]}) {
    const std::string summary = arff + ".summary";
    const std::string command =
        "java -cp " + jar + " weka.core.Instances " + arff + " > " + summary + " 2>&1";
    ASSERT_EQ(std::system(command.c_str()), 0) << command;
    std::ifstream in(summary);
    const std::string text((std::istreambuf_iterator<char>(in)), {});
    const std::size_t rows = ml::read_arff(arff).num_rows();
    EXPECT_NE(text.find("Num Instances:  " + std::to_string(rows) + "\n"), std::string::npos)
        << text;
    const std::size_t columns =
        diagnosis::feature_definitions(FeatureSetKind::kExtended).size() + 1;
    EXPECT_NE(text.find("Num Attributes: " + std::to_string(columns) + "\n"), std::string::npos)
        << text;
  }
}

}  // namespace faultbench::scenarios
