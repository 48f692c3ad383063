#include "scenarios/internal/campaign_results.h"

#include <filesystem>

#include "base/build_info.h"
#include "base/error.h"
#include "diagnosis/model_directory.h"
#include "diagnosis/results.h"
#include "diagnosis/sweep_curves.h"
#include "experiments/kb_scale.h"
#include "scenarios/internal/campaign_renders.h"

namespace faultbench::scenarios::internal {

namespace fs = std::filesystem;

CampaignProvenance campaign_provenance(const CampaignSpec& campaign, const std::string& model_dir,
                                       const CampaignShard& shard) {
  CampaignProvenance p;
  p.campaign_name = campaign.name;
  p.campaign_file = fs::absolute(campaign.source_path).lexically_normal().string();
  p.campaign_sha256 = campaign.source_sha256;
  p.model_dir = fs::absolute(model_dir).lexically_normal().string();
  p.model_sha256 = diagnosis::model_fingerprint(model_dir);
  p.shard = shard;
  return p;
}

void record_provenance(diagnosis::ResultsDatabase& db, const CampaignProvenance& p) {
  db.set_meta("campaign_name", p.campaign_name);
  db.set_meta("campaign_file", p.campaign_file);
  db.set_meta("campaign_sha256", p.campaign_sha256);
  db.set_meta("model_dir", p.model_dir);
  db.set_meta("model_sha256", p.model_sha256);
  db.set_meta("shard", p.shard.text());
  db.set_meta("sessions", diagnosis::sessions_json(p.sessions));
}

diagnosis::ResultsSession this_session(const std::string& command_line) {
  return {std::string(base::faultbench_version()), std::string(base::source_commit()),
          command_line};
}

diagnosis::ResultsProvenance results_provenance(const CampaignProvenance& p) {
  return {p.campaign_name, p.campaign_file, p.campaign_sha256, p.model_dir,
          p.model_sha256,  p.shard.text(),  p.sessions};
}

std::optional<CampaignProvenance> read_provenance(const diagnosis::ResultsDatabase& db) {
  const auto shard = db.meta("shard");
  if (!shard) return std::nullopt;
  CampaignProvenance p;
  p.campaign_name = db.meta("campaign_name").value_or("");
  p.campaign_file = db.meta("campaign_file").value_or("");
  p.campaign_sha256 = db.meta("campaign_sha256").value_or("");
  p.model_dir = db.meta("model_dir").value_or("");
  p.model_sha256 = db.meta("model_sha256").value_or("");
  try {
    p.shard = parse_shard(*shard);
  } catch (const base::InputError& e) {
    throw base::InputError(db.file().string() + ": meta shard: " + e.what());
  }
  if (const auto sessions = db.meta("sessions"))
    p.sessions = diagnosis::sessions_from_json(*sessions, db.file().string() + ": meta");
  return p;
}

namespace {

// DIR/plots and DIR/report.{md,html}: the scores, the reasoning time against the ontology's
// size (the model's own ontology, measured now), and links to the runs rendered whole.
std::vector<std::string> write_campaign_report(const CampaignSpec& campaign, const std::string& out,
                                               const CampaignProvenance& provenance,
                                               const CampaignResult& result,
                                               std::vector<diagnosis::RunScore> scores,
                                               double wall) {
  const std::string& model_dir = provenance.model_dir;
  CampaignRenderInputs in;
  in.campaign_name = campaign.name;
  in.campaign_file = campaign.source_path;
  in.provenance = results_provenance(provenance);
  in.wall_time_s = wall;
  in.score = result.score;
  in.run_scores = std::move(scores);
  in.severity = result.severity;
  in.operating = result.operating;
  experiments::KbScaleOptions scale;
  scale.sizes_mb = kCampaignKbScaleSizesMb;
  scale.ontology_path = (fs::path(model_dir) / "ontology" / "jackal.ttl").string();
  in.kb_scale = experiments::run_kb_scale(scale);
  for (const std::string& name : campaign.scenarios) {
    const fs::path run = fs::path("runs") / name;
    if (fs::exists(fs::path(out) / run / "report.html")) in.rendered_runs.push_back(run.string());
  }
  return write_campaign_renders(out, in);
}

}  // namespace

void finish_campaign(const CampaignSpec& campaign, const std::string& out,
                     const CampaignProvenance& provenance, diagnosis::ResultsDatabase& db,
                     bool render, double wall_seconds, CampaignResult& result) {
  std::vector<diagnosis::RunScore> scores = db.load_scores();
  result.score = diagnosis::score_campaign(scores, campaign.persistence);
  result.wall_seconds = wall_seconds;
  result.campaign_name = campaign.name;
  db.record_aggregates(result.score);
  db.set_meta("wall_seconds", std::to_string(wall_seconds));
  diagnosis::write_results(out, result.score, wall_seconds, results_provenance(provenance));
  result.severity = diagnosis::severity_curves(scores);
  result.operating = diagnosis::operating_curves(
      db.load_ticks(), diagnosis::operating_rules(campaign.persistence.min_hold_s));
  diagnosis::write_sweep_results(out, result.severity, result.operating);
  if (render) {
    result.report_files =
        write_campaign_report(campaign, out, provenance, result, std::move(scores), wall_seconds);
  }
}

}  // namespace faultbench::scenarios::internal
