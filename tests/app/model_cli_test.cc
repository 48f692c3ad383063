// The model commands as a user meets them: a tiny model trained by `faultbench train`, then a
// model directory from another feature set and a corrupt model file refused by `diagnose` and
// `run --model` with one line naming the file, exit code 2.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "tests/app/run_faultbench.h"
#include "tests/renders/report_links.h"

namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

using Result = cli_tests::CliResult;
Result faultbench(const std::string& args) { return cli_tests::run_faultbench(args); }

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

class ModelCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = new fs::path(fs::temp_directory_path() /
                         ("faultbench_model_cli_" + std::to_string(::getpid())));
    fs::remove_all(*root_);
    fs::create_directories(*root_);
    const fs::path campaign = *root_ / "tiny.yaml";
    std::ofstream(campaign) << "name: tiny\nscenario_dir: " FAULTBENCH_SOURCE_DIR "/scenarios\n"
                            << "scenarios: [baseline_jackal, lidarIntercept_jackal]\n"
                            << "duration: 12\ntraining: {seeds: [1], onsets: [{time: 6}]}\n"
                            << "evaluation: {seeds: [2], onsets: [{time: 6}]}\nalgorithms: [j48]\n";
    const Result train =
        faultbench("train " + campaign.string() + " --out " + (*root_ / "model").string() + " -q");
    ASSERT_EQ(train.exit_code, 0) << train.output;
    const Result run = faultbench("run " FAULTBENCH_SOURCE_DIR
                                  "/scenarios/baseline_jackal.yaml "
                                  "--duration 3 -q --out " +
                                  (*root_ / "recorded").string());
    ASSERT_EQ(run.exit_code, 0) << run.output;
  }
  static void TearDownTestSuite() {
    fs::remove_all(*root_);
    delete root_;
  }
  // A copy of the trained model to break.
  fs::path copy_model(const std::string& name) {
    const fs::path dir = *root_ / name;
    fs::remove_all(dir);
    fs::copy(*root_ / "model", dir, fs::copy_options::recursive);
    return dir;
  }
  void expect_refused(const fs::path& model, const std::string& file) {
    for (const std::string& command :
         {"diagnose " + (*root_ / "recorded").string() + " --model " + model.string(),
          "run " FAULTBENCH_SOURCE_DIR "/scenarios/baseline_jackal.yaml --duration 2 -q --model " +
              model.string()}) {
      const Result r = faultbench(command);
      EXPECT_EQ(r.exit_code, 2) << command << "\n" << r.output;
      EXPECT_THAT(r.output, HasSubstr(file)) << command;
      EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
    }
  }
  static fs::path* root_;
};

fs::path* ModelCli::root_ = nullptr;

TEST_F(ModelCli, TrainWritesTheModelDirectoryAndDiagnoseUsesIt) {
  EXPECT_TRUE(fs::exists(*root_ / "model" / "manifest.json"));
  EXPECT_TRUE(fs::exists(*root_ / "model" / "models" / "j48.model"));
  EXPECT_TRUE(fs::exists(*root_ / "model" / "ontology" / "tree_rules.ttl"));
  EXPECT_TRUE(fs::exists(*root_ / "model" / "ontology" / "envelope_rules.ttl"));
  EXPECT_TRUE(fs::exists(*root_ / "model" / "datasets" / "extended-train.arff"));
  EXPECT_TRUE(fs::exists(*root_ / "model" / "datasets" / "paper-test.csv"));
  const Result r = faultbench("diagnose " + (*root_ / "recorded").string() + " --model " +
                              (*root_ / "model").string() + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json out = nlohmann::json::parse(r.output);
  ASSERT_EQ(out.at("diagnosers").size(), 4u);
  EXPECT_EQ(out["diagnosers"][0]["name"], "two_tier");
  EXPECT_EQ(out["diagnosers"][3]["name"], "ros_baseline");
  EXPECT_EQ(out["diagnosers"][0]["score"]["diagnosed_class"], "Normal");
}

TEST_F(ModelCli, ACampaignEvaluatesEveryDiagnoserAndResumesWhereItStopped) {
  const std::string args = (*root_ / "tiny.yaml").string() + " --no-train --model " +
                           (*root_ / "model").string() + " --out " + (*root_ / "campaign").string();
  const Result first = faultbench("campaign " + args);
  ASSERT_EQ(first.exit_code, 0) << first.output;
  EXPECT_THAT(first.output, HasSubstr("2 runs to do (0 done before)"));
  const nlohmann::json results = nlohmann::json::parse(slurp(*root_ / "campaign" / "results.json"));
  for (const char* d : {"two_tier", "ml_only", "kb_only", "ros_baseline"}) {
    EXPECT_EQ(results["diagnosers"][d]["runs"], 2) << d;
    EXPECT_EQ(results["diagnosers"][d]["cases"]["lidarIntercept_jackal"]["runs"], 1) << d;
  }
  EXPECT_TRUE(fs::exists(*root_ / "campaign" / "results.md"));
  // The report, its plots, and the first run of each case rendered whole with its own report.
  const fs::path out = *root_ / "campaign";
  for (const char* f :
       {"report.md", "report.html", "plots/confusion_two_tier.png", "plots/latency.svg",
        "plots/tick_time.png", "plots/kb_scale.png", "runs/baseline_jackal/report.html",
        "runs/lidarIntercept_jackal/run.json", "runs/lidarIntercept_jackal/frames/onset_top.png"}) {
    EXPECT_TRUE(fs::exists(out / f)) << f;
  }
  const std::string report = slurp(out / "report.md");
  const auto links = faultbench::renders::report_links(report, slurp(out / "report.html"));
  EXPECT_GT(links.size(), 20u);
  for (const std::string& l : links) EXPECT_TRUE(fs::exists(out / l)) << l;
  EXPECT_THAT(report, HasSubstr("[runs/lidarIntercept_jackal: report]"
                                "(runs/lidarIntercept_jackal/report.html)"));
  EXPECT_THAT(report, HasSubstr("| lidarIntercept_jackal | two_tier | 1 |"));
  const Result again = faultbench("campaign " + args + " --resume");
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_THAT(again.output, HasSubstr("0 runs to do (2 done before)"));
  const nlohmann::json resumed = nlohmann::json::parse(slurp(*root_ / "campaign" / "results.json"));
  EXPECT_EQ(resumed["diagnosers"]["two_tier"]["runs"], 2);
}

TEST_F(ModelCli, ACampaignWithNoRenderWritesResultsOnly) {
  const fs::path out = *root_ / "campaign_no_render";
  const Result r = faultbench("campaign " + (*root_ / "tiny.yaml").string() +
                              " --no-train --no-render -q --model " + (*root_ / "model").string() +
                              " --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(out / "results.json"));
  for (const char* absent : {"report.md", "report.html", "plots", "runs"}) {
    EXPECT_FALSE(fs::exists(out / absent)) << absent;
  }
}

TEST_F(ModelCli, AModelOfAnotherFeatureSetIsRefused) {
  const fs::path model = copy_model("other-set");
  nlohmann::json manifest = nlohmann::json::parse(slurp(model / "manifest.json"));
  manifest["feature_set"]["name"] = "paper";  // the extended set's fingerprint stays
  std::ofstream(model / "manifest.json") << manifest.dump(2);
  expect_refused(model, "manifest.json: feature fingerprint");
}

TEST_F(ModelCli, ACorruptModelFileIsRefused) {
  const fs::path model = copy_model("corrupt");
  std::string text = slurp(model / "models" / "j48.model");
  text.resize(text.size() / 2);
  std::ofstream(model / "models" / "j48.model") << text;
  expect_refused(model, "j48.model");
}

}  // namespace
