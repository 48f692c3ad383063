#pragma once
// The reference campaign's data sets: each shipped scenario run with feature extractors
// observing it live, its rows labelled by the run's own ground truth (diagnosis/dataset.h).
// This is what the training campaign calls.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "diagnosis/dataset.h"
#include "scenarios/runner.h"
#include "scenarios/scenario_spec.h"

namespace faultbench::scenarios::internal {

// The seven scenarios of the reference campaign (scenarios/<name>.yaml).
const std::vector<std::string>& reference_scenarios();

struct DatasetRunOptions {
  std::uint64_t seed = 1;
  std::optional<double> duration;    // s; replaces the mission's duration
  std::optional<double> onset_time;  // s; replaces every fault's onset (lap or time)
  std::vector<diagnosis::FeatureSetKind> kinds{diagnosis::FeatureSetKind::kPaper,
                                               diagnosis::FeatureSetKind::kExtended};
  diagnosis::FeatureParams params;
  // When set, each run's telemetry and run.json go to record_root/<scenario>-seed<seed>.
  std::string record_root;
};

// The spec with the options' seed, duration and onset applied.
ScenarioSpec with_options(ScenarioSpec spec, const DatasetRunOptions& options);

// The ground truth of a finished run: onsets and ends from the summary, the intermittent
// pattern from the spec (the same values run.json records).
diagnosis::RunGroundTruth ground_truth_of(const ScenarioSpec& spec, const RunSummary& summary);

// Runs the spec as it is (with_options already applied) and returns one labelled run per
// options.kinds, in that order. output_dir as RunOptions::output_dir.
std::vector<diagnosis::LabelledRun> labelled_live_run(const ScenarioSpec& spec,
                                                      const DatasetRunOptions& options,
                                                      const std::string& output_dir = "");

// Every reference scenario of scenario_dir, run once with the options: the labelled runs of
// each feature set, in reference_scenarios() order.
std::map<diagnosis::FeatureSetKind, std::vector<diagnosis::LabelledRun>> build_reference_datasets(
    const std::string& scenario_dir, const DatasetRunOptions& options);

// Groups each feature set's runs into training and test rows and writes
// DIR/<set>-train.arff, <set>-test.arff, <set>-train.csv, <set>-test.csv. Returns the paths.
std::vector<std::string> write_reference_datasets(
    const std::map<diagnosis::FeatureSetKind, std::vector<diagnosis::LabelledRun>>& runs,
    const std::string& directory);

}  // namespace faultbench::scenarios::internal
