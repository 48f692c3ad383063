#pragma once
// A whole campaign as one call: train into DIR/model (or take a given model), evaluate every
// held-out run on `jobs` threads with the four diagnosers observing it (two_tier in the loop),
// commit each run to DIR/results.sqlite in its own transaction, render the first run of each
// case whole into DIR/runs/<case>, score, and write DIR/results.{json,md}, DIR/plots and
// DIR/report.{md,html}. A resumed campaign keeps the runs already stored and does the rest.
// A campaign may be split: into shards that separate processes run and merge_campaign_shards
// joins (campaign_merge.h), or over processes that a RunFarm (MPI ranks) feeds run by run.

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "diagnosis/external_diagnoser.h"
#include "diagnosis/model_bundle.h"
#include "diagnosis/results_database.h"
#include "diagnosis/scoring.h"
#include "diagnosis/sweep_curves.h"
#include "scenarios/campaign.h"
#include "scenarios/campaign_training.h"
#include "scenarios/model_training.h"

namespace faultbench::scenarios {

// Progress of a campaign, for the command line; every callback may be left empty. Each is called
// from one thread at a time.
struct CampaignProgress {
  TrainingProgress training;                         // training runs simulated, models trained
  std::function<void(const TrainedModel&)> trained;  // the model is saved
  std::function<void(std::size_t to_do, std::size_t done_before)> evaluation_start;
  RunsProgress evaluation;  // evaluation runs done
  std::function<void(std::size_t done, std::size_t count, const std::string& run_dir)> render;
  // A problem of a diagnoser from outside the bench in one run evaluated here (it crashed, hung
  // or answered garbage): the run's key and the sentence.
  std::function<void(const std::string& run, const std::string& problem)> problem;
};

// Which share of a campaign's evaluation runs one process does: shard K of N (1-based) takes
// the runs whose index in campaign_runs order is K - 1 modulo N. 1/1 is the whole campaign.
struct CampaignShard {
  int index = 1;
  int count = 1;
  std::string text() const;  // "K/N"
  bool operator==(const CampaignShard&) const = default;
};
// Parses "K/N" (1 <= K <= N); base::InputError quoting the text otherwise.
CampaignShard parse_shard(const std::string& text);

// One evaluation run for a RunFarm: its index in campaign_runs(campaign, campaign.evaluation),
// and whether it may go to another process. A run recorded whole stays: this process writes its
// directory and renders.
struct FarmedRun {
  std::size_t run_index = 0;
  bool anywhere = true;
};

// Spreads evaluation runs over processes (the MPI ranks of cluster/mpi_campaign.h). It gives
// each run to exactly one of: evaluate_here(i) (runs[i] evaluated and stored by this process, on
// a thread of the farm's), or another process, whose results come back as a results database's
// bytes for store(bytes, i). Returns once every run is stored; model_dir is where the other
// processes find the model.
class RunFarm {
 public:
  virtual ~RunFarm() = default;
  virtual void evaluate(
      const std::string& model_dir, const std::vector<FarmedRun>& runs,
      const std::function<void(std::size_t)>& evaluate_here,
      const std::function<void(const std::vector<unsigned char>&, std::size_t)>& store,
      const RunsProgress& progress) = 0;
};

struct CampaignOptions {
  std::string out;           // the campaign directory
  bool resume = false;       // keep DIR/model and the runs already in DIR/results.sqlite
  std::string model;         // evaluate this model directory instead of training one
  std::string ontology_dir;  // the shipped ontology the learnt rules follow (kb/ontologies)
  int jobs = 0;              // parallel runs; > 0 overrides the campaign's
  bool render = true;        // plots, renders and reports
  CampaignShard shard;       // this process's share of the evaluation runs
  RunFarm* farm = nullptr;   // spreads the runs over processes; null: `jobs` threads here
  CampaignProgress progress;
  std::string command_line;  // the command that ran this session, for the provenance
  // A diagnoser of the user's (--diagnoser-cmd), watching the runs the first diagnoser steers
  // (with closed_loop: each; every run with first), scored beside the four: one process a run.
  std::optional<diagnosis::ExternalDiagnoserOptions> external;
};

struct CampaignResult {
  std::string model_dir;
  std::optional<TrainedModel> trained;               // when this call trained the model
  std::size_t evaluation_runs = 0;                   // in the campaign (in the shard, for a shard)
  std::size_t evaluated_now = 0;                     // by this call (the rest were stored before)
  diagnosis::CampaignScore score;                    // of every stored run
  std::vector<diagnosis::SeverityPoint> severity;    // the sweeps' curves (sweep.json)
  std::vector<diagnosis::OperatingPoint> operating;  // the operating curves (sweep.json)
  double wall_seconds = 0.0;
  std::string campaign_name;
  std::vector<std::string> report_files;  // DIR/report.html first; empty without renders
};

// Runs the campaign. Throws base::InputError for bad input (a model the diagnosers cannot use,
// an unwritable directory), before any run where it can.
CampaignResult run_campaign(const CampaignSpec& campaign, const CampaignOptions& options);

// The run's key in the results database.
diagnosis::RunKey campaign_run_key(const CampaignRun& run);

// What another process of a RunFarm does with one run: evaluates
// campaign_runs(campaign, campaign.evaluation)[run_index] with the bundle's diagnosers and
// returns the run as a results database's bytes (ResultsDatabase::serialize).
std::vector<unsigned char> evaluate_campaign_run(
    const CampaignSpec& campaign, std::size_t run_index, const diagnosis::ModelBundle& bundle,
    const std::optional<diagnosis::ExternalDiagnoserOptions>& external = std::nullopt);

}  // namespace faultbench::scenarios
