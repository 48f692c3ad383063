#include "diagnosis/results.h"

#include <gtest/gtest.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "base/error.h"
#include "diagnosis/results_database.h"
#include "diagnosis/tick_segments.h"

namespace faultbench::diagnosis {
namespace {

namespace fs = std::filesystem;

// A fresh directory of its own per process (builds may run the tests side by side), removed
// when the test ends.
struct ScratchDir {
  explicit ScratchDir(const std::string& name)
      : path(fs::temp_directory_path() /
             ("faultbench_results_test_" + std::to_string(getpid()) + "_" + name)) {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~ScratchDir() {
    std::error_code ignored;
    fs::remove_all(path, ignored);
  }
  fs::path path;
};

RunScore hand_score(std::string case_name, std::string diagnoser, bool faulty, bool detected,
                    double latency_s, bool isolated, std::string diagnosed, int false_alarms,
                    double nominal_s, std::vector<double> ticks) {
  RunScore s;
  s.case_name = std::move(case_name);
  s.diagnoser = std::move(diagnoser);
  s.faulty = faulty;
  s.detected = detected;
  s.missed = faulty && !detected;
  s.latency_s = latency_s;
  s.confirmed_latency_s = latency_s + 1.0;
  s.isolated = isolated;
  s.diagnosed_class = std::move(diagnosed);
  s.false_alarms = false_alarms;
  s.nominal_s = nominal_s;
  for (double t : ticks) s.tick_times.push_back({t, 2.0 * t});  // wall: twice the CPU time
  if (faulty) s.correct_time_fraction = 0.0;
  if (faulty && detected) {
    s.declared_s = 36.0 + latency_s;
    s.correct_time_fraction = 0.9;
    s.scored_s = 100.0;
    s.class_changes = 3;
    s.class_changes_per_minute = 1.8;
    s.wrong_class_episodes = 1;
    s.wrong_class_s = 2.5;
    s.loop.in_the_loop = true;
    s.loop.end_state = "at_emergency_waypoint";
    s.loop.actions = {{36.0 + latency_s, "return_to_emergency_waypoint", 1, true, 50.0}};
    s.loop.actions_after_onset = 1;
    s.loop.return_ordered = s.loop.return_reached = true;
  }
  return s;
}

DiagnosisEvent event(double time, std::string fault_class, std::string component) {
  DiagnosisEvent e;
  e.time = time;
  e.diagnoser = "two_tier";
  e.fault_class = std::move(fault_class);
  e.component = std::move(component);
  e.action = Action::kReturnToEmergencyWaypoint;
  e.confidence = 0.75;
  e.cause_chain = {"deflated_front_right_tyre", "odometry_drift"};
  e.rules = {"rule_7"};
  e.facts = {"feedback current 3.1 A"};
  return e;
}

// Writes one complete run of key with two events and one score.
void write_run(ResultsDatabase& db, const RunKey& key, double latency_s) {
  db.begin_run(key, case_ground_truth(key.case_name, 36.0, std::nullopt, 0.0, 150.0));
  db.record_detection(event(36.5, kNormal, ""));
  db.record_detection(event(37.0, "AbNormalFlatyre", "front_right_wheel"));
  db.record_score(hand_score(key.case_name, "two_tier", true, true, latency_s, true,
                             "AbNormalFlatyre", 0, 36.0, {0.001, 0.002, 0.003}));
  db.end_run();
}

const RunKey kA{"flatyre_jackal", 1, "lap 2", "", ""};
const RunKey kB{"flatyre_jackal", 2, "lap 2", "", ""};
const RunKey kC{"flatyre_jackal", 3, "lap 2", "", ""};

// The same scenario, seed and onset steered by two diagnosers are two runs, each found by its key.
TEST(ResultsDatabase, RunsSteeredByDifferentDiagnosersAreKeptApart) {
  const ScratchDir scratch("steered");
  ResultsDatabase db(scratch.path / "results.sqlite");
  const RunKey by_ml{"flatyre_jackal", 1, "lap 2", "ml_only", ""};
  write_run(db, kA, 1.0);
  write_run(db, by_ml, 2.0);
  EXPECT_EQ(db.completed_runs(), (std::vector<RunKey>{kA, by_ml}));
  EXPECT_TRUE(db.is_complete(by_ml));
  EXPECT_FALSE(db.is_complete({"flatyre_jackal", 1, "lap 2", "kb_only", ""}));
  EXPECT_EQ(db.load_detections(by_ml).size(), 2u);
  write_run(db, by_ml, 3.0);  // run again: replaced, the other kept
  const std::vector<RunScore> scores = db.load_scores();
  ASSERT_EQ(scores.size(), 2u);
  EXPECT_DOUBLE_EQ(scores[0].latency_s, 1.0);
  EXPECT_DOUBLE_EQ(scores[1].latency_s, 3.0);
}

TEST(ResultsDatabase, AWriterDestroyedMidRunLeavesExactlyTheFinishedRuns) {
  const ScratchDir scratch("destroyed");
  const fs::path file = scratch.path / "results.sqlite";
  {
    ResultsDatabase db(file);
    write_run(db, kA, 1.0);
    write_run(db, kB, 2.0);
    db.begin_run(kC, case_ground_truth("flatyre_jackal", 36.0, std::nullopt, 0.0, 150.0));
    db.record_detection(event(40.0, "AbNormalFlatyre", "front_right_wheel"));
    db.record_score(hand_score("flatyre_jackal", "two_tier", true, true, 4.0, true,
                               "AbNormalFlatyre", 0, 36.0, {0.5}));
  }  // no end_run
  ResultsDatabase db(file);
  EXPECT_EQ(db.completed_runs(), (std::vector<RunKey>{kA, kB}));
  EXPECT_TRUE(db.is_complete(kA));
  EXPECT_FALSE(db.is_complete(kC));
  EXPECT_TRUE(db.load_detections(kC).empty());
  const std::vector<RunScore> scores = db.load_scores();
  ASSERT_EQ(scores.size(), 2u);
  EXPECT_DOUBLE_EQ(scores[0].latency_s, 1.0);
  EXPECT_DOUBLE_EQ(scores[1].latency_s, 2.0);
  ASSERT_EQ(scores[1].tick_times.size(), 3u);
  EXPECT_DOUBLE_EQ(scores[1].tick_times[2].cpu, 0.003);
  EXPECT_DOUBLE_EQ(scores[1].tick_times[2].wall, 0.006);
  ASSERT_TRUE(scores[1].tick_cpu);
  EXPECT_DOUBLE_EQ(scores[1].tick_cpu->max, 0.003);
  EXPECT_TRUE(scores[1].faulty && scores[1].detected && scores[1].isolated);
  // Every figure the aggregates need comes back, so a resumed campaign scores as a whole one.
  EXPECT_EQ(scores[1].correct_time_fraction, std::optional<double>(0.9));
  EXPECT_EQ(scores[1].class_changes_per_minute, std::optional<double>(1.8));
  EXPECT_EQ(scores[1].wrong_class_episodes, 1);
  EXPECT_DOUBLE_EQ(scores[1].wrong_class_s, 2.5);
  EXPECT_TRUE(scores[1].loop.in_the_loop && scores[1].loop.return_reached);
  EXPECT_EQ(scores[1].loop.end_state, "at_emergency_waypoint");
  ASSERT_EQ(scores[1].loop.actions.size(), 1u);
  EXPECT_EQ(scores[1].loop.actions[0].action, "return_to_emergency_waypoint");
  EXPECT_EQ(scores[1].loop.actions[0].achieved_at, std::optional<double>(50.0));

  const std::vector<DiagnosisEvent> events = db.load_detections(kA);
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[1].fault_class, "AbNormalFlatyre");
  EXPECT_EQ(events[1].component, "front_right_wheel");
  EXPECT_EQ(events[1].action, Action::kReturnToEmergencyWaypoint);
  EXPECT_DOUBLE_EQ(events[1].confidence, 0.75);
  EXPECT_EQ(events[1].cause_chain,
            (std::vector<std::string>{"deflated_front_right_tyre", "odometry_drift"}));
  EXPECT_EQ(events[1].facts, std::vector<std::string>{"feedback current 3.1 A"});
}

TEST(ResultsDatabase, AProcessKilledMidRunLeavesExactlyTheFinishedRuns) {
  const ScratchDir scratch("killed");
  const fs::path file = scratch.path / "results.sqlite";
  {
    ResultsDatabase db(file);
    write_run(db, kA, 1.0);
    write_run(db, kB, 2.0);
  }
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    // The campaign dies in the middle of run C: no commit, no destructor.
    auto* db = new ResultsDatabase(file);
    db->begin_run(kC, case_ground_truth("flatyre_jackal", 36.0, std::nullopt, 0.0, 150.0));
    for (int i = 0; i < 20000; ++i) db->record_detection(event(36.0 + i, "AbNormalFlatyre", "x"));
    _exit(0);
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  // Enough rows that SQLite spilled uncommitted pages to its write-ahead log.
  EXPECT_GT(fs::file_size(fs::path(file.string() + "-wal")), 1u << 20);
  ResultsDatabase db(file);
  EXPECT_EQ(db.completed_runs(), (std::vector<RunKey>{kA, kB}));
  EXPECT_EQ(db.load_scores().size(), 2u);
  // --resume finishes the rest.
  write_run(db, kC, 3.0);
  EXPECT_EQ(db.completed_runs(), (std::vector<RunKey>{kA, kB, kC}));
}

TEST(ResultsDatabase, ARerunReplacesTheRunOfTheSameKey) {
  const ScratchDir scratch("rerun");
  const fs::path file = scratch.path / "results.sqlite";
  ResultsDatabase db(file);
  write_run(db, kA, 1.0);
  write_run(db, kA, 5.0);
  EXPECT_EQ(db.completed_runs(), std::vector<RunKey>{kA});
  ASSERT_EQ(db.load_scores().size(), 1u);
  EXPECT_DOUBLE_EQ(db.load_scores()[0].latency_s, 5.0);
  EXPECT_EQ(db.load_detections(kA).size(), 2u);
}

TEST(ResultsDatabase, AFileThatIsNotSqliteIsRefusedByName) {
  const ScratchDir scratch("bad");
  const fs::path file = scratch.path / "notes.sqlite";
  std::ofstream(file)
      << "this is a text file, not an SQLite database, long enough to have a header\n";
  try {
    ResultsDatabase db(file);
    FAIL() << "opened a text file";
  } catch (const base::InputError& e) {
    EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("not a database"), std::string::npos) << e.what();
  }
}

TEST(ResultsDatabase, AnotherSqliteDatabaseIsRefusedByName) {
  const ScratchDir scratch("other");
  const fs::path& dir = scratch.path;
  const fs::path file = dir / "other.sqlite";
  sqlite3* other = nullptr;
  ASSERT_EQ(sqlite3_open(file.c_str(), &other), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(other, "CREATE TABLE runs (x INTEGER)", nullptr, nullptr, nullptr),
            SQLITE_OK);
  sqlite3_close(other);
  try {
    ResultsDatabase db(file);
    FAIL() << "opened another schema";
  } catch (const base::InputError& e) {
    EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("not faultbench results"), std::string::npos) << e.what();
  }
}

// Shards and MPI workers hand their runs over as databases: every row of every run arrives,
// a run of a key already here is replaced, and the scores come back in key order whatever
// order the runs were stored in.
TEST(ResultsDatabase, ImportedRunsArriveWholeAndReplaceTheirKey) {
  const ScratchDir scratch("import");
  const fs::path shard_file = scratch.path / "shard.sqlite";
  {
    ResultsDatabase shard(shard_file);
    write_run(shard, kC, 3.0);
    write_run(shard, kA, 1.5);
  }
  ResultsDatabase worker(":memory:");
  write_run(worker, kB, 2.0);
  worker.set_meta("shard", "2/3");

  ResultsDatabase db(scratch.path / "results.sqlite");
  write_run(db, kA, 9.0);  // replaced by the shard's run of the same key
  db.import_runs(shard_file);
  db.import_runs(worker.serialize(), "rank 1");
  EXPECT_EQ(db.completed_runs(), (std::vector<RunKey>{kC, kA, kB}));
  const std::vector<RunScore> scores = db.load_scores();
  ASSERT_EQ(scores.size(), 3u);
  EXPECT_DOUBLE_EQ(scores[0].latency_s, 1.5);  // kA: seed 1 first
  EXPECT_DOUBLE_EQ(scores[1].latency_s, 2.0);
  EXPECT_DOUBLE_EQ(scores[2].latency_s, 3.0);
  EXPECT_EQ(scores[0].tick_times.size(), 3u);
  ASSERT_EQ(scores[1].loop.actions.size(), 1u);
  EXPECT_EQ(db.load_detections(kB).size(), 2u);
  EXPECT_EQ(db.load_detections(kA).front().cause_chain, event(0, "", "").cause_chain);
  EXPECT_FALSE(db.meta("shard").has_value()) << "the source's meta stays with it";
}

TEST(ResultsDatabase, ImportingSomethingElseIsRefusedByNameAndChangesNothing) {
  const ScratchDir scratch("import_bad");
  ResultsDatabase db(scratch.path / "results.sqlite");
  write_run(db, kA, 1.0);
  const fs::path text = scratch.path / "notes.sqlite";
  std::ofstream(text) << "this is a text file, not an SQLite database, long enough\n";
  EXPECT_THROW(db.import_runs(scratch.path / "missing.sqlite"), base::InputError);
  EXPECT_THROW(db.import_runs(text), base::InputError);
  try {
    db.import_runs(std::vector<unsigned char>{1, 2, 3}, "rank 2");
    FAIL() << "imported three bytes";
  } catch (const base::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("rank 2"), std::string::npos) << e.what();
  }
  EXPECT_EQ(db.completed_runs(), std::vector<RunKey>{kA});
  write_run(db, kB, 2.0);  // still usable: nothing left attached or open
  EXPECT_EQ(db.completed_runs().size(), 2u);
}

// Two faults at once: the tyre from 20 s, the drift from 36 s to 50 s.
GroundTruth two_fault_truth() {
  GroundTruth truth;
  truth.case_name = "drift_during_deflation_jackal";
  truth.run_end_s = 60.0;
  truth.set_faults({{0, "AbNormalFlatyre", {"front_right_wheel", "front_right_tyre"}, 20.0, {}},
                    {1, "AbNormalOdomDrift", {"left_encoder"}, 36.0, 50.0}});
  return truth;
}

// Ticks every 0.5 s to 60 s: the tyre named from 22 s, the drift beside it from 38 s.
std::vector<DiagnosisEvent> two_fault_events() {
  std::vector<DiagnosisEvent> events;
  for (int i = 0; i <= 120; ++i) {
    const double t = 0.5 * i;
    events.push_back(event(t, t >= 22.0 ? "AbNormalFlatyre" : kNormal, "front_right_wheel"));
    if (t >= 38.0) events.push_back(event(t, "AbNormalOdomDrift", "left_encoder"));
  }
  return events;
}

void expect_same_faults(const std::vector<FaultScore>& a, const std::vector<FaultScore>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].index, b[k].index) << k;
    EXPECT_EQ(a[k].fault_class, b[k].fault_class) << k;
    EXPECT_DOUBLE_EQ(a[k].onset_s, b[k].onset_s) << k;
    EXPECT_EQ(a[k].detected, b[k].detected) << k;
    EXPECT_EQ(a[k].missed, b[k].missed) << k;
    EXPECT_DOUBLE_EQ(a[k].latency_s, b[k].latency_s) << k;
    EXPECT_DOUBLE_EQ(a[k].confirmed_latency_s, b[k].confirmed_latency_s) << k;
    EXPECT_EQ(a[k].named_first, b[k].named_first) << k;
  }
}

TEST(ResultsDatabase, EveryFaultOfARunAndItsOwnScoreReadBackAndTravelWithTheRun) {
  const ScratchDir scratch("two_faults");
  const RunKey key{"drift_during_deflation_jackal", 7, "default", "", ""};
  const GroundTruth truth = two_fault_truth();
  const std::vector<DiagnosisEvent> events = two_fault_events();
  const RunScore live = score_run(truth, "two_tier", events, {});
  ASSERT_EQ(live.faults.size(), 2u);
  ASSERT_TRUE(live.faults[1].detected);  // 2 s, and the tyre's 2 s too
  const fs::path file = scratch.path / "results.sqlite";
  {
    ResultsDatabase db(file);
    RunParameters parameters;
    parameters.fault_params_json = {R"({"joint":"front_right_wheel","radius_loss":0.02})",
                                    R"({"side":"left","scale_rate":0.002,"bias":0.0})"};
    db.begin_run(key, truth, parameters);
    db.record_ticks("two_tier", tick_segments(events));
    db.record_score(live);
    db.end_run();
  }
  ResultsDatabase db(file);
  const std::vector<RunScore> scores = db.load_scores();
  ASSERT_EQ(scores.size(), 1u);
  expect_same_faults(scores[0].faults, live.faults);
  const std::vector<RecordedTicks> ticks = db.load_ticks();
  ASSERT_EQ(ticks.size(), 1u);
  const std::vector<TruthFault> stored = ticks[0].truth.acting_faults();
  ASSERT_EQ(stored.size(), 2u);
  EXPECT_EQ(stored[1].index, 1u);
  EXPECT_EQ(stored[1].fault_class, "AbNormalOdomDrift");
  EXPECT_EQ(stored[1].components, std::vector<std::string>{"left_encoder"});
  EXPECT_DOUBLE_EQ(stored[1].onset_s, 36.0);
  EXPECT_DOUBLE_EQ(*stored[1].end_s, 50.0);
  EXPECT_FALSE(stored[0].end_s);
  // Each fault's parameters, the one the sweep did not vary included.
  EXPECT_EQ(ticks[0].parameters.fault_params_json,
            std::vector<std::string>({R"({"joint":"front_right_wheel","radius_loss":0.02})",
                                      R"({"side":"left","scale_rate":0.002,"bias":0.0})"}));
  // The stored truth and ticks score again to the live per-fault figures.
  expect_same_faults(
      score_run(ticks[0].truth, "two_tier", replay_events("two_tier", ticks[0].segments), {})
          .faults,
      live.faults);

  // A shard's run arrives with its faults; a rerun of the key leaves one run's rows.
  ResultsDatabase merged(":memory:");
  merged.import_runs(file);
  merged.import_runs(file);
  const std::vector<RunScore> imported = merged.load_scores();
  ASSERT_EQ(imported.size(), 1u);
  expect_same_faults(imported[0].faults, live.faults);
  ASSERT_EQ(merged.load_ticks().size(), 1u);
  EXPECT_EQ(merged.load_ticks()[0].truth.faults.size(), 2u);

  // The per-fault aggregates are stored beside the case's.
  db.record_aggregates(score_campaign(scores));
  sqlite3* raw = nullptr;
  ASSERT_EQ(sqlite3_open(file.c_str(), &raw), SQLITE_OK);
  sqlite3_stmt* st = nullptr;
  ASSERT_EQ(sqlite3_prepare_v2(raw,
                               "SELECT runs, value FROM aggregates WHERE diagnoser = 'two_tier' "
                               "AND case_name = 'drift_during_deflation_jackal' AND figure = "
                               "'faults[1].latency_median_s'",
                               -1, &st, nullptr),
            SQLITE_OK);
  ASSERT_EQ(sqlite3_step(st), SQLITE_ROW);
  EXPECT_EQ(sqlite3_column_int(st, 0), 1);
  EXPECT_DOUBLE_EQ(sqlite3_column_double(st, 1), 2.0);
  sqlite3_finalize(st);
  sqlite3_close(raw);
}

// A run's row deleted by hand (a shard's last run dropped to mimic a kill) leaves its children;
// SQLite gives the next run the same id, and the next run must not inherit them.
TEST(ResultsDatabase, ARunDeletedByHandLeavesNothingToTheNextRunOfItsId) {
  const ScratchDir scratch("orphans");
  const fs::path file = scratch.path / "results.sqlite";
  const RunKey key{"drift_during_deflation_jackal", 7, "default", "", ""};
  {
    ResultsDatabase db(file);
    db.begin_run(key, two_fault_truth());
    db.record_score(score_run(two_fault_truth(), "two_tier", two_fault_events(), {}));
    db.end_run();
  }
  sqlite3* raw = nullptr;
  ASSERT_EQ(sqlite3_open(file.c_str(), &raw), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(raw, "DELETE FROM scores; DELETE FROM runs;", nullptr, nullptr, nullptr),
            SQLITE_OK);
  sqlite3_close(raw);
  ResultsDatabase db(file);
  db.begin_run(kA, case_ground_truth("flatyre_jackal", 36.0, std::nullopt, 0.0, 150.0));
  db.record_score(hand_score("flatyre_jackal", "two_tier", true, true, 1.0, true, "AbNormalFlatyre",
                             0, 36.0, {}));
  db.end_run();
  const std::vector<RunScore> scores = db.load_scores();
  ASSERT_EQ(scores.size(), 1u);
  EXPECT_TRUE(scores[0].faults.empty());  // the hand score has none; the old run's are gone
  db.begin_run(kB, two_fault_truth());
  db.end_run();
}

// A fault-free run has no fault class and no onset: a query for them finds NULL, as SQL means
// "none", not '' and 0.0, which read as a class and an onset at 0 s.
TEST(ResultsDatabase, AFaultFreeRunStoresNullForItsFaultClassAndOnset) {
  const ScratchDir scratch("nulls");
  const fs::path file = scratch.path / "results.sqlite";
  const RunKey baseline{"baseline_jackal", 1, "lap 2", "", ""};
  {
    ResultsDatabase db(file);
    db.begin_run(baseline, case_ground_truth("baseline_jackal", 36.0, std::nullopt, 0.0, 150.0));
    db.end_run();
    write_run(db, kA, 1.0);
  }
  sqlite3* raw = nullptr;
  ASSERT_EQ(sqlite3_open(file.c_str(), &raw), SQLITE_OK);
  std::vector<std::string> rows;
  const auto collect = [](void* out, int n, char** values, char**) {
    std::string row;
    for (int i = 0; i < n; ++i) row += std::string(i ? "|" : "") + (values[i] ? values[i] : "NULL");
    static_cast<std::vector<std::string>*>(out)->push_back(row);
    return 0;
  };
  ASSERT_EQ(sqlite3_exec(raw, "SELECT case_name, fault_class, onset_s FROM runs ORDER BY id",
                         collect, &rows, nullptr),
            SQLITE_OK);
  sqlite3_close(raw);
  EXPECT_EQ(rows, (std::vector<std::string>{"baseline_jackal|NULL|NULL",
                                            "flatyre_jackal|AbNormalFlatyre|36.0"}));
}

TEST(ResultsDatabase, MetaValuesAreKeptAndReplaced) {
  const ScratchDir scratch("meta");
  const fs::path file = scratch.path / "results.sqlite";
  {
    ResultsDatabase db(file);
    EXPECT_FALSE(db.meta("campaign_sha256").has_value());
    db.set_meta("campaign_sha256", "abc");
    db.set_meta("campaign_sha256", "def");
  }
  EXPECT_EQ(ResultsDatabase(file).meta("campaign_sha256"), "def");
}

// Two tyre runs and a baseline hour for two_tier, one tyre run for ros_baseline.
CampaignScore hand_campaign() {
  std::vector<RunScore> runs = {
      hand_score("flatyre_jackal", "two_tier", true, true, 0.8, true, "AbNormalFlatyre", 0, 36.0,
                 {0.001, 0.002}),
      hand_score("flatyre_jackal", "two_tier", true, false, 0.0, false, kNormal, 0, 36.0, {0.001}),
      hand_score("baseline_jackal", "two_tier", false, false, 0.0, false, "AbNormalPower", 1,
                 3600.0 - 72.0, {0.004}),
      hand_score("flatyre_jackal", "ros_baseline", true, true, 6.0, false, "AbNormalFlatyre", 0,
                 36.0, {}),
  };
  return score_campaign(runs);
}

TEST(Results, JsonHasTheIssuesKeysForEachDiagnoserAndCase) {
  const nlohmann::json j = nlohmann::json::parse(results_json(hand_campaign(), 93.5));
  EXPECT_DOUBLE_EQ(j.at("wall_time_s").get<double>(), 93.5);
  EXPECT_EQ(j.at("persistence").at("min_ticks").get<int>(), 3);
  const auto& diagnosers = j.at("diagnosers");
  ASSERT_EQ(diagnosers.size(), 4u);
  const std::vector<std::string> keys = {"runs",
                                         "detected",
                                         "missed",
                                         "detection_rate",
                                         "detection_rate_ci95",
                                         "latency_median_s",
                                         "latency_median_s_ci95",
                                         "latency_max_s",
                                         "isolation_accuracy",
                                         "isolation_accuracy_ci95",
                                         "correct_time_mean",
                                         "correct_time_mean_ci95",
                                         "class_changes_per_minute_median",
                                         "class_changes_per_minute_median_ci95",
                                         "wrong_class_episodes",
                                         "false_alarms_per_hour",
                                         "false_alarms_per_hour_ci95",
                                         "return_reached_share",
                                         "return_reached_share_ci95",
                                         "tick_cpu_s",
                                         "tick_wall_s"};
  for (const char* name : {"two_tier", "ml_only", "kb_only", "ros_baseline"}) {
    const auto& d = diagnosers.at(name);
    for (const std::string& key : keys) EXPECT_TRUE(d.contains(key)) << name << " " << key;
    ASSERT_EQ(d.at("cases").size(), 7u) << name;
    for (const std::string& case_name : kCaseNames) {
      for (const std::string& key : keys) EXPECT_TRUE(d.at("cases").at(case_name).contains(key));
    }
  }
  const auto& tyre = diagnosers.at("two_tier").at("cases").at("flatyre_jackal");
  EXPECT_EQ(tyre.at("runs"), 2);
  EXPECT_EQ(tyre.at("detected"), 1);
  EXPECT_EQ(tyre.at("missed"), 1);
  EXPECT_DOUBLE_EQ(tyre.at("latency_median_s").get<double>(), 0.8);
  EXPECT_DOUBLE_EQ(tyre.at("latency_max_s").get<double>(), 0.8);
  EXPECT_DOUBLE_EQ(tyre.at("isolation_accuracy").get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(tyre.at("false_alarms_per_hour").get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(tyre.at("tick_cpu_s").at("p99").get<double>(), 0.002);
  EXPECT_DOUBLE_EQ(tyre.at("tick_wall_s").at("p99").get<double>(), 0.004);
  // Wilson's interval for 1 of 2.
  EXPECT_NEAR(tyre.at("isolation_accuracy_ci95").at(0).get<double>(), 0.0945, 1e-4);
  EXPECT_NEAR(tyre.at("isolation_accuracy_ci95").at(1).get<double>(), 0.9055, 1e-4);
  // The correct-time mean is over both faulty runs: 0.9 and 0 for the run never diagnosed.
  EXPECT_DOUBLE_EQ(tyre.at("correct_time_mean").get<double>(), 0.45);
  EXPECT_EQ(tyre.at("returns_ordered"), 1);
  EXPECT_EQ(tyre.at("returns_reached"), 1);
  const auto& two = diagnosers.at("two_tier");
  EXPECT_EQ(two.at("runs"), 3);
  EXPECT_DOUBLE_EQ(two.at("false_alarms_per_hour").get<double>(), 1.0);  // 1 alarm in 3528 + 72 s
  const auto& clean = two.at("cases").at("baseline_jackal");
  EXPECT_TRUE(clean.at("latency_median_s").is_null());
  EXPECT_TRUE(clean.at("isolation_accuracy").is_null());
  EXPECT_EQ(diagnosers.at("ml_only").at("runs"), 0);
  EXPECT_TRUE(diagnosers.at("ml_only").at("tick_cpu_s").is_null());
  // Garwood's interval for 1 alarm in an hour.
  EXPECT_NEAR(two.at("false_alarms_per_hour_ci95").at(0).get<double>(), 0.0253, 1e-4);
  EXPECT_NEAR(two.at("false_alarms_per_hour_ci95").at(1).get<double>(), 5.5716, 1e-4);
  EXPECT_EQ(two.at("confusion").at("cases").at("baseline_jackal").at(6), 1);  // Other
  EXPECT_EQ(two.at("confusion").at("cases").at("flatyre_jackal").at(0), 1);   // Normal
}

TEST(Results, MarkdownHasThePerFaultSideBySideAndConfusionTables) {
  const std::string md = results_markdown(hand_campaign(), 93.5);
  EXPECT_NE(md.find("Wall time 93.5 s"), std::string::npos);
  EXPECT_NE(md.find("| flatyre_jackal | 2 | 1 / 2 | 0.80 [0.80, 0.80] | 0.80 | "
                    "50.0 % [9.5 %, 90.5 %] | 45.0 % [0.0 %, 90.0 %] | 1.80 [1.80, 1.80] | "
                    "1 (2.5 s) | 0.00 [0.00, 184.44] | 1 / 1 | 1 / 1 | 2.000 | 4.000 |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| baseline_jackal | 1 | – | – | – | – | – | – | 0 (0.0 s) | "
                    "1.02 [0.03, 5.69] | – | – | 4.000 | 8.000 |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| case | two_tier | ml_only | kb_only | ros_baseline |"), std::string::npos);
  EXPECT_NE(md.find("| flatyre_jackal | 1 / 2, 0.80, 50.0 %, 45.0 % | –, –, –, – | "
                    "–, –, –, – | 1 / 1, 6.00, 0.0 %, 90.0 % |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("## Confusion: two_tier"), std::string::npos);
  EXPECT_NE(md.find("| flatyre_jackal | 1 | 1 | 0 | 0 | 0 | 0 | 0 |"), std::string::npos) << md;
  EXPECT_EQ(md.find("## Confusion: ml_only"), std::string::npos);  // it did not run
}

// results.md says what each column counts, and sets the latency targets beside the medians.
TEST(Results, MarkdownDefinesItsColumnsAndGivesTheLatencyTargets) {
  const std::string md = results_markdown(hand_campaign(), 1.0);
  ASSERT_EQ(aggregate_columns().size(), aggregate_column_definitions().size());
  for (std::size_t c = 0; c < aggregate_columns().size(); ++c) {
    EXPECT_NE(md.find("- **" + aggregate_columns()[c] + "**: " + aggregate_column_definitions()[c]),
              std::string::npos)
        << aggregate_columns()[c];
  }
  EXPECT_NE(md.find("## Latency targets"), std::string::npos) << md;
  EXPECT_NE(md.find("| flatyre_jackal | <= 3.0 | 0.80 [0.80, 0.80], 1 / 2 detected | "),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| 6.00 [6.00, 6.00], 1 / 1 detected |"), std::string::npos) << md;
  // Only the cases that ran, and a fault-free case has no target.
  const TextTable targets = latency_target_table(hand_campaign());
  ASSERT_EQ(targets.rows.size(), 1u);
  EXPECT_EQ(targets.header.at(2), "two_tier: median (s), runs");
}

// Three runs of two faults at once for two_tier: both found in one (the drift first), the tyre
// alone in another, neither in the third.
CampaignScore two_fault_campaign() {
  std::vector<RunScore> runs;
  for (int k = 0; k < 3; ++k) {
    RunScore s = hand_score("drift_during_deflation_jackal", "two_tier", true, k == 0, 2.0, k < 2,
                            "AbNormalFlatyre", 0, 20.0, {0.001});
    FaultScore tyre{0, "AbNormalFlatyre", 20.0, k < 2, k == 2, 3.0 + k, 4.0 + k, k == 1};
    FaultScore drift{1, "AbNormalOdomDrift", 36.0, k == 0, k != 0, 1.5, 2.5, k == 0};
    s.faults = {tyre, drift};
    runs.push_back(std::move(s));
  }
  return score_campaign(runs);
}

TEST(Results, EachFaultOfACaseOfSeveralIsReportedWithItsIntervals) {
  const nlohmann::json j = nlohmann::json::parse(results_json(two_fault_campaign(), 1.0));
  const auto& at_once = j.at("diagnosers").at("two_tier").at("faults_at_once");
  const auto& pair = at_once.at("drift_during_deflation_jackal");
  EXPECT_EQ(pair.at("runs"), 3);
  EXPECT_EQ(pair.at("all_detected"), 1);
  EXPECT_EQ(pair.at("none_detected"), 1);
  EXPECT_EQ(pair.at("named_together"), 0);
  ASSERT_EQ(pair.at("faults").size(), 2u);
  const auto& tyre = pair.at("faults").at(0);
  EXPECT_EQ(tyre.at("fault_class"), "AbNormalFlatyre");
  EXPECT_EQ(tyre.at("detected"), 2);
  EXPECT_DOUBLE_EQ(tyre.at("latency_median_s").get<double>(), 3.5);
  EXPECT_EQ(tyre.at("named_first"), 1);
  // Wilson's interval for 2 of 3: [20.8 %, 93.9 %].
  EXPECT_NEAR(tyre.at("detection_rate_ci95").at(0).get<double>(), 0.2077, 1e-4);
  EXPECT_NEAR(tyre.at("detection_rate_ci95").at(1).get<double>(), 0.9385, 1e-4);
  EXPECT_EQ(pair.at("faults").at(1).at("named_first"), 1);
  EXPECT_TRUE(j.at("diagnosers").at("ml_only").at("faults_at_once").empty());
  // A campaign without such runs has no such key: its results read as before.
  EXPECT_FALSE(nlohmann::json::parse(results_json(hand_campaign(), 1.0))
                   .at("diagnosers")
                   .at("two_tier")
                   .contains("faults_at_once"));

  const std::string md = results_markdown(two_fault_campaign(), 1.0);
  EXPECT_NE(md.find("## Two faults at once"), std::string::npos);
  EXPECT_NE(md.find("| drift_during_deflation_jackal | two_tier | faults[0] AbNormalFlatyre | 3 | "
                    "2 / 3, 66.7 % [20.8 %, 93.9 %] |"),
            std::string::npos)
      << md;
  EXPECT_NE(
      md.find("| drift_during_deflation_jackal | two_tier | 3 | 1 / 3, 33.3 % [6.1 %, 79.2 %] "
              "| AbNormalFlatyre 1, AbNormalOdomDrift 1 | 0 | 1 |"),
      std::string::npos)
      << md;
  EXPECT_EQ(results_markdown(hand_campaign(), 1.0).find("Two faults at once"), std::string::npos);
}

TEST(Results, WritesBothFilesAndRefusesAnUnwritableDirectory) {
  const ScratchDir scratch("write");
  const fs::path& dir = scratch.path;
  write_results(dir / "out", hand_campaign(), 1.0);
  EXPECT_TRUE(fs::exists(dir / "out" / "results.json"));
  EXPECT_TRUE(fs::exists(dir / "out" / "results.md"));
  std::ofstream(dir / "file") << "x";
  EXPECT_THROW(write_results(dir / "file", hand_campaign(), 1.0), base::InputError);
}

}  // namespace
}  // namespace faultbench::diagnosis
