#include "app/campaign_command.h"

#include <malloc.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "app/train_command.h"
#include "base/error.h"
#include "diagnosis/diagnosers.h"
#include "diagnosis/kb_scale.h"
#include "diagnosis/model_directory.h"
#include "diagnosis/results.h"
#include "diagnosis/results_database.h"
#include "robots/robot_model.h"
#include "scenarios/campaign_evaluation.h"
#include "scenarios/campaign_renders.h"
#include "scenarios/campaign_training.h"
#include "scenarios/run_renders.h"

namespace faultbench::app {

namespace fs = std::filesystem;

namespace {

struct CampaignArguments {
  std::string campaign;
  std::string out;
  bool resume = false;
  bool no_train = false;
  std::string model;
  int jobs = 0;
  bool quiet = false;
  bool no_render = false;
};

// The resident set of this process (kB), from /proc: the check that memory stays flat per run.
long resident_kb() {
  std::ifstream in("/proc/self/status");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("VmRSS:", 0) == 0) return std::stol(line.substr(6));
  }
  return -1;
}

// DIR/plots and DIR/report.{md,html}: the scores, the reasoning time against the ontology's
// size (the model's own ontology, measured now), and links to the runs rendered whole.
void write_campaign_report(const CampaignArguments& args, const scenarios::CampaignSpec& campaign,
                           const std::string& model_dir, const diagnosis::CampaignScore& score,
                           diagnosis::ResultsDatabase& db, double wall) {
  scenarios::CampaignRenderInputs in;
  in.campaign_name = campaign.name;
  in.campaign_file = campaign.source_path;
  in.wall_time_s = wall;
  in.score = score;
  in.run_scores = db.load_scores();
  diagnosis::KbScaleOptions scale;
  scale.sizes_mb = scenarios::kCampaignKbScaleSizesMb;
  scale.ontology_path = (fs::path(model_dir) / "ontology" / "jackal.ttl").string();
  in.kb_scale = diagnosis::run_kb_scale(scale);
  for (const std::string& name : campaign.scenarios) {
    const fs::path run = fs::path("runs") / name;
    if (fs::exists(fs::path(args.out) / run / "report.html"))
      in.rendered_runs.push_back(run.string());
  }
  const auto files = scenarios::write_campaign_renders(args.out, in);
  if (!args.quiet) std::fprintf(stderr, "[report] %s\n", files.front().c_str());
}

int run_campaign(const CampaignArguments& args) {
  const auto start = std::chrono::steady_clock::now();
  const scenarios::CampaignSpec campaign = scenarios::load_campaign(args.campaign);
  if (args.no_train && args.model.empty())
    throw base::InputError("--no-train needs --model MODELDIR");
  fs::create_directories(args.out);
  std::string model_dir = args.model;
  if (!args.no_train) {
    model_dir = (fs::path(args.out) / "model").string();
    const bool reuse = args.resume && fs::exists(fs::path(model_dir) / "manifest.json");
    if (!reuse) train_model_directory(campaign, model_dir, args.jobs, args.quiet);
  }
  const diagnosis::ModelBundle bundle = diagnosis::load_model_bundle(model_dir);
  diagnosis::make_diagnosers(bundle);  // a model the diagnosers cannot use fails before any run

  diagnosis::ResultsDatabase db(fs::path(args.out) / "results.sqlite");
  std::vector<scenarios::CampaignRun> runs;
  for (const scenarios::CampaignRun& r : scenarios::campaign_runs(campaign, campaign.evaluation)) {
    const diagnosis::RunKey key{r.scenario, static_cast<std::int64_t>(r.seed), r.onset.key()};
    if (args.resume && db.is_complete(key)) continue;
    runs.push_back(r);
  }
  const std::size_t total = scenarios::campaign_runs(campaign, campaign.evaluation).size();
  if (!args.quiet)
    std::fprintf(stderr, "[evaluate] %zu runs to do (%zu done before)\n", runs.size(),
                 total - runs.size());
  // The first evaluation run of each case is recorded whole into DIR/runs/<case> and rendered
  // with its report; the others keep only their scores.
  std::map<std::string, scenarios::CampaignRun> first_of_case;
  for (const scenarios::CampaignRun& r : scenarios::campaign_runs(campaign, campaign.evaluation)) {
    first_of_case.try_emplace(r.scenario, r);
  }
  auto rendered = [&](const scenarios::CampaignRun& r) {
    const scenarios::CampaignRun& first = first_of_case.at(r.scenario);
    return !args.no_render && first.seed == r.seed && first.onset.key() == r.onset.key();
  };
  if (!args.no_render) fs::create_directories(fs::path(args.out) / "runs");
  // One transaction per run: a killed campaign keeps every run stored.
  const auto store = [&db](const scenarios::CampaignRun& r, const scenarios::EvaluatedRun& done) {
    db.begin_run({r.scenario, static_cast<std::int64_t>(r.seed), r.onset.key()}, done.truth);
    for (const auto& events : done.events)
      for (const diagnosis::DiagnosisEvent* e : diagnosis::diagnosis_changes(events))
        db.record_detection(*e);
    for (const diagnosis::RunScore& s : done.scores) db.record_score(s);
    db.end_run();
  };
  // The runs recorded whole are rendered once every run is evaluated: a render beside an
  // evaluation (OSMesa rasterises on a thread per core) would take a core from the other run's
  // diagnosers mid-tick, and their tick times would be the renderer's. Such a run is stored
  // after its renders, so that a resumed campaign evaluates and renders it again.
  struct Recorded {
    std::size_t index;
    std::string dir;
    robots::RobotModel robot;
    scenarios::EvaluatedRun done;
  };
  std::vector<Recorded> recorded;
  std::mutex db_mutex;
  scenarios::run_in_parallel(
      runs.size(), args.jobs > 0 ? args.jobs : campaign.jobs,
      [&](std::size_t i) {
        const scenarios::CampaignRun& r = runs[i];
        scenarios::DiagnoserPanel panel(diagnosis::make_diagnosers(bundle));
        const scenarios::ScenarioSpec spec = scenarios::campaign_run_spec(campaign, r);
        const std::string run_dir =
            rendered(r) ? (fs::path(args.out) / "runs" / r.scenario).string() : std::string();
        scenarios::EvaluatedRun done =
            scenarios::evaluate_run(spec, r, panel, campaign.persistence, run_dir);
        {
          std::lock_guard<std::mutex> lock(db_mutex);
          if (run_dir.empty()) {
            store(r, done);
          } else {
            recorded.push_back({i, run_dir, spec.world.robot, std::move(done)});
          }
        }
        // Hand the finished run's freed heap back to the system: with two runs at once glibc's
        // per-thread arenas otherwise keep their high-water marks, and VmRSS creeps up.
        malloc_trim(0);
      },
      [&](std::size_t done, std::size_t count) {
        if (!args.quiet)
          std::fprintf(stderr, "[evaluate] runs %zu / %zu (VmRSS %ld kB)\n", done, count,
                       resident_kb());
      });
  // One at a time, in run order: the renders share PLplot's and OSMesa's process-wide state.
  std::sort(recorded.begin(), recorded.end(),
            [](const Recorded& a, const Recorded& b) { return a.index < b.index; });
  for (std::size_t k = 0; k < recorded.size(); ++k) {
    const Recorded& rec = recorded[k];
    scenarios::write_run_renders(rec.dir, rec.robot, {rec.done.events, rec.done.scores});
    store(runs[rec.index], rec.done);
    if (!args.quiet)
      std::fprintf(stderr, "[render] runs %zu / %zu: %s\n", k + 1, recorded.size(),
                   rec.dir.c_str());
  }
  const diagnosis::CampaignScore score =
      diagnosis::score_campaign(db.load_scores(), campaign.persistence);
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  diagnosis::write_results(args.out, score, wall);
  if (!args.no_render) write_campaign_report(args, campaign, model_dir, score, db, wall);
  std::cout << diagnosis::results_markdown(score, wall);
  std::cout << "\ncampaign      " << campaign.name << ": " << total << " evaluation runs, " << wall
            << " s wall; results in " << args.out << "/results.{json,md,sqlite}\n";
  return 0;
}

}  // namespace

Command add_campaign_command(CLI::App& app) {
  auto args = std::make_shared<CampaignArguments>();
  CLI::App* cmd = app.add_subcommand(
      "campaign",
      "Train on a campaign's training runs, then evaluate two_tier, ml_only, kb_only and the ROS "
      "baseline on its held-out runs and print the scoring tables");
  cmd->add_option("campaign", args->campaign, "Campaign YAML file")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("-o,--out", args->out, "Campaign directory (model/, results.*)")->required();
  cmd->add_flag("--resume", args->resume,
                "Keep the runs already in DIR/results.sqlite (and DIR/model) and do the rest");
  cmd->add_flag("--no-train", args->no_train, "Evaluate the model given by --model");
  cmd->add_option("--model", args->model, "Model directory for --no-train");
  cmd->add_option("-j,--jobs", args->jobs, "Parallel runs (default: the campaign's jobs)")
      ->check(CLI::PositiveNumber);
  cmd->add_flag("-q,--quiet", args->quiet, "No progress lines");
  cmd->add_flag("--no-render", args->no_render,
                "Write no plots, renders or reports (by default DIR/plots, DIR/report.md and "
                "report.html, and the first evaluation run of each case whole in DIR/runs/<case> "
                "with its own plots, renders and report)");
  return {cmd, [args]() { return run_campaign(*args); }};
}

}  // namespace faultbench::app
