#include "scenarios/campaign_training.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include "ml/classifier.h"
#include "scenarios/internal/training_datasets.h"

namespace faultbench::scenarios {

using internal::DatasetRunOptions;
using internal::labelled_live_run;

namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

void run_in_parallel(std::size_t count, int jobs, const std::function<void(std::size_t)>& work,
                     const RunsProgress& progress) {
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::mutex mutex;
  std::size_t done = 0;
  std::exception_ptr error;
  auto worker = [&] {
    for (;;) {
      const std::size_t i = next.fetch_add(1);
      if (i >= count || failed) return;
      try {
        work(i);
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex);
        if (!error) error = std::current_exception();
        failed = true;
        return;
      }
      std::lock_guard<std::mutex> lock(mutex);
      ++done;
      if (progress) progress(done, count);
    }
  };
  const std::size_t threads = std::min<std::size_t>(static_cast<std::size_t>(std::max(jobs, 1)),
                                                    std::max<std::size_t>(count, 1));
  std::vector<std::thread> pool;
  for (std::size_t t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

TrainingOutcome train_campaign(const CampaignSpec& campaign, const std::string& datasets_dir,
                               int jobs, const TrainingProgress& progress) {
  TrainingOutcome out;
  const std::vector<CampaignRun> runs = campaign_runs(campaign, campaign.training);
  out.runs = runs.size();
  std::vector<std::vector<diagnosis::LabelledRun>> labelled(runs.size());
  DatasetRunOptions options;
  options.kinds = campaign.feature_sets;
  options.params = campaign.feature_params;
  auto start = std::chrono::steady_clock::now();
  if (progress.runs) progress.runs(0, runs.size());
  run_in_parallel(
      runs.size(), jobs > 0 ? jobs : campaign.jobs,
      [&](std::size_t i) {
        labelled[i] = labelled_live_run(campaign_run_spec(campaign, runs[i]), options);
      },
      progress.runs);
  out.simulate_seconds = seconds_since(start);

  std::map<diagnosis::FeatureSetKind, std::vector<diagnosis::LabelledRun>> by_set;
  for (auto& run : labelled)
    for (std::size_t k = 0; k < run.size(); ++k)
      by_set[campaign.feature_sets[k]].push_back(std::move(run[k]));
  labelled.clear();
  std::filesystem::create_directories(datasets_dir);
  for (auto& [kind, set_runs] : by_set) {
    diagnosis::TrainTestData data = diagnosis::group_runs(set_runs);
    const auto written =
        diagnosis::write_train_test(data, datasets_dir, diagnosis::feature_set_name(kind));
    out.dataset_files.insert(out.dataset_files.end(), written.begin(), written.end());
    out.datasets.emplace(kind, std::move(data));
  }

  // Each (set, algorithm) trains independently: the same threads, results at fixed places.
  struct Job {
    diagnosis::FeatureSetKind kind;
    std::string algorithm;
  };
  std::vector<Job> trainings;
  for (diagnosis::FeatureSetKind kind : campaign.feature_sets)
    for (const std::string& a : campaign.algorithms) trainings.push_back({kind, a});
  std::vector<std::unique_ptr<ml::Classifier>> models(trainings.size());
  std::vector<double> seconds(trainings.size());
  start = std::chrono::steady_clock::now();
  if (progress.models) progress.models(0, trainings.size(), "");
  std::mutex progress_mutex;
  std::size_t trained = 0;
  run_in_parallel(trainings.size(), jobs > 0 ? jobs : campaign.jobs, [&](std::size_t i) {
    const auto t0 = std::chrono::steady_clock::now();
    models[i] = ml::make_classifier(trainings[i].algorithm);
    const ml::Dataset& train = out.datasets.at(trainings[i].kind).train;
    const auto stride = campaign.training.row_stride.find(trainings[i].algorithm);
    if (stride == campaign.training.row_stride.end() || stride->second == 1) {
      models[i]->train(train);
    } else {
      ml::Dataset thinned = train.empty_copy();
      for (std::size_t r = 0; r < train.num_rows(); r += static_cast<std::size_t>(stride->second))
        thinned.add_row(train.rows[r], train.weights[r]);
      models[i]->train(thinned);
    }
    seconds[i] = seconds_since(t0);
    if (progress.models) {
      const std::lock_guard<std::mutex> lock(progress_mutex);
      progress.models(++trained, trainings.size(),
                      std::string(diagnosis::feature_set_name(trainings[i].kind)) + "/" +
                          trainings[i].algorithm);
    }
  });
  out.train_seconds = seconds_since(start);

  out.bundle.feature_set = campaign.online_feature_set;
  out.bundle.feature_params = campaign.feature_params;
  out.bundle.fingerprint =
      diagnosis::feature_fingerprint(campaign.online_feature_set, campaign.feature_params);
  out.bundle.class_names = diagnosis::dataset_class_labels();
  out.bundle.chosen_algorithm = campaign.online_algorithm;
  for (std::size_t i = 0; i < trainings.size(); ++i) {
    const diagnosis::TrainTestData& data = out.datasets.at(trainings[i].kind);
    ml::Evaluation e(data.train);
    e.set_priors(data.train);
    e.add_predictions(*models[i], data.test);
    out.table2.push_back({trainings[i].kind, trainings[i].algorithm, std::move(e), seconds[i]});
    if (trainings[i].kind == campaign.online_feature_set)
      out.bundle.classifiers[trainings[i].algorithm] = std::move(models[i]);
  }
  return out;
}

std::string table2_text(const std::vector<Table2Row>& rows) {
  std::string out;
  std::optional<diagnosis::FeatureSetKind> current;
  char line[256];
  for (const Table2Row& r : rows) {
    if (!current || *current != r.feature_set) {
      current = r.feature_set;
      std::snprintf(line, sizeof line, "\nTable 2, %s features (test rows: %.0f)\n",
                    diagnosis::feature_set_name(r.feature_set), r.evaluation.total_weight());
      out += line;
      std::snprintf(line, sizeof line, "%-9s %9s %7s %7s %7s %8s %8s %9s\n", "algorithm",
                    "correct%", "kappa", "MAE", "RMSE", "RAE%", "RRSE%", "train_s");
      out += line;
    }
    const ml::Evaluation& e = r.evaluation;
    std::snprintf(line, sizeof line, "%-9s %9.2f %7.3f %7.4f %7.4f %8.2f %8.2f %9.2f\n",
                  r.algorithm.c_str(), e.correct_pct(), e.kappa(), e.mean_absolute_error(),
                  e.root_mean_squared_error(), e.relative_absolute_error_pct(),
                  e.root_relative_squared_error_pct(), r.train_seconds);
    out += line;
  }
  return out;
}

}  // namespace faultbench::scenarios
