// The command line as a user meets it: help, exit codes, one-line errors, outputs.

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <utility>
#include <vector>

#include "tests/app/run_faultbench.h"
#include "tests/scratch.h"

namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

using Result = cli_tests::CliResult;
Result faultbench(const std::string& args) { return cli_tests::run_faultbench(args); }

// Files are named by this process too: ctest runs these tests side by side, each in its own
// process, and two tests writing one path would race.
std::string write_file(const std::string& name, const std::string& text) {
  const std::string path = test_scratch::scratch_path(name);
  std::ofstream(path) << text;
  return path;
}

const std::string kRobot = std::string(FAULTBENCH_SOURCE_DIR) + "/robots/jackal.yaml";
const std::string kScenarios = std::string(FAULTBENCH_SOURCE_DIR) + "/scenarios";

}  // namespace

TEST(Cli, HelpListsTheRunCommandAndExitsZero) {
  const Result r = faultbench("--help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_THAT(r.output, HasSubstr("run"));
  const Result run = faultbench("run --help");
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_THAT(run.output, HasSubstr("--out"));
  EXPECT_THAT(run.output, HasSubstr("--seed"));
}

TEST(Cli, VersionPrintsTheVersion) {
  const Result r = faultbench("--version");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_THAT(r.output, HasSubstr("faultbench " FAULTBENCH_VERSION));
}

TEST(Cli, UsageErrorsExitWithTwo) {
  EXPECT_EQ(faultbench("").exit_code, 2);
  EXPECT_EQ(faultbench("fly").exit_code, 2);
  EXPECT_EQ(faultbench("run /nonexistent/scenario.yaml").exit_code, 2);
}

TEST(Cli, AnUnknownCommandIsNamed) {
  const Result r = faultbench("bogus");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output,
              HasSubstr("faultbench: error: unknown command 'bogus' (the commands: run,"));
}

TEST(Cli, ADurationOrASeedThatIsNotOneIsRefusedSayingWhy) {
  const std::string scenario = kScenarios + "/baseline_jackal.yaml";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--duration nan", "not a finite number of seconds: 'nan'"},
      {"--duration abc", "not a number of seconds: 'abc'"},
      {"--duration -5", "must be more than 0 s, not -5"},
      {"--duration 0", "must be more than 0 s, not 0"},
      {"--seed -1", "not '-1'"},
      {"--seed 18446744073709551616", "at most 18446744073709551615 (2^64 - 1)"},
      {"--seed 1e23", "not '1e23'"}};
  for (const auto& [option, message] : cases) {
    const Result r = faultbench("run " + scenario + " --no-telemetry " + option);
    EXPECT_EQ(r.exit_code, 2) << option;
    EXPECT_THAT(r.output, HasSubstr(message)) << option;
    EXPECT_LT(r.output.size(), 400u) << option << ": " << r.output;
  }
}

TEST(Cli, BadScenarioKeyIsOneLineNamingFileLineAndKeyAndWritesNothing) {
  const std::string path =
      write_file("typo.yaml", "name: typo\nrobot: " + kRobot +
                                  "\nfaults:\n  - type: imu_loss\n    onsett: {lap: 1}\n");
  const std::string out = test_scratch::scratch_path("typo_out");
  fs::remove_all(out);
  const Result r = faultbench("run " + path + " --out " + out);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.output,
            "faultbench: error: " + path + ":5:5: faults[0].onsett: unknown key 'onsett'\n");
  EXPECT_FALSE(fs::exists(out));
  EXPECT_FALSE(fs::exists(out + ".partial"));
}

TEST(Cli, ADeviceOrAFifoGivenAsAFileIsRefusedAtOnce) {
  const Result zero = faultbench("run /dev/zero");
  EXPECT_EQ(zero.exit_code, 2);
  EXPECT_EQ(zero.output,
            "faultbench: error: /dev/zero: cannot read scenario file: not a regular file (a "
            "directory, device or FIFO)\n");
  const std::string scenario = write_file("robot_zero.yaml", "name: z\nrobot: /dev/urandom\n");
  const Result r = faultbench("run " + scenario + " --duration 1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("/dev/urandom: cannot read YAML file: not a regular file"));
}

TEST(Cli, BrokenUrdfIsNamedWithExitTwo) {
  const std::string urdf = write_file("broken.urdf", "<robot name='x'><link name='a'>");
  const std::string robot = write_file("broken_robot.yaml", "urdf: " + urdf + "\n");
  const std::string path =
      write_file("broken_robot_scenario.yaml", "name: b\nrobot: " + robot + "\n");
  const Result r = faultbench("run " + path);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr(urdf + ": invalid URDF"));
}

TEST(Cli, RunWritesRosbagStyleCsvPerTopicAndRunJson) {
  const std::string out = test_scratch::scratch_path("cli_run");
  fs::remove_all(out);
  const Result r = faultbench("run " + std::string(FAULTBENCH_SOURCE_DIR) +
                              "/scenarios/imuIntercept_jackal.yaml --duration 3 -q --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("scenario      imuIntercept_jackal"));
  EXPECT_THAT(r.output, HasSubstr("localisation  error mean"));
  for (const char* file :
       {"cmd_drive.csv", "cmd_vel.csv", "diagnostics.csv", "feedback.csv",
        "jackal_velocity_controller-cmd_vel.csv", "jackal_velocity_controller-odom.csv",
        "move_base-current_goal.csv", "move_base-feedback.csv", "move_base-status.csv",
        "odometry-filtered.csv", "status.csv", "imu-data.csv", "scan.csv", "ground_truth.csv",
        "run.json"}) {
    EXPECT_TRUE(fs::exists(fs::path(out) / file)) << file;
  }
  std::ifstream odom(fs::path(out) / "odometry-filtered.csv");
  std::string header;
  std::getline(odom, header);
  EXPECT_EQ(header.rfind("%time,field.header.seq,field.header.stamp,field.header.frame_id,", 0),
            0u);
  // The plots come by default, whole: no plots.partial is left.
  for (const char* plot : {"wheels", "currents", "ekf", "scan", "goal_status", "trajectory"}) {
    for (const char* ext : {".png", ".svg"}) {
      EXPECT_TRUE(fs::exists(fs::path(out) / "plots" / (std::string(plot) + ext))) << plot << ext;
    }
  }
  EXPECT_FALSE(fs::exists(fs::path(out) / "plots.partial"));
  // And the renders: the fault never acts in 3 s, so the end is the one moment.
  EXPECT_TRUE(fs::exists(fs::path(out) / "frames" / "end_top.png"));
  EXPECT_TRUE(fs::exists(fs::path(out) / "frames" / "end_chase.png"));
  EXPECT_FALSE(fs::exists(fs::path(out) / "frames.partial"));
  // And the report, in both formats.
  EXPECT_TRUE(fs::exists(fs::path(out) / "report.md"));
  EXPECT_TRUE(fs::exists(fs::path(out) / "report.html"));
}

TEST(Cli, RunRefusesVideoWithNoRender) {
  const Result r =
      faultbench("run " + std::string(FAULTBENCH_SOURCE_DIR) +
                 "/scenarios/baseline_jackal.yaml --duration 1 -q --no-render --video");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("--no-render excludes --video"));
}

TEST(Cli, RunWithoutOutSaysThatNothingIsWritten) {
  const Result r = faultbench("run " + kScenarios + "/baseline_jackal.yaml --duration 1 -q");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("output        none: without --out DIR no telemetry"));
}

// A model given to a campaign that trains its own would go unused: refused before training.
TEST(Cli, ACampaignGivenAModelToEvaluateButNotToldNoTrainIsRefused) {
  const std::string out = test_scratch::scratch_path("no_train");
  fs::remove_all(out);
  const Result r =
      faultbench("campaign " + kScenarios + "/paper.yaml --model some/model --out " + out);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("--model some/model is evaluated only with --no-train"));
  EXPECT_FALSE(fs::exists(out));
}

// The shipped example diagnoser, in the loop of a live run and on its recording offline: the
// same diagnosis both times, scored as the bench's own are.
TEST(Cli, AnExternalDiagnoserIsScoredLiveAndOfflineAlike) {
  const std::string out = test_scratch::scratch_path("external");
  fs::remove_all(out);
  const std::string diagnoser = "--diagnoser-cmd '/usr/bin/python3 " FAULTBENCH_SOURCE_DIR
                                "/examples/diagnosers/topic_rate_watchdog.py'";
  const Result live =
      faultbench("run " + kScenarios + "/lidarIntercept_jackal.yaml --duration 40 " +
                 "-q --no-render --out " + out + " " + diagnoser);
  ASSERT_EQ(live.exit_code, 0) << live.output;
  EXPECT_THAT(live.output, HasSubstr("diagnoser     external: detected, latency 0.52 s, isolated, "
                                     "diagnosed AbNormalLidarIntercept, false alarms 0"));
  // Alone, it was the one in the loop: its change of plan reached the robot.
  EXPECT_THAT(live.output, HasSubstr("closed loop   1 actions sent"));
  EXPECT_THAT(fs::exists(out + "/run.json") ? std::string("run.json") : "", HasSubstr("run.json"));
  const Result offline = faultbench("diagnose " + out + " " + diagnoser + " --json");
  ASSERT_EQ(offline.exit_code, 0) << offline.output;
  EXPECT_THAT(offline.output, HasSubstr("\"name\": \"external\""));
  EXPECT_THAT(offline.output, HasSubstr("\"latency_s\": 0.518"));
  fs::remove_all(out);
}

// One that fails never fails the run: it is named, and its ticks are scored as Normal.
TEST(Cli, AnExternalDiagnoserThatCrashesIsReportedAndTheRunGoesOn) {
  const std::string out = test_scratch::scratch_path("crashing");
  const Result r = faultbench("run " + kScenarios + "/baseline_jackal.yaml --duration 2 -q " +
                              "--diagnoser-cmd 'exit 3' --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream report(out + "/report.md");
  const std::string text((std::istreambuf_iterator<char>(report)), {});
  EXPECT_THAT(text, HasSubstr("## Problems of the diagnosers\n\n- external: ended before the "));
  EXPECT_THAT(r.output, HasSubstr("problem       external: ended before the "));
  EXPECT_THAT(r.output, HasSubstr("exit status 3"));
  EXPECT_THAT(r.output, HasSubstr("diagnoser     external: fault-free run"));
  const Result neither = faultbench("diagnose " + kScenarios);
  EXPECT_EQ(neither.exit_code, 2);
  EXPECT_THAT(neither.output, HasSubstr("give --model MODELDIR, --diagnoser-cmd COMMAND or both"));
}

TEST(Cli, RunWithNoRenderWritesNoPlotsRendersOrReport) {
  const std::string out = test_scratch::scratch_path("cli_run_no_render");
  fs::remove_all(out);
  const Result r =
      faultbench("run " + std::string(FAULTBENCH_SOURCE_DIR) +
                 "/scenarios/baseline_jackal.yaml --duration 1 -q --no-render --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(fs::path(out) / "run.json"));
  EXPECT_FALSE(fs::exists(fs::path(out) / "plots"));
  EXPECT_FALSE(fs::exists(fs::path(out) / "frames"));
  EXPECT_FALSE(fs::exists(fs::path(out) / "report.md"));
}

const std::string kGlass = std::string(FAULTBENCH_SOURCE_DIR) + "/ml/data/glass.arff";

TEST(CliMl, EvaluatePrintsTable2RowsPerAlgorithm) {
  const Result r = faultbench("ml evaluate " + kGlass + " --algorithms j48,nb");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("10-fold cross-validation, seed 1"));
  // Weka 3.6's figures for J48 and Naive Bayes on glass.
  EXPECT_THAT(
      r.output,
      HasSubstr("j48          66.8224      33.1776  0.5500  0.1026  0.2897   48.4507   89.2727"));
  EXPECT_THAT(
      r.output,
      HasSubstr("nb           48.5981      51.4019  0.3168  0.1541  0.3399   72.7766  104.7431"));
}

TEST(CliMl, EvaluateJsonHasTheTable2Keys) {
  const Result r = faultbench("ml evaluate " + kGlass + " --algorithms j48 --json");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  for (const char* key :
       {"\"algorithm\": \"j48\"", "\"correct_pct\"", "\"incorrect_pct\"", "\"kappa\"", "\"mae\"",
        "\"rmse\"", "\"rae_pct\"", "\"rrse_pct\"", "\"build_seconds\""}) {
    EXPECT_THAT(r.output, HasSubstr(key));
  }
  EXPECT_THAT(r.output, HasSubstr("66.822429906"));
  // Weka's per-class detail for J48 on glass: headlamps recall 23 / 29.
  EXPECT_THAT(r.output, HasSubstr("\"class\": \"headlamps\""));
  EXPECT_THAT(r.output, HasSubstr("\"recall\": 0.793103448"));
}

// Weka 3.8's blocks, in its order, for each algorithm; with --json as well it is one or the other.
TEST(CliMl, EvaluateWekaPrintsWekasBlocksAndTheJsonHasMccRocAndPrc) {
  const Result r = faultbench("ml evaluate " + kGlass + " --algorithms j48,nb --weka");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  std::size_t at = 0;
  for (const char* heading :
       {"=== j48 ===", "=== Stratified cross-validation ===\n=== Summary ===",
        "Correctly Classified Instances         143               66.8224 %",
        "=== Detailed Accuracy By Class ===", "MCC      ROC Area  PRC Area  Class",
        "=== Confusion Matrix ===", " 50 15  3  0  0  1  1 |  a = build wind float",
        "=== nb ===", "Correctly Classified Instances         104               48.5981 %"}) {
    const std::size_t next = r.output.find(heading, at);
    EXPECT_NE(next, std::string::npos) << heading;
    if (next != std::string::npos) at = next;
  }
  const Result split = faultbench("ml evaluate " + kGlass + " --algorithms nb --split 66 --weka");
  EXPECT_THAT(split.output, HasSubstr("=== Evaluation on test split ===\n=== Summary ==="));
  const Result json = faultbench("ml evaluate " + kGlass + " --algorithms j48 --json");
  for (const char* key :
       {"\"tp_rate\"", "\"fp_rate\"", "\"mcc\"", "\"roc_area\"", "\"prc_area\"", "\"weighted\""}) {
    EXPECT_THAT(json.output, HasSubstr(key));
  }
  EXPECT_THAT(json.output, HasSubstr("\"precision\": null"));  // the class with no instance
  EXPECT_EQ(faultbench("ml evaluate " + kGlass + " --weka --json").exit_code, 2);
}

// Weka's -c: the class attribute by number from 1, or first or last; one that cannot be a class
// is refused naming the file and why.
TEST(CliMl, TheClassAttributeIsChosenAsWekasDashC) {
  const std::string vote = std::string(FAULTBENCH_SOURCE_DIR) + "/ml/data/vote.arff";
  const Result first = faultbench("ml evaluate " + vote + " --algorithms nb -c first");
  EXPECT_EQ(first.exit_code, 0) << first.output;
  EXPECT_THAT(first.output, HasSubstr("class 'handicapped-infants'"));
  // Weka 3.6's `J48 -t vote.arff -c 2 -no-cv`, its tree as printed.
  const Result second = faultbench("ml tree " + vote + " --class 2");
  EXPECT_EQ(second.exit_code, 0) << second.output;
  std::ifstream weka(FAULTBENCH_SOURCE_DIR "/tests/ml/weka36/j48-vote-class2-tree.txt");
  const std::string weka_tree((std::istreambuf_iterator<char>(weka)),
                              std::istreambuf_iterator<char>());
  EXPECT_EQ(second.output, weka_tree);
  EXPECT_THAT(faultbench("ml evaluate " + vote + " --algorithms nb -c last").output,
              HasSubstr("class 'Class'"));
  const Result zero = faultbench("ml evaluate " + kGlass + " -c 0");
  EXPECT_EQ(zero.exit_code, 2);
  EXPECT_THAT(zero.output, HasSubstr("--class: '0' is not first, last or an attribute number of " +
                                     kGlass + " (1 to 10)"));
  const Result numeric = faultbench("ml tree " + kGlass + " -c first");
  EXPECT_EQ(numeric.exit_code, 2);
  EXPECT_THAT(numeric.output, HasSubstr(kGlass + ": the class attribute 'RI' must be nominal"));
}

TEST(CliMl, TreePrintsWekasGlassTree) {
  const Result r = faultbench("ml tree " + kGlass);
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(
      r.output.rfind("J48 pruned tree\n------------------\n\nBa <= 0.27\n|   Mg <= 2.41\n", 0), 0u);
  EXPECT_THAT(r.output, HasSubstr("Number of Leaves  : \t30"));
  EXPECT_THAT(r.output, HasSubstr("Size of the tree : \t59"));
}

TEST(CliMl, TrainThenPredictAppliesTheSavedModel) {
  const std::string model = test_scratch::scratch_path("glass.j48");
  const Result t = faultbench("ml train " + kGlass + " -a j48 --out " + model);
  EXPECT_EQ(t.exit_code, 0) << t.output;
  const Result p = faultbench("ml predict " + model + " " + kGlass);
  EXPECT_EQ(p.exit_code, 0) << p.output;
  // Instance 1 of glass is build wind float, and the tree classifies it so.
  EXPECT_THAT(p.output, HasSubstr("     1 build wind float         build wind float"));
  const Result split = faultbench("ml evaluate " + kGlass + " --algorithms nb --split 66");
  EXPECT_EQ(split.exit_code, 0);
  EXPECT_THAT(split.output, HasSubstr("66 % split, seed 1"));
}

TEST(CliMl, BadInputIsOneLineAndExitCodeTwo) {
  const std::string bad = write_file(
      "bad.arff", "@relation r\n@attribute x numeric\n@attribute c {a,b}\n@data\n1,a\n2,z\n");
  const Result r = faultbench("ml evaluate " + bad);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output,
              HasSubstr("bad.arff:6: column 2 ('c'): 'z' is not one of its nominal values"));
  const Result unknown = faultbench("ml evaluate " + kGlass + " --algorithms j48,c45");
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_THAT(unknown.output, HasSubstr("unknown algorithm 'c45'"));
  const Result no_sub = faultbench("ml");
  EXPECT_EQ(no_sub.exit_code, 2);
}

TEST(CliMl, TreeTakesWekasJ48Options) {
  const Result r =
      faultbench("ml tree " + std::string(FAULTBENCH_SOURCE_DIR) + "/ml/data/labor.arff -S");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("wage-increase-first-year > 2.5: good (41.73/7.0)"));
  const Result u = faultbench("ml tree " + kGlass + " -U");
  EXPECT_THAT(u.output, HasSubstr("J48 unpruned tree"));
  const Result bad = faultbench("ml tree " + kGlass + " -C 0.9");
  EXPECT_EQ(bad.exit_code, 2);
}

TEST(CliMl, MlpSettingsShapeTheTrainedNetwork) {
  const std::string model = test_scratch::scratch_path("glass.mlp");
  const Result t =
      faultbench("ml train " + kGlass + " -a mlp --mlp-hidden 7,4 --mlp-epochs 20 -o " + model);
  ASSERT_EQ(t.exit_code, 0) << t.output;
  // The saved model lists its layers: 9 inputs, the two hidden layers, 7 class outputs.
  std::ifstream in(model);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_THAT(text, HasSubstr("9 7 4 7"));
  const Result bad = faultbench("ml evaluate " + kGlass + " --algorithms mlp --mlp-hidden 7,x");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_THAT(bad.output, HasSubstr("--mlp-hidden: 'x' is not a positive number of units"));
}

TEST(CliMl, SvmProbabilityEstimatesChangeTheDistributions) {
  const Result votes = faultbench("ml evaluate " + kGlass + " --algorithms svm --json");
  const Result platt =
      faultbench("ml evaluate " + kGlass + " --algorithms svm --svm-probability --json");
  ASSERT_EQ(votes.exit_code, 0) << votes.output;
  ASSERT_EQ(platt.exit_code, 0) << platt.output;
  // Same training, other class distributions: the error figures differ.
  const auto mae = [](const std::string& json) {
    const auto at = json.find("\"mae\": ");
    return json.substr(at, json.find(',', at) - at);
  };
  EXPECT_NE(mae(votes.output), mae(platt.output));
}

const std::string kTurtlePrefixes =
    R"ttl(@prefix rdf: <http://www.w3.org/1999/02/22-rdf-syntax-ns#> .
@prefix rdfs: <http://www.w3.org/2000/01/rdf-schema#> .
@prefix xsd: <http://www.w3.org/2001/XMLSchema#> .
@prefix swrl: <http://www.w3.org/2003/11/swrl#> .
@prefix swrlb: <http://www.w3.org/2003/11/swrlb#> .
@prefix : <http://example.org/robot#> .
)ttl";

// A motor hotter than 80 degrees is overheating (a SWRL rule), an overheating motor is faulty.
const std::string kMotorRule = R"ttl(
:Overheating rdfs:subClassOf :Faulty .
:m :temperature "85.5"^^xsd:double .
:x a swrl:Variable . :t a swrl:Variable .
:hot a swrl:Imp ; rdfs:label "hot motor" ;
  swrl:body ( [ a swrl:DatavaluedPropertyAtom ; swrl:propertyPredicate :temperature ;
                swrl:argument1 :x ; swrl:argument2 :t ]
              [ a swrl:BuiltinAtom ; swrl:builtin swrlb:greaterThan ;
                swrl:arguments ( :t "80"^^xsd:integer ) ] ) ;
  swrl:head ( [ a swrl:ClassAtom ; swrl:classPredicate :Overheating ; swrl:argument1 :x ] ) .
)ttl";

TEST(CliKb, ReasonAppliesTheFilesSwrlRulesAndExplainsEachInferredTriple) {
  const std::string path = write_file("kb_motor.ttl", kTurtlePrefixes + kMotorRule);
  const Result r = faultbench("kb reason " + path + " --explain");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("1 SWRL rules (1 enabled)"));
  EXPECT_THAT(r.output, HasSubstr("<http://example.org/robot#m> "
                                  "<http://www.w3.org/1999/02/22-rdf-syntax-ns#type> "
                                  "<http://example.org/robot#Overheating> .\n  by hot motor from\n"
                                  "    <http://example.org/robot#m> "
                                  "<http://example.org/robot#temperature> "
                                  "\"85.5\"^^<http://www.w3.org/2001/XMLSchema#double> ."));
  EXPECT_THAT(r.output, HasSubstr("<http://example.org/robot#Faulty> .\n  by cax-sco from"));
  const Result json = faultbench("kb reason " + path + " --json");
  EXPECT_EQ(json.exit_code, 0);
  // 2 from the rule and 48 that every closure holds (cls-thing, cls-nothing1, prp-ap, dt-type1
  // and scm-cls on owl:Thing and owl:Nothing).
  EXPECT_THAT(json.output, HasSubstr("\"inferred\": 50"));
  EXPECT_THAT(json.output, HasSubstr("\"swrl_rules\": 1"));
  const Result explained = faultbench("kb reason " + path + " --explain --json");
  EXPECT_EQ(explained.exit_code, 0);
  EXPECT_THAT(explained.output, HasSubstr("\"rule\": \"hot motor\""));
  EXPECT_THAT(explained.output, HasSubstr("\"premises\": ["));
}

// The shipped expert rules with the ontologies they import, found through the catalog beside
// them as Protégé finds them; an import no catalog maps is named, not fetched.
TEST(CliKb, ReasonAndCheckReadTheImportsTheCatalogResolves) {
  const std::string shipped = std::string(FAULTBENCH_SOURCE_DIR) + "/kb/ontologies/";
  const Result r = faultbench("kb reason " + shipped + "expert_rules.ttl");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("36 SWRL rules (36 enabled)"));
  EXPECT_THAT(r.output, HasSubstr("imports " + shipped + "jackal_features.ttl\n"));
  EXPECT_THAT(r.output, HasSubstr("imports " + shipped + "jackal.ttl\n"));
  const Result json = faultbench("kb check " + shipped + "jackal_features.ttl --json");
  EXPECT_EQ(json.exit_code, 0) << json.output;
  EXPECT_THAT(json.output, HasSubstr("\"imports\": [\n    \"" + shipped + "jackal.ttl\""));
  EXPECT_THAT(json.output, HasSubstr("\"unresolved_imports\": []"));
  const std::string lone = write_file(
      "kb_imports.ttl",
      kTurtlePrefixes +
          "<http://example.org/o> a <http://www.w3.org/2002/07/owl#Ontology> ;\n"
          "  <http://www.w3.org/2002/07/owl#imports> <http://example.org/elsewhere> .\n");
  const Result unresolved = faultbench("kb check " + lone);
  EXPECT_EQ(unresolved.exit_code, 0) << unresolved.output;
  EXPECT_THAT(unresolved.output,
              HasSubstr("import not resolved: http://example.org/elsewhere (no catalog-v001.xml "
                        "entry beside the file importing it)"));
}

TEST(CliKb, CheckReportsEachClashWithItsFactsAndExitsThree) {
  const std::string clash = R"ttl(
:w a :Wheel , :Motor .
:x a swrl:Variable .
:disjoint a swrl:Imp ; rdfs:label "wheel and motor are disjoint" ;
  swrl:body ( [ a swrl:ClassAtom ; swrl:classPredicate :Wheel ; swrl:argument1 :x ]
              [ a swrl:ClassAtom ; swrl:classPredicate :Motor ; swrl:argument1 :x ] ) ;
  swrl:head () .
)ttl";
  const std::string bad = write_file("kb_clash.ttl", kTurtlePrefixes + clash);
  const Result r = faultbench("kb check " + bad);
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_THAT(r.output, HasSubstr("inconsistent, 1 clash\n"));
  EXPECT_THAT(r.output, HasSubstr("wheel and motor are disjoint:\n    "
                                  "<http://example.org/robot#w> "
                                  "<http://www.w3.org/1999/02/22-rdf-syntax-ns#type> "
                                  "<http://example.org/robot#Wheel> ."));
  const Result json = faultbench("kb check " + bad + " --json");
  EXPECT_EQ(json.exit_code, 3);
  EXPECT_THAT(json.output, HasSubstr("\"consistent\": false"));
  const Result good =
      faultbench("kb check " + write_file("kb_motor.ttl", kTurtlePrefixes + kMotorRule));
  EXPECT_EQ(good.exit_code, 0) << good.output;
  EXPECT_THAT(good.output, HasSubstr(": consistent ("));
}

TEST(CliKb, CheckExplainsHowEachInferredFactOfAClashFollows) {
  const std::string disjoint = R"ttl(
@prefix owl: <http://www.w3.org/2002/07/owl#> .
:Wheel owl:disjointWith :Motor .
:LeftWheel rdfs:subClassOf :Wheel .
:w a :LeftWheel , :Motor .
)ttl";
  const Result r =
      faultbench("kb check " + write_file("kb_disjoint.ttl", kTurtlePrefixes + disjoint));
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_THAT(r.output, HasSubstr("cax-dw:\n"
                                  "    <http://example.org/robot#Wheel> "
                                  "<http://www.w3.org/2002/07/owl#disjointWith> "
                                  "<http://example.org/robot#Motor> .\n"));
  // (w type Wheel) is inferred: its derivation follows, one level deeper.
  EXPECT_THAT(r.output, HasSubstr("<http://example.org/robot#Wheel> .\n      by cax-sco from\n"
                                  "        <http://example.org/robot#LeftWheel> "
                                  "<http://www.w3.org/2000/01/rdf-schema#subClassOf> "
                                  "<http://example.org/robot#Wheel> .\n"));
  const Result json = faultbench(
      "kb check " + write_file("kb_disjoint.ttl", kTurtlePrefixes + disjoint) + " --json");
  EXPECT_THAT(json.output, HasSubstr("\"rule\": \"cax-sco\""));
}

TEST(CliKb, GlassAgreesWithTheTreeOnEverySample) {
  const Result r = faultbench("kb glass --data " + kGlass + " --json");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("\"instances\": 214"));
  EXPECT_THAT(r.output, HasSubstr("\"agreement\": 214"));
  EXPECT_THAT(r.output, HasSubstr("\"rules\": 30"));
  for (const char* step :
       {"\"train\"", "\"generate_rules\"", "\"populate\"", "\"reason\"", "\"read_back\""}) {
    EXPECT_THAT(r.output, HasSubstr(step));
  }
  const Result text = faultbench("kb glass --data " + kGlass);
  EXPECT_THAT(text.output, HasSubstr("agrees with the tree on 214/214 instances (100.00 %)"));
}

TEST(CliKb, GlassOutWritesAnOntologyThatReasonsAgainInBothSyntaxes) {
  const std::string out = test_scratch::scratch_path("kb_glass_out");
  fs::remove_all(out);
  const Result r = faultbench("kb glass --data " + kGlass + " --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* file : {"glass.ttl", "glass.owl"}) {
    const Result again = faultbench("kb reason " + out + "/" + file);
    EXPECT_EQ(again.exit_code, 0) << again.output;
    EXPECT_THAT(again.output, HasSubstr("30 SWRL rules (30 enabled)")) << file;
  }
  std::ifstream rules(out + "/rules.txt");
  std::string first;
  std::getline(rules, first);
  EXPECT_EQ(first.rfind("has_Ba(?x, ?ba) ^ swrlb:lessThanOrEqual(?ba, 0.27) ^ ", 0), 0u) << first;
}

TEST(CliKb, BadInputIsOneLineAndExitCodeTwo) {
  const Result malformed =
      faultbench("kb reason " + write_file("kb_bad.ttl", kTurtlePrefixes + ":a :b .\n"));
  EXPECT_EQ(malformed.exit_code, 2);
  EXPECT_THAT(malformed.output, HasSubstr("kb_bad.ttl:7"));
  EXPECT_EQ(faultbench("kb reason /nonexistent.ttl").exit_code, 2);
  EXPECT_EQ(faultbench("kb").exit_code, 2);
}

// A rule the reasoner cannot apply (an unknown built-in) is left out with a warning naming it,
// and counted in the JSON; the file's other rules still apply.
TEST(CliKb, ARuleWithAnUnknownBuiltInIsLeftOutAndTheOthersApply) {
  std::string unknown = kMotorRule;
  unknown.replace(unknown.find("swrlb:greaterThan"), 17, "swrlb:hotterThan");
  unknown.replace(unknown.find(":hot a"), 6, ":hotter a");
  unknown.replace(unknown.find("\"hot motor\""), 11, "\"hotter motor\"");
  const std::string path =
      write_file("kb_unknown_builtin.ttl", kTurtlePrefixes + kMotorRule + unknown);
  const Result text = faultbench("kb reason " + path);
  EXPECT_EQ(text.exit_code, 0) << text.output;
  EXPECT_THAT(text.output, HasSubstr("warning: SWRL rule 'hotter motor'"));
  EXPECT_THAT(text.output,
              HasSubstr("unknown built-in <http://www.w3.org/2003/11/swrlb#hotterThan>"));
  EXPECT_THAT(text.output, HasSubstr("(the rule is left out)"));
  EXPECT_THAT(text.output, HasSubstr("1 SWRL rules (1 enabled)"));
  // Hot motor's and its superclass, and the 48 axiomatic triples and their scm-cls ones.
  EXPECT_THAT(text.output, HasSubstr("inferred 50 triples"));
  const Result json = faultbench("kb check " + path + " --json");
  EXPECT_EQ(json.exit_code, 0) << json.output;
  const nlohmann::json j = nlohmann::json::parse(json.output.substr(json.output.find('{')));
  ASSERT_EQ(j["rules_left_out"].size(), 1u);
  EXPECT_THAT(j["rules_left_out"][0].get<std::string>(), HasSubstr("'hotter motor'"));
}

// An axiom outside OWL 2 RL is named in a warning and counted in the JSON, never dropped
// silently; the Jackal ontology has none.
TEST(CliKb, AnAxiomTheReasonerDoesNotApplyIsNamedAndCounted) {
  const std::string path = write_file(
      "kb_outside_rl.ttl", kTurtlePrefixes + "@prefix owl: <http://www.w3.org/2002/07/owl#> .\n" +
                               ":Jackal rdfs:subClassOf [ owl:onProperty :wheel ; "
                               "owl:minCardinality \"4\"^^xsd:nonNegativeInteger ] .\n");
  const Result text = faultbench("kb check " + path);
  EXPECT_EQ(text.exit_code, 0) << text.output;
  EXPECT_THAT(text.output, HasSubstr("warning: not applied: _:"));
  EXPECT_THAT(text.output, HasSubstr("(a minimum cardinality is outside OWL 2 RL)"));
  const Result json = faultbench("kb reason " + path + " --json");
  const nlohmann::json j = nlohmann::json::parse(json.output.substr(json.output.find('{')));
  EXPECT_EQ(j["unapplied_axiom_count"], 1);
  EXPECT_EQ(j["unapplied_axioms"][0]["why"], "a minimum cardinality is outside OWL 2 RL");
  const Result jackal =
      faultbench("kb check " + std::string(FAULTBENCH_SOURCE_DIR) + "/kb/ontologies/jackal.ttl");
  EXPECT_THAT(jackal.output, ::testing::Not(HasSubstr("warning")));
}

TEST(CliKb, ScalePrintsOneRowPerSizeAndJsonWithTheIssuesKeys) {
  const Result table = faultbench("kb scale --sizes 0.2,0.4 --timed-samples 3");
  ASSERT_EQ(table.exit_code, 0) << table.output;
  EXPECT_THAT(table.output, HasSubstr("materialise_s"));
  EXPECT_THAT(table.output, HasSubstr("     0.200"));
  EXPECT_THAT(table.output, HasSubstr("     0.400"));
  const Result json = faultbench("kb scale --sizes 0.2 --timed-samples 3 --json 2>/dev/null");
  ASSERT_EQ(json.exit_code, 0) << json.output;
  for (const char* key : {"\"ontology_mb\"", "\"raw_mb\"", "\"triples\"", "\"materialise_seconds\"",
                          "\"incremental_sample_seconds\""}) {
    EXPECT_THAT(json.output, HasSubstr(key));
  }
}

TEST(CliKb, ScaleRefusesBadSizesAndAMissingOntologyWithExitTwo) {
  EXPECT_EQ(faultbench("kb scale --sizes 0.2,x").exit_code, 2);
  const Result negative = faultbench("kb scale --sizes=0.2,-1");
  EXPECT_EQ(negative.exit_code, 2);
  EXPECT_THAT(negative.output, HasSubstr("sizes must be positive"));
  const Result missing = faultbench("kb scale --sizes 0.2 --ontology /nonexistent/j.ttl");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_THAT(missing.output, HasSubstr("/nonexistent/j.ttl"));
}
