#include "app/train_command.h"

#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <memory>

#include "scenarios/campaign.h"
#include "scenarios/model_training.h"

namespace faultbench::app {

namespace {

struct TrainArguments {
  std::string campaign;
  std::string out;
  int jobs = 0;
  bool quiet = false;
};

}  // namespace

scenarios::RunsProgress runs_printer(const std::string& what) {
  const bool tty = ::isatty(STDERR_FILENO) != 0;
  return [what, tty](std::size_t done, std::size_t total) {
    if (tty) {
      std::fprintf(stderr, "\r[%s] runs %zu / %zu", what.c_str(), done, total);
      if (done == total) std::fprintf(stderr, "\n");
    } else {
      std::fprintf(stderr, "[%s] runs %zu / %zu\n", what.c_str(), done, total);
    }
    std::fflush(stderr);
  };
}

Command add_train_command(CLI::App& app) {
  auto args = std::make_shared<TrainArguments>();
  CLI::App* cmd = app.add_subcommand(
      "train",
      "Simulate a campaign's training runs, build the paper and extended data sets, train every "
      "algorithm, print Table 2 and save the model directory");
  cmd->add_option("campaign", args->campaign, "Campaign YAML file")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("-o,--out", args->out, "Model directory to write")->required();
  cmd->add_option("-j,--jobs", args->jobs, "Parallel runs (default: the campaign's jobs)")
      ->check(CLI::PositiveNumber);
  cmd->add_flag("-q,--quiet", args->quiet, "No progress lines");
  return {cmd, [args]() {
            const scenarios::TrainedModel trained = scenarios::train_model_directory(
                scenarios::load_campaign(args->campaign), args->out, FAULTBENCH_ONTOLOGY_DIR,
                args->jobs, args->quiet ? scenarios::RunsProgress{} : runs_printer("train"));
            std::cout << scenarios::trained_model_text(trained);
            return 0;
          }};
}

}  // namespace faultbench::app
