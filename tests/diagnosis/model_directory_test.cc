// A saved model directory loads back as it was saved, and every way it can be broken is refused
// with the file and the reason: the diagnoser never runs on a partial, altered or foreign model.

#include "diagnosis/model_directory.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "base/digest.h"
#include "base/error.h"
#include "base/file_bytes.h"
#include "ml/arff.h"

namespace faultbench::diagnosis {
namespace {

namespace fs = std::filesystem;

class ModelDirectory : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("faultbench_model_dir_" + std::to_string(::getpid()) + "_" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
    fs::create_directories(root_);
    base::write_file_bytes(root_ / "jackal.ttl",
                           "@prefix j: <http://example.org/j#> .\nj:a j:b j:c .\n");
    base::write_file_bytes(
        root_ / "tree_rules.ttl",
        "@prefix j: <http://example.org/j#> .\nj:r j:s j:t .\n"
        "<http://example.org/j/tree> a <http://www.w3.org/2002/07/owl#Ontology> .\n");
    const ml::Dataset glass = ml::read_arff(FAULTBENCH_SOURCE_DIR "/ml/data/glass.arff");
    for (const char* algorithm : {"j48", "nb"}) {
      auto c = ml::make_classifier(algorithm);
      c->train(glass);
      bundle_.classifiers[algorithm] = std::move(c);
    }
    bundle_.feature_set = FeatureSetKind::kPaper;
    bundle_.fingerprint = feature_fingerprint(bundle_.feature_set, bundle_.feature_params);
    bundle_.class_names = {"Normal", "AbNormalFlatyre"};
    bundle_.chosen_algorithm = "j48";
    bundle_.ontology_files = {(root_ / "jackal.ttl").string(), (root_ / "tree_rules.ttl").string()};
    dir_ = root_ / "model";
    save_model_bundle(bundle_, dir_.string());
  }
  void TearDown() override { fs::remove_all(root_); }

  // The message of the InputError load_model_bundle throws, or "" if it loads.
  std::string refusal() {
    try {
      load_model_bundle(dir_.string());
    } catch (const base::InputError& e) {
      return e.what();
    }
    return "";
  }

  nlohmann::json manifest() {
    return nlohmann::json::parse(base::read_file_bytes(dir_ / "manifest.json"));
  }
  void set_manifest(const nlohmann::json& m) {
    base::write_file_bytes(dir_ / "manifest.json", m.dump(2));
  }

  fs::path root_, dir_;
  ModelBundle bundle_;
};

TEST_F(ModelDirectory, LoadsBackWhatWasSaved) {
  const ModelBundle loaded = load_model_bundle(dir_.string());
  EXPECT_EQ(loaded.feature_set, FeatureSetKind::kPaper);
  EXPECT_EQ(loaded.fingerprint, bundle_.fingerprint);
  EXPECT_EQ(loaded.class_names, bundle_.class_names);
  EXPECT_EQ(loaded.chosen_algorithm, "j48");
  ASSERT_EQ(loaded.classifiers.size(), 2u);
  const ml::Dataset glass = ml::read_arff(FAULTBENCH_SOURCE_DIR "/ml/data/glass.arff");
  for (const auto& [algorithm, classifier] : bundle_.classifiers)
    for (std::size_t i = 0; i < glass.num_rows(); ++i)
      ASSERT_EQ(loaded.classifiers.at(algorithm)->predict(glass.rows[i]),
                classifier->predict(glass.rows[i]))
          << algorithm << " row " << i;
  ASSERT_EQ(loaded.ontology_files.size(), 2u);
  EXPECT_EQ(fs::path(loaded.ontology_files[0]).filename(), "jackal.ttl");
  EXPECT_EQ(fs::path(loaded.ontology_files[1]).filename(), "tree_rules.ttl");
  EXPECT_EQ(base::read_file_bytes(loaded.ontology_files[1]),
            base::read_file_bytes(root_ / "tree_rules.ttl"));
  EXPECT_FALSE(fs::exists(dir_.string() + ".partial"));
  EXPECT_EQ(manifest().at("feature_set").at("features").size(), 11u);
}

// Protégé's catalog beside the ontology files: an entry for each file that declares an
// ontology (jackal.ttl here declares none), listed in the manifest with its digest.
TEST_F(ModelDirectory, TheOntologyFolderHasProtegesCatalog) {
  EXPECT_EQ(base::read_file_bytes(dir_ / "ontology" / "catalog-v001.xml"),
            "<?xml version=\"1.0\" encoding=\"UTF-8\" standalone=\"no\"?>\n"
            "<catalog prefer=\"public\" xmlns=\"urn:oasis:names:tc:entity:xmlns:xml:catalog\">\n"
            "  <uri name=\"http://example.org/j/tree\" uri=\"tree_rules.ttl\"/>\n"
            "</catalog>\n");
  bool listed = false;
  const nlohmann::json m = manifest();
  for (const auto& f : m.at("files")) {
    listed |= f.at("path") == "ontology/catalog-v001.xml" && f.at("role") == "catalog";
  }
  EXPECT_TRUE(listed);
  EXPECT_EQ(load_model_bundle(dir_.string()).ontology_files.size(), 2u);
}

TEST_F(ModelDirectory, AFailedSaveLeavesTheEarlierModelAndNoPartialDirectory) {
  ModelBundle broken;
  broken.chosen_algorithm = "j48";
  broken.classifiers["j48"] = ml::make_classifier("j48");  // untrained
  EXPECT_THROW(save_model_bundle(broken, dir_.string()), base::InputError);
  EXPECT_FALSE(fs::exists(dir_.string() + ".partial"));
  EXPECT_EQ(refusal(), "");
  bundle_.ontology_files.push_back((root_ / "absent.ttl").string());
  EXPECT_THROW(save_model_bundle(bundle_, dir_.string()), base::InputError);
  EXPECT_FALSE(fs::exists(dir_.string() + ".partial"));
  EXPECT_EQ(refusal(), "");
}

TEST_F(ModelDirectory, RefusesToReplaceADirectoryThatIsNotAModel) {
  const fs::path other = root_ / "other";
  fs::create_directories(other);
  base::write_file_bytes(other / "notes.txt", "mine");
  try {
    save_model_bundle(bundle_, other.string());
    FAIL() << "replaced a foreign directory";
  } catch (const base::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not a model directory"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(fs::exists(other / "notes.txt"));
}

TEST_F(ModelDirectory, RefusesAMissingManifest) {
  fs::remove(dir_ / "manifest.json");
  EXPECT_NE(refusal().find("manifest.json: missing"), std::string::npos) << refusal();
}

TEST_F(ModelDirectory, RefusesACorruptManifest) {
  base::write_file_bytes(dir_ / "manifest.json", "{\"format\": 1, ");
  EXPECT_NE(refusal().find("manifest.json: not valid JSON"), std::string::npos) << refusal();
  set_manifest({{"format", kModelFormatVersion}});
  EXPECT_NE(refusal().find("manifest.json: corrupt manifest"), std::string::npos) << refusal();
}

TEST_F(ModelDirectory, RefusesAnotherFormatVersion) {
  nlohmann::json m = manifest();
  m["format"] = 99;
  set_manifest(m);
  EXPECT_NE(refusal().find("format version 99"), std::string::npos) << refusal();
}

TEST_F(ModelDirectory, RefusesAnAlteredFile) {
  std::string model = base::read_file_bytes(dir_ / "models" / "nb.model");
  model[model.size() / 2] ^= 1;
  base::write_file_bytes(dir_ / "models" / "nb.model", model);
  EXPECT_NE(refusal().find("nb.model: SHA-256 differs"), std::string::npos) << refusal();
}

TEST_F(ModelDirectory, RefusesAMissingFile) {
  fs::remove(dir_ / "ontology" / "tree_rules.ttl");
  EXPECT_NE(refusal().find("tree_rules.ttl: missing"), std::string::npos) << refusal();
}

TEST_F(ModelDirectory, RefusesAModelThatDoesNotLoad) {
  // A corrupt model whose manifest hash was updated to match: the loader itself refuses it.
  base::write_file_bytes(dir_ / "models" / "j48.model", "not a model\n");
  nlohmann::json m = manifest();
  for (auto& f : m["files"])
    if (f["path"] == "models/j48.model") f["sha256"] = base::sha256_hex("not a model\n");
  set_manifest(m);
  EXPECT_NE(refusal().find("j48.model"), std::string::npos) << refusal();
}

TEST_F(ModelDirectory, RefusesAModelOfAnotherFeatureSet) {
  // The extended set's fingerprint under the paper set's name: rows would not match the model.
  nlohmann::json m = manifest();
  m["feature_set"]["fingerprint"] = feature_fingerprint(FeatureSetKind::kExtended, {});
  set_manifest(m);
  EXPECT_NE(refusal().find("a model of other features"), std::string::npos) << refusal();
  m["feature_set"]["fingerprint"] = bundle_.fingerprint;
  m["feature_set"]["parameters"]["tick_hz"] = 20.0;
  set_manifest(m);
  EXPECT_NE(refusal().find("a model of other features"), std::string::npos) << refusal();
}

}  // namespace
}  // namespace faultbench::diagnosis
