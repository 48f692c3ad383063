// A campaign split into shards, as the tasks of a Slurm job array run it
// (`faultbench campaign FILE --shard K/N --out DIR_K`), and joined by `faultbench campaign merge`:
// the merged database and results equal the campaign run whole; a merge of shards that do not
// make one campaign is refused before it writes anything.

#include <gtest/gtest.h>
#include <sqlite3.h>

#include <filesystem>
#include <fstream>

#include "tests/app/campaign_scale_test_support.h"
#include "tests/app/results_content.h"
#include "tests/app/run_faultbench.h"

namespace cli_tests {
namespace {

namespace fs = std::filesystem;

class CampaignShards : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scratch_ = new Scratch("campaign_shards");
    std::ofstream(*scratch_ / "small.yaml") << small_campaign_text();
    // The campaign whole, training the model the shards are then given.
    whole_ = run_faultbench("campaign " + *scratch_ / "small.yaml" + " --out " +
                            *scratch_ / "whole" + " --no-render -q");
  }
  static void TearDownTestSuite() { delete scratch_; }

  static std::string shard(int k, int n, const std::string& dir, const std::string& extra = "") {
    return "campaign " + *scratch_ / "small.yaml" + " --shard " + std::to_string(k) + "/" +
           std::to_string(n) + " --out " + *scratch_ / dir + " --no-train --model " +
           *scratch_ / "whole/model" + " --no-render -q " + extra;
  }

  static Scratch* scratch_;
  static CliResult whole_;
};
Scratch* CampaignShards::scratch_ = nullptr;
CliResult CampaignShards::whole_;

TEST_F(CampaignShards, ThreeShardsRunOneAfterTheOtherMergeIntoTheWholeCampaign) {
  ASSERT_EQ(whole_.exit_code, 0) << whole_.output;
  const char* const dirs[] = {"s1", "s2", "s3"};
  for (int k = 1; k <= 3; ++k) {
    const CliResult r = run_faultbench(shard(k, 3, dirs[k - 1]));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("small_scale: 4 evaluation runs"), std::string::npos) << r.output;
  }
  const CliResult merged =
      run_faultbench("campaign merge " + *scratch_ / "s3" + " " + *scratch_ / "s1" + " " +
                     *scratch_ / "s2" + " --out " + *scratch_ / "merged" + " --no-render -q");
  ASSERT_EQ(merged.exit_code, 0) << merged.output;
  EXPECT_NE(merged.output.find("small_scale: 12 evaluation runs"), std::string::npos)
      << merged.output;
  const std::string whole = results_content(*scratch_ / "whole/results.sqlite");
  EXPECT_NE(whole.find("flatyre_jackal|5|t6"), std::string::npos) << whole;
  EXPECT_EQ(results_content(*scratch_ / "merged/results.sqlite"), whole);
  EXPECT_EQ(timeless_results(scratch_->path / "merged"),
            timeless_results(scratch_->path / "whole"));
  // A shard on its own holds its share only.
  EXPECT_EQ(
      std::count(whole.begin(), whole.end(), '\n') >
          [] {
            const std::string s = results_content(*scratch_ / "s1/results.sqlite");
            return std::count(s.begin(), s.end(), '\n');
          }(),
      true);
}

TEST_F(CampaignShards, AMergeOfShardsThatAreNotOneCampaignIsRefusedAndWritesNothing) {
  ASSERT_EQ(whole_.exit_code, 0) << whole_.output;
  ASSERT_EQ(run_faultbench(shard(1, 2, "h1")).exit_code, 0);
  ASSERT_EQ(run_faultbench(shard(2, 2, "h2")).exit_code, 0);
  const auto merge = [](const std::string& dirs) {
    return run_faultbench("campaign merge " + dirs + " --out " + *scratch_ / "bad" +
                          " --no-render -q");
  };
  CliResult r = merge(*scratch_ / "h1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("shard 2/2 is missing"), std::string::npos) << r.output;
  r = merge(*scratch_ / "h1 " + *scratch_ / "h1 " + *scratch_ / "h2");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("given twice"), std::string::npos) << r.output;
  r = merge(*scratch_ / "h1 " + *scratch_ / "whole");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("another shard count"), std::string::npos) << r.output;

  // A shard killed before its last run: the merge says which and how to finish it.
  fs::copy(scratch_->path / "h2", scratch_->path / "h2_unfinished", fs::copy_options::recursive);
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open((*scratch_ / "h2_unfinished/results.sqlite").c_str(), &db), SQLITE_OK);
  const char* drop_last =
      "DELETE FROM detections WHERE run_id = (SELECT max(id) FROM runs);"
      "DELETE FROM scores WHERE run_id = (SELECT max(id) FROM runs);"
      "DELETE FROM actions WHERE run_id = (SELECT max(id) FROM runs);"
      "DELETE FROM timings WHERE run_id = (SELECT max(id) FROM runs);"
      "DELETE FROM runs WHERE id = (SELECT max(id) FROM runs);";
  ASSERT_EQ(sqlite3_exec(db, drop_last, nullptr, nullptr, nullptr), SQLITE_OK);
  sqlite3_close(db);
  r = merge(*scratch_ / "h1 " + *scratch_ / "h2_unfinished");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("1 of its 6 runs are not stored"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("--shard 2/2 --out " + *scratch_ / "h2_unfinished" + " --resume"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(scratch_->path / "bad" / "results.sqlite"));

  // Resumed as the message says, the shard completes and the merge goes through.
  r = run_faultbench(shard(2, 2, "h2_unfinished", "--resume"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = merge(*scratch_ / "h1 " + *scratch_ / "h2_unfinished");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(results_content(*scratch_ / "bad/results.sqlite"),
            results_content(*scratch_ / "whole/results.sqlite"));
}

TEST_F(CampaignShards, AShardIsResumedOnlyAsItselfAndABadShardTextIsRefused) {
  ASSERT_EQ(whole_.exit_code, 0) << whole_.output;
  ASSERT_EQ(run_faultbench(shard(1, 4, "q1")).exit_code, 0);
  CliResult r = run_faultbench(shard(2, 4, "q1", "--resume"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("its runs are shard 1/4, not 2/4"), std::string::npos) << r.output;
  for (const char* bad : {"0/3", "4/3", "3", "a/b", "1/", "/2", "-1/2"}) {
    r = run_faultbench("campaign " + *scratch_ / "small.yaml" + " --shard " + bad + " --out " +
                       *scratch_ / "x --no-render -q");
    EXPECT_EQ(r.exit_code, 2) << bad;
    EXPECT_NE(r.output.find("not K/N"), std::string::npos) << bad << ": " << r.output;
  }
}

}  // namespace
}  // namespace cli_tests
