#pragma once
// A campaign's training made into a model directory: the training runs, both data sets, every
// algorithm on each (Table 2), the J48 tree's and the nominal envelopes' rules, and the model
// bundle (diagnosis/model_directory.h). `faultbench train` and `faultbench campaign` call it.

#include <cstddef>
#include <string>

#include "scenarios/campaign.h"
#include "scenarios/campaign_training.h"

namespace faultbench::scenarios {

// What the training made, for the command line to print.
struct TrainedModel {
  std::string model_dir;
  TrainingOutcome outcome;     // data sets, Table 2, the bundle with its ontology files
  std::size_t tree_rules = 0;  // SWRL rules of the J48 tree (ontology/tree_rules.ttl)
};

// Trains the campaign into model_dir, datasets/ included, through a staging directory
// (model_dir.training) that a failure removes. jobs > 0 overrides the campaign's. The learnt
// rules are written after the shipped ontology of ontology_dir. Throws base::InputError naming
// the file at fault.
TrainedModel train_model_directory(const CampaignSpec& campaign, const std::string& model_dir,
                                   const std::string& ontology_dir, int jobs = 0,
                                   const TrainingProgress& progress = {});

// The summary `faultbench train` prints: the runs and their time, Table 2, the rules and the
// model.
std::string trained_model_text(const TrainedModel& trained);

}  // namespace faultbench::scenarios
