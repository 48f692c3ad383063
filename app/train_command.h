#pragma once
// `faultbench train CAMPAIGN.yaml --out MODELDIR`: the campaign's training runs, both data sets,
// every algorithm on each (Table 2 on the test rows), the tree rules, the model directory.

#include <string>

#include "app/command.h"
#include "scenarios/campaign_training.h"

namespace faultbench::app {

Command add_train_command(CLI::App& app);

// Progress lines "[what] runs N / M" on stderr, rewritten in place on a terminal. Shared with
// `faultbench campaign`.
scenarios::RunsProgress runs_printer(const std::string& what);

}  // namespace faultbench::app
