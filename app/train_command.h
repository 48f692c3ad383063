#pragma once
// `faultbench train CAMPAIGN.yaml --out MODELDIR`: the campaign's training runs, both data sets,
// every algorithm on each (Table 2 on the test rows), the tree rules, the model directory.

#include <string>

#include "app/command.h"
#include "scenarios/campaign_training.h"

namespace faultbench::app {

Command add_train_command(CLI::App& app);

// Training's progress lines on stderr: "[train] runs N / M ..." as the runs are simulated, then
// "[train] models N / M (extended/j48) ..." as the models are trained, each with its elapsed time
// and an estimate of the time left (app/progress_line.h). Shared with `faultbench campaign`.
scenarios::TrainingProgress training_printer();

}  // namespace faultbench::app
