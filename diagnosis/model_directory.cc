#include "diagnosis/model_directory.h"

#include <filesystem>
#include <nlohmann/json.hpp>
#include <system_error>

#include "base/digest.h"
#include "base/error.h"
#include "base/file_bytes.h"
#include "base/replaceable_directory.h"
#include "kb/ontology_catalog.h"
#include "ml/classifier.h"

namespace faultbench::diagnosis {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// Removes the staging directory unless the save reached its rename.
struct Staging {
  fs::path path;
  bool done = false;
  ~Staging() {
    if (!done) {
      std::error_code ec;
      fs::remove_all(path, ec);
    }
  }
};

json params_json(const FeatureParams& p) {
  return {{"tick_hz", p.tick_hz},
          {"rate_window_s", p.rate_window_s},
          {"residual_window_s", p.residual_window_s},
          {"route_cell_m", p.route.cell_m},
          {"route_heading_sectors", p.route.heading_sectors},
          {"route_delay_s", p.route.delay_s},
          {"route_records_per_cell", p.route.records_per_cell},
          {"route_min_passes", p.route.min_passes},
          {"route_pass_gap_s", p.route.pass_gap_s},
          {"route_pose_max_age_s", p.route_pose_max_age_s}};
}

}  // namespace

void save_model_bundle(const ModelBundle& bundle, const std::string& dir_name) {
  if (bundle.classifiers.find(bundle.chosen_algorithm) == bundle.classifiers.end())
    throw base::InputError(std::string("model bundle: the chosen algorithm '")
                               .append(bundle.chosen_algorithm)
                               .append("' has no classifier"));
  const fs::path dir(dir_name);
  base::check_replaceable_directory(dir, "manifest.json", "a model directory");
  Staging staging{fs::path(dir_name + ".partial")};
  std::error_code ec;
  fs::remove_all(staging.path, ec);
  fs::create_directories(staging.path / "models", ec);
  fs::create_directories(staging.path / "ontology", ec);
  if (ec)
    throw base::InputError(staging.path.string() + ": cannot create directory: " + ec.message());

  json files = json::array();
  auto add_file = [&](const std::string& relative, const std::string& role) {
    files.push_back(
        {{"path", relative},
         {"role", role},
         {"sha256", base::sha256_hex(base::read_file_bytes((staging.path / relative).string()))}});
  };
  json models = json::object();
  for (const auto& [algorithm, classifier] : bundle.classifiers) {
    if (!classifier || !classifier->trained())
      throw base::InputError("model bundle: classifier '" + algorithm + "' is not trained");
    const std::string relative = "models/" + algorithm + ".model";
    classifier->save((staging.path / relative).string());
    add_file(relative, "model");
    models[algorithm] = relative;
  }
  json ontology = json::array();
  std::vector<std::string> copies;
  for (const std::string& source : bundle.ontology_files) {
    const std::string relative = "ontology/" + fs::path(source).filename().string();
    copies.push_back((staging.path / relative).string());
    base::write_file_bytes(copies.back(), base::read_file_bytes(source));
    add_file(relative, "ontology");
    ontology.push_back(relative);
  }
  // Protégé's catalog, so that each file's owl:imports opens its neighbour, offline.
  if (!copies.empty()) {
    const std::string catalog = std::string("ontology/") + kb::kCatalogFileName;
    base::write_file_bytes((staging.path / catalog).string(), kb::xml_catalog(copies));
    add_file(catalog, "catalog");
  }
  json features = json::array();
  for (const FeatureDefinition& d : feature_definitions(bundle.feature_set))
    features.push_back({{"name", d.name}, {"unit", d.unit}, {"meaning", d.meaning}});
  const json manifest = {
      {"format", kModelFormatVersion},
      {"feature_set",
       {{"name", feature_set_name(bundle.feature_set)},
        {"parameters", params_json(bundle.feature_params)},
        {"fingerprint", feature_fingerprint(bundle.feature_set, bundle.feature_params)},
        {"features", features}}},
      {"class_names", bundle.class_names},
      {"chosen_algorithm", bundle.chosen_algorithm},
      {"models", models},
      {"ontology", ontology},
      {"files", files}};
  base::write_file_bytes((staging.path / "manifest.json").string(), manifest.dump(2) + "\n");

  base::check_replaceable_directory(dir, "manifest.json", "a model directory");
  fs::remove_all(dir, ec);
  fs::rename(staging.path, dir, ec);
  if (ec)
    throw base::InputError(dir.string() +
                           ": cannot move the saved model into place: " + ec.message());
  staging.done = true;
}

ModelBundle load_model_bundle(const std::string& dir_name) {
  const fs::path dir(dir_name);
  const fs::path manifest_path = dir / "manifest.json";
  const std::string where = manifest_path.string();
  std::error_code ec;
  if (!fs::is_regular_file(manifest_path, ec))
    throw base::InputError(where + ": missing (not a model directory)");
  json manifest;
  try {
    manifest = json::parse(base::read_file_bytes(manifest_path.string()));
  } catch (const json::exception& e) {
    throw base::InputError(where + ": not valid JSON: " + e.what());
  }
  ModelBundle bundle;
  std::map<std::string, std::string> model_files;
  std::vector<std::string> ontology;
  std::string fingerprint;
  try {
    const int format = manifest.at("format").get<int>();
    if (format != kModelFormatVersion)
      throw base::InputError(where + ": format version " + std::to_string(format) +
                             ", this build reads version " + std::to_string(kModelFormatVersion));
    const json& set = manifest.at("feature_set");
    bundle.feature_set = parse_feature_set(set.at("name").get<std::string>());
    const json& p = set.at("parameters");
    bundle.feature_params.tick_hz = p.at("tick_hz").get<double>();
    bundle.feature_params.rate_window_s = p.at("rate_window_s").get<double>();
    bundle.feature_params.residual_window_s = p.at("residual_window_s").get<double>();
    bundle.feature_params.route.cell_m = p.at("route_cell_m").get<double>();
    bundle.feature_params.route.heading_sectors = p.at("route_heading_sectors").get<int>();
    bundle.feature_params.route.delay_s = p.at("route_delay_s").get<double>();
    bundle.feature_params.route.records_per_cell = p.at("route_records_per_cell").get<int>();
    bundle.feature_params.route.min_passes = p.at("route_min_passes").get<int>();
    bundle.feature_params.route.pass_gap_s = p.at("route_pass_gap_s").get<double>();
    bundle.feature_params.route_pose_max_age_s = p.at("route_pose_max_age_s").get<double>();
    fingerprint = set.at("fingerprint").get<std::string>();
    bundle.class_names = manifest.at("class_names").get<std::vector<std::string>>();
    bundle.chosen_algorithm = manifest.at("chosen_algorithm").get<std::string>();
    model_files = manifest.at("models").get<std::map<std::string, std::string>>();
    ontology = manifest.at("ontology").get<std::vector<std::string>>();
    for (const json& f : manifest.at("files")) {
      const std::string relative = f.at("path").get<std::string>();
      const std::string expected = f.at("sha256").get<std::string>();
      const fs::path path = dir / relative;
      if (!fs::is_regular_file(path, ec))
        throw base::InputError(path.string() + ": missing (listed in " + where + ")");
      if (base::sha256_hex(base::read_file_bytes(path.string())) != expected)
        throw base::InputError(path.string() + ": SHA-256 differs from " + where +
                               " (the file was altered)");
    }
  } catch (const json::exception& e) {
    throw base::InputError(where + ": corrupt manifest: " + e.what());
  } catch (const base::InputError& e) {
    const std::string message = e.what();
    if (message.rfind(dir.string(), 0) == 0) throw;
    throw base::InputError(where + ": " + message);
  }
  const std::string computed = feature_fingerprint(bundle.feature_set, bundle.feature_params);
  if (fingerprint != computed)
    throw base::InputError(where + ": feature fingerprint " + fingerprint +
                           " is not this build's " + computed +
                           " for that feature set (a model of other features)");
  bundle.fingerprint = computed;
  for (const auto& [algorithm, relative] : model_files) {
    const fs::path path = dir / relative;
    try {
      bundle.classifiers[algorithm] = ml::load_classifier(path.string());
    } catch (const base::InputError& e) {
      const std::string message = e.what();
      if (message.find(path.filename().string()) != std::string::npos) throw;
      throw base::InputError(path.string() + ": the model does not load: " + message);
    }
  }
  if (bundle.classifiers.find(bundle.chosen_algorithm) == bundle.classifiers.end())
    throw base::InputError(where + ": chosen_algorithm '" + bundle.chosen_algorithm +
                           "' has no model");
  for (const std::string& relative : ontology)
    bundle.ontology_files.push_back(fs::absolute(dir / relative).lexically_normal().string());
  return bundle;
}

std::string model_fingerprint(const std::string& dir) {
  return base::sha256_hex(base::read_file_bytes((fs::path(dir) / "manifest.json").string()));
}

}  // namespace faultbench::diagnosis
