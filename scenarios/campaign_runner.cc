#include "scenarios/campaign_runner.h"

#include <malloc.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <map>
#include <mutex>

#include "base/check.h"
#include "base/directory_lock.h"
#include "base/error.h"
#include "diagnosis/diagnosers.h"
#include "diagnosis/model_directory.h"
#include "diagnosis/results.h"
#include "diagnosis/results_database.h"
#include "robots/robot_model.h"
#include "scenarios/campaign_evaluation.h"
#include "scenarios/fault_params.h"
#include "scenarios/internal/campaign_results.h"
#include "scenarios/run_renders.h"

namespace faultbench::scenarios {

using internal::CampaignProvenance;

namespace fs = std::filesystem;

namespace {

// What a sweep varied in the run, as the database keeps it: every parameter of the fault the
// variant changes (the scenario's first fault for a run as it is), and every fault's own.
diagnosis::RunParameters run_parameters(const CampaignRun& r, const ScenarioSpec& spec) {
  diagnosis::RunParameters p;
  if (r.variant.fault < spec.world.faults.size())
    p.params_json = fault_params_json(spec.world.faults[r.variant.fault]);
  for (const sim::FaultSpec& f : spec.world.faults)
    p.fault_params_json.push_back(fault_params_json(f));
  p.severity_param = r.variant.severity_param;
  p.severity = r.variant.severity;
  p.coverage = coverage_name(r.variant.coverage);
  return p;
}

bool is_built_in(const std::string& diagnoser) {
  const auto& names = diagnosis::kDiagnoserNames;
  return std::find(names.begin(), names.end(), diagnoser) != names.end();
}

// Commits one evaluated run, its diagnosis changes and its scores, in one transaction: a killed
// campaign keeps every run stored. A run one diagnoser steered keeps only that one's of the
// four (the others may have watched it for its report, and are scored on their own runs) and
// the user's diagnoser's, which watches only the runs it is scored on.
void store_run(diagnosis::ResultsDatabase& db, const CampaignRun& r, const ScenarioSpec& spec,
               const EvaluatedRun& done) {
  const auto kept = [&](const std::string& diagnoser) {
    return r.steered_by.empty() || diagnoser == r.steered_by || !is_built_in(diagnoser);
  };
  db.begin_run(campaign_run_key(r), done.truth, run_parameters(r, spec));
  for (std::size_t i = 0; i < done.events.size() && i < done.scores.size(); ++i)
    if (kept(done.scores[i].diagnoser))
      db.record_ticks(done.scores[i].diagnoser, diagnosis::tick_segments(done.events[i]));
  for (const auto& events : done.events)
    for (const diagnosis::DiagnosisEvent* e : diagnosis::diagnosis_changes(events))
      if (kept(e->diagnoser)) db.record_detection(*e);
  for (const diagnosis::RunScore& s : done.scores)
    if (kept(s.diagnoser)) db.record_score(s);
  db.end_run();
}

// The diagnosers of a run: all four when they share it, or when it is recorded whole for its
// report (the one steering first, the others watching); else the one that steers, alone. The
// user's diagnoser, when there is one, watches the runs the first of the four steers (or
// shares), so that it is scored once on each mission.
std::vector<std::unique_ptr<diagnosis::Diagnoser>> run_diagnosers(
    const diagnosis::ModelBundle& bundle, const CampaignRun& r, bool recorded,
    const std::optional<diagnosis::ExternalDiagnoserOptions>& external) {
  std::vector<std::unique_ptr<diagnosis::Diagnoser>> out;
  if (!r.steered_by.empty()) out.push_back(diagnosis::make_diagnoser(bundle, r.steered_by));
  if (r.steered_by.empty() || recorded) {
    for (const std::string& name : diagnosis::kDiagnoserNames) {
      if (name != r.steered_by) out.push_back(diagnosis::make_diagnoser(bundle, name));
    }
  }
  if (external && (r.steered_by.empty() || r.steered_by == diagnosis::kDiagnoserNames.front()))
    out.push_back(std::make_unique<diagnosis::ExternalDiagnoser>(*external));
  return out;
}

// A run recorded whole, waiting for its renders.
struct RecordedRun {
  std::size_t index;
  std::string dir;
  ScenarioSpec spec;
  EvaluatedRun done;
};

// The runs still to do (runs[k] is campaign run run_indices[k]), with the directory of each
// run recorded whole (empty for the others).
struct EvaluationQueue {
  std::vector<CampaignRun> runs;
  std::vector<std::size_t> run_indices;
  std::vector<std::string> run_dirs;
};

// The campaign's wall time summed over its sessions: a resumed campaign adds its own to what the
// earlier ones recorded, and each stored run brings the figure in the database up to date, so
// that a session killed mid-campaign counts up to its last stored run.
class CampaignWallClock {
 public:
  CampaignWallClock() : start_(std::chrono::steady_clock::now()) {}
  // The time earlier sessions recorded in `db`, when the campaign resumes them.
  void resume_from(const diagnosis::ResultsDatabase& db) {
    if (const auto stored = db.meta("wall_seconds")) earlier_ = std::stod(*stored);
  }
  double seconds() const {
    return earlier_ +
           std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }
  void record(diagnosis::ResultsDatabase& db) const {
    db.set_meta("wall_seconds", std::to_string(seconds()));
  }

 private:
  std::chrono::steady_clock::time_point start_;
  double earlier_ = 0.0;
};

// What every evaluation run of this process is given beside its spec: the provenance a recorded
// run's run.json keeps, and the user's diagnoser.
struct EvaluationContext {
  RunProvenance recorded_as;
  std::optional<diagnosis::ExternalDiagnoserOptions> external;
  std::function<void(const std::string&, const std::string&)> on_problem;  // from any thread
};

// Evaluates the queue on `jobs` threads, or over the farm's processes. Runs without a directory
// are stored as they finish; the recorded ones are returned in run order, to be rendered and
// stored afterwards.
std::vector<RecordedRun> evaluate_runs(
    const CampaignSpec& campaign, const EvaluationQueue& queue, const std::string& model_dir,
    const EvaluationContext& context, const diagnosis::ModelBundle& bundle, int jobs, RunFarm* farm,
    diagnosis::ResultsDatabase& db, const CampaignWallClock& clock, const RunsProgress& progress) {
  std::vector<RecordedRun> recorded;
  std::mutex db_mutex;
  const auto evaluate_here = [&](std::size_t i) {
    const CampaignRun& run = queue.runs[i];
    const std::string& dir = queue.run_dirs[i];
    DiagnoserPanel panel(run_diagnosers(bundle, run, !dir.empty(), context.external));
    const ScenarioSpec spec = campaign_run_spec(campaign, run);
    EvaluatedRun done =
        evaluate_run(spec, run, panel, campaign.persistence, dir, context.recorded_as);
    if (context.on_problem) {
      for (const std::string& p : done.problems)
        context.on_problem(run.scenario + " seed " + std::to_string(run.seed), p);
    }
    {
      std::lock_guard<std::mutex> lock(db_mutex);
      if (dir.empty()) {
        store_run(db, run, spec, done);
        clock.record(db);
      } else {
        recorded.push_back({i, dir, spec, std::move(done)});
      }
    }
    // Hand the finished run's freed heap back to the system: with two runs at once glibc's
    // per-thread arenas otherwise keep their high-water marks, and VmRSS creeps up.
    malloc_trim(0);
  };
  if (farm == nullptr) {
    run_in_parallel(queue.runs.size(), jobs, evaluate_here, progress);
  } else {
    std::vector<FarmedRun> farmed;
    for (std::size_t i = 0; i < queue.runs.size(); ++i)
      farmed.push_back({queue.run_indices[i], queue.run_dirs[i].empty()});
    const auto store = [&](const std::vector<unsigned char>& bytes, std::size_t i) {
      std::lock_guard<std::mutex> lock(db_mutex);
      db.import_runs(bytes, "the results of run " + std::to_string(queue.run_indices[i]));
      clock.record(db);
    };
    farm->evaluate(model_dir, farmed, evaluate_here, store, progress);
  }
  std::sort(recorded.begin(), recorded.end(),
            [](const RecordedRun& a, const RecordedRun& b) { return a.index < b.index; });
  return recorded;
}

// A resumed campaign must be the one that stored the runs: the same campaign file, model and
// shard, or its scores would mix two campaigns.
void check_resumable(const diagnosis::ResultsDatabase& db, const CampaignProvenance& now) {
  const std::optional<CampaignProvenance> stored = internal::read_provenance(db);
  if (!stored) return;
  const auto refuse = [&](const std::string& what) {
    throw base::InputError(db.file().string() + ": --resume: " + what +
                           "; run without --resume to start afresh");
  };
  if (stored->campaign_sha256 != now.campaign_sha256)
    refuse("its runs were stored by another campaign file (" + stored->campaign_file + ")");
  if (stored->model_sha256 != now.model_sha256)
    refuse("its runs were evaluated with another model (" + stored->model_dir + ")");
  if (!(stored->shard == now.shard))
    refuse("its runs are shard " + stored->shard.text() + ", not " + now.shard.text());
}

// The runs of the campaign still to do in this process's shard. The first run of each case is
// recorded whole into DIR/runs/<case> and rendered with its report (two_tier's, when each
// diagnoser steers its own), by whichever shard holds it; the others keep only their scores.
EvaluationQueue runs_to_do(const std::vector<CampaignRun>& all, const CampaignOptions& options,
                           const diagnosis::ResultsDatabase& db) {
  std::map<std::string, const CampaignRun*> first_of_case;
  for (const CampaignRun& r : all) first_of_case.try_emplace(r.scenario, &r);
  EvaluationQueue queue;
  for (std::size_t i = 0; i < all.size(); ++i) {
    const CampaignRun& r = all[i];
    if (static_cast<int>(i % static_cast<std::size_t>(options.shard.count)) !=
        options.shard.index - 1)
      continue;
    if (options.resume && db.is_complete(campaign_run_key(r))) continue;
    queue.runs.push_back(r);
    queue.run_indices.push_back(i);
    const bool whole = options.render && first_of_case.at(r.scenario) == &r;
    queue.run_dirs.push_back(whole ? (fs::path(options.out) / "runs" / r.scenario).string() : "");
  }
  return queue;
}

}  // namespace

diagnosis::RunKey campaign_run_key(const CampaignRun& r) {
  return {r.scenario, static_cast<std::int64_t>(r.seed), r.onset.key(), r.steered_by,
          r.variant.key()};
}

std::string CampaignShard::text() const {
  return std::to_string(index) + "/" + std::to_string(count);
}

CampaignShard parse_shard(const std::string& text) {
  const auto fail = [&text]() {
    return base::InputError("--shard '" + text + "': not K/N with 1 <= K <= N (for example 2/8)");
  };
  const std::size_t slash = text.find('/');
  const auto number = [&](const std::string& digits) {
    if (digits.empty() || digits.size() > 6 ||
        digits.find_first_not_of("0123456789") != std::string::npos)
      throw fail();
    return std::stoi(digits);
  };
  if (slash == std::string::npos) throw fail();
  const CampaignShard shard{number(text.substr(0, slash)), number(text.substr(slash + 1))};
  if (shard.index < 1 || shard.index > shard.count) throw fail();
  return shard;
}

std::vector<unsigned char> evaluate_campaign_run(
    const CampaignSpec& campaign, std::size_t run_index, const diagnosis::ModelBundle& bundle,
    const std::optional<diagnosis::ExternalDiagnoserOptions>& external) {
  const std::vector<CampaignRun> all = campaign_runs(campaign, campaign.evaluation);
  FB_CHECK(run_index < all.size());
  const CampaignRun& run = all[run_index];
  DiagnoserPanel panel(run_diagnosers(bundle, run, false, external));
  const ScenarioSpec spec = campaign_run_spec(campaign, run);
  const EvaluatedRun done = evaluate_run(spec, run, panel, campaign.persistence);
  diagnosis::ResultsDatabase db(":memory:");
  store_run(db, run, spec, done);
  return db.serialize();
}

CampaignResult run_campaign(const CampaignSpec& campaign, const CampaignOptions& options) {
  CampaignWallClock clock;
  CampaignResult result;
  fs::create_directories(options.out);
  // One campaign per directory: a second one would mix its runs and database into this one's.
  const base::DirectoryLock lock(options.out, "campaign");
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

  // A campaign that is not resumed starts its database afresh: runs of an earlier campaign in
  // the same directory must not be scored with this one's.
  const fs::path db_file = fs::path(options.out) / "results.sqlite";
  if (!options.resume) {
    for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(db_file.string() + suffix);
  }
  diagnosis::ResultsDatabase db(db_file);
  CampaignProvenance provenance =
      internal::campaign_provenance(campaign, result.model_dir, options.shard);
  if (options.resume) {
    check_resumable(db, provenance);
    if (const auto stored = internal::read_provenance(db)) provenance.sessions = stored->sessions;
    clock.resume_from(db);
  }
  provenance.sessions.push_back(internal::this_session(options.command_line));
  internal::record_provenance(db, provenance);

  const std::vector<CampaignRun> all = campaign_runs(campaign, campaign.evaluation);
  const EvaluationQueue queue = runs_to_do(all, options, db);
  const std::size_t in_shard =
      (all.size() + static_cast<std::size_t>(options.shard.count - options.shard.index)) /
      static_cast<std::size_t>(options.shard.count);
  result.evaluation_runs = in_shard;
  result.evaluated_now = queue.runs.size();
  if (options.progress.evaluation_start)
    options.progress.evaluation_start(queue.runs.size(), in_shard - queue.runs.size());
  if (options.render) fs::create_directories(fs::path(options.out) / "runs");

  // The runs recorded whole are rendered once every run is evaluated: a render beside an
  // evaluation (OSMesa rasterises on a thread per core) would take a core from the other run's
  // diagnosers mid-tick, and their tick times would be the renderer's. Such a run is stored
  // after its renders, so that a resumed campaign evaluates and renders it again. One at a
  // time, in run order: the renders share PLplot's and OSMesa's process-wide state.
  const EvaluationContext context{
      {options.command_line, campaign.name, provenance.model_dir, provenance.model_sha256,
       options.external ? options.external->command : ""},
      options.external,
      options.progress.problem};
  const std::vector<RecordedRun> recorded =
      evaluate_runs(campaign, queue, result.model_dir, context, bundle,
                    options.jobs > 0 ? options.jobs : campaign.jobs, options.farm, db, clock,
                    options.progress.evaluation);
  for (std::size_t k = 0; k < recorded.size(); ++k) {
    const RecordedRun& rec = recorded[k];
    write_run_renders(rec.dir, rec.spec.world.robot, {rec.done.events, rec.done.scores, {}});
    store_run(db, queue.runs[rec.index], rec.spec, rec.done);
    clock.record(db);
    if (options.progress.render) options.progress.render(k + 1, recorded.size(), rec.dir);
  }

  internal::finish_campaign(campaign, options.out, provenance, db, options.render, clock.seconds(),
                            result);
  return result;
}

}  // namespace faultbench::scenarios
