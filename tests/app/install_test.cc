// faultbench installed as a tool: `cmake --install` puts the binary in PREFIX/bin and its data
// under PREFIX/share/faultbench, and the binary, run from any directory, finds the shipped
// scenarios, robot, ontologies and data sets there by the names the README gives them; a file
// of that name in the current directory comes first, and FAULTBENCH_DATA_DIR moves the data.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "tests/app/run_faultbench.h"

namespace {

namespace fs = std::filesystem;
using cli_tests::CliResult;
using cli_tests::run_command;
using ::testing::HasSubstr;
using ::testing::Not;

class Installed : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = new fs::path(fs::temp_directory_path() /
                         ("faultbench_install_" + std::to_string(::getpid())));
    fs::remove_all(*root_);
    fs::create_directories(*root_ / "elsewhere");
    const CliResult install =
        run_command(std::string(CMAKE_COMMAND) + " --install " + FAULTBENCH_BUILD_DIR +
                    " --prefix " + (*root_ / "prefix").string());
    ASSERT_EQ(install.exit_code, 0) << install.output;
  }
  static void TearDownTestSuite() {
    fs::remove_all(*root_);
    delete root_;
  }
  // `args` run by the installed faultbench from a directory that holds none of its data.
  static CliResult installed(const std::string& args, const std::string& env = "") {
    return run_command("cd " + (*root_ / "elsewhere").string() + " && " + env + " " +
                       (*root_ / "prefix" / "bin" / "faultbench").string() + " " + args);
  }
  static fs::path* root_;
};

fs::path* Installed::root_ = nullptr;

TEST_F(Installed, TheBinaryAndItsDataAreInThePrefix) {
  const fs::path share = *root_ / "prefix" / "share" / "faultbench";
  for (const char* f : {"scenarios/paper.yaml", "scenarios/baseline_jackal.yaml",
                        "robots/jackal.yaml", "robots/jackal.urdf", "kb/ontologies/jackal.ttl",
                        "kb/ontologies/catalog-v001.xml", "ml/data/glass.arff"}) {
    EXPECT_TRUE(fs::is_regular_file(share / f)) << f;
  }
  EXPECT_FALSE(fs::exists(share / "scenarios" / "internal")) << "no sources";
  EXPECT_FALSE(fs::exists(share / "scenarios" / "runner.cc")) << "no sources";
}

TEST_F(Installed, FindsItsDataFromAnyDirectory) {
  const CliResult glass = installed("kb glass");
  ASSERT_EQ(glass.exit_code, 0) << glass.output;
  EXPECT_THAT(glass.output, HasSubstr("agrees with the tree on 214/214 instances"));
  const fs::path out = *root_ / "run";
  const CliResult run = installed(
      "run scenarios/baseline_jackal.yaml --duration 1 -q --no-render --out " + out.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  std::ifstream in(out / "run.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(
      j["scenario"]["file"],
      (*root_ / "prefix" / "share" / "faultbench" / "scenarios" / "baseline_jackal.yaml").string());
  EXPECT_EQ(j["scenario"]["urdf"],
            (*root_ / "prefix" / "share" / "faultbench" / "robots" / "jackal.urdf").string());
  const CliResult tree = installed("ml tree ml/data/vote.arff");
  EXPECT_EQ(tree.exit_code, 0) << tree.output;
  EXPECT_THAT(tree.output, HasSubstr("J48 pruned tree"));
}

TEST_F(Installed, AFileInTheCurrentDirectoryComesFirst) {
  fs::create_directories(*root_ / "elsewhere" / "ml" / "data");
  std::ofstream(*root_ / "elsewhere" / "ml" / "data" / "vote.arff")
      << "@relation mine\n@attribute a {x,y}\n@attribute class {p,q}\n@data\nx,p\ny,q\nx,p\n";
  const CliResult tree = installed("ml tree ml/data/vote.arff");
  EXPECT_EQ(tree.exit_code, 0) << tree.output;
  // Three rows of the file here, none of the shipped vote data's 435.
  EXPECT_THAT(tree.output, HasSubstr(": p (3.0/1.0)"));
  EXPECT_THAT(tree.output, Not(HasSubstr("physician-fee-freeze")));
  fs::remove_all(*root_ / "elsewhere" / "ml");
}

TEST_F(Installed, FaultbenchDataDirMovesTheDataAndAMissingFileIsNamed) {
  const fs::path empty = *root_ / "empty";
  fs::create_directories(empty);
  const CliResult glass = installed("kb glass", "FAULTBENCH_DATA_DIR=" + empty.string());
  EXPECT_EQ(glass.exit_code, 2) << glass.output;
  EXPECT_THAT(glass.output, HasSubstr("ml/data/glass.arff"));
  const CliResult run = installed("run scenarios/nowhere.yaml");
  EXPECT_NE(run.exit_code, 0);
  EXPECT_THAT(run.output, HasSubstr("scenarios/nowhere.yaml"));
}

// The build tree's binary finds the source tree's data, from anywhere too.
TEST_F(Installed, TheBuildTreesBinaryFindsTheSourceTree) {
  const CliResult glass =
      run_command("cd " + (*root_ / "elsewhere").string() + " && " FAULTBENCH_BINARY " kb glass");
  ASSERT_EQ(glass.exit_code, 0) << glass.output;
  EXPECT_THAT(glass.output, HasSubstr("214/214"));
}

}  // namespace
