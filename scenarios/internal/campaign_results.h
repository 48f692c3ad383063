#pragma once
// What a campaign directory records beside its runs, and how a campaign is finished: the meta
// table's provenance (which campaign file, which model, which shard made these results), which a
// resume and a merge check, and the scoring, results files and report written from every stored
// run, shared by run_campaign and merge_campaign_shards.

#include <optional>
#include <string>
#include <vector>

#include "diagnosis/results.h"
#include "diagnosis/results_database.h"
#include "scenarios/campaign.h"
#include "scenarios/campaign_runner.h"

namespace faultbench::scenarios::internal {

struct CampaignProvenance {
  std::string campaign_name;
  std::string campaign_file;  // absolute
  std::string campaign_sha256;
  std::string model_dir;     // absolute
  std::string model_sha256;  // of the model's manifest.json, which lists every file's SHA-256
  CampaignShard shard;
  std::vector<diagnosis::ResultsSession> sessions;  // that stored its runs, in order
};

// This process's session: its faultbench, its sources' commit, its command line.
diagnosis::ResultsSession this_session(const std::string& command_line);
// The provenance as the results files and the report give it.
diagnosis::ResultsProvenance results_provenance(const CampaignProvenance& provenance);

// The provenance of a campaign run into model_dir's model as `shard`.
CampaignProvenance campaign_provenance(const CampaignSpec& campaign, const std::string& model_dir,
                                       const CampaignShard& shard);
void record_provenance(diagnosis::ResultsDatabase& db, const CampaignProvenance& provenance);
// nullopt for a database that records none (written by an older faultbench).
std::optional<CampaignProvenance> read_provenance(const diagnosis::ResultsDatabase& db);

// Scores every run stored in db under the campaign's persistence rule, records the aggregates
// and wall_seconds, writes DIR/results.{json,md} and, with render, DIR/plots and the report.
// Fills result.score and result.report_files.
void finish_campaign(const CampaignSpec& campaign, const std::string& out,
                     const CampaignProvenance& provenance, diagnosis::ResultsDatabase& db,
                     bool render, double wall_seconds, CampaignResult& result);

}  // namespace faultbench::scenarios::internal
