// The small campaign of golden_campaign.yaml (the fixture golden.SmallCampaign) with
// `closed_loop: each`: every diagnoser steered runs of its own, so every one has a closed loop
// of its own in the results, scored on its own runs only.

#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <string>

#include "diagnosis/results.h"
#include "diagnosis/results_database.h"

namespace faultbench::diagnosis {
namespace {

namespace fs = std::filesystem;

TEST(GoldenCampaign, EachDiagnoserSteersRunsOfItsOwnAndIsScoredOnThem) {
  const fs::path db_file = fs::path(FAULTBENCH_GOLDEN_CAMPAIGN_DIR) / "results.sqlite";
  ASSERT_TRUE(fs::exists(db_file)) << db_file << ": the fixture golden.SmallCampaign makes it";
  const ResultsDatabase db(db_file);
  std::map<std::string, int> runs_steered;
  for (const RunKey& key : db.completed_runs()) ++runs_steered[key.steered_by];
  std::map<std::string, int> scores, in_the_loop;
  for (const RunScore& s : db.load_scores()) {
    ++scores[s.diagnoser];
    if (s.loop.in_the_loop) ++in_the_loop[s.diagnoser];
  }
  // Three scenarios, one seed, one onset: three runs for each diagnoser, one score each.
  for (const std::string& name : kDiagnoserNames) {
    EXPECT_EQ(runs_steered[name], 3) << name;
    EXPECT_EQ(scores[name], 3) << name;
    EXPECT_EQ(in_the_loop[name], 3) << name;
  }
  EXPECT_EQ(runs_steered.size(), kDiagnoserNames.size()) << "no run shared by all four";
}

}  // namespace
}  // namespace faultbench::diagnosis
