#include "scenarios/campaign_runner.h"

#include <malloc.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <map>
#include <mutex>

#include "base/error.h"
#include "diagnosis/diagnosers.h"
#include "diagnosis/model_directory.h"
#include "diagnosis/results.h"
#include "diagnosis/results_database.h"
#include "experiments/kb_scale.h"
#include "robots/robot_model.h"
#include "scenarios/campaign_evaluation.h"
#include "scenarios/internal/campaign_renders.h"
#include "scenarios/run_renders.h"

namespace faultbench::scenarios {

using internal::CampaignRenderInputs;
using internal::kCampaignKbScaleSizesMb;
using internal::write_campaign_renders;

namespace fs = std::filesystem;

namespace {

diagnosis::RunKey run_key(const CampaignRun& r) {
  return {r.scenario, static_cast<std::int64_t>(r.seed), r.onset.key(), r.steered_by};
}

// Commits one evaluated run, its diagnosis changes and its scores, in one transaction: a killed
// campaign keeps every run stored. A run one diagnoser steered keeps only that one's: the
// others may have watched it for its report, and are scored on their own runs.
void store_run(diagnosis::ResultsDatabase& db, const CampaignRun& r, const EvaluatedRun& done) {
  const auto kept = [&](const std::string& diagnoser) {
    return r.steered_by.empty() || diagnoser == r.steered_by;
  };
  db.begin_run(run_key(r), done.truth);
  for (const auto& events : done.events)
    for (const diagnosis::DiagnosisEvent* e : diagnosis::diagnosis_changes(events))
      if (kept(e->diagnoser)) db.record_detection(*e);
  for (const diagnosis::RunScore& s : done.scores)
    if (kept(s.diagnoser)) db.record_score(s);
  db.end_run();
}

// The diagnosers of a run: all four when they share it, or when it is recorded whole for its
// report (the one steering first, the others watching); else the one that steers, alone.
std::vector<std::unique_ptr<diagnosis::Diagnoser>> run_diagnosers(
    const diagnosis::ModelBundle& bundle, const CampaignRun& r, bool recorded) {
  std::vector<std::unique_ptr<diagnosis::Diagnoser>> out;
  if (!r.steered_by.empty()) out.push_back(diagnosis::make_diagnoser(bundle, r.steered_by));
  if (!r.steered_by.empty() && !recorded) return out;
  for (const std::string& name : diagnosis::kDiagnoserNames) {
    if (name != r.steered_by) out.push_back(diagnosis::make_diagnoser(bundle, name));
  }
  return out;
}

// A run recorded whole, waiting for its renders.
struct RecordedRun {
  std::size_t index;
  std::string dir;
  robots::RobotModel robot;
  EvaluatedRun done;
};

// Evaluates `runs` on `jobs` threads. Runs without a directory are stored as they finish; the
// recorded ones are returned in run order, to be rendered and stored afterwards.
std::vector<RecordedRun> evaluate_runs(const CampaignSpec& campaign,
                                       const std::vector<CampaignRun>& runs,
                                       const std::vector<std::string>& run_dirs,
                                       const diagnosis::ModelBundle& bundle, int jobs,
                                       diagnosis::ResultsDatabase& db,
                                       const RunsProgress& progress) {
  std::vector<RecordedRun> recorded;
  std::mutex db_mutex;
  run_in_parallel(
      runs.size(), jobs,
      [&](std::size_t i) {
        DiagnoserPanel panel(run_diagnosers(bundle, runs[i], !run_dirs[i].empty()));
        const ScenarioSpec spec = campaign_run_spec(campaign, runs[i]);
        EvaluatedRun done = evaluate_run(spec, runs[i], panel, campaign.persistence, run_dirs[i]);
        {
          std::lock_guard<std::mutex> lock(db_mutex);
          if (run_dirs[i].empty()) {
            store_run(db, runs[i], done);
          } else {
            recorded.push_back({i, run_dirs[i], spec.world.robot, std::move(done)});
          }
        }
        // Hand the finished run's freed heap back to the system: with two runs at once glibc's
        // per-thread arenas otherwise keep their high-water marks, and VmRSS creeps up.
        malloc_trim(0);
      },
      progress);
  std::sort(recorded.begin(), recorded.end(),
            [](const RecordedRun& a, const RecordedRun& b) { return a.index < b.index; });
  return recorded;
}

// DIR/plots and DIR/report.{md,html}: the scores, the reasoning time against the ontology's
// size (the model's own ontology, measured now), and links to the runs rendered whole.
std::vector<std::string> write_campaign_report(const CampaignSpec& campaign, const std::string& out,
                                               const std::string& model_dir,
                                               const diagnosis::CampaignScore& score,
                                               diagnosis::ResultsDatabase& db, double wall) {
  CampaignRenderInputs in;
  in.campaign_name = campaign.name;
  in.campaign_file = campaign.source_path;
  in.wall_time_s = wall;
  in.score = score;
  in.run_scores = db.load_scores();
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

CampaignResult run_campaign(const CampaignSpec& campaign, const CampaignOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  CampaignResult result;
  fs::create_directories(options.out);
  result.model_dir = options.model;
  if (options.model.empty()) {
    result.model_dir = (fs::path(options.out) / "model").string();
    const bool reuse = options.resume && fs::exists(fs::path(result.model_dir) / "manifest.json");
    if (!reuse) {
      result.trained = train_model_directory(campaign, result.model_dir, options.ontology_dir,
                                             options.jobs, options.progress.training);
      if (options.progress.trained) options.progress.trained(*result.trained);
    }
  }
  const diagnosis::ModelBundle bundle = diagnosis::load_model_bundle(result.model_dir);
  diagnosis::make_diagnosers(bundle);  // a model the diagnosers cannot use fails before any run

  // The runs still to do; the first of each case is recorded whole into DIR/runs/<case> and
  // rendered with its report, the others keep only their scores.
  // A campaign that is not resumed starts its database afresh: runs of an earlier campaign in
  // the same directory must not be scored with this one's.
  const fs::path db_file = fs::path(options.out) / "results.sqlite";
  if (!options.resume) {
    for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(db_file.string() + suffix);
  }
  diagnosis::ResultsDatabase db(db_file);
  const std::vector<CampaignRun> all = campaign_runs(campaign, campaign.evaluation);
  result.evaluation_runs = all.size();
  // Recorded whole: the first run of each case (two_tier's, when each diagnoser steers its own).
  std::map<std::string, const CampaignRun*> first_of_case;
  for (const CampaignRun& r : all) first_of_case.try_emplace(r.scenario, &r);
  std::vector<CampaignRun> runs;
  std::vector<std::string> run_dirs;
  for (const CampaignRun& r : all) {
    if (options.resume && db.is_complete(run_key(r))) continue;
    runs.push_back(r);
    const bool whole = options.render && first_of_case.at(r.scenario) == &r;
    run_dirs.push_back(whole ? (fs::path(options.out) / "runs" / r.scenario).string() : "");
  }
  result.evaluated_now = runs.size();
  if (options.progress.evaluation_start)
    options.progress.evaluation_start(runs.size(), all.size() - runs.size());
  if (options.render) fs::create_directories(fs::path(options.out) / "runs");

  // The runs recorded whole are rendered once every run is evaluated: a render beside an
  // evaluation (OSMesa rasterises on a thread per core) would take a core from the other run's
  // diagnosers mid-tick, and their tick times would be the renderer's. Such a run is stored
  // after its renders, so that a resumed campaign evaluates and renders it again. One at a
  // time, in run order: the renders share PLplot's and OSMesa's process-wide state.
  const std::vector<RecordedRun> recorded = evaluate_runs(
      campaign, runs, run_dirs, bundle, options.jobs > 0 ? options.jobs : campaign.jobs, db,
      options.progress.evaluation);
  for (std::size_t k = 0; k < recorded.size(); ++k) {
    const RecordedRun& rec = recorded[k];
    write_run_renders(rec.dir, rec.robot, {rec.done.events, rec.done.scores});
    store_run(db, runs[rec.index], rec.done);
    if (options.progress.render) options.progress.render(k + 1, recorded.size(), rec.dir);
  }

  result.score = diagnosis::score_campaign(db.load_scores(), campaign.persistence);
  db.record_aggregates(result.score);
  result.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  diagnosis::write_results(options.out, result.score, result.wall_seconds);
  if (options.render) {
    result.report_files = write_campaign_report(campaign, options.out, result.model_dir,
                                                result.score, db, result.wall_seconds);
  }
  return result;
}

}  // namespace faultbench::scenarios
