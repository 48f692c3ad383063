// One campaign over the ranks of `mpirun --oversubscribe -n N faultbench campaign ...`: the
// results database and results.json are the same for 1, 2 and 3 ranks as for the campaign on
// threads of one process, and a job killed mid-campaign resumes, on another number of ranks, to
// the same results.

#include <dirent.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "tests/app/campaign_scale_test_support.h"
#include "tests/app/results_content.h"
#include "tests/app/run_faultbench.h"

namespace cli_tests {
namespace {

namespace fs = std::filesystem;

// mpirun refuses root unless told twice (CI runs as root); and on a 2-core machine 3 ranks
// need --oversubscribe.
std::string mpirun(int ranks) {
  ::setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 1);
  ::setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 1);
  return "mpirun --oversubscribe -n " + std::to_string(ranks) + " " FAULTBENCH_BINARY;
}

std::int64_t stored_runs(const std::string& file) {
  sqlite3* db = nullptr;
  std::int64_t n = 0;
  if (sqlite3_open_v2(file.c_str(), &db, SQLITE_OPEN_READONLY, nullptr) == SQLITE_OK) {
    sqlite3_stmt* st = nullptr;
    if (sqlite3_prepare_v2(db, "SELECT count(*) FROM runs", -1, &st, nullptr) == SQLITE_OK &&
        sqlite3_step(st) == SQLITE_ROW)
      n = sqlite3_column_int64(st, 0);
    sqlite3_finalize(st);
  }
  sqlite3_close(db);
  return n;
}

// The processes of a session (field 6 of /proc/PID/stat), as a batch system's kill sees a job.
std::vector<pid_t> session_processes(pid_t session) {
  std::vector<pid_t> out;
  DIR* proc = opendir("/proc");
  while (dirent* e = proc ? readdir(proc) : nullptr) {
    const pid_t pid = std::atoi(e->d_name);
    if (pid <= 0) continue;
    std::ifstream stat("/proc/" + std::string(e->d_name) + "/stat");
    std::string line;
    std::getline(stat, line);
    const std::size_t close = line.rfind(')');
    if (close == std::string::npos) continue;
    std::istringstream fields(line.substr(close + 2));
    std::string state;
    pid_t ppid = 0, pgrp = 0, sid = 0;
    fields >> state >> ppid >> pgrp >> sid;
    if (sid == session && state != "Z") out.push_back(pid);
  }
  if (proc) closedir(proc);
  return out;
}

class MpiCampaign : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scratch_ = new Scratch("mpi_campaign");
    std::ofstream(*scratch_ / "small.yaml") << small_campaign_text();
    threads_ = run_faultbench("campaign " + *scratch_ / "small.yaml" + " --out " +
                              *scratch_ / "threads" + " --no-render -q -j 2");
  }
  static void TearDownTestSuite() { delete scratch_; }

  static std::string campaign_args(const std::string& file, const std::string& out) {
    return " campaign " + *scratch_ / file + " --out " + *scratch_ / out + " --no-train --model " +
           *scratch_ / "threads/model" + " --no-render -q";
  }

  static Scratch* scratch_;
  static CliResult threads_;
};
Scratch* MpiCampaign::scratch_ = nullptr;
CliResult MpiCampaign::threads_;

TEST_F(MpiCampaign, OneTwoAndThreeRanksGiveTheResultsOfOneProcess) {
  ASSERT_EQ(threads_.exit_code, 0) << threads_.output;
  const std::string expected = results_content(*scratch_ / "threads/results.sqlite");
  EXPECT_NE(expected.find("lidarIntercept_jackal|4|t6"), std::string::npos) << expected;
  const char* const dirs[] = {"ranks1", "ranks2", "ranks3"};
  for (int ranks : {1, 2, 3}) {
    const std::string out = dirs[ranks - 1];
    const CliResult r = run_command(mpirun(ranks) + campaign_args("small.yaml", out));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    // Rank 0 alone prints the tables.
    const std::string line = "small_scale: 12 evaluation runs";
    const std::size_t first = r.output.find(line);
    EXPECT_NE(first, std::string::npos) << r.output;
    EXPECT_EQ(r.output.find(line, first + 1), std::string::npos) << r.output;
    EXPECT_EQ(results_content(*scratch_ / (out + "/results.sqlite")), expected) << ranks;
    EXPECT_EQ(timeless_results(scratch_->path / out), timeless_results(scratch_->path / "threads"))
        << ranks;
  }
}

TEST_F(MpiCampaign, AJobKilledMidCampaignResumesOnOtherRanksToTheSameResults) {
  ASSERT_EQ(threads_.exit_code, 0) << threads_.output;
  // Longer runs, so that the kill lands while runs are still being handed out.
  std::string text = small_campaign_text();
  text.replace(text.find("duration: 12"), 12, "duration: 30");
  text.replace(text.find("seeds: [2, 3, 4, 5]"), 19, "seeds: [2, 3, 4, 5, 6, 7]");
  std::ofstream(*scratch_ / "long.yaml") << text;
  const CliResult whole = run_faultbench(campaign_args("long.yaml", "long_threads") + " -j 2");
  ASSERT_EQ(whole.exit_code, 0) << whole.output;

  const std::string db = *scratch_ / "killed/results.sqlite";
  const std::string command =
      mpirun(2) + campaign_args("long.yaml", "killed") + " > " + *scratch_ / "killed.log" + " 2>&1";
  const pid_t job = fork();
  ASSERT_GE(job, 0);
  if (job == 0) {
    setsid();  // the job's own session: every rank of it is killed below
    execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (stored_runs(db) < 3 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  for (pid_t pid : session_processes(job)) kill(pid, SIGKILL);
  int status = 0;
  waitpid(job, &status, 0);
  while (!session_processes(job).empty() && std::chrono::steady_clock::now() < deadline) {
    for (pid_t pid : session_processes(job)) kill(pid, SIGKILL);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  const std::int64_t at_kill = stored_runs(db);
  EXPECT_GE(at_kill, 3);
  EXPECT_LT(at_kill, 18) << "the kill came after the last run";

  const CliResult resumed =
      run_command(mpirun(3) + campaign_args("long.yaml", "killed") + " --resume");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_EQ(results_content(db), results_content(*scratch_ / "long_threads/results.sqlite"));
  EXPECT_EQ(timeless_results(scratch_->path / "killed"),
            timeless_results(scratch_->path / "long_threads"));
}

TEST_F(MpiCampaign, AFailureOnOneRankEndsTheWholeJobWithItsMessage) {
  const CliResult r = run_command(mpirun(2) + " campaign " + *scratch_ / "small.yaml" + " --out " +
                                  *scratch_ / "broken" + " --no-train --model " +
                                  *scratch_ / "no_such_model --no-render -q");
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("no_such_model"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace cli_tests
