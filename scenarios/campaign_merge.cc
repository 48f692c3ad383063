#include "scenarios/campaign_merge.h"

#include <filesystem>
#include <map>
#include <memory>
#include <system_error>

#include "base/directory_lock.h"
#include "base/error.h"
#include "diagnosis/results_database.h"
#include "scenarios/internal/campaign_results.h"

namespace faultbench::scenarios {

using internal::CampaignProvenance;

namespace fs = std::filesystem;

namespace {

struct Shard {
  std::string dir;
  CampaignProvenance provenance;
  double wall_seconds = 0.0;
};

Shard read_shard(const std::string& dir) {
  const fs::path file = fs::path(dir) / "results.sqlite";
  std::error_code unreadable;  // a path the file system refuses (too long) is not one either
  if (!fs::is_regular_file(file, unreadable))
    throw base::InputError(dir + ": not a campaign directory (no results.sqlite)");
  const diagnosis::ResultsDatabase db(file);
  const std::optional<CampaignProvenance> provenance = internal::read_provenance(db);
  if (!provenance)
    throw base::InputError(file.string() + ": records no campaign or shard (an older faultbench?)");
  Shard shard{dir, *provenance, 0.0};
  if (const auto wall = db.meta("wall_seconds")) shard.wall_seconds = std::stod(*wall);
  return shard;
}

// Every shard of one campaign, model and count, each once; ordered by shard index.
std::vector<Shard> check_shards(std::vector<Shard> shards) {
  if (shards.empty()) throw base::InputError("campaign merge: no shard directories given");
  const CampaignProvenance& first = shards.front().provenance;
  std::map<int, const Shard*> by_index;
  for (const Shard& s : shards) {
    const CampaignProvenance& p = s.provenance;
    const auto differs = [&](const std::string& what) {
      return base::InputError(s.dir + ": " + what + " than " + shards.front().dir);
    };
    if (p.campaign_sha256 != first.campaign_sha256)
      throw differs("another campaign file (" + p.campaign_file + ")");
    if (p.model_sha256 != first.model_sha256) throw differs("another model (" + p.model_dir + ")");
    if (p.shard.count != first.shard.count)
      throw differs("shard " + p.shard.text() + ": another shard count");
    if (!by_index.emplace(p.shard.index, &s).second)
      throw base::InputError(s.dir + ": shard " + p.shard.text() + " is given twice (also " +
                             by_index.at(p.shard.index)->dir + ")");
  }
  for (int k = 1; k <= first.shard.count; ++k) {
    if (!by_index.count(k))
      throw base::InputError("campaign merge: shard " + std::to_string(k) + "/" +
                             std::to_string(first.shard.count) + " is missing");
  }
  std::vector<Shard> ordered;
  ordered.reserve(by_index.size());
  for (const auto& [k, s] : by_index) ordered.push_back(*s);
  return ordered;
}

// Every run of the shard's share must be stored: a merge of unfinished shards would score a
// campaign with runs missing.
void check_complete(const Shard& shard, const std::vector<CampaignRun>& all) {
  const diagnosis::ResultsDatabase db(fs::path(shard.dir) / "results.sqlite");
  std::size_t missing = 0, share = 0;
  const auto n = static_cast<std::size_t>(shard.provenance.shard.count);
  for (std::size_t i = static_cast<std::size_t>(shard.provenance.shard.index - 1); i < all.size();
       i += n) {
    ++share;
    if (!db.is_complete(campaign_run_key(all[i]))) ++missing;
  }
  if (missing > 0) {
    throw base::InputError(shard.dir + ": " + std::to_string(missing) + " of its " +
                           std::to_string(share) + " runs are not stored; finish it with " +
                           "faultbench campaign " + shard.provenance.campaign_file + " --shard " +
                           shard.provenance.shard.text() + " --out " + shard.dir + " --resume");
  }
}

// Copies a directory tree, replacing what is at `to`.
void copy_tree(const fs::path& from, const fs::path& to) {
  fs::remove_all(to);
  fs::create_directories(to.parent_path());
  fs::copy(from, to, fs::copy_options::recursive);
}

}  // namespace

CampaignResult merge_campaign_shards(const MergeOptions& options) {
  std::vector<Shard> read;
  for (const std::string& dir : options.shard_dirs) read.push_back(read_shard(dir));
  const std::vector<Shard> shards = check_shards(std::move(read));
  const CampaignProvenance& first = shards.front().provenance;
  const CampaignSpec campaign = load_campaign(first.campaign_file);
  if (campaign.source_sha256 != first.campaign_sha256)
    throw base::InputError(first.campaign_file + ": changed since the shards ran");
  const std::vector<CampaignRun> all = campaign_runs(campaign, campaign.evaluation);
  for (const Shard& s : shards) check_complete(s, all);
  for (const Shard& s : shards) {
    if (fs::equivalent(fs::absolute(s.dir), fs::absolute(options.out)))
      throw base::InputError(options.out + ": is shard " + s.dir + " itself; merge into another");
  }

  // The model: a shard's own (trained into DIR_K/model, the same bytes in each) is copied
  // beside the results; a model the shards were given stays where it is.
  CampaignResult result;
  fs::create_directories(options.out);
  const base::DirectoryLock lock(options.out, "campaign");
  result.model_dir = first.model_dir;
  const fs::path own_model =
      fs::absolute(fs::path(shards.front().dir) / "model").lexically_normal();
  if (own_model.string() == first.model_dir) {
    result.model_dir = (fs::path(options.out) / "model").string();
    copy_tree(own_model, result.model_dir);
  }

  // The database is written beside its final name and takes it only once whole.
  const fs::path db_file = fs::path(options.out) / "results.sqlite";
  const fs::path partial = db_file.string() + ".partial";
  for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(partial.string() + suffix);
  double wall = 0.0;
  {
    diagnosis::ResultsDatabase db(partial);
    for (const Shard& s : shards) {
      db.import_runs(fs::path(s.dir) / "results.sqlite");
      wall += s.wall_seconds;
    }
    // The shards' sessions in shard order, then this merge's.
    CampaignProvenance merged = internal::campaign_provenance(campaign, result.model_dir, {});
    for (const Shard& s : shards)
      merged.sessions.insert(merged.sessions.end(), s.provenance.sessions.begin(),
                             s.provenance.sessions.end());
    merged.sessions.push_back(internal::this_session(options.command_line));
    internal::record_provenance(db, merged);
    if (options.render) {
      for (const std::string& name : campaign.scenarios)
        for (const Shard& s : shards) {
          const fs::path run = fs::path(s.dir) / "runs" / name;
          if (fs::exists(run / "report.html"))
            copy_tree(run, fs::path(options.out) / "runs" / name);
        }
    }
    internal::finish_campaign(campaign, options.out, merged, db, options.render, wall, result);
  }
  for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(db_file.string() + suffix);
  fs::rename(partial, db_file);
  for (const char* suffix : {"-wal", "-shm"}) fs::remove(partial.string() + suffix);
  result.evaluation_runs = all.size();
  return result;
}

}  // namespace faultbench::scenarios
