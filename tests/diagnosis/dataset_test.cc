#include "diagnosis/dataset.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "base/error.h"
#include "base/sim_time.h"
#include "diagnosis/diagnosis_event.h"
#include "ml/arff.h"
#include "ml/csv.h"
#include "robots/telemetry_csv.h"
#include "robots/topics.h"
#include "tests/scratch.h"

namespace faultbench::diagnosis {

namespace {

namespace fs = std::filesystem;
constexpr std::int64_t kS = base::kNsPerSecond;

// A run of n rows, one every 100 ms, whose labels follow the ground truth.
LabelledRun run_of(const RunGroundTruth& truth, std::size_t n) {
  LabelledRun run;
  run.scenario = truth.scenario;
  run.fingerprint = feature_fingerprint(FeatureSetKind::kPaper, {});
  const std::size_t width = feature_definitions(FeatureSetKind::kPaper).size();
  for (std::size_t i = 0; i < n; ++i) {
    FeatureRow row{static_cast<std::int64_t>(i) * kS / 10, std::vector<double>(width, 0.5 * i)};
    row.values[1] = i % 3 == 0 ? std::nan("") : -1.25;
    row.values[2] = i % 7 == 0 ? INFINITY : 3.0;
    run.labels.push_back(label_at(truth, row.time_ns));
    run.rows.push_back(row);
  }
  return run;
}

RunGroundTruth fault_at(std::int64_t onset_ns, const std::string& label = "AbNormalFlatyre") {
  RunGroundTruth t;
  t.scenario = "test";
  t.duration_ns = 10 * kS;
  GroundTruthFault f;
  f.label = label;
  f.onset_ns = onset_ns;
  t.faults.push_back(f);
  return t;
}

std::string fresh_dir(const std::string& name) {
  const std::string dir = test_scratch::scratch_path("dataset_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

}  // namespace

TEST(DatasetLabels, NormalBeforeOnsetAndTheFaultsLabelFromItsOnset) {
  const RunGroundTruth truth = fault_at(3 * kS);
  EXPECT_EQ(label_at(truth, 3 * kS - 1), kNormal);
  EXPECT_EQ(label_at(truth, 3 * kS), "AbNormalFlatyre");
  RunGroundTruth never = truth;
  never.faults[0].onset_ns.reset();  // the run ended before the fault
  EXPECT_EQ(label_at(never, 9 * kS), kNormal);
}

TEST(DatasetLabels, AFaultThatEndsAndAnIntermittentFaultLabelOnlyTheirActiveIntervals) {
  RunGroundTruth truth = fault_at(2 * kS, "AbNormalLidarIntercept");
  truth.faults[0].end_ns = 8 * kS;
  truth.faults[0].on_ns = 1 * kS;
  truth.faults[0].off_ns = 2 * kS;
  const std::vector<std::pair<double, std::string>> expected = {{1.9, kNormal},
                                                                {2.0, "AbNormalLidarIntercept"},
                                                                {2.9, "AbNormalLidarIntercept"},
                                                                {3.0, kNormal},
                                                                {4.9, kNormal},
                                                                {5.0, "AbNormalLidarIntercept"},
                                                                {6.0, kNormal},
                                                                {8.0, kNormal},
                                                                {8.5, kNormal}};
  for (const auto& [t, label] : expected) {
    EXPECT_EQ(label_at(truth, std::llround(t * kS)), label) << t;
  }
}

TEST(DatasetSplit, EachLabelBlockIsCutEightyTwentyInTimeOrder) {
  const LabelledRun run = run_of(fault_at(3 * kS), 101);  // 30 Normal rows, 71 faulty
  const RunSplit split = split_run(run);
  ASSERT_EQ(split.train.size() + split.test.size(), 101u);
  // Normal: rows 0-23 train, 24-29 test; fault: rows 30-86 (57 = round(56.8)) train, 87-100 test.
  std::vector<std::size_t> train, test;
  for (std::size_t i = 0; i < 24; ++i) train.push_back(i);
  for (std::size_t i = 24; i < 30; ++i) test.push_back(i);
  for (std::size_t i = 30; i < 87; ++i) train.push_back(i);
  for (std::size_t i = 87; i < 101; ++i) test.push_back(i);
  EXPECT_EQ(split.train, train);
  EXPECT_EQ(split.test, test);
  EXPECT_THROW(split_run(run, 1.5), base::InputError);
}

TEST(DatasetFiles, GroupedRunsWriteArffAndCsvThatReadBackRowForRow) {
  const std::vector<LabelledRun> runs = {run_of(fault_at(3 * kS), 50),    // 30 Normal, 20 faulty
                                         run_of(fault_at(20 * kS), 40)};  // all Normal
  const TrainTestData data = group_runs(runs);
  EXPECT_EQ(data.train.num_rows(), 24u + 16u + 32u);
  EXPECT_EQ(data.test.num_rows(), 6u + 4u + 8u);
  EXPECT_EQ(data.train.class_attribute().values, dataset_class_labels());
  EXPECT_EQ(data.train.relation, "faultbench-" + runs[0].fingerprint);

  const std::string dir = fresh_dir("files");
  const auto paths = write_train_test(data, dir, "paper");
  ASSERT_EQ(paths.size(), 4u);
  EXPECT_EQ(paths[0], dir + "/paper-train.arff");
  const std::vector<const ml::Dataset*> expected = {&data.train, &data.test, &data.train,
                                                    &data.test};
  for (std::size_t p = 0; p < paths.size(); ++p) {
    const ml::Dataset& want = *expected[p];
    const ml::Dataset got = ml::conform_to(want, ml::read_dataset(paths[p]), paths[p]);
    ASSERT_EQ(got.num_rows(), want.num_rows()) << paths[p];
    for (std::size_t r = 0; r < want.num_rows(); ++r) {
      for (std::size_t a = 0; a < want.num_attributes(); ++a) {
        const double x = want.rows[r][a], y = got.rows[r][a];
        ASSERT_TRUE((std::isnan(x) && std::isnan(y)) || x == y)
            << paths[p] << " row " << r << " attribute " << a << ": " << x << " vs " << y;
      }
    }
  }
  // Infinite feature values are missing in the files: Weka reads no "inf".
  EXPECT_TRUE(std::isnan(data.train.rows[0][2]));
  std::ifstream arff(paths[0]);
  const std::string text((std::istreambuf_iterator<char>(arff)), {});
  EXPECT_NE(text.find("@attribute class {Normal,AbNormalLidarIntercept,AbNormalImuIntercept,"
                      "AbNormalOdomDrift,AbNormalFlatyre,AbNormalUnseenObstacle}"),
            std::string::npos);
  EXPECT_EQ(text.find("inf"), std::string::npos);
}

TEST(DatasetFiles, RunsOfDifferentFeatureSetsDoNotMix) {
  LabelledRun a = run_of(fault_at(3 * kS), 10);
  LabelledRun b = a;
  b.fingerprint = feature_fingerprint(FeatureSetKind::kExtended, {});
  EXPECT_THROW(group_runs({a, b}), base::InputError);
  EXPECT_THROW(group_runs({}), base::InputError);
}

TEST(RunDatasetBuilder, RefusesAFaultLabelThatIsNoClass) {
  RunDatasetBuilder builder(FeatureSetKind::kPaper);
  EXPECT_THROW(builder.finish(fault_at(kS, "AbNormalGremlins")), base::InputError);
}

// A row takes one class: rows under two faults at once are refused, naming the run and the
// row's time; two faults one after the other label their rows as before.
TEST(RunDatasetBuilder, RefusesARunWithRowsUnderTwoFaultsAtOnceNamingIt) {
  const auto rows_of = [](const RunGroundTruth& truth) {
    RunDatasetBuilder builder(FeatureSetKind::kPaper);
    builder.on_message({robots::topics::kCmdDrive, 0, robots::Drive{}});
    return builder.finish(truth);
  };
  RunGroundTruth truth = fault_at(3 * kS, "AbNormalFlatyre");
  truth.scenario = "drift_during_deflation_jackal";
  truth.seed = 4;
  GroundTruthFault drift;
  drift.label = "AbNormalOdomDrift";
  drift.onset_ns = 6 * kS;
  truth.faults.push_back(drift);
  try {
    rows_of(truth);
    FAIL() << "rows under two faults were labelled";
  } catch (const base::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("run drift_during_deflation_jackal (seed 4): its data "
                                         "row at 6.00 s lies under two faults at once "
                                         "(AbNormalFlatyre and AbNormalOdomDrift)"),
              std::string::npos)
        << e.what();
  }
  truth.faults[0].end_ns = 6 * kS;  // the tyre is mended as the drift begins: one at a time
  const LabelledRun run = rows_of(truth);
  ASSERT_EQ(run.labels.size(), 101u);  // 0 ... 10 s
  EXPECT_EQ(run.labels[59], "AbNormalFlatyre");
  EXPECT_EQ(run.labels[60], "AbNormalOdomDrift");
}

TEST(RecordedRun, GroundTruthIsReadFromRunJsonAndBadKeysAreNamed) {
  const std::string dir = fresh_dir("run_json");
  std::ofstream(dir + "/run.json") << R"({"scenario": {"name": "x"}, "seed": 3,
    "duration_s": 12.5, "faults": [
      {"type": "lidar_loss", "label": "AbNormalLidarIntercept", "onset_ns": 4000000000,
       "end_s": 9.0, "intermittent": {"on_s": 1.0, "off_s": 0.5}},
      {"type": "imu_loss", "label": "AbNormalImuIntercept", "onset_ns": null}]})";
  const RunGroundTruth t = read_ground_truth(dir);
  EXPECT_EQ(t.scenario, "x");
  EXPECT_EQ(t.seed, 3u);
  EXPECT_EQ(t.duration_ns, 12'500'000'000);
  ASSERT_EQ(t.faults.size(), 2u);
  EXPECT_EQ(t.faults[0].onset_ns, 4 * kS);
  EXPECT_EQ(t.faults[0].end_ns, 9 * kS);
  EXPECT_EQ(t.faults[0].on_ns, kS);
  EXPECT_EQ(t.faults[0].off_ns, kS / 2);
  EXPECT_FALSE(t.faults[1].onset_ns);

  std::ofstream(dir + "/run.json") << R"({"scenario": {"name": "x"}, "seed": 3,
    "duration_s": 12.5, "faults": [{"type": "lidar_loss", "onset_ns": 1}]})";
  try {
    read_ground_truth(dir);
    FAIL() << "a fault without a label was accepted";
  } catch (const base::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("run.json: missing key faults[0].label"),
              std::string::npos)
        << e.what();
  }
  std::ofstream(dir + "/run.json") << R"({"scenario": {"name": "x"}, "seed": "three",
    "duration_s": 12.5, "faults": []})";
  EXPECT_THROW(read_ground_truth(dir), base::InputError);
}

TEST(RecordedRun, ARecordedDirectoryGivesTheRowsOfTheSameMessagesFedLive) {
  const std::string dir = fresh_dir("recorded");
  robots::TelemetryRecorder recorder(dir);
  RunDatasetBuilder live(FeatureSetKind::kExtended);
  for (int i = 0; i <= 100; ++i) {
    robots::Drive d;
    d.drivers = {0.1f * i, 0.2f * i};
    robots::Imu imu;
    imu.angular_velocity.z = i % 2 ? 0.5 : std::nan("");
    const std::vector<robots::TopicMessage> messages = {
        {robots::topics::kCmdDrive, i * kS / 50, d},
        {robots::topics::kImu, i * kS / 50 + 3, imu},
        {robots::topics::kGroundTruth, i * kS / 50, robots::Odometry{}}};
    for (const auto& m : messages) {
      recorder.record(m);
      live.on_message(m);
    }
  }
  recorder.close();
  std::ofstream(dir + "/run.json") << R"({"scenario": {"name": "hand"}, "seed": 1,
    "duration_s": 2.5, "faults": [{"type": "imu_loss", "label": "AbNormalImuIntercept",
    "onset_ns": 1050000000}]})";
  const LabelledRun from_files = labelled_recorded_run(dir, FeatureSetKind::kExtended);
  const LabelledRun from_live = live.finish(read_ground_truth(dir));
  ASSERT_EQ(from_files.rows.size(), 26u);  // ticks 0 ... 2.5 s
  ASSERT_EQ(from_live.rows.size(), from_files.rows.size());
  EXPECT_EQ(from_files.labels, from_live.labels);
  EXPECT_EQ(from_files.labels[10], kNormal);
  EXPECT_EQ(from_files.labels[11], "AbNormalImuIntercept");  // first tick at or after 1.05 s
  for (std::size_t r = 0; r < from_live.rows.size(); ++r) {
    EXPECT_EQ(from_files.rows[r].time_ns, from_live.rows[r].time_ns);
    for (std::size_t a = 0; a < from_live.rows[r].values.size(); ++a) {
      const double x = from_live.rows[r].values[a], y = from_files.rows[r].values[a];
      EXPECT_TRUE((std::isnan(x) && std::isnan(y)) || x == y) << r << " " << a;
    }
  }
}

}  // namespace faultbench::diagnosis
