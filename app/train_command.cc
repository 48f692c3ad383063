#include "app/train_command.h"

#include <iostream>
#include <memory>

#include "app/data_files.h"
#include "app/progress_line.h"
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

scenarios::TrainingProgress training_printer() {
  auto line = std::make_shared<ProgressLine>("train");
  scenarios::TrainingProgress p;
  p.runs = [line](std::size_t done, std::size_t total) { line->update("runs", done, total); };
  p.models = [line](std::size_t done, std::size_t total, const std::string& model) {
    line->update("models", done, total, model);
  };
  return p;
}

Command add_train_command(CLI::App& app) {
  auto args = std::make_shared<TrainArguments>();
  CLI::App* cmd = app.add_subcommand(
      "train",
      "Simulate a campaign's training runs, build the paper and extended data sets, train every "
      "algorithm, print Table 2 and save the model directory");
  cmd->add_option("campaign", args->campaign, "Campaign YAML file")
      ->required()
      ->transform(existing_data_file());
  cmd->add_option("-o,--out", args->out, "Model directory to write")->required();
  cmd->add_option("-j,--jobs", args->jobs, "Parallel runs (default: the campaign's jobs)")
      ->check(CLI::PositiveNumber);
  cmd->add_flag("-q,--quiet", args->quiet, "No progress lines");
  return {cmd, [args]() {
            const scenarios::TrainedModel trained = scenarios::train_model_directory(
                scenarios::load_campaign(args->campaign), args->out, data_dir() + "/kb/ontologies",
                args->jobs, args->quiet ? scenarios::TrainingProgress{} : training_printer());
            std::cout << scenarios::trained_model_text(trained);
            return 0;
          }};
}

}  // namespace faultbench::app
