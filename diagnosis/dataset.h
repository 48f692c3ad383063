#pragma once
// Data sets as the reference experiment made them (its Experiment Two): feature rows at the
// tick, labelled Normal before a fault's onset and AbNormal<Case> while it acts (from the
// ground truth, never guessed), split 80 % / 20 % per run into training and test rows, and
// the rows of several runs grouped into one training and one test file (ARFF and CSV).
//
// One code path after the message source: a RunDatasetBuilder takes messages from the live
// runner's observer or from replay_recorded_run alike.

#include <cstdint>
#include <string>
#include <vector>

#include "diagnosis/features.h"
#include "diagnosis/telemetry_run.h"
#include "ml/dataset.h"

namespace faultbench::diagnosis {

// The class values of every data set, in this order: Normal and the five fault cases.
const std::vector<std::string>& dataset_class_labels();

// One run's rows and their labels.
struct LabelledRun {
  std::string scenario;
  std::uint64_t seed = 0;
  FeatureSetKind kind = FeatureSetKind::kPaper;
  std::string fingerprint;
  std::vector<FeatureRow> rows;     // in tick order
  std::vector<std::string> labels;  // one per row
};

// Collects a run's feature rows; labels them once the run (and so its ground truth) is over.
class RunDatasetBuilder {
 public:
  explicit RunDatasetBuilder(FeatureSetKind kind, FeatureParams params = {});
  // Not movable: the extractor's row callback points at this builder.
  RunDatasetBuilder(const RunDatasetBuilder&) = delete;
  RunDatasetBuilder& operator=(const RunDatasetBuilder&) = delete;
  void on_message(const robots::TopicMessage& msg);
  // Closes the ticks up to truth.duration_ns and labels each row with label_at(its tick).
  // Throws base::InputError when a fault's label is not a class of dataset_class_labels().
  LabelledRun finish(const RunGroundTruth& truth);

 private:
  FeatureExtractor extractor_;
  std::vector<FeatureRow> rows_;
};

// A recorded run directory (CSVs and run.json) as labelled rows.
LabelledRun labelled_recorded_run(const std::string& run_directory, FeatureSetKind kind,
                                  FeatureParams params = {});

// Which rows of a run train and which test. Each maximal block of rows with one label is cut
// in two: its first round(0.8 n) rows train, the rest test. Contiguous, not random: rows 100 ms
// apart share held values and sliding windows, so a random split would put near-copies of each
// test row in training; this way only the rows next to one cut per block are neighbours.
struct RunSplit {
  std::vector<std::size_t> train, test;  // row indexes, increasing
};
RunSplit split_run(const LabelledRun& run, double train_fraction = 0.8);

// An ml::Dataset of the set's features (numeric, NaN and +-inf missing) and a nominal class
// `class` with dataset_class_labels(); relation "faultbench-<fingerprint>".
ml::Dataset empty_feature_dataset(FeatureSetKind kind, const std::string& fingerprint);

// The training and test rows of several runs of one feature set, each run split by split_run.
// Throws base::InputError when the runs mix feature sets or fingerprints.
struct TrainTestData {
  ml::Dataset train, test;
};
TrainTestData group_runs(const std::vector<LabelledRun>& runs, double train_fraction = 0.8);

// Writes a data set as CSV with a header line (Weka's CSVLoader and ml::read_csv read it),
// missing values as '?'. Throws base::InputError when the file cannot be written.
void write_dataset_csv(const ml::Dataset& data, const std::string& path);

// Writes DIR/<stem>-train.arff, -test.arff, -train.csv and -test.csv; creates DIR. Returns the
// paths written, in that order.
std::vector<std::string> write_train_test(const TrainTestData& data, const std::string& directory,
                                          const std::string& stem);

}  // namespace faultbench::diagnosis
