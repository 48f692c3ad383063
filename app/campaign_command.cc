#include "app/campaign_command.h"

#include <sys/resource.h>

#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <mutex>
#include <string>

#include "app/command_line.h"
#include "app/data_files.h"
#include "app/external_diagnoser_options.h"
#include "app/progress_line.h"
#include "app/train_command.h"
#include "base/error.h"
#include "base/number_text.h"
#include "diagnosis/results.h"
#include "scenarios/campaign_merge.h"
#include "scenarios/campaign_runner.h"

#ifdef FAULTBENCH_WITH_MPI
#include "cluster/mpi_campaign.h"
#endif

namespace faultbench::app {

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
  std::string shard;
  ExternalDiagnoserArguments external;
};

struct MergeArguments {
  std::vector<std::string> shards;
  std::string out;
  bool quiet = false;
  bool no_render = false;
};

// Whether mpirun or srun started this process as one rank of several: each launcher names the
// job's size in the environment (OpenMPI, PMI-1/2, PMIx).
int launched_ranks() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_SIZE"}) {
    if (const char* value = std::getenv(name)) return std::atoi(value);
  }
  return std::getenv("PMIX_RANK") ? 2 : 1;
}

// srun without an MPI plugin (--mpi=none) starts its tasks as independent copies, which would
// each run the whole campaign into one directory.
void refuse_copies_of_one_step(int ranks) {
  const char* tasks = std::getenv("SLURM_STEP_NUM_TASKS");
  if (ranks == 1 && tasks != nullptr && std::atoi(tasks) > 1)
    throw base::InputError(
        "started as one of " + std::string(tasks) +
        " tasks of a Slurm step without MPI: each would run the whole campaign; use srun "
        "--mpi=pmix (scripts/slurm/campaign.sbatch), or one task per --shard");
}

scenarios::CampaignProgress progress_lines(bool quiet) {
  scenarios::CampaignProgress p;
  // Even when quiet: a diagnoser that failed is no progress, and its runs are scored as Normal.
  auto problems = std::make_shared<std::mutex>();
  p.problem = [problems](const std::string& run, const std::string& problem) {
    const std::lock_guard<std::mutex> lock(*problems);
    std::fprintf(stderr, "faultbench: note: %s: %s\n", run.c_str(), problem.c_str());
  };
  if (quiet) return p;
  p.training = training_printer();
  auto line = std::make_shared<ProgressLine>("evaluate");
  p.evaluation_start = [line](std::size_t to_do, std::size_t done_before) {
    std::fprintf(stderr, "[evaluate] %zu runs to do (%zu done before)\n", to_do, done_before);
    line->update("runs", 0, to_do);
  };
  p.evaluation = [line](std::size_t done, std::size_t count) { line->update("runs", done, count); };
  p.render = [](std::size_t done, std::size_t count, const std::string& dir) {
    std::fprintf(stderr, "[render] runs %zu / %zu: %s\n", done, count, dir.c_str());
  };
  return p;
}

// The most memory this process held at once (its peak resident set), in MB.
long peak_memory_mb() {
  struct rusage usage {};
  ::getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024;  // kB on Linux
}

void print_result(const scenarios::CampaignResult& result, const std::string& name,
                  const std::string& out, bool quiet) {
  if (!quiet && !result.report_files.empty())
    std::fprintf(stderr, "[report] %s\n", result.report_files.front().c_str());
  std::cout << diagnosis::results_markdown(result.score, result.wall_seconds);
  std::cout << "\ncampaign      " << name << ": " << result.evaluation_runs << " evaluation runs, "
            << base::fixed(result.wall_seconds, 1) << " s wall, peak memory " << peak_memory_mb()
            << " MB; results in " << out << "/results.{json,md,sqlite}\n";
}

int campaign(const CampaignArguments& args) {
  if (args.campaign.empty() || args.out.empty())
    throw base::InputError("campaign: give a campaign file and --out DIR (or: campaign merge)");
  const scenarios::CampaignSpec spec = scenarios::load_campaign(args.campaign);
  if (args.no_train && args.model.empty())
    throw base::InputError("--no-train needs --model MODELDIR");
  // Else the campaign would train its own model into DIR/model and the one given go unused.
  if (!args.no_train && !args.model.empty())
    throw base::InputError("--model " + args.model +
                           " is evaluated only with --no-train; give both, or neither to train "
                           "the campaign's own model into " +
                           args.out + "/model");
  scenarios::CampaignOptions options;
  options.out = args.out;
  options.resume = args.resume;
  if (args.no_train) options.model = args.model;
  options.ontology_dir = data_dir() + "/kb/ontologies";
  options.jobs = args.jobs;
  options.render = !args.no_render;
  if (!args.shard.empty()) options.shard = scenarios::parse_shard(args.shard);
  options.progress = progress_lines(args.quiet);
  options.command_line = command_line();
  if (!args.external.command.empty()) {
    options.external = diagnosis::ExternalDiagnoserOptions{};
    options.external->command = args.external.command;
    options.external->name = args.external.name;
    options.external->answer_timeout_s = args.external.timeout_s;
    diagnosis::check_external_diagnoser(*options.external);  // before any training
  }
  options.progress.trained = [](const scenarios::TrainedModel& trained) {
    std::cout << scenarios::trained_model_text(trained) << std::flush;
  };
  refuse_copies_of_one_step(launched_ranks());
  if (launched_ranks() > 1) {
#ifdef FAULTBENCH_WITH_MPI
    if (options.shard.count > 1)
      throw base::InputError("--shard splits a campaign between jobs; under mpirun give neither");
    const cluster::MpiSession session;
    if (session.rank() != 0) {
      options.progress = {};
      std::cout.setstate(std::ios::failbit);  // rank 0 alone prints
    }
    try {
      const std::optional<scenarios::CampaignResult> result =
          cluster::run_campaign_on_ranks(spec, options, session);
      if (result) print_result(*result, spec.name, args.out, args.quiet);
    } catch (const std::exception& e) {
      std::cerr << "faultbench: error: rank " << session.rank() << ": " << e.what() << '\n';
      std::cerr.flush();
      session.abort(2);
    }
    return 0;
#else
    throw base::InputError(
        "this faultbench was built without MPI (cmake found none): under mpirun every rank would "
        "run the whole campaign; install libopenmpi-dev and rebuild, or run it without mpirun");
#endif
  }
  print_result(scenarios::run_campaign(spec, options), spec.name, args.out, args.quiet);
  return 0;
}

int merge(const MergeArguments& args) {
  scenarios::MergeOptions options;
  options.shard_dirs = args.shards;
  options.out = args.out;
  options.render = !args.no_render;
  options.command_line = command_line();
  const scenarios::CampaignResult result = scenarios::merge_campaign_shards(options);
  print_result(result, result.campaign_name, args.out, args.quiet);
  return 0;
}

}  // namespace

Command add_campaign_command(CLI::App& app) {
  auto args = std::make_shared<CampaignArguments>();
  CLI::App* cmd = app.add_subcommand(
      "campaign",
      "Train on a campaign's training runs, then evaluate two_tier, ml_only, kb_only and the ROS "
      "baseline on its held-out runs and print the scoring tables. Under mpirun (or srun) the "
      "runs are spread over the ranks");
  // Required unless `campaign merge` is given: checked in campaign().
  cmd->add_option("campaign", args->campaign, "Campaign YAML file")
      ->transform(existing_data_file());
  cmd->add_option("-o,--out", args->out, "Campaign directory (model/, results.*)");
  cmd->add_flag("--resume", args->resume,
                "Keep the runs already in DIR/results.sqlite (and DIR/model) and do the rest");
  cmd->add_flag("--no-train", args->no_train, "Evaluate the model given by --model");
  cmd->add_option("--model", args->model, "Model directory to evaluate (with --no-train)");
  cmd->add_option("-j,--jobs", args->jobs, "Parallel runs (default: the campaign's jobs)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--shard", args->shard,
                  "K/N: evaluate only every N-th run, from the K-th (a task of a job array); "
                  "`campaign merge` joins the N directories");
  cmd->add_flag("-q,--quiet", args->quiet, "No progress lines");
  cmd->add_flag("--no-render", args->no_render,
                "Write no plots, renders or reports (by default DIR/plots, DIR/report.md and "
                "report.html, and the first evaluation run of each case whole in DIR/runs/<case> "
                "with its own plots, renders and report)");
  add_external_diagnoser_options(*cmd, args->external);

  auto merge_args = std::make_shared<MergeArguments>();
  CLI::App* merge_cmd = cmd->add_subcommand(
      "merge",
      "Join the directories of a campaign's shards (--shard K/N) into one results database and "
      "report, as the campaign run whole would have written them");
  merge_cmd->add_option("shards", merge_args->shards, "The shards' campaign directories")
      ->required()
      ->check(CLI::ExistingDirectory);
  merge_cmd->add_option("-o,--out", merge_args->out, "The merged campaign directory")->required();
  merge_cmd->add_flag("-q,--quiet", merge_args->quiet, "No progress lines");
  merge_cmd->add_flag("--no-render", merge_args->no_render, "Write no plots or reports");
  return {cmd, [args, merge_args, merge_cmd]() {
            return merge_cmd->parsed() ? merge(*merge_args) : campaign(*args);
          }};
}

}  // namespace faultbench::app
