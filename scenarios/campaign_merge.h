#pragma once
// Joining a campaign's shards (each a directory that `faultbench campaign FILE --shard K/N`
// wrote, for example by the tasks of a Slurm job array) into one campaign directory: one
// results database with every run, the model, the runs recorded whole, the results files and the
// report, the same as the campaign run unsharded would have written.

#include <string>
#include <vector>

#include "scenarios/campaign_runner.h"

namespace faultbench::scenarios {

struct MergeOptions {
  std::vector<std::string> shard_dirs;  // one per shard, 1/N to N/N in any order
  std::string out;                      // the merged campaign directory
  bool render = true;                   // plots and reports
  std::string command_line;             // the merge's, for the provenance
};

// Merges the shards. Throws base::InputError, before writing anything into out, when a
// directory holds no shard, the shards are of different campaigns, models or shard counts, a
// shard is missing or given twice, the campaign file changed since they ran, or a shard has not
// finished its runs (the message says how to resume it). wall_seconds is the sum of the shards'.
CampaignResult merge_campaign_shards(const MergeOptions& options);

}  // namespace faultbench::scenarios
