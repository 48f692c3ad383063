// The golden-digest check itself: one changed byte of one topic is caught and named, a clone in
// another folder gives the same run.json digest, and wall-clock figures never enter a digest.

#include "tests/golden/golden_digests.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include "base/file_bytes.h"

namespace faultbench::golden {
namespace {

namespace fs = std::filesystem;

constexpr const char* kRunJson = R"({"scenario": {"name": "s", "file": "ROOT/scenarios/s.yaml",
  "robot": "ROOT/robots/jackal.yaml", "urdf": "ROOT/robots/jackal.urdf"}, "seed": 1})";

std::string with_root(std::string text, const std::string& root) {
  for (std::size_t at; (at = text.find("ROOT")) != std::string::npos;) text.replace(at, 4, root);
  return text;
}

// A run directory of two topics and a run.json made under `root`.
fs::path make_run(const fs::path& dir, const std::string& root) {
  fs::create_directories(dir);
  base::write_file_bytes((dir / "cmd_drive.csv").string(), "%time,field.drivers0\n1,0.5\n");
  base::write_file_bytes((dir / "imu-data.csv").string(), "%time,field.header.seq\n1,0\n");
  base::write_file_bytes((dir / "notes.csv").string(), "not a topic\n");
  base::write_file_bytes((dir / "run.json").string(), with_root(kRunJson, root));
  return dir;
}

class GoldenDigests : public ::testing::Test {
 protected:
  void SetUp() override {
    scratch_ = fs::path(::testing::TempDir()) / ("golden_" + std::to_string(::getpid()));
    fs::remove_all(scratch_);
  }
  void TearDown() override { fs::remove_all(scratch_); }
  fs::path scratch_;
};

TEST_F(GoldenDigests, OneChangedByteOfOneTopicIsNamed) {
  const fs::path run = make_run(scratch_ / "a", "/src");
  const Digests before = run_directory_digests(run, "a", "/src");
  EXPECT_EQ(before.size(), 3u) << "two topics and run.json; notes.csv is no topic";
  std::string bytes = base::read_file_bytes((run / "cmd_drive.csv").string());
  bytes[bytes.size() - 2] = '6';  // 0.5 -> 0.6
  base::write_file_bytes((run / "cmd_drive.csv").string(), bytes);
  const Digests after = run_directory_digests(run, "a", "/src");
  EXPECT_EQ(digest_differences(before, after),
            std::vector<std::string>{"changed: a/cmd_drive.csv"});
  EXPECT_TRUE(digest_differences(before, before).empty());
}

TEST_F(GoldenDigests, ACheckoutElsewhereGivesTheSameRunJsonDigest) {
  const Digests here = run_directory_digests(make_run(scratch_ / "a", "/src"), "m", "/src");
  const Digests there =
      run_directory_digests(make_run(scratch_ / "b", "/ci/clone"), "m", "/ci/clone");
  EXPECT_TRUE(digest_differences(here, there).empty());
  const std::string text = location_free_run_json(with_root(kRunJson, "/src"), "/src");
  EXPECT_NE(text.find("\"scenarios/s.yaml\""), std::string::npos) << text;
}

// The same run made by another command or build: its provenance differs, its digest does not;
// a change of what it did still shows.
TEST_F(GoldenDigests, TheRunJsonProvenanceIsLeftOut) {
  const std::string run = with_root(kRunJson, "/src");
  const auto made_by = [&run](const std::string& provenance) {
    return run.substr(0, run.size() - 1) + R"(, "provenance": )" + provenance + "}";
  };
  const std::string a = made_by(R"({"source_commit": "abc", "command_line": "faultbench run"})");
  const std::string b = made_by(R"({"source_commit": "def", "command_line": null})");
  EXPECT_EQ(location_free_run_json(a, "/src"), location_free_run_json(b, "/src"));
  EXPECT_EQ(location_free_run_json(a, "/src").find("provenance"), std::string::npos);
  std::string other_seed = a;
  other_seed.replace(other_seed.find("\"seed\": 1"), 9, "\"seed\": 2");
  EXPECT_NE(location_free_run_json(a, "/src"), location_free_run_json(other_seed, "/src"));
}

TEST_F(GoldenDigests, WallClockFiguresAreLeftOutOfResults) {
  const std::string a = R"({"wall_time_s": 3.5, "diagnosers": {"two_tier": {"detected": 5,
    "tick_cpu_s": {"p99": 0.0007}, "tick_wall_s": {"p99": 0.0009},
    "cases": {"flatyre_jackal": {"tick_cpu_s": {"p99": 0.0006}, "tick_wall_s": null}}}}})";
  const std::string b = R"({"wall_time_s": 9.1, "diagnosers": {"two_tier": {"detected": 5,
    "tick_cpu_s": {"p99": 0.02}, "tick_wall_s": {"p99": 0.03},
    "cases": {"flatyre_jackal": {"tick_cpu_s": {"p99": 0.01}, "tick_wall_s": {"p99": 0.5}}}}}})";
  const std::string c = R"({"wall_time_s": 3.5, "diagnosers": {"two_tier": {"detected": 4,
    "tick_cpu_s": {"p99": 0.0007}, "tick_wall_s": {"p99": 0.0009},
    "cases": {"flatyre_jackal": {"tick_cpu_s": {"p99": 0.0006}, "tick_wall_s": null}}}}})";
  EXPECT_EQ(timing_free_results_json(a), timing_free_results_json(b));
  EXPECT_NE(timing_free_results_json(a), timing_free_results_json(c));
  EXPECT_EQ(timing_free_results_json(a).find("tick_"), std::string::npos);
}

TEST_F(GoldenDigests, TheFileReadsBackWhatWasWrittenAndRefusesAMalformedLine) {
  fs::create_directories(scratch_);
  const Digests digests = {{"m/run.json", std::string(64, 'a')},
                           {"campaign/results.json", std::string(64, 'b')}};
  write_digests(scratch_ / "d.sha256", digests);
  EXPECT_EQ(read_digests(scratch_ / "d.sha256"), digests);
  base::write_file_bytes((scratch_ / "bad.sha256").string(), "abc m/run.json\n");
  try {
    read_digests(scratch_ / "bad.sha256");
    FAIL() << "a malformed line was read";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("bad.sha256:1"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace faultbench::golden
