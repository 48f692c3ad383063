// A campaign killed with SIGKILL at seeded random moments, in its training and in its
// evaluation, and resumed with --resume after each kill, ends with the database and results of
// the same campaign run without a kill. The moments: the first quarter of the kills (at least
// one) land in training, each at a random share of the training time the uninterrupted run took
// (a resumed campaign trains again until its model is whole); the others in evaluation, each at
// a random share of the evaluation time still to go, from the runs stored.
//
// Environment (scripts/kill_resume.sh sets them): FAULTBENCH_KILLS (default 4),
// FAULTBENCH_KILL_SEED (default 1), FAULTBENCH_KILL_CAMPAIGN (a campaign file; default the
// small campaign of campaign_scale_test_support.h) and FAULTBENCH_KILL_ARGS (more options for
// every `faultbench campaign`, default `--no-render`).

#include <gtest/gtest.h>
#include <signal.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "tests/app/campaign_scale_test_support.h"
#include "tests/app/results_content.h"

namespace cli_tests {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

std::string env_or(const char* name, const std::string& otherwise) {
  const char* v = std::getenv(name);
  return v != nullptr && *v != '\0' ? v : otherwise;
}

// `faultbench campaign FILE --out DIR ARGS... [--resume]` in its own process group, its output
// to `log`.
pid_t start_campaign(const std::string& file, const std::string& dir, const std::string& args,
                     bool resume, const std::string& log) {
  std::vector<std::string> argv = {FAULTBENCH_BINARY, "campaign", file, "--out", dir};
  std::istringstream extra(args);
  for (std::string a; extra >> a;) argv.push_back(a);
  if (resume) argv.emplace_back("--resume");
  std::fflush(stdout);  // or the child's copy of the buffer is written again
  const pid_t pid = fork();
  if (pid == 0) {
    setpgid(0, 0);
    std::FILE* out = std::freopen(log.c_str(), "a", stdout);
    if (out != nullptr) dup2(fileno(stdout), STDERR_FILENO);
    std::vector<char*> c;
    for (std::string& a : argv) c.push_back(a.data());
    c.push_back(nullptr);
    execv(c[0], c.data());
    _exit(127);
  }
  return pid;
}

// Waits for `pid` up to `limit` (or for ever); returns its exit code, -1 if still running.
int wait_for(pid_t pid, std::optional<Clock::duration> limit) {
  const auto until = limit ? Clock::now() + *limit : Clock::time_point::max();
  for (;;) {
    int status = 0;
    if (waitpid(pid, &status, limit ? WNOHANG : 0) == pid) {
      return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    }
    if (Clock::now() >= until) return -1;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}

std::int64_t stored_runs(const std::string& db_file) {
  if (!fs::exists(db_file)) return 0;
  sqlite3* db = nullptr;
  std::int64_t n = 0;
  if (sqlite3_open_v2(db_file.c_str(), &db, SQLITE_OPEN_READONLY, nullptr) == SQLITE_OK) {
    n = std::atoll(query_rows(db, "SELECT count(*) FROM runs").c_str());
  }
  sqlite3_close(db);
  return n;
}

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

TEST(CampaignKill, KilledAtRandomMomentsAndResumedItEndsWithTheResultsOfOneUninterruptedRun) {
  const Scratch scratch("campaign_kill");
  std::string file = env_or("FAULTBENCH_KILL_CAMPAIGN", "");
  if (file.empty()) {
    file = scratch / "small.yaml";
    std::ofstream(file) << small_campaign_text();
  }
  const std::string args = env_or("FAULTBENCH_KILL_ARGS", "--no-render");
  const int kills = std::stoi(env_or("FAULTBENCH_KILLS", "4"));
  std::mt19937_64 rng(std::stoull(env_or("FAULTBENCH_KILL_SEED", "1")));

  // The uninterrupted campaign, timed: its training (until the model is whole) and the rest.
  const std::string ref = scratch / "uninterrupted";
  const auto start = Clock::now();
  const pid_t pid = start_campaign(file, ref, args, false, scratch / "uninterrupted.log");
  double train_s = 0.0;
  int rc = -1;
  while ((rc = wait_for(pid, std::chrono::milliseconds(5))) == -1) {
    if (train_s == 0.0 && fs::exists(fs::path(ref) / "model/manifest.json")) {
      train_s = seconds_since(start);
    }
  }
  ASSERT_EQ(rc, 0) << "see " << scratch / "uninterrupted.log";
  ASSERT_GT(train_s, 0.0) << "the campaign trained no model: give one that trains";
  const double total_s = seconds_since(start);
  const std::int64_t runs = stored_runs(ref + "/results.sqlite");
  ASSERT_GT(runs, 0);
  std::printf("uninterrupted: %.2f s, training %.2f s, %lld runs\n", total_s, train_s,
              static_cast<long long>(runs));

  const std::string dir = scratch / "killed";
  const int in_training = std::max(1, kills / 4);
  int landed_training = 0, landed_evaluation = 0;
  for (int k = 0; k < kills; ++k) {
    const std::int64_t stored = stored_runs(dir + "/results.sqlite");
    const bool training = k < in_training;
    const double span = training ? train_s : (total_s - train_s) * double(runs - stored) / runs;
    // Training kills stop short of the reference's end of training, which a resumed attempt
    // under less load may reach sooner.
    const double at =
        std::uniform_real_distribution<double>(0.05, training ? 0.8 : 0.95)(rng) * span;
    const pid_t p = start_campaign(file, dir, args, k > 0, scratch / "killed.log");
    const int rc =
        wait_for(p, std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(at)));
    if (rc != -1) {
      ASSERT_EQ(rc, 0) << "see " << scratch / "killed.log";
      std::printf("kill %2d: the campaign finished before %.2f s\n", k + 1, at);
      break;
    }
    kill(-p, SIGKILL);
    wait_for(p, std::nullopt);
    const bool had_model = fs::exists(fs::path(dir) / "model/manifest.json");
    (had_model ? landed_evaluation : landed_training) += 1;
    std::printf("kill %2d at %6.2f s: %s, %lld of %lld runs stored\n", k + 1, at,
                had_model ? "evaluating" : "training",
                static_cast<long long>(stored_runs(dir + "/results.sqlite")),
                static_cast<long long>(runs));
  }
  const pid_t last = start_campaign(file, dir, args, true, scratch / "killed.log");
  ASSERT_EQ(wait_for(last, std::nullopt), 0) << "see " << scratch / "killed.log";
  std::printf("kills landed: %d in training, %d in evaluation\n", landed_training,
              landed_evaluation);

  EXPECT_GE(landed_training, 1);
  EXPECT_GE(landed_evaluation, 1);
  EXPECT_EQ(results_content(dir + "/results.sqlite"), results_content(ref + "/results.sqlite"));
  EXPECT_EQ(timeless_results(dir), timeless_results(ref));
}

}  // namespace
}  // namespace cli_tests
