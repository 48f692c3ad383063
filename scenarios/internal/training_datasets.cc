#include "scenarios/internal/training_datasets.h"

#include <cmath>
#include <memory>

#include "base/sim_time.h"
#include "scenarios/scenario_loader.h"

namespace faultbench::scenarios::internal {

namespace {}  // namespace

const std::vector<std::string>& reference_scenarios() {
  static const std::vector<std::string> kNames = {
      "baseline_jackal",  "weightedbaseline_jackal", "lidarIntercept_jackal", "imuIntercept_jackal",
      "odomDrift_jackal", "flatyre_jackal",          "unseenObstacle_jackal"};
  return kNames;
}

ScenarioSpec with_options(ScenarioSpec spec, const DatasetRunOptions& options) {
  spec.world.seed = options.seed;
  if (options.duration) spec.mission.duration = *options.duration;
  if (options.onset_time) {
    for (sim::FaultSpec& f : spec.world.faults)
      f.onset = sim::FaultOnset{*options.onset_time, {}, {}};
  }
  return spec;
}

diagnosis::RunGroundTruth ground_truth_of(const ScenarioSpec& spec, const RunSummary& summary) {
  diagnosis::RunGroundTruth truth;
  truth.scenario = spec.name;
  truth.seed = spec.world.seed;
  truth.duration_ns = base::nanoseconds(spec.mission.duration);
  for (std::size_t i = 0; i < summary.faults.size(); ++i) {
    const FaultRecord& r = summary.faults[i];
    diagnosis::GroundTruthFault f;
    f.type = r.type;
    f.label = r.label;
    if (r.onset) f.onset_ns = base::nanoseconds(*r.onset);
    if (r.end) f.end_ns = base::nanoseconds(*r.end);
    if (i < spec.world.faults.size()) {
      const sim::FaultSpec& s = spec.world.faults[i];
      if (s.intermittent_on && s.intermittent_off) {
        f.on_ns = base::nanoseconds(*s.intermittent_on);
        f.off_ns = base::nanoseconds(*s.intermittent_off);
      }
    }
    truth.faults.push_back(f);
  }
  return truth;
}

std::vector<diagnosis::LabelledRun> labelled_live_run(const ScenarioSpec& spec,
                                                      const DatasetRunOptions& options,
                                                      const std::string& output_dir) {
  std::vector<std::unique_ptr<diagnosis::RunDatasetBuilder>> builders;
  for (diagnosis::FeatureSetKind kind : options.kinds) {
    builders.push_back(std::make_unique<diagnosis::RunDatasetBuilder>(kind, options.params));
  }
  RunOptions run;
  run.output_dir = output_dir;
  run.observer = [&](const robots::TopicMessage& m) {
    for (auto& b : builders) b->on_message(m);
  };
  const RunSummary summary = run_scenario(spec, run);
  const diagnosis::RunGroundTruth truth = ground_truth_of(spec, summary);
  std::vector<diagnosis::LabelledRun> out;
  out.reserve(builders.size());
  for (auto& b : builders) out.push_back(b->finish(truth));
  return out;
}

std::map<diagnosis::FeatureSetKind, std::vector<diagnosis::LabelledRun>> build_reference_datasets(
    const std::string& scenario_dir, const DatasetRunOptions& options) {
  std::map<diagnosis::FeatureSetKind, std::vector<diagnosis::LabelledRun>> out;
  for (const std::string& name : reference_scenarios()) {
    const ScenarioSpec spec =
        with_options(load_scenario(scenario_dir + "/" + name + ".yaml"), options);
    const std::string output =
        options.record_root.empty()
            ? std::string()
            : options.record_root + "/" + name + "-seed" + std::to_string(options.seed);
    std::vector<diagnosis::LabelledRun> runs = labelled_live_run(spec, options, output);
    for (std::size_t k = 0; k < runs.size(); ++k) {
      out[options.kinds[k]].push_back(std::move(runs[k]));
    }
  }
  return out;
}

std::vector<std::string> write_reference_datasets(
    const std::map<diagnosis::FeatureSetKind, std::vector<diagnosis::LabelledRun>>& runs,
    const std::string& directory) {
  std::vector<std::string> paths;
  for (const auto& [kind, set_runs] : runs) {
    const auto written = diagnosis::write_train_test(diagnosis::group_runs(set_runs), directory,
                                                     diagnosis::feature_set_name(kind));
    paths.insert(paths.end(), written.begin(), written.end());
  }
  return paths;
}

}  // namespace faultbench::scenarios::internal
