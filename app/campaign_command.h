#pragma once
// `faultbench campaign CAMPAIGN.yaml --out DIR [--resume] [--no-train --model MODELDIR]`: trains
// into DIR/model, evaluates every diagnoser on the held-out runs (one simulation each, two_tier
// in the loop), commits each run to DIR/results.sqlite, writes results.json and results.md and
// prints the tables.

#include "app/command.h"

namespace faultbench::app {

Command add_campaign_command(CLI::App& app);

}  // namespace faultbench::app
