#pragma once
// A training and evaluation campaign (schema: docs/scenarios.md#campaign-files): which scenarios
// run over which seeds and fault onsets, how long a mission lasts, which feature sets and
// algorithms are learnt, which model runs online, how detections are scored, and how many runs
// go in parallel. Loaded strictly: every error names the file, line and key.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "diagnosis/features.h"
#include "diagnosis/scoring.h"
#include "scenarios/scenario_spec.h"

namespace faultbench::scenarios {

// When a run's faults begin (every fault of the run at once): at a time, or after a number of
// completed laps, or at the next arrival at a route waypoint after them (a place on the route);
// none (a file's {own: true}) keeps the scenario file's own onset for each of its faults. A
// file's {window: [A, B], draws: N, seed: S} becomes N times drawn uniformly in [A, B] (to
// 0.01 s) from seed S.
struct CampaignOnset {
  std::optional<double> time;  // s
  std::optional<int> lap;
  std::optional<std::string> waypoint;  // with lap

  // "t36.1", "lap2", "lap2@WP3" or "default": the onset's part of a run's key in the results
  // database.
  std::string key() const;
};

// One parameter of a sweep's variant: its name under the fault's params and its value as the
// campaign file writes it (a YAML scalar), which replaces the scenario file's.
struct SweepParam {
  std::string name;
  std::string value;
  bool operator==(const SweepParam&) const = default;
};

// Whether training saw a variant's severity: the very value (trained), a value between the
// smallest and largest it saw (inside), beyond them (outside); none for a run without one.
enum class Coverage { kNone, kTrained, kInside, kOutside };
const char* coverage_name(Coverage c);  // "", trained, inside, outside

// A scenario's fault with some parameters replaced: one point of a sweep.
struct RunVariant {
  std::size_t fault = 0;           // which of the scenario's faults
  std::vector<SweepParam> params;  // empty: the scenario file as it is
  std::string severity_param;      // the parameter the sweep's curves are drawn against
  std::optional<double> severity;  // its value in this variant
  Coverage coverage = Coverage::kNone;

  // "radius_loss=0.02,deflation_time=10": the variant's part of a run's key; empty for none.
  std::string key() const;
};

// A sweep over one scenario's fault (docs/scenarios.md#sweeps): a grid of parameter values
// (every combination) or a seeded uniform sample of them, each variant run over the sweep's
// seeds and onsets (the run set's when not given).
struct Sweep {
  std::string scenario;
  std::size_t fault = 0;
  std::string severity;              // a numeric parameter of the grid or the sample; empty: none
  std::vector<RunVariant> variants;  // expanded from the file, in its order
  std::optional<std::vector<std::uint64_t>> seeds;
  std::optional<std::vector<CampaignOnset>> onsets;
};

// One set of runs: every scenario over every seed and every onset.
struct RunSet {
  std::vector<std::uint64_t> seeds;
  std::vector<CampaignOnset> onsets{CampaignOnset{}};
  // Training only: an algorithm learns from every n-th training row (absent: 1). Rows 100 ms
  // apart are near-copies, and SVM, logistic regression and the MLP cost a second per thousand
  // rows or more.
  std::map<std::string, int> row_stride;
  // Each run drives its own world seed, derived from the seed, the scenario and the onset
  // (run_world_seed), instead of every scenario driving the seed itself. Without it, the runs of
  // one seed share their fault-free part tick for tick, and the nominal envelopes learn from as
  // many fault-free missions as there are seeds.
  bool seed_per_run = false;
  // Evaluation only (closed_loop: each): every diagnoser steers runs of its own, one run per
  // diagnoser of each scenario, seed and onset, in the same world, so each closed loop is
  // measured. Otherwise (closed_loop: first) the four share each run, two_tier in the loop and
  // the others watching the same telemetry.
  bool each_diagnoser_steers = false;
  // Variants of the scenarios' faults, run beside the scenarios as they are.
  std::vector<Sweep> sweeps;
};

struct CampaignSpec {
  std::string name;
  std::string source_path;
  std::string source_sha256;           // of the file's bytes: what a shard or a resume checks
  std::string scenario_dir;            // absolute; the scenarios' YAML files are here
  std::vector<std::string> scenarios;  // names, scenario_dir/<name>.yaml
  std::optional<double> duration;      // s; replaces each mission's duration
  RunSet training;
  RunSet evaluation;  // seeds disjoint from training's
  std::vector<diagnosis::FeatureSetKind> feature_sets{diagnosis::FeatureSetKind::kPaper,
                                                      diagnosis::FeatureSetKind::kExtended};
  diagnosis::FeatureParams feature_params;
  std::vector<std::string> algorithms;  // ml::algorithm_names() order by default
  diagnosis::FeatureSetKind online_feature_set = diagnosis::FeatureSetKind::kExtended;
  std::string online_algorithm = "j48";
  double envelope_margin = 0.0;  // each nominal envelope widened by this times its width
  diagnosis::PersistenceRule persistence;
  int jobs = 2;
};

// One run of a campaign: a scenario file with the seed, duration and onset applied.
struct CampaignRun {
  std::string scenario;    // name
  std::uint64_t seed = 0;  // the campaign's seed
  CampaignOnset onset;
  std::uint64_t world_seed = 0;  // the simulation's: seed, or run_world_seed with seed_per_run
  // The one diagnoser that runs and steers (each_diagnoser_steers); empty: all, the first steers.
  std::string steered_by;
  RunVariant variant;  // a sweep's; none for the scenario as it is
};

// The world seed of a run under seed_per_run: a 64-bit mix (SplitMix64's finaliser) of the seed,
// the scenario's name and the onset's index in its run set.
std::uint64_t run_world_seed(std::uint64_t seed, const std::string& scenario,
                             std::size_t onset_index);

// Reads a campaign file; scenario_dir is taken from the file's directory.
CampaignSpec load_campaign(const std::string& path);
CampaignSpec load_campaign_text(const std::string& text, const std::string& source_name,
                                const std::string& base_dir);

// Every run of a run set, scenario-major, then seed, then onset, then (each_diagnoser_steers)
// diagnoser in diagnosis::kDiagnoserNames' order; then each sweep's, variant-major, then seed,
// onset and diagnoser.
std::vector<CampaignRun> campaign_runs(const CampaignSpec& campaign, const RunSet& set);

// The run's scenario loaded from the campaign's directory with its variant's parameters, seed,
// duration and onset applied.
ScenarioSpec campaign_run_spec(const CampaignSpec& campaign, const CampaignRun& run);

}  // namespace faultbench::scenarios
