#pragma once
// The training half of a campaign: the training runs simulated in parallel, labelled into the
// paper and extended data sets, each algorithm trained on each set and scored on its test rows
// (Table 2), and the online set's classifiers gathered into a model bundle.

#include <cstddef>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "diagnosis/dataset.h"
#include "diagnosis/model_bundle.h"
#include "ml/evaluation.h"
#include "scenarios/campaign.h"

namespace faultbench::scenarios {

// progress(runs done, runs in all): called from the worker threads, one call at a time.
using RunsProgress = std::function<void(std::size_t, std::size_t)>;

// What training reports as it goes: its runs simulated, then its models trained (done of total,
// and the one finished last, "extended/j48"). Each stage is first reported with 0 done, as it
// starts. Called from the worker threads, one call at a time.
struct TrainingProgress {
  RunsProgress runs;
  std::function<void(std::size_t done, std::size_t total, const std::string& model)> models;
};

// Runs work(0) ... work(count - 1) on `jobs` threads; each index's result lands at that index,
// so the output does not depend on which thread ran what, or when. The first exception thrown
// by a work item is rethrown after every thread has stopped.
void run_in_parallel(std::size_t count, int jobs, const std::function<void(std::size_t)>& work,
                     const RunsProgress& progress = {});

// One row of Table 2: an algorithm trained on a set's training rows, scored on its test rows.
struct Table2Row {
  diagnosis::FeatureSetKind feature_set = diagnosis::FeatureSetKind::kPaper;
  std::string algorithm;
  ml::Evaluation evaluation;
  double train_seconds = 0.0;  // wall
};

struct TrainingOutcome {
  std::map<diagnosis::FeatureSetKind, diagnosis::TrainTestData> datasets;
  std::vector<std::string> dataset_files;  // written under the datasets directory
  std::vector<Table2Row> table2;           // feature set major, algorithm in campaign order
  // The online feature set's classifiers, class names and parameters (no ontology files yet).
  diagnosis::ModelBundle bundle;
  std::size_t runs = 0;
  double simulate_seconds = 0.0, train_seconds = 0.0;  // wall
};

// Simulates the campaign's training runs on campaign.jobs threads (jobs > 0 overrides it), builds
// both data sets, writes them into datasets_dir (ARFF and CSV, train and test), and trains every
// algorithm on every set.
TrainingOutcome train_campaign(const CampaignSpec& campaign, const std::string& datasets_dir,
                               int jobs = 0, const TrainingProgress& progress = {});

// Table 2 as text: per feature set, each algorithm's correct %, Kappa, MAE, RMSE, RAE, RRSE on
// the test rows, and its training time.
std::string table2_text(const std::vector<Table2Row>& rows);

}  // namespace faultbench::scenarios
