#include "app/train_command.h"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <system_error>

#include "base/error.h"
#include "diagnosis/fault_rules.h"
#include "diagnosis/model_directory.h"
#include "diagnosis/nominal_envelope.h"
#include "ml/j48.h"
#include "scenarios/campaign_training.h"

namespace faultbench::app {

namespace fs = std::filesystem;

namespace {

struct TrainArguments {
  std::string campaign;
  std::string out;
  int jobs = 0;
  bool quiet = false;
};

scenarios::RunsProgress runs_printer(const std::string& what, bool quiet) {
  if (quiet) return {};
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

// Removes a staging directory unless it was moved into place.
struct ScratchDirectory {
  fs::path path;
  ~ScratchDirectory() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

}  // namespace

void train_model_directory(const scenarios::CampaignSpec& campaign, const std::string& model_dir,
                           int jobs, bool quiet) {
  const ScratchDirectory scratch{fs::path(model_dir + ".training")};
  std::error_code ec;
  fs::remove_all(scratch.path, ec);
  fs::create_directories(scratch.path / "ontology", ec);
  if (ec)
    throw base::InputError(scratch.path.string() + ": cannot create directory: " + ec.message());
  scenarios::TrainingOutcome outcome = scenarios::train_campaign(
      campaign, (scratch.path / "datasets").string(), jobs, runs_printer("train", quiet));
  std::cout << "training      " << outcome.runs << " runs simulated in " << outcome.simulate_seconds
            << " s wall; " << outcome.table2.size() << " models trained in "
            << outcome.train_seconds << " s wall\n";
  std::cout << scenarios::table2_text(outcome.table2);
  // The rules learnt from the online feature set's training rows: the J48 tree's and the
  // nominal envelopes', after the shipped ontology and expert rules.
  const auto* tree = dynamic_cast<const ml::J48*>(outcome.bundle.classifiers.at("j48").get());
  outcome.bundle.ontology_files = diagnosis::write_learned_ontology(
      *tree, outcome.datasets.at(outcome.bundle.feature_set).train, outcome.bundle.feature_set,
      FAULTBENCH_ONTOLOGY_DIR, (scratch.path / "ontology").string(), campaign.envelope_margin);
  diagnosis::save_model_bundle(outcome.bundle, model_dir);
  fs::rename(scratch.path / "datasets", fs::path(model_dir) / "datasets", ec);
  if (ec)
    throw base::InputError(model_dir +
                           "/datasets: cannot move the data sets into place: " + ec.message());
  std::cout << "tree rules    "
            << diagnosis::tree_rules_protege(*tree, outcome.bundle.feature_set).size()
            << " SWRL rules from the J48 tree (ontology/tree_rules.ttl), symptom rules from the "
               "nominal envelopes (ontology/envelope_rules.ttl)\n";
  std::cout << "model         " << model_dir << " (" << outcome.bundle.chosen_algorithm << " on "
            << diagnosis::feature_set_name(outcome.bundle.feature_set) << " features, "
            << outcome.bundle.fingerprint << ")\n";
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
            train_model_directory(scenarios::load_campaign(args->campaign), args->out, args->jobs,
                                  args->quiet);
            return 0;
          }};
}

}  // namespace faultbench::app
