#include "scenarios/internal/output_directory.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "base/error.h"
#include "tests/scratch.h"

namespace faultbench::scenarios {

using internal::OutputDirectory;

namespace fs = std::filesystem;

TEST(OutputDirectory, NothingIsLeftWhenTheRunDoesNotCommit) {
  const fs::path dir = fs::path(test_scratch::scratch_path("od_abandoned"));
  fs::remove_all(dir);
  {
    OutputDirectory out(dir.string());
    std::ofstream(out.staging_path() + "/half.csv") << "x";
  }
  EXPECT_FALSE(fs::exists(dir));
  EXPECT_FALSE(fs::exists(dir.string() + ".partial"));
}

TEST(OutputDirectory, CommitReplacesAnEarlierRun) {
  const fs::path dir = fs::path(test_scratch::scratch_path("od_replace"));
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "run.json") << "{}";
  std::ofstream(dir / "stale.csv") << "old";
  OutputDirectory out(dir.string());
  std::ofstream(out.staging_path() + "/run.json") << "{\"new\": 1}";
  out.commit();
  EXPECT_TRUE(fs::exists(dir / "run.json"));
  EXPECT_FALSE(fs::exists(dir / "stale.csv"));
}

TEST(OutputDirectory, ASecondWriterIsRefusedWhileTheFirstHoldsTheDirectory) {
  const fs::path dir = fs::path(test_scratch::scratch_path("od_two_writers"));
  fs::remove_all(dir);
  {
    OutputDirectory first(dir.string());
    std::ofstream(first.staging_path() + "/run.json") << "{\"first\": 1}";
    try {
      OutputDirectory second(dir.string());
      FAIL() << "a second writer was let in";
    } catch (const base::InputError& e) {
      EXPECT_THAT(e.what(), ::testing::HasSubstr("another faultbench run is writing it now"));
    }
    // The refused writer touched nothing of the first's.
    EXPECT_TRUE(fs::exists(first.staging_path() + "/run.json"));
    first.commit();
  }
  EXPECT_TRUE(fs::exists(dir / "run.json"));
  EXPECT_FALSE(fs::exists(dir.string() + ".lock"));
  // Once the first is done, the next one may write.
  OutputDirectory next(dir.string());
  EXPECT_FALSE(next.removed_stale_partial());
}

TEST(OutputDirectory, APartialDirectoryThatAKilledRunLeftIsRemovedAndSaidSo) {
  const fs::path dir = fs::path(test_scratch::scratch_path("od_stale"));
  fs::remove_all(dir);
  fs::remove_all(dir.string() + ".partial");
  fs::create_directories(dir.string() + ".partial");
  std::ofstream(dir.string() + ".partial/feedback.csv") << "half";
  std::ofstream(dir.string() + ".lock");  // a killed holder leaves its file, unlocked
  OutputDirectory out(dir.string());
  EXPECT_TRUE(out.removed_stale_partial());
  EXPECT_FALSE(fs::exists(out.staging_path() + "/feedback.csv"));
}

TEST(OutputDirectory, RefusesToReplaceSomethingThatIsNotARun) {
  const fs::path dir = fs::path(test_scratch::scratch_path("od_precious"));
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "thesis.tex") << "precious";
  try {
    OutputDirectory out(dir.string());
    FAIL() << "no error";
  } catch (const base::InputError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("refusing to replace it"));
  }
  EXPECT_TRUE(fs::exists(dir / "thesis.tex"));
}

}  // namespace faultbench::scenarios
