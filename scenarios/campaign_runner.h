#pragma once
// A whole campaign as one call: train into DIR/model (or take a given model), evaluate every
// held-out run on `jobs` threads with the four diagnosers observing it (two_tier in the loop),
// commit each run to DIR/results.sqlite in its own transaction, render the first run of each
// case whole into DIR/runs/<case>, score, and write DIR/results.{json,md}, DIR/plots and
// DIR/report.{md,html}. A resumed campaign keeps the runs already stored and does the rest.

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "diagnosis/scoring.h"
#include "scenarios/campaign.h"
#include "scenarios/campaign_training.h"
#include "scenarios/model_training.h"

namespace faultbench::scenarios {

// Progress of a campaign, for the command line; every callback may be left empty. Each is called
// from one thread at a time.
struct CampaignProgress {
  RunsProgress training;                             // training runs simulated
  std::function<void(const TrainedModel&)> trained;  // the model is saved
  std::function<void(std::size_t to_do, std::size_t done_before)> evaluation_start;
  RunsProgress evaluation;  // evaluation runs done
  std::function<void(std::size_t done, std::size_t count, const std::string& run_dir)> render;
};

struct CampaignOptions {
  std::string out;           // the campaign directory
  bool resume = false;       // keep DIR/model and the runs already in DIR/results.sqlite
  std::string model;         // evaluate this model directory instead of training one
  std::string ontology_dir;  // the shipped ontology the learnt rules follow (kb/ontologies)
  int jobs = 0;              // parallel runs; > 0 overrides the campaign's
  bool render = true;        // plots, renders and reports
  CampaignProgress progress;
};

struct CampaignResult {
  std::string model_dir;
  std::optional<TrainedModel> trained;  // when this call trained the model
  std::size_t evaluation_runs = 0;      // in the campaign
  std::size_t evaluated_now = 0;        // by this call (the rest were stored before)
  diagnosis::CampaignScore score;       // of every stored run
  double wall_seconds = 0.0;
  std::vector<std::string> report_files;  // DIR/report.html first; empty without renders
};

// Runs the campaign. Throws base::InputError for bad input (a model the diagnosers cannot use,
// an unwritable directory), before any run where it can.
CampaignResult run_campaign(const CampaignSpec& campaign, const CampaignOptions& options);

}  // namespace faultbench::scenarios
