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

#include "base/digest.h"
#include "base/directory_lock.h"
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
    // Not quiet: TrainingPrintsItsProgress reads the progress lines.
    const Result train =
        faultbench("train " + campaign.string() + " --out " + (*root_ / "model").string());
    ASSERT_EQ(train.exit_code, 0) << train.output;
    train_output_ = new std::string(train.output);
    const Result run = faultbench("run " FAULTBENCH_SOURCE_DIR
                                  "/scenarios/baseline_jackal.yaml "
                                  "--duration 3 -q --out " +
                                  (*root_ / "recorded").string());
    ASSERT_EQ(run.exit_code, 0) << run.output;
  }
  static void TearDownTestSuite() {
    fs::remove_all(*root_);
    delete root_;
    delete train_output_;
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
  static std::string* train_output_;
};

fs::path* ModelCli::root_ = nullptr;
std::string* ModelCli::train_output_ = nullptr;

// Training reports each stage as it starts and each run and model as it ends, with the time so
// far and the time left (one line each when stderr is not a terminal, as here).
TEST_F(ModelCli, TrainingPrintsItsProgressWithElapsedAndLeftTimes) {
  using ::testing::ContainsRegex;
  const std::string& out = *train_output_;
  EXPECT_THAT(out, HasSubstr("[train] runs 0 / 2\n"));
  EXPECT_THAT(out, ContainsRegex("\\[train\\] runs 1 / 2, [0-9]+:[0-9]{2} elapsed, about "
                                 "[0-9]+:[0-9]{2} left\n"));
  EXPECT_THAT(out, ContainsRegex("\\[train\\] runs 2 / 2, [0-9]+:[0-9]{2} elapsed\n"));
  EXPECT_THAT(out, HasSubstr("[train] models 0 / 2\n"));
  EXPECT_THAT(out, ContainsRegex("\\[train\\] models 1 / 2 \\((paper|extended)/j48\\), "
                                 "[0-9]+:[0-9]{2} elapsed, about [0-9]+:[0-9]{2} left\n"));
  EXPECT_THAT(out, ContainsRegex("\\[train\\] models 2 / 2 \\((paper|extended)/j48\\), "
                                 "[0-9]+:[0-9]{2} elapsed\n"));
}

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

// run.json and the run's report say what made the run: this faultbench, the command, the model.
TEST_F(ModelCli, ARunRecordsItsProvenanceInRunJsonAndItsReport) {
  const fs::path out = *root_ / "run_with_model";
  const std::string command = "run " FAULTBENCH_SOURCE_DIR
                              "/scenarios/baseline_jackal.yaml --duration 2 -q --model " +
                              (*root_ / "model").string() + " --out " + out.string();
  const Result r = faultbench(command);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json p = nlohmann::json::parse(slurp(out / "run.json")).at("provenance");
  EXPECT_EQ(p["faultbench_version"], FAULTBENCH_VERSION);
  EXPECT_FALSE(p["source_commit"].get<std::string>().empty());
  EXPECT_THAT(p["command_line"].get<std::string>(), HasSubstr(command));
  EXPECT_TRUE(p["campaign"].is_null());
  EXPECT_EQ(p["model"]["dir"], (*root_ / "model").string());
  EXPECT_EQ(p["model"]["sha256"],
            faultbench::base::sha256_hex(slurp(*root_ / "model" / "manifest.json")));
  const std::string report = slurp(out / "report.md");
  EXPECT_THAT(report, HasSubstr("## Provenance"));
  EXPECT_THAT(report, HasSubstr("- command line: "));
  EXPECT_THAT(report, HasSubstr(p["model"]["sha256"].get<std::string>()));
  // Without a model nothing was in the loop, and run.json says so.
  const nlohmann::json recorded = nlohmann::json::parse(slurp(*root_ / "recorded" / "run.json"));
  EXPECT_TRUE(recorded.at("provenance").at("model").is_null());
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
  // What each column counts, and the lidar's 1 s target beside its medians.
  EXPECT_THAT(report, HasSubstr("## What each column counts"));
  EXPECT_THAT(report, HasSubstr("| false alarms / h | persistent diagnoses of a fault"));
  EXPECT_THAT(report, HasSubstr("## Latency targets"));
  EXPECT_THAT(report, HasSubstr("| lidarIntercept_jackal | <= 1.0 |"));
  // A recorded run names its campaign and model, as the campaign's results do.
  const nlohmann::json run_provenance =
      nlohmann::json::parse(slurp(out / "runs" / "lidarIntercept_jackal" / "run.json"))
          .at("provenance");
  EXPECT_EQ(run_provenance["campaign"], "tiny");
  EXPECT_EQ(run_provenance["model"]["sha256"], results["provenance"]["model_sha256"]);
  EXPECT_THAT(run_provenance["command_line"].get<std::string>(), HasSubstr("campaign "));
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

// The user's diagnoser in a campaign: scored on every mission beside the four, in every table.
TEST_F(ModelCli, ACampaignScoresAnExternalDiagnoserBesideTheFour) {
  const fs::path out = *root_ / "campaign_external";
  const Result r = faultbench(
      "campaign " + (*root_ / "tiny.yaml").string() + " --no-train --no-render -q --model " +
      (*root_ / "model").string() + " --out " + out.string() +
      " --diagnoser-cmd '/usr/bin/python3 " FAULTBENCH_SOURCE_DIR
      "/examples/diagnosers/topic_rate_watchdog.py' --diagnoser-name watchdog");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json results = nlohmann::json::parse(slurp(out / "results.json"));
  const nlohmann::json& watchdog = results.at("diagnosers").at("watchdog");
  EXPECT_EQ(watchdog.at("runs"), 2);
  EXPECT_EQ(watchdog.at("cases").at("lidarIntercept_jackal").at("detected"), 1);
  EXPECT_EQ(watchdog.at("cases").at("baseline_jackal").at("false_alarms_per_hour"), 0.0);
  EXPECT_EQ(results.at("diagnosers").at("two_tier").at("runs"), 2);
  EXPECT_THAT(slurp(out / "results.md"), HasSubstr("\n## watchdog\n"));
  // One that crashes is named for each run, quiet or not, and scored as it did: no detection.
  const fs::path crashed = *root_ / "campaign_crashing";
  const Result c = faultbench("campaign " + (*root_ / "tiny.yaml").string() +
                              " --no-train --no-render -q --model " + (*root_ / "model").string() +
                              " --out " + crashed.string() + " --diagnoser-cmd 'exit 3'");
  ASSERT_EQ(c.exit_code, 0) << c.output;
  EXPECT_THAT(c.output,
              HasSubstr("faultbench: note: lidarIntercept_jackal seed 2: external: ended"));
  const nlohmann::json crashed_results = nlohmann::json::parse(slurp(crashed / "results.json"));
  EXPECT_EQ(crashed_results.at("diagnosers").at("external").at("runs"), 2);
  EXPECT_EQ(crashed_results.at("diagnosers").at("external").at("detected"), 0);
  const Result named =
      faultbench("campaign " + (*root_ / "tiny.yaml").string() + " --out " +
                 (*root_ / "never").string() + " --diagnoser-cmd cat --diagnoser-name kb_only");
  EXPECT_EQ(named.exit_code, 2) << named.output;
  EXPECT_THAT(named.output, HasSubstr("--diagnoser-name kb_only: a built-in diagnoser's name"));
  EXPECT_FALSE(fs::exists(*root_ / "never" / "model")) << "refused before any training";
}

TEST_F(ModelCli, ASecondCampaignIntoADirectoryInUseIsRefusedAndTouchesNothing) {
  const fs::path out = *root_ / "campaign_in_use";
  fs::create_directories(out);
  std::ofstream(out / "results.sqlite") << "the running campaign's";
  const std::string campaign = "campaign " + (*root_ / "tiny.yaml").string() +
                               " --no-train --no-render -q --model " + (*root_ / "model").string();
  const fs::path done = *root_ / "campaign_done";  // a finished one, to merge
  ASSERT_EQ(faultbench(campaign + " --out " + done.string()).exit_code, 0);
  const faultbench::base::DirectoryLock running(out.string(), "campaign");  // as its holder
  const Result r = faultbench(campaign + " --out " + out.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output,
              HasSubstr(out.string() + ": another faultbench campaign is writing it now"));
  EXPECT_EQ(slurp(out / "results.sqlite"), "the running campaign's");
  const Result merge = faultbench("campaign merge " + done.string() + " --out " + out.string());
  EXPECT_EQ(merge.exit_code, 2) << merge.output;
  EXPECT_THAT(merge.output, HasSubstr("another faultbench campaign is writing it now"));
}

TEST_F(ModelCli, AModelOfAnotherFeatureSetIsRefused) {
  const fs::path model = copy_model("other-set");
  nlohmann::json manifest = nlohmann::json::parse(slurp(model / "manifest.json"));
  manifest["feature_set"]["name"] = "paper";  // the extended set's fingerprint stays
  std::ofstream(model / "manifest.json") << manifest.dump(2);
  expect_refused(model, "manifest.json: feature fingerprint");
}

// A copy of the recorded run, without its run.json, as a real robot's export would come.
fs::path copy_recording(const fs::path& from, const fs::path& to) {
  fs::remove_all(to);
  fs::create_directories(to);
  for (const auto& entry : fs::directory_iterator(from)) {
    if (entry.path().extension() == ".csv") fs::copy(entry.path(), to / entry.path().filename());
  }
  return to;
}

// Every stamp column (%time and each *.stamp) of every CSV of dir moved on by offset_ns.
void shift_stamps(const fs::path& dir, std::int64_t offset_ns) {
  for (const auto& entry : fs::directory_iterator(dir)) {
    std::istringstream in(slurp(entry.path()));
    std::ostringstream out;
    std::string line;
    std::vector<bool> stamp;
    while (std::getline(in, line)) {
      std::vector<std::string> cells;
      std::stringstream cs(line);
      for (std::string c; std::getline(cs, c, ',');) cells.push_back(c);
      if (stamp.empty()) {
        for (const std::string& c : cells) {
          stamp.push_back(c == "%time" || (c.size() > 6 && c.ends_with(".stamp")));
        }
      } else {
        for (std::size_t i = 0; i < cells.size() && i < stamp.size(); ++i) {
          if (stamp[i] && !cells[i].empty()) {
            cells[i] = std::to_string(std::stoll(cells[i]) + offset_ns);
          }
        }
      }
      for (std::size_t i = 0; i < cells.size(); ++i) out << (i ? "," : "") << cells[i];
      out << '\n';
    }
    std::ofstream(entry.path()) << out.str();
  }
}

TEST_F(ModelCli, DiagnoseRefusesADirectoryWithoutTelemetry) {
  const fs::path dir = *root_ / "no_telemetry";
  fs::create_directories(dir);
  std::ofstream(dir / "notes.txt") << "not telemetry\n";
  const Result r =
      faultbench("diagnose " + dir.string() + " --model " + (*root_ / "model").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr(dir.string() + ": no telemetry: no file is a known topic's CSV"));
}

TEST_F(ModelCli, DiagnoseListsMisnamedFilesAndRefusesMissingTopicsTheModelReads) {
  const fs::path dir = copy_recording(*root_ / "recorded", *root_ / "misnamed");
  fs::rename(dir / "odometry-filtered.csv", dir / "odometry_filtered.csv");
  fs::rename(dir / "imu-data.csv", dir / "imu.csv");
  const std::string diagnose =
      "diagnose " + dir.string() + " --model " + (*root_ / "model").string();
  const Result refused = faultbench(diagnose);
  EXPECT_EQ(refused.exit_code, 2) << refused.output;
  EXPECT_THAT(refused.output, HasSubstr("odometry_filtered.csv: unknown topic, skipped (did you "
                                        "mean odometry-filtered.csv?)"));
  EXPECT_THAT(refused.output, HasSubstr("imu.csv: unknown topic, skipped\n"));
  EXPECT_THAT(refused.output,
              HasSubstr(": the model reads topics the run lacks: imu/data (imu-data.csv), "
                        "odometry/filtered (odometry-filtered.csv); give --allow-missing TOPIC"));

  const Result one = faultbench(diagnose + " --allow-missing imu/data");
  EXPECT_EQ(one.exit_code, 2) << one.output;
  EXPECT_THAT(one.output, HasSubstr("reads a topic the run lacks: odometry/filtered ("));

  const Result allowed =
      faultbench(diagnose + " --allow-missing imu/data --allow-missing odometry/filtered");
  EXPECT_EQ(allowed.exit_code, 0) << allowed.output;
  EXPECT_THAT(allowed.output, HasSubstr("note: diagnosing without odometry/filtered"));
  EXPECT_THAT(allowed.output, HasSubstr("ml_only"));

  const Result unknown = faultbench(diagnose + " --allow-missing imu");
  EXPECT_EQ(unknown.exit_code, 2) << unknown.output;
  EXPECT_THAT(unknown.output, HasSubstr("--allow-missing imu: not a topic faultbench reads"));
}

TEST_F(ModelCli, DiagnoseShowsUnixStampsFromTheFirstMessageWithTheSameDiagnoses) {
  const fs::path sim = copy_recording(*root_ / "recorded", *root_ / "sim_clock");
  const fs::path epoch = copy_recording(*root_ / "recorded", *root_ / "unix_clock");
  // 2025-12-22T10:40:00Z, a whole number of ticks, so the ticks fall as on the simulated clock.
  const std::int64_t offset_ns = 1'766'400'000'000'000'000;
  shift_stamps(epoch, offset_ns);
  const std::string model = " --model " + (*root_ / "model").string() + " --json";
  const Result a = faultbench("diagnose " + sim.string() + model);
  const Result b = faultbench("diagnose " + epoch.string() + model);
  ASSERT_EQ(a.exit_code, 0) << a.output;
  ASSERT_EQ(b.exit_code, 0) << b.output;
  // The notes go to stderr, before the JSON on stdout.
  const nlohmann::json ja = nlohmann::json::parse(a.output.substr(a.output.find('{')));
  const nlohmann::json jb = nlohmann::json::parse(b.output.substr(b.output.find('{')));
  EXPECT_EQ(ja["time_origin_ns"], 0);
  const std::int64_t origin = jb["time_origin_ns"];
  EXPECT_GE(origin, offset_ns);
  EXPECT_LT(origin, offset_ns + 1'000'000'000);
  EXPECT_THAT(jb["notes"].dump(), HasSubstr("stamps are UNIX time; times are from the first "
                                            "message, at 2025-12-22T10:40:00."));
  const double origin_s = static_cast<double>(origin - offset_ns) * 1e-9;
  ASSERT_EQ(ja["diagnosers"].size(), jb["diagnosers"].size());
  for (std::size_t d = 0; d < ja["diagnosers"].size(); ++d) {
    const nlohmann::json& ca = ja["diagnosers"][d]["changes"];
    const nlohmann::json& cb = jb["diagnosers"][d]["changes"];
    ASSERT_EQ(ca.size(), cb.size()) << d;
    ASSERT_GT(ca.size(), 0u);
    for (std::size_t k = 0; k < ca.size(); ++k) {
      EXPECT_NEAR(cb[k]["time_s"].get<double>() + origin_s, ca[k]["time_s"].get<double>(), 1e-6);
      EXPECT_EQ(cb[k]["fault_class"], ca[k]["fault_class"]);
      EXPECT_EQ(cb[k]["confidence"], ca[k]["confidence"]) << ja["diagnosers"][d]["name"];
    }
  }
}

// The diagnoses and scores of a --json diagnose, without the CPU and wall times of the ticks.
nlohmann::json diagnoses(const Result& r) {
  nlohmann::json j = nlohmann::json::parse(r.output.substr(r.output.find('{'))).at("diagnosers");
  for (auto& d : j) {
    if (!d.contains("score")) continue;
    d["score"].erase("tick_cpu_p99_s");
    d["score"].erase("tick_wall_p99_s");
  }
  return j;
}

// A run's run.bag replays as its CSV directory does, and is scored against the run.json beside it.
TEST_F(ModelCli, DiagnoseReadsARunsBagAsItsCsvDirectory) {
  const std::string model = " --model " + (*root_ / "model").string() + " --json";
  const Result csv = faultbench("diagnose " + (*root_ / "recorded").string() + model);
  const Result bag = faultbench("diagnose " + (*root_ / "recorded" / "run.bag").string() + model);
  ASSERT_EQ(csv.exit_code, 0) << csv.output;
  ASSERT_EQ(bag.exit_code, 0) << bag.output;
  ASSERT_GT(diagnoses(csv)[0]["ticks"].get<int>(), 20);
  EXPECT_TRUE(diagnoses(bag)[0].contains("score"));
  EXPECT_EQ(diagnoses(bag), diagnoses(csv));
}

// A real robot's bag, written by python3-rosbag, with its EKF's output under /odom: refused with
// the topic named, then read with --remap as the bench's own recording.
TEST_F(ModelCli, DiagnoseReadsABagOfAnotherWriterWithItsTopicsRemapped) {
  const fs::path robot = *root_ / "robot_log";
  fs::create_directories(robot);
  const fs::path bag = robot / "jackal_2025-12-22.bag";
  const Result rewrite = cli_tests::run_command(
      "/usr/bin/python3 -c \"import rosbag, sys\n"
      "with rosbag.Bag(sys.argv[2], 'w') as out:\n"
      "    for topic, msg, t in rosbag.Bag(sys.argv[1]).read_messages():\n"
      "        if topic != '/ground_truth':\n"
      "            out.write('/odom' if topic == '/odometry/filtered' else topic, msg, t)\" " +
      (*root_ / "recorded" / "run.bag").string() + " " + bag.string());
  ASSERT_EQ(rewrite.exit_code, 0) << rewrite.output;
  const std::string diagnose =
      "diagnose " + bag.string() + " --model " + (*root_ / "model").string() + " --json";
  const Result refused = faultbench(diagnose);
  EXPECT_EQ(refused.exit_code, 2) << refused.output;
  EXPECT_THAT(refused.output, HasSubstr(bag.string() + ": the model reads a topic the run lacks: "
                                                       "odometry/filtered (/odometry/filtered)"));
  EXPECT_THAT(refused.output, HasSubstr("--remap TOPIC:=/NAME"));
  EXPECT_THAT(refused.output, HasSubstr("/odom, /tf, /tf_static"));

  const Result read = faultbench(diagnose + " --remap /odometry/filtered:=/odom");
  ASSERT_EQ(read.exit_code, 0) << read.output;
  const Result csv = faultbench("diagnose " + (*root_ / "recorded").string() + " --model " +
                                (*root_ / "model").string() + " --json");
  nlohmann::json expected = diagnoses(csv);
  for (auto& d : expected) d.erase("score");  // no run.json beside a robot's bag
  EXPECT_EQ(diagnoses(read), expected);

  const Result bad = faultbench(diagnose + " --remap /odom");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_THAT(bad.output, HasSubstr("--remap /odom: not FROM:=TO"));
}

// A stamp a century ahead (a corrupt bag's or CSV's) is left out with a note, not ticked
// through: 0.1 s ticks up to it would never end.
TEST_F(ModelCli, DiagnoseLeavesOutAStampFarAheadOfTheRest) {
  const fs::path dir = copy_recording(*root_ / "recorded", *root_ / "far_stamp");
  std::string text = slurp(dir / "status.csv");
  const std::string last = text.substr(text.rfind('\n', text.size() - 2) + 1);
  std::ofstream(dir / "status.csv", std::ios::app)
      << "3155760000000000000" << last.substr(last.find(','));
  const Result r = faultbench("diagnose " + dir.string() + " --model " +
                              (*root_ / "model").string() + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("1 message stamped more than an hour after all before (the first "
                                  "at 3155760000.000 s) left out as corrupt stamps"));
  EXPECT_LT(diagnoses(r)[0]["ticks"].get<int>(), 100);
}

TEST_F(ModelCli, ACorruptModelFileIsRefused) {
  const fs::path model = copy_model("corrupt");
  std::string text = slurp(model / "models" / "j48.model");
  text.resize(text.size() / 2);
  std::ofstream(model / "models" / "j48.model") << text;
  expect_refused(model, "j48.model");
}

}  // namespace
