#include "scenarios/model_training.h"

#include <filesystem>
#include <sstream>
#include <system_error>

#include "base/error.h"
#include "diagnosis/fault_rules.h"
#include "diagnosis/model_directory.h"
#include "diagnosis/nominal_envelope.h"
#include "ml/j48.h"

namespace faultbench::scenarios {

namespace fs = std::filesystem;

namespace {

// Removes a staging directory unless it was moved into place.
struct ScratchDirectory {
  fs::path path;
  ~ScratchDirectory() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

}  // namespace

TrainedModel train_model_directory(const CampaignSpec& campaign, const std::string& model_dir,
                                   const std::string& ontology_dir, int jobs,
                                   const TrainingProgress& progress) {
  const ScratchDirectory scratch{fs::path(model_dir + ".training")};
  std::error_code ec;
  fs::remove_all(scratch.path, ec);
  fs::create_directories(scratch.path / "ontology", ec);
  if (ec)
    throw base::InputError(scratch.path.string() + ": cannot create directory: " + ec.message());
  TrainedModel out;
  out.model_dir = model_dir;
  out.outcome = train_campaign(campaign, (scratch.path / "datasets").string(), jobs, progress);
  diagnosis::ModelBundle& bundle = out.outcome.bundle;
  // The rules learnt from the online feature set's training rows: the J48 tree's and the
  // nominal envelopes', after the shipped ontology and expert rules.
  const auto* tree = dynamic_cast<const ml::J48*>(bundle.classifiers.at("j48").get());
  bundle.ontology_files = diagnosis::write_learned_ontology(
      *tree, out.outcome.datasets.at(bundle.feature_set).train, bundle.feature_set, ontology_dir,
      (scratch.path / "ontology").string(), campaign.envelope_margin);
  diagnosis::save_model_bundle(bundle, model_dir);
  fs::rename(scratch.path / "datasets", fs::path(model_dir) / "datasets", ec);
  if (ec)
    throw base::InputError(model_dir +
                           "/datasets: cannot move the data sets into place: " + ec.message());
  out.tree_rules = diagnosis::tree_rules_protege(*tree, bundle.feature_set).size();
  return out;
}

std::string trained_model_text(const TrainedModel& trained) {
  const TrainingOutcome& outcome = trained.outcome;
  std::ostringstream out;
  out << "training      " << outcome.runs << " runs simulated in " << outcome.simulate_seconds
      << " s wall; " << outcome.table2.size() << " models trained in " << outcome.train_seconds
      << " s wall\n";
  out << table2_text(outcome.table2);
  out << "tree rules    " << trained.tree_rules
      << " SWRL rules from the J48 tree (ontology/tree_rules.ttl), symptom rules from the "
         "nominal envelopes (ontology/envelope_rules.ttl)\n";
  out << "model         " << trained.model_dir << " (" << outcome.bundle.chosen_algorithm << " on "
      << diagnosis::feature_set_name(outcome.bundle.feature_set) << " features, "
      << outcome.bundle.fingerprint << ")\n";
  return out.str();
}

}  // namespace faultbench::scenarios
