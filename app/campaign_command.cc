#include "app/campaign_command.h"

#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>

#include "app/train_command.h"
#include "base/error.h"
#include "diagnosis/results.h"
#include "scenarios/campaign_runner.h"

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
};

// The resident set of this process (kB), from /proc: the check that memory stays flat per run.
long resident_kb() {
  std::ifstream in("/proc/self/status");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("VmRSS:", 0) == 0) return std::stol(line.substr(6));
  }
  return -1;
}

scenarios::CampaignProgress progress_lines(bool quiet) {
  scenarios::CampaignProgress p;
  if (quiet) return p;
  p.training = runs_printer("train");
  p.evaluation_start = [](std::size_t to_do, std::size_t done_before) {
    std::fprintf(stderr, "[evaluate] %zu runs to do (%zu done before)\n", to_do, done_before);
  };
  p.evaluation = [](std::size_t done, std::size_t count) {
    std::fprintf(stderr, "[evaluate] runs %zu / %zu (VmRSS %ld kB)\n", done, count, resident_kb());
  };
  p.render = [](std::size_t done, std::size_t count, const std::string& dir) {
    std::fprintf(stderr, "[render] runs %zu / %zu: %s\n", done, count, dir.c_str());
  };
  return p;
}

int campaign(const CampaignArguments& args) {
  const scenarios::CampaignSpec spec = scenarios::load_campaign(args.campaign);
  if (args.no_train && args.model.empty())
    throw base::InputError("--no-train needs --model MODELDIR");
  scenarios::CampaignOptions options;
  options.out = args.out;
  options.resume = args.resume;
  if (args.no_train) options.model = args.model;
  options.ontology_dir = FAULTBENCH_ONTOLOGY_DIR;
  options.jobs = args.jobs;
  options.render = !args.no_render;
  options.progress = progress_lines(args.quiet);
  options.progress.trained = [](const scenarios::TrainedModel& trained) {
    std::cout << scenarios::trained_model_text(trained) << std::flush;
  };
  const scenarios::CampaignResult result = scenarios::run_campaign(spec, options);
  if (!args.quiet && !result.report_files.empty())
    std::fprintf(stderr, "[report] %s\n", result.report_files.front().c_str());
  std::cout << diagnosis::results_markdown(result.score, result.wall_seconds);
  std::cout << "\ncampaign      " << spec.name << ": " << result.evaluation_runs
            << " evaluation runs, " << result.wall_seconds << " s wall; results in " << args.out
            << "/results.{json,md,sqlite}\n";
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
  return {cmd, [args]() { return campaign(*args); }};
}

}  // namespace faultbench::app
