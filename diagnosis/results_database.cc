#include "diagnosis/results_database.h"

#include <sqlite3.h>

#include <nlohmann/json.hpp>
#include <optional>
#include <string_view>
#include <utility>

#include "base/check.h"
#include "base/error.h"

namespace faultbench::diagnosis {
namespace {

constexpr const char* kSchemaVersion = "faultbench-results-1";

constexpr const char* kSchema = R"sql(
CREATE TABLE IF NOT EXISTS meta (key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS runs (
  id INTEGER PRIMARY KEY,
  case_name TEXT NOT NULL, seed INTEGER NOT NULL, onset TEXT NOT NULL,
  fault_class TEXT NOT NULL, components TEXT NOT NULL,
  onset_s REAL NOT NULL, end_s REAL, run_start_s REAL NOT NULL, run_end_s REAL NOT NULL,
  UNIQUE (case_name, seed, onset));
CREATE TABLE IF NOT EXISTS detections (
  run_id INTEGER NOT NULL REFERENCES runs (id), diagnoser TEXT NOT NULL, time_s REAL NOT NULL,
  fault_class TEXT NOT NULL, component TEXT NOT NULL, action TEXT NOT NULL,
  confidence REAL NOT NULL, intermittent INTEGER NOT NULL,
  cause_chain TEXT NOT NULL, rules TEXT NOT NULL, facts TEXT NOT NULL);
CREATE INDEX IF NOT EXISTS detections_by_run ON detections (run_id, diagnoser, time_s);
CREATE TABLE IF NOT EXISTS scores (
  run_id INTEGER NOT NULL REFERENCES runs (id), diagnoser TEXT NOT NULL,
  detected INTEGER NOT NULL, missed INTEGER NOT NULL, latency_s REAL, confirmed_latency_s REAL,
  isolated INTEGER NOT NULL, diagnosed_class TEXT NOT NULL, diagnosed_component TEXT NOT NULL,
  false_alarms INTEGER NOT NULL, spurious_ticks INTEGER NOT NULL, nominal_s REAL NOT NULL,
  tick_seconds_mean REAL NOT NULL, tick_seconds_p99 REAL NOT NULL,
  PRIMARY KEY (run_id, diagnoser));
CREATE TABLE IF NOT EXISTS timings (
  run_id INTEGER NOT NULL REFERENCES runs (id), diagnoser TEXT NOT NULL, tick INTEGER NOT NULL,
  seconds REAL NOT NULL, PRIMARY KEY (run_id, diagnoser, tick));
)sql";

std::string error_of(const std::filesystem::path& file, sqlite3* db, std::string_view doing) {
  return std::string(file.string())
      .append(": ")
      .append(doing)
      .append(": ")
      .append(db ? sqlite3_errmsg(db) : "out of memory");
}

// One prepared statement, finalised on scope exit.
class Statement {
 public:
  Statement(sqlite3* db, const std::filesystem::path& file, const char* sql)
      : db_(db), file_(file) {
    if (sqlite3_prepare_v2(db, sql, -1, &statement_, nullptr) != SQLITE_OK) {
      throw base::InputError(error_of(file, db, "preparing a query"));
    }
  }
  ~Statement() { sqlite3_finalize(statement_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  Statement& bind(int index, std::string_view text) {
    check(sqlite3_bind_text(statement_, index, text.data(), static_cast<int>(text.size()),
                            SQLITE_TRANSIENT));
    return *this;
  }
  Statement& bind(int index, std::int64_t value) {
    check(sqlite3_bind_int64(statement_, index, value));
    return *this;
  }
  Statement& bind(int index, double value) {
    check(sqlite3_bind_double(statement_, index, value));
    return *this;
  }
  Statement& bind(int index, std::optional<double> value) {
    if (value) return bind(index, *value);
    check(sqlite3_bind_null(statement_, index));
    return *this;
  }
  // Runs to the next row: true while rows come.
  bool step() {
    const int rc = sqlite3_step(statement_);
    if (rc == SQLITE_ROW) return true;
    if (rc != SQLITE_DONE) throw base::InputError(error_of(file_, db_, "writing or reading"));
    return false;
  }
  // Runs a statement that returns no rows, and readies it for the next use even if it failed.
  void run_and_reset() {
    const int rc = sqlite3_step(statement_);
    const std::string message =
        rc == SQLITE_DONE || rc == SQLITE_ROW ? "" : error_of(file_, db_, "writing");
    sqlite3_reset(statement_);
    sqlite3_clear_bindings(statement_);
    if (!message.empty()) throw base::InputError(message);
  }
  std::string text(int column) const {
    const auto* text = sqlite3_column_text(statement_, column);
    return text ? reinterpret_cast<const char*>(text) : "";
  }
  std::int64_t integer(int column) const { return sqlite3_column_int64(statement_, column); }
  double real(int column) const { return sqlite3_column_double(statement_, column); }
  bool is_null(int column) const { return sqlite3_column_type(statement_, column) == SQLITE_NULL; }

 private:
  void check(int rc) {
    if (rc != SQLITE_OK) throw base::InputError(error_of(file_, db_, "binding a value"));
  }
  sqlite3* db_;
  const std::filesystem::path& file_;
  sqlite3_stmt* statement_ = nullptr;
};

std::string json_list(const std::vector<std::string>& items) {
  return nlohmann::json(items).dump();
}

std::vector<std::string> from_json_list(const std::string& text) {
  return nlohmann::json::parse(text).get<std::vector<std::string>>();
}

Action action_from_name(std::string_view name) {
  for (Action a : {Action::kContinue, Action::kSlowDown, Action::kChangePlan,
                   Action::kReturnToEmergencyWaypoint, Action::kStop}) {
    if (action_name(a) == name) return a;
  }
  return Action::kContinue;
}

}  // namespace

struct ResultsDatabase::Impl {
  sqlite3* db = nullptr;
  std::optional<std::int64_t> open_run;  // the id of the run in the open transaction
  // The two inserts a run repeats thousands of times, prepared once.
  std::unique_ptr<Statement> insert_detection, insert_timing;

  void exec(const std::filesystem::path& file, const char* sql, std::string_view doing) const {
    char* message = nullptr;
    if (sqlite3_exec(db, sql, nullptr, nullptr, &message) != SQLITE_OK) {
      std::string text = std::string(file.string()).append(": ").append(doing).append(": ");
      text.append(message ? message : sqlite3_errmsg(db));
      sqlite3_free(message);
      throw base::InputError(text);
    }
  }
};

ResultsDatabase::ResultsDatabase(const std::filesystem::path& file)
    : file_(file), impl_(std::make_unique<Impl>()) {
  if (sqlite3_open_v2(file.c_str(), &impl_->db, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE,
                      nullptr) != SQLITE_OK) {
    const std::string message = error_of(file, impl_->db, "cannot open the results database");
    sqlite3_close(impl_->db);
    throw base::InputError(message);
  }
  try {
    // The first read finds out whether the file is SQLite at all ("file is not a database").
    std::int64_t tables = 0;
    bool ours = false;
    {
      Statement count(impl_->db, file_, "SELECT count(*) FROM sqlite_master WHERE type = 'table'");
      if (count.step()) tables = count.integer(0);
    }
    if (tables > 0) {
      Statement has_meta(
          impl_->db, file_,
          "SELECT count(*) FROM sqlite_master WHERE type = 'table' AND name = 'meta'");
      if (has_meta.step() && has_meta.integer(0) == 1) {
        Statement version(impl_->db, file_, "SELECT value FROM meta WHERE key = 'schema'");
        ours = version.step() && version.text(0) == kSchemaVersion;
      }
      if (!ours) {
        throw base::InputError(std::string(file_.string())
                                   .append(": an SQLite database, but not faultbench results (")
                                   .append(kSchemaVersion)
                                   .append(")"));
      }
    }
    impl_->exec(file_,
                "PRAGMA foreign_keys = ON; PRAGMA journal_mode = WAL; PRAGMA synchronous = NORMAL;",
                "configuring");
    impl_->exec(file_, kSchema, "creating the tables");
    Statement mark(impl_->db, file_,
                   "INSERT OR IGNORE INTO meta (key, value) VALUES ('schema', ?)");
    mark.bind(1, std::string_view(kSchemaVersion)).run_and_reset();
  } catch (...) {
    sqlite3_close(impl_->db);
    throw;
  }
}

ResultsDatabase::~ResultsDatabase() {
  if (impl_->open_run) sqlite3_exec(impl_->db, "ROLLBACK", nullptr, nullptr, nullptr);
  impl_->insert_detection.reset();
  impl_->insert_timing.reset();
  sqlite3_close(impl_->db);
}

void ResultsDatabase::begin_run(const RunKey& key, const GroundTruth& truth) {
  FB_CHECK(!impl_->open_run);
  impl_->exec(file_, "BEGIN IMMEDIATE", "beginning a run");
  try {
    std::optional<std::int64_t> old;
    {
      Statement find(impl_->db, file_,
                     "SELECT id FROM runs WHERE case_name = ? AND seed = ? AND onset = ?");
      find.bind(1, key.case_name).bind(2, key.seed).bind(3, key.onset);
      if (find.step()) old = find.integer(0);
    }
    if (old) {
      for (const char* sql :
           {"DELETE FROM detections WHERE run_id = ?", "DELETE FROM scores WHERE run_id = ?",
            "DELETE FROM timings WHERE run_id = ?", "DELETE FROM runs WHERE id = ?"}) {
        Statement erase(impl_->db, file_, sql);
        erase.bind(1, *old).run_and_reset();
      }
    }
    Statement insert(impl_->db, file_,
                     "INSERT INTO runs (case_name, seed, onset, fault_class, components, onset_s, "
                     "end_s, run_start_s, run_end_s) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?)");
    insert.bind(1, key.case_name)
        .bind(2, key.seed)
        .bind(3, key.onset)
        .bind(4, truth.fault_class)
        .bind(5, json_list(truth.components))
        .bind(6, truth.onset_s)
        .bind(7, truth.end_s)
        .bind(8, truth.run_start_s)
        .bind(9, truth.run_end_s)
        .run_and_reset();
    impl_->open_run = sqlite3_last_insert_rowid(impl_->db);
  } catch (...) {
    sqlite3_exec(impl_->db, "ROLLBACK", nullptr, nullptr, nullptr);
    throw;
  }
}

void ResultsDatabase::record_detection(const DiagnosisEvent& event) {
  FB_CHECK(impl_->open_run);
  if (!impl_->insert_detection) {
    impl_->insert_detection = std::make_unique<Statement>(
        impl_->db, file_,
        "INSERT INTO detections (run_id, diagnoser, time_s, fault_class, component, action, "
        "confidence, intermittent, cause_chain, rules, facts) "
        "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
  }
  Statement& insert = *impl_->insert_detection;
  insert.bind(1, *impl_->open_run)
      .bind(2, event.diagnoser)
      .bind(3, event.time)
      .bind(4, event.fault_class)
      .bind(5, event.component)
      .bind(6, action_name(event.action))
      .bind(7, event.confidence)
      .bind(8, std::int64_t{event.intermittent})
      .bind(9, json_list(event.cause_chain))
      .bind(10, json_list(event.rules))
      .bind(11, json_list(event.facts))
      .run_and_reset();
}

void ResultsDatabase::record_score(const RunScore& score) {
  FB_CHECK(impl_->open_run);
  const auto optional_if = [](bool present, double value) {
    return present ? std::optional<double>(value) : std::nullopt;
  };
  Statement insert(impl_->db, file_,
                   "INSERT OR REPLACE INTO scores (run_id, diagnoser, detected, missed, latency_s, "
                   "confirmed_latency_s, isolated, diagnosed_class, diagnosed_component, "
                   "false_alarms, spurious_ticks, nominal_s, tick_seconds_mean, tick_seconds_p99) "
                   "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
  insert.bind(1, *impl_->open_run)
      .bind(2, score.diagnoser)
      .bind(3, std::int64_t{score.detected})
      .bind(4, std::int64_t{score.missed})
      .bind(5, optional_if(score.detected, score.latency_s))
      .bind(6, optional_if(score.detected, score.confirmed_latency_s))
      .bind(7, std::int64_t{score.isolated})
      .bind(8, score.diagnosed_class)
      .bind(9, score.diagnosed_component)
      .bind(10, std::int64_t{score.false_alarms})
      .bind(11, std::int64_t{score.spurious_ticks})
      .bind(12, score.nominal_s)
      .bind(13, score.tick_seconds_mean)
      .bind(14, score.tick_seconds_p99)
      .run_and_reset();
  if (!impl_->insert_timing) {
    impl_->insert_timing = std::make_unique<Statement>(
        impl_->db, file_,
        "INSERT OR REPLACE INTO timings (run_id, diagnoser, tick, seconds) VALUES (?, ?, ?, ?)");
  }
  Statement& timing = *impl_->insert_timing;
  for (std::size_t i = 0; i < score.tick_seconds.size(); ++i) {
    timing.bind(1, *impl_->open_run)
        .bind(2, score.diagnoser)
        .bind(3, static_cast<std::int64_t>(i))
        .bind(4, score.tick_seconds[i])
        .run_and_reset();
  }
}

void ResultsDatabase::end_run() {
  FB_CHECK(impl_->open_run);
  impl_->exec(file_, "COMMIT", "committing a run");
  impl_->open_run.reset();
}

std::vector<RunKey> ResultsDatabase::completed_runs() const {
  std::vector<RunKey> keys;
  Statement select(impl_->db, file_, "SELECT case_name, seed, onset FROM runs ORDER BY id");
  while (select.step()) keys.push_back(RunKey{select.text(0), select.integer(1), select.text(2)});
  return keys;
}

bool ResultsDatabase::is_complete(const RunKey& key) const {
  Statement find(impl_->db, file_,
                 "SELECT 1 FROM runs WHERE case_name = ? AND seed = ? AND onset = ?");
  find.bind(1, key.case_name).bind(2, key.seed).bind(3, key.onset);
  return find.step();
}

std::vector<RunScore> ResultsDatabase::load_scores() const {
  std::vector<RunScore> scores;
  Statement select(
      impl_->db, file_,
      "SELECT s.run_id, r.case_name, r.fault_class, s.diagnoser, s.detected, s.missed, "
      "s.latency_s, s.confirmed_latency_s, s.isolated, s.diagnosed_class, "
      "s.diagnosed_component, s.false_alarms, s.spurious_ticks, s.nominal_s, "
      "s.tick_seconds_mean, s.tick_seconds_p99 "
      "FROM scores s JOIN runs r ON r.id = s.run_id ORDER BY s.run_id, s.diagnoser");
  Statement ticks(impl_->db, file_,
                  "SELECT seconds FROM timings WHERE run_id = ? AND diagnoser = ? ORDER BY tick");
  while (select.step()) {
    RunScore s;
    s.case_name = select.text(1);
    s.faulty = !select.text(2).empty();
    s.diagnoser = select.text(3);
    s.detected = select.integer(4) != 0;
    s.missed = select.integer(5) != 0;
    s.latency_s = select.is_null(6) ? 0.0 : select.real(6);
    s.confirmed_latency_s = select.is_null(7) ? 0.0 : select.real(7);
    s.isolated = select.integer(8) != 0;
    s.diagnosed_class = select.text(9);
    s.diagnosed_component = select.text(10);
    s.false_alarms = static_cast<int>(select.integer(11));
    s.spurious_ticks = static_cast<int>(select.integer(12));
    s.nominal_s = select.real(13);
    s.tick_seconds_mean = select.real(14);
    s.tick_seconds_p99 = select.real(15);
    ticks.bind(1, select.integer(0)).bind(2, s.diagnoser);
    while (ticks.step()) s.tick_seconds.push_back(ticks.real(0));
    ticks.run_and_reset();
    scores.push_back(std::move(s));
  }
  return scores;
}

std::vector<DiagnosisEvent> ResultsDatabase::load_detections(const RunKey& key) const {
  std::vector<DiagnosisEvent> events;
  Statement select(
      impl_->db, file_,
      "SELECT d.diagnoser, d.time_s, d.fault_class, d.component, d.action, "
      "d.confidence, d.intermittent, d.cause_chain, d.rules, d.facts "
      "FROM detections d JOIN runs r ON r.id = d.run_id "
      "WHERE r.case_name = ? AND r.seed = ? AND r.onset = ? ORDER BY d.time_s, d.rowid");
  select.bind(1, key.case_name).bind(2, key.seed).bind(3, key.onset);
  while (select.step()) {
    DiagnosisEvent e;
    e.diagnoser = select.text(0);
    e.time = select.real(1);
    e.fault_class = select.text(2);
    e.component = select.text(3);
    e.action = action_from_name(select.text(4));
    e.confidence = select.real(5);
    e.intermittent = select.integer(6) != 0;
    e.cause_chain = from_json_list(select.text(7));
    e.rules = from_json_list(select.text(8));
    e.facts = from_json_list(select.text(9));
    events.push_back(std::move(e));
  }
  return events;
}

}  // namespace faultbench::diagnosis
