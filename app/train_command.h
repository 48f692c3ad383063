#pragma once
// `faultbench train CAMPAIGN.yaml --out MODELDIR`: the campaign's training runs, both data sets,
// every algorithm on each (Table 2 on the test rows), the tree rules, the model directory.

#include <string>

#include "app/command.h"
#include "scenarios/campaign.h"

namespace faultbench::app {

Command add_train_command(CLI::App& app);

// Trains the campaign into model_dir (datasets/ included) and prints Table 2 to stdout and the
// progress to stderr. jobs > 0 overrides the campaign's. Shared with `faultbench campaign`.
void train_model_directory(const scenarios::CampaignSpec& campaign, const std::string& model_dir,
                           int jobs, bool quiet);

}  // namespace faultbench::app
