#include "diagnosis/dataset.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "base/error.h"
#include "base/number_text.h"
#include "base/sim_time.h"
#include "diagnosis/diagnosis_event.h"
#include "ml/arff.h"

namespace faultbench::diagnosis {

namespace {

// The CSV cell of a value: shortest round-trip text, '?' when missing.
void append_cell(std::string& out, double v) {
  if (!std::isfinite(v)) {
    out += '?';
    return;
  }
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

// A row has one class: under two faults at once either label would teach a learner one fault's
// signature mixed with the other's, so such a run does not make data (docs/diagnosis.md).
void refuse_two_faults_at_once(const RunGroundTruth& truth, std::int64_t t_ns) {
  std::vector<std::string> active;
  for (const GroundTruthFault& f : truth.faults)
    if (f.active(t_ns)) active.push_back(f.label);
  if (active.size() < 2) return;
  throw base::InputError(
      std::string("run ") + truth.scenario + " (seed " + std::to_string(truth.seed) +
      "): its data row at " + base::fixed(base::seconds(t_ns), 2) + " s lies under two faults " +
      "at once (" + active[0] + " and " + active[1] + "), and a row takes one class; run such " +
      "a scenario in evaluation only (docs/diagnosis.md#several-faults-in-one-run)");
}

}  // namespace

const std::vector<std::string>& dataset_class_labels() {
  static const std::vector<std::string> kLabels = {
      kNormal,           "AbNormalLidarIntercept", "AbNormalImuIntercept", "AbNormalOdomDrift",
      "AbNormalFlatyre", "AbNormalUnseenObstacle"};
  return kLabels;
}

RunDatasetBuilder::RunDatasetBuilder(FeatureSetKind kind, FeatureParams params)
    : extractor_(kind, params, [this](const FeatureRow& row) { rows_.push_back(row); }) {}

void RunDatasetBuilder::on_message(const robots::TopicMessage& msg) { extractor_.on_message(msg); }

LabelledRun RunDatasetBuilder::finish(const RunGroundTruth& truth) {
  for (const GroundTruthFault& f : truth.faults) {
    const auto& labels = dataset_class_labels();
    if (std::find(labels.begin(), labels.end(), f.label) == labels.end()) {
      throw base::InputError("run " + truth.scenario + ": fault label '" + f.label +
                             "' is not a class of the data sets");
    }
  }
  extractor_.advance_to(truth.duration_ns);
  LabelledRun out;
  out.scenario = truth.scenario;
  out.seed = truth.seed;
  out.kind = extractor_.kind();
  out.fingerprint = extractor_.fingerprint();
  out.rows = std::move(rows_);
  rows_.clear();
  out.labels.reserve(out.rows.size());
  for (const FeatureRow& row : out.rows) {
    refuse_two_faults_at_once(truth, row.time_ns);
    out.labels.push_back(label_at(truth, row.time_ns));
  }
  return out;
}

LabelledRun labelled_recorded_run(const std::string& run_directory, FeatureSetKind kind,
                                  FeatureParams params) {
  const RunGroundTruth truth = read_ground_truth(run_directory);
  RunDatasetBuilder builder(kind, params);
  replay_recorded_run(run_directory, feature_topics(kind),
                      [&](const robots::TopicMessage& m) { builder.on_message(m); });
  return builder.finish(truth);
}

RunSplit split_run(const LabelledRun& run, double train_fraction) {
  if (!(train_fraction >= 0.0 && train_fraction <= 1.0)) {
    throw base::InputError("the training fraction must lie in [0, 1]");
  }
  RunSplit out;
  std::size_t begin = 0;
  while (begin < run.labels.size()) {
    std::size_t end = begin;
    while (end < run.labels.size() && run.labels[end] == run.labels[begin]) ++end;
    const auto n = static_cast<double>(end - begin);
    const std::size_t cut = begin + static_cast<std::size_t>(std::llround(train_fraction * n));
    for (std::size_t i = begin; i < end; ++i) (i < cut ? out.train : out.test).push_back(i);
    begin = end;
  }
  return out;
}

ml::Dataset empty_feature_dataset(FeatureSetKind kind, const std::string& fingerprint) {
  ml::Dataset data;
  data.relation = "faultbench-" + fingerprint;
  for (const FeatureDefinition& d : feature_definitions(kind)) {
    data.attributes.push_back({d.name, ml::AttributeType::kNumeric, {}, {}});
  }
  data.attributes.push_back({"class", ml::AttributeType::kNominal, dataset_class_labels(), {}});
  data.class_index = data.attributes.size() - 1;
  return data;
}

TrainTestData group_runs(const std::vector<LabelledRun>& runs, double train_fraction) {
  if (runs.empty()) throw base::InputError("no runs to make data sets of");
  TrainTestData out{empty_feature_dataset(runs.front().kind, runs.front().fingerprint), {}};
  out.test = out.train.empty_copy();
  const auto& labels = dataset_class_labels();
  for (const LabelledRun& run : runs) {
    if (run.fingerprint != runs.front().fingerprint) {
      throw base::InputError("run " + run.scenario + " has features " + run.fingerprint +
                             ", the others " + runs.front().fingerprint);
    }
    const RunSplit split = split_run(run, train_fraction);
    auto add = [&](ml::Dataset& data, std::size_t i) {
      std::vector<double> row = run.rows[i].values;
      for (double& v : row) {
        if (!std::isfinite(v)) v = ml::kMissing;
      }
      const auto label = std::find(labels.begin(), labels.end(), run.labels[i]);
      if (label == labels.end()) {
        throw base::InputError("run " + run.scenario + ": label '" + run.labels[i] +
                               "' is not a class of the data sets");
      }
      row.push_back(static_cast<double>(label - labels.begin()));
      data.add_row(std::move(row));
    };
    for (std::size_t i : split.train) add(out.train, i);
    for (std::size_t i : split.test) add(out.test, i);
  }
  return out;
}

void write_dataset_csv(const ml::Dataset& data, const std::string& path) {
  std::string text;
  for (std::size_t a = 0; a < data.attributes.size(); ++a) {
    text += (a ? "," : "");
    text += data.attributes[a].name;
  }
  text += '\n';
  for (const auto& row : data.rows) {
    for (std::size_t a = 0; a < row.size(); ++a) {
      if (a) text += ',';
      const ml::Attribute& att = data.attributes[a];
      if (att.is_nominal() && !ml::is_missing(row[a])) {
        text += att.values[static_cast<std::size_t>(row[a])];
      } else {
        append_cell(text, row[a]);
      }
    }
    text += '\n';
  }
  std::ofstream out(path, std::ios::binary);
  if (!out) throw base::InputError(path + ": cannot write the CSV file");
  out << text;
  if (!out) throw base::InputError(path + ": writing the CSV file failed");
}

std::vector<std::string> write_train_test(const TrainTestData& data, const std::string& directory,
                                          const std::string& stem) {
  std::error_code ec;
  std::filesystem::create_directories(directory, ec);
  if (ec) throw base::InputError(directory + ": cannot create: " + ec.message());
  const std::string base = directory + "/" + stem;
  std::vector<std::string> paths = {base + "-train.arff", base + "-test.arff", base + "-train.csv",
                                    base + "-test.csv"};
  ml::write_arff(data.train, paths[0]);
  ml::write_arff(data.test, paths[1]);
  write_dataset_csv(data.train, paths[2]);
  write_dataset_csv(data.test, paths[3]);
  return paths;
}

}  // namespace faultbench::diagnosis
