#include "diagnosis/results_database.h"

#include <sqlite3.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <optional>
#include <string_view>
#include <system_error>
#include <utility>

#include "base/check.h"
#include "base/error.h"

namespace faultbench::diagnosis {
namespace {

constexpr const char* kSchemaVersion = "faultbench-results-6";

constexpr const char* kSchema = R"sql(
CREATE TABLE IF NOT EXISTS meta (key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS runs (
  id INTEGER PRIMARY KEY,
  case_name TEXT NOT NULL, seed INTEGER NOT NULL, onset TEXT NOT NULL, steered_by TEXT NOT NULL,
  variant TEXT NOT NULL,
  fault_class TEXT, components TEXT NOT NULL,
  onset_s REAL, end_s REAL, run_start_s REAL NOT NULL, run_end_s REAL NOT NULL,
  params TEXT NOT NULL, severity_param TEXT NOT NULL, severity REAL, coverage TEXT NOT NULL,
  UNIQUE (case_name, seed, onset, steered_by, variant));
CREATE TABLE IF NOT EXISTS run_faults (
  run_id INTEGER NOT NULL REFERENCES runs (id), n INTEGER NOT NULL,
  fault_class TEXT NOT NULL, components TEXT NOT NULL, onset_s REAL NOT NULL, end_s REAL,
  params TEXT NOT NULL, PRIMARY KEY (run_id, n));
CREATE TABLE IF NOT EXISTS detections (
  run_id INTEGER NOT NULL REFERENCES runs (id), diagnoser TEXT NOT NULL, time_s REAL NOT NULL,
  fault_class TEXT NOT NULL, component TEXT NOT NULL, action TEXT NOT NULL,
  confidence REAL NOT NULL, intermittent INTEGER NOT NULL,
  cause_chain TEXT NOT NULL, rules TEXT NOT NULL, facts TEXT NOT NULL);
CREATE INDEX IF NOT EXISTS detections_by_run ON detections (run_id, diagnoser, time_s);
CREATE TABLE IF NOT EXISTS scores (
  run_id INTEGER NOT NULL REFERENCES runs (id), diagnoser TEXT NOT NULL,
  detected INTEGER NOT NULL, missed INTEGER NOT NULL, latency_s REAL, confirmed_latency_s REAL,
  isolated INTEGER NOT NULL, component_right INTEGER NOT NULL, diagnosed_class TEXT NOT NULL,
  diagnosed_component TEXT NOT NULL, declared_s REAL, correct_time_fraction REAL,
  scored_s REAL NOT NULL, class_changes INTEGER NOT NULL, class_changes_per_minute REAL,
  wrong_class_episodes INTEGER NOT NULL, wrong_class_s REAL NOT NULL,
  normal_lapses INTEGER NOT NULL, normal_lapse_s REAL NOT NULL,
  false_alarms INTEGER NOT NULL, spurious_ticks INTEGER NOT NULL, nominal_s REAL NOT NULL,
  in_the_loop INTEGER NOT NULL, end_state TEXT NOT NULL, actions_after_onset INTEGER NOT NULL,
  return_ordered INTEGER NOT NULL, return_reached INTEGER NOT NULL,
  tick_cpu_p99_s REAL, tick_wall_p99_s REAL,
  PRIMARY KEY (run_id, diagnoser));
CREATE TABLE IF NOT EXISTS fault_scores (
  run_id INTEGER NOT NULL REFERENCES runs (id), diagnoser TEXT NOT NULL, n INTEGER NOT NULL,
  fault_class TEXT NOT NULL, onset_s REAL NOT NULL, detected INTEGER NOT NULL,
  missed INTEGER NOT NULL, latency_s REAL, confirmed_latency_s REAL, named_first INTEGER NOT NULL,
  PRIMARY KEY (run_id, diagnoser, n));
CREATE TABLE IF NOT EXISTS actions (
  run_id INTEGER NOT NULL REFERENCES runs (id), diagnoser TEXT NOT NULL, n INTEGER NOT NULL,
  time_s REAL NOT NULL, action TEXT NOT NULL, episode INTEGER NOT NULL,
  achieved INTEGER NOT NULL, achieved_at_s REAL, PRIMARY KEY (run_id, diagnoser, n));
CREATE TABLE IF NOT EXISTS tick_segments (
  run_id INTEGER NOT NULL REFERENCES runs (id), diagnoser TEXT NOT NULL, segments TEXT NOT NULL,
  PRIMARY KEY (run_id, diagnoser));
CREATE TABLE IF NOT EXISTS timings (
  run_id INTEGER NOT NULL REFERENCES runs (id), diagnoser TEXT NOT NULL, tick INTEGER NOT NULL,
  cpu_s REAL NOT NULL, wall_s REAL NOT NULL, PRIMARY KEY (run_id, diagnoser, tick));
CREATE TABLE IF NOT EXISTS aggregates (
  diagnoser TEXT NOT NULL, case_name TEXT NOT NULL, figure TEXT NOT NULL, runs INTEGER NOT NULL,
  value REAL, ci95_lower REAL, ci95_upper REAL, PRIMARY KEY (diagnoser, case_name, figure));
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
  Statement& bind_text_or_null(int index, std::optional<std::string_view> text) {
    if (text) return bind(index, *text);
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

// What finds a run by its key; bind_key binds the five values in this order.
constexpr const char* kKeyIs =
    "case_name = ? AND seed = ? AND onset = ? AND steered_by = ? AND variant = ?";

void bind_key(Statement& st, const RunKey& key, int first) {
  st.bind(first, key.case_name)
      .bind(first + 1, key.seed)
      .bind(first + 2, key.onset)
      .bind(first + 3, key.steered_by)
      .bind(first + 4, key.variant);
}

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

  // Whether `schema` ("main", or an attached "src") holds faultbench results of this version;
  // nullopt when it holds no table at all.
  std::optional<bool> holds_our_schema(const std::filesystem::path& file,
                                       const std::string& schema) const {
    Statement count(
        db, file,
        ("SELECT count(*) FROM " + schema + ".sqlite_master WHERE type = 'table'").c_str());
    if (!count.step() || count.integer(0) == 0) return std::nullopt;
    Statement has_meta(
        db, file,
        ("SELECT count(*) FROM " + schema + ".sqlite_master WHERE type = 'table' AND name = 'meta'")
            .c_str());
    if (!has_meta.step() || has_meta.integer(0) != 1) return false;
    Statement version(db, file,
                      ("SELECT value FROM " + schema + ".meta WHERE key = 'schema'").c_str());
    return version.step() && version.text(0) == kSchemaVersion;
  }

  // Deletes the committed run of `key` and everything recorded of it, if there is one.
  void erase_run(const std::filesystem::path& file, const RunKey& key) const {
    Statement find(db, file, (std::string("SELECT id FROM runs WHERE ") + kKeyIs).c_str());
    bind_key(find, key, 1);
    if (!find.step()) return;
    const std::int64_t old = find.integer(0);
    erase_children(file, old);
    Statement erase(db, file, "DELETE FROM runs WHERE id = ?");
    erase.bind(1, old).run_and_reset();
  }

  // Deletes every row recorded under run id `id` but the run's own. begin_run calls it for a
  // new id too: SQLite hands out a deleted run's id again, and rows of it deleted by hand
  // elsewhere than here (a run's row removed, its children left) must not join the new run.
  void erase_children(const std::filesystem::path& file, std::int64_t id) const {
    for (const char* sql :
         {"DELETE FROM run_faults WHERE run_id = ?", "DELETE FROM detections WHERE run_id = ?",
          "DELETE FROM scores WHERE run_id = ?", "DELETE FROM fault_scores WHERE run_id = ?",
          "DELETE FROM actions WHERE run_id = ?", "DELETE FROM timings WHERE run_id = ?",
          "DELETE FROM tick_segments WHERE run_id = ?"}) {
      Statement erase(db, file, sql);
      erase.bind(1, id).run_and_reset();
    }
  }

  // Copies every run of the attached schema "src" into main, in one transaction; `source`
  // names it in errors.
  void copy_runs_from_src(const std::filesystem::path& file, const std::string& source) const;
};

namespace {

// The columns of one of our tables after its first (run_id, or id for runs), comma-separated.
std::string columns_after_first(sqlite3* db, const std::filesystem::path& file,
                                const std::string& table) {
  Statement info(db, file, ("PRAGMA main.table_info(" + table + ")").c_str());
  std::string columns;
  for (bool first = true; info.step(); first = false) {
    if (first) continue;
    if (!columns.empty()) columns += ", ";
    columns += info.text(1);
  }
  return columns;
}

}  // namespace

void ResultsDatabase::Impl::copy_runs_from_src(const std::filesystem::path& file,
                                               const std::string& source) const {
  std::optional<bool> ours;
  try {
    ours = holds_our_schema(file, "src");
  } catch (const base::InputError&) {  // not SQLite at all: name the source, not this file
    throw base::InputError(source + ": not faultbench results (" + kSchemaVersion + ")");
  }
  if (!ours || !*ours) {
    throw base::InputError(source + ": not faultbench results (" + kSchemaVersion + ")");
  }
  const std::string run_columns = columns_after_first(db, file, "runs");
  exec(file, "BEGIN IMMEDIATE", "importing runs");
  try {
    Statement runs(db, file,
                   "SELECT id, case_name, seed, onset, steered_by, variant FROM src.runs "
                   "ORDER BY id");
    Statement copy_run(db, file,
                       ("INSERT INTO main.runs (" + run_columns + ") SELECT " + run_columns +
                        " FROM src.runs WHERE id = ?")
                           .c_str());
    std::vector<std::unique_ptr<Statement>> copy_children;
    for (const char* table : {"run_faults", "detections", "scores", "fault_scores", "actions",
                              "timings", "tick_segments"}) {
      const std::string columns = columns_after_first(db, file, table);
      copy_children.push_back(std::make_unique<Statement>(
          db, file,
          ("INSERT INTO main." + std::string(table) + " (run_id, " + columns + ") SELECT ?, " +
           columns + " FROM src." + table + " WHERE run_id = ? ORDER BY rowid")
              .c_str()));
    }
    while (runs.step()) {
      const std::int64_t from = runs.integer(0);
      erase_run(file,
                RunKey{runs.text(1), runs.integer(2), runs.text(3), runs.text(4), runs.text(5)});
      copy_run.bind(1, from).run_and_reset();
      const std::int64_t to = sqlite3_last_insert_rowid(db);
      erase_children(file, to);
      for (const auto& child : copy_children) child->bind(1, to).bind(2, from).run_and_reset();
    }
  } catch (...) {
    sqlite3_exec(db, "ROLLBACK", nullptr, nullptr, nullptr);
    throw;
  }
  exec(file, "COMMIT", "committing the imported runs");
}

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
    const std::optional<bool> ours = impl_->holds_our_schema(file_, "main");
    if (ours && !*ours) {
      throw base::InputError(std::string(file_.string())
                                 .append(": an SQLite database, but not faultbench results (")
                                 .append(kSchemaVersion)
                                 .append(")"));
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

void ResultsDatabase::begin_run(const RunKey& key, const GroundTruth& truth,
                                const RunParameters& parameters) {
  FB_CHECK(!impl_->open_run);
  impl_->exec(file_, "BEGIN IMMEDIATE", "beginning a run");
  try {
    impl_->erase_run(file_, key);
    Statement insert(
        impl_->db, file_,
        "INSERT INTO runs (case_name, seed, onset, steered_by, variant, fault_class, components, "
        "onset_s, end_s, run_start_s, run_end_s, params, severity_param, severity, coverage) "
        "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
    // A fault-free run has no fault class and no onset: NULL, not '' and 0.0.
    const bool faulty = truth.faulty();
    insert.bind(1, key.case_name)
        .bind(2, key.seed)
        .bind(3, key.onset)
        .bind(4, key.steered_by)
        .bind(5, key.variant)
        .bind_text_or_null(
            6, faulty ? std::optional<std::string_view>(truth.fault_class) : std::nullopt)
        .bind(7, json_list(truth.components))
        .bind(8, faulty ? std::optional<double>(truth.onset_s) : std::nullopt)
        .bind(9, truth.end_s)
        .bind(10, truth.run_start_s)
        .bind(11, truth.run_end_s)
        .bind(12, parameters.params_json)
        .bind(13, parameters.severity_param)
        .bind(14, parameters.severity)
        .bind(15, parameters.coverage)
        .run_and_reset();
    impl_->open_run = sqlite3_last_insert_rowid(impl_->db);
    impl_->erase_children(file_, *impl_->open_run);
    // Every fault that acted, the first-fault columns above included.
    Statement fault(impl_->db, file_,
                    "INSERT INTO run_faults (run_id, n, fault_class, components, onset_s, end_s, "
                    "params) VALUES (?, ?, ?, ?, ?, ?, ?)");
    for (const TruthFault& f : truth.acting_faults()) {
      const std::vector<std::string>& params = parameters.fault_params_json;
      fault.bind(1, *impl_->open_run)
          .bind(2, static_cast<std::int64_t>(f.index))
          .bind(3, f.fault_class)
          .bind(4, json_list(f.components))
          .bind(5, f.onset_s)
          .bind(6, f.end_s)
          .bind(7, f.index < params.size() ? params[f.index] : std::string("{}"))
          .run_and_reset();
    }
  } catch (...) {
    sqlite3_exec(impl_->db, "ROLLBACK", nullptr, nullptr, nullptr);
    throw;
  }
}

void ResultsDatabase::record_ticks(const std::string& diagnoser,
                                   const std::vector<TickSegment>& segments) {
  FB_CHECK(impl_->open_run);
  Statement insert(impl_->db, file_,
                   "INSERT OR REPLACE INTO tick_segments (run_id, diagnoser, segments) "
                   "VALUES (?, ?, ?)");
  insert.bind(1, *impl_->open_run)
      .bind(2, diagnoser)
      .bind(3, tick_segments_json(segments))
      .run_and_reset();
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
  const auto p99 = [](const std::optional<TickTimeStats>& t) {
    return t ? std::optional<double>(t->p99) : std::nullopt;
  };
  Statement insert(
      impl_->db, file_,
      "INSERT OR REPLACE INTO scores (run_id, diagnoser, detected, missed, latency_s, "
      "confirmed_latency_s, isolated, component_right, diagnosed_class, diagnosed_component, "
      "declared_s, correct_time_fraction, scored_s, class_changes, class_changes_per_minute, "
      "wrong_class_episodes, wrong_class_s, normal_lapses, normal_lapse_s, false_alarms, "
      "spurious_ticks, nominal_s, in_the_loop, end_state, actions_after_onset, return_ordered, "
      "return_reached, tick_cpu_p99_s, tick_wall_p99_s) "
      "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, "
      "?)");
  insert.bind(1, *impl_->open_run)
      .bind(2, score.diagnoser)
      .bind(3, std::int64_t{score.detected})
      .bind(4, std::int64_t{score.missed})
      .bind(5, optional_if(score.detected, score.latency_s))
      .bind(6, optional_if(score.detected, score.confirmed_latency_s))
      .bind(7, std::int64_t{score.isolated})
      .bind(8, std::int64_t{score.component_right})
      .bind(9, score.diagnosed_class)
      .bind(10, score.diagnosed_component)
      .bind(11, score.declared_s)
      .bind(12, score.correct_time_fraction)
      .bind(13, score.scored_s)
      .bind(14, std::int64_t{score.class_changes})
      .bind(15, score.class_changes_per_minute)
      .bind(16, std::int64_t{score.wrong_class_episodes})
      .bind(17, score.wrong_class_s)
      .bind(18, std::int64_t{score.normal_lapses})
      .bind(19, score.normal_lapse_s)
      .bind(20, std::int64_t{score.false_alarms})
      .bind(21, std::int64_t{score.spurious_ticks})
      .bind(22, score.nominal_s)
      .bind(23, std::int64_t{score.loop.in_the_loop})
      .bind(24, score.loop.end_state)
      .bind(25, std::int64_t{score.loop.actions_after_onset})
      .bind(26, std::int64_t{score.loop.return_ordered})
      .bind(27, std::int64_t{score.loop.return_reached})
      .bind(28, p99(score.tick_cpu))
      .bind(29, p99(score.tick_wall))
      .run_and_reset();
  Statement fault(
      impl_->db, file_,
      "INSERT OR REPLACE INTO fault_scores (run_id, diagnoser, n, fault_class, onset_s, "
      "detected, missed, latency_s, confirmed_latency_s, named_first) "
      "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
  for (const FaultScore& f : score.faults) {
    fault.bind(1, *impl_->open_run)
        .bind(2, score.diagnoser)
        .bind(3, static_cast<std::int64_t>(f.index))
        .bind(4, f.fault_class)
        .bind(5, f.onset_s)
        .bind(6, std::int64_t{f.detected})
        .bind(7, std::int64_t{f.missed})
        .bind(8, optional_if(f.detected, f.latency_s))
        .bind(9, optional_if(f.detected, f.confirmed_latency_s))
        .bind(10, std::int64_t{f.named_first})
        .run_and_reset();
  }
  Statement action(impl_->db, file_,
                   "INSERT OR REPLACE INTO actions (run_id, diagnoser, n, time_s, action, episode, "
                   "achieved, achieved_at_s) VALUES (?, ?, ?, ?, ?, ?, ?, ?)");
  for (std::size_t n = 0; n < score.loop.actions.size(); ++n) {
    const ActionOutcome& a = score.loop.actions[n];
    action.bind(1, *impl_->open_run)
        .bind(2, score.diagnoser)
        .bind(3, static_cast<std::int64_t>(n))
        .bind(4, a.time)
        .bind(5, a.action)
        .bind(6, std::int64_t{a.episode})
        .bind(7, std::int64_t{a.achieved})
        .bind(8, a.achieved_at)
        .run_and_reset();
  }
  if (!impl_->insert_timing) {
    impl_->insert_timing = std::make_unique<Statement>(
        impl_->db, file_,
        "INSERT OR REPLACE INTO timings (run_id, diagnoser, tick, cpu_s, wall_s) "
        "VALUES (?, ?, ?, ?, ?)");
  }
  Statement& timing = *impl_->insert_timing;
  for (std::size_t i = 0; i < score.tick_times.size(); ++i) {
    timing.bind(1, *impl_->open_run)
        .bind(2, score.diagnoser)
        .bind(3, static_cast<std::int64_t>(i))
        .bind(4, score.tick_times[i].cpu)
        .bind(5, score.tick_times[i].wall)
        .run_and_reset();
  }
}

void ResultsDatabase::record_aggregates(const CampaignScore& score) {
  FB_CHECK(!impl_->open_run);
  impl_->exec(file_, "BEGIN IMMEDIATE; DELETE FROM aggregates;", "replacing the aggregates");
  try {
    Statement insert(impl_->db, file_,
                     "INSERT INTO aggregates (diagnoser, case_name, figure, runs, value, "
                     "ci95_lower, ci95_upper) VALUES (?, ?, ?, ?, ?, ?, ?)");
    const auto row = [&](const std::string& diagnoser, const std::string& case_name,
                         const char* figure, int runs, const std::optional<double>& value,
                         const std::optional<Interval>& interval) {
      insert.bind(1, diagnoser)
          .bind(2, case_name)
          .bind(3, std::string_view(figure))
          .bind(4, std::int64_t{runs})
          .bind(5, value)
          .bind(6, interval ? std::optional<double>(interval->lower) : std::nullopt)
          .bind(7, interval ? std::optional<double>(interval->upper) : std::nullopt)
          .run_and_reset();
    };
    const auto rows = [&](const std::string& diagnoser, const std::string& case_name,
                          const Aggregate& a) {
      row(diagnoser, case_name, "detection_rate", a.faulty_runs, a.detection_rate,
          a.detection_interval);
      row(diagnoser, case_name, "latency_median_s", a.detected, a.latency_median_s,
          a.latency_median_interval);
      row(diagnoser, case_name, "isolation_accuracy", a.faulty_runs, a.isolation_accuracy,
          a.isolation_interval);
      row(diagnoser, case_name, "correct_time_mean", a.faulty_runs, a.correct_time_mean,
          a.correct_time_interval);
      row(diagnoser, case_name, "class_changes_per_minute_median", a.class_change_runs,
          a.class_changes_per_minute_median, a.class_changes_per_minute_interval);
      row(diagnoser, case_name, "false_alarms_per_hour", a.runs, a.false_alarms_per_hour,
          a.false_alarm_interval);
      row(diagnoser, case_name, "return_reached_share", a.returns_ordered, a.return_reached_share,
          a.return_reached_interval);
      row(diagnoser, case_name, "tick_cpu_p99_s", a.runs,
          a.tick_cpu ? std::optional<double>(a.tick_cpu->p99) : std::nullopt, std::nullopt);
      row(diagnoser, case_name, "tick_wall_p99_s", a.runs,
          a.tick_wall ? std::optional<double>(a.tick_wall->p99) : std::nullopt, std::nullopt);
    };
    // A case of several faults at once: each fault's figures as faults[N].<figure>, N its place
    // in the schedule.
    const auto fault_rows = [&](const std::string& diagnoser, const std::string& case_name,
                                const MultiFaultAggregate& m) {
      row(diagnoser, case_name, "all_faults_detected_rate", m.runs, m.all_detected_rate,
          m.all_detected_interval);
      for (const FaultAggregate& f : m.faults) {
        const std::string at = "faults[" + std::to_string(f.index) + "].";
        row(diagnoser, case_name, (at + "detection_rate").c_str(), f.runs, f.detection_rate,
            f.detection_interval);
        row(diagnoser, case_name, (at + "latency_median_s").c_str(), f.detected, f.latency_median_s,
            f.latency_median_interval);
        row(diagnoser, case_name, (at + "named_first_share").c_str(), f.runs, f.named_first_share,
            f.named_first_interval);
      }
    };
    for (const auto& [name, d] : score.diagnosers) {
      rows(name, "", d.all);
      for (const auto& [case_name, a] : d.cases) rows(name, case_name, a);
      for (const auto& [case_name, m] : d.multi_fault) fault_rows(name, case_name, m);
    }
  } catch (...) {
    sqlite3_exec(impl_->db, "ROLLBACK", nullptr, nullptr, nullptr);
    throw;
  }
  impl_->exec(file_, "COMMIT", "committing the aggregates");
}

void ResultsDatabase::end_run() {
  FB_CHECK(impl_->open_run);
  impl_->exec(file_, "COMMIT", "committing a run");
  impl_->open_run.reset();
}

void ResultsDatabase::set_meta(const std::string& key, const std::string& value) {
  FB_CHECK(!impl_->open_run);
  Statement insert(impl_->db, file_, "INSERT OR REPLACE INTO meta (key, value) VALUES (?, ?)");
  insert.bind(1, key).bind(2, value).run_and_reset();
}

std::optional<std::string> ResultsDatabase::meta(const std::string& key) const {
  Statement select(impl_->db, file_, "SELECT value FROM meta WHERE key = ?");
  select.bind(1, key);
  if (!select.step()) return std::nullopt;
  return select.text(0);
}

void ResultsDatabase::import_runs(const std::filesystem::path& other) {
  FB_CHECK(!impl_->open_run);
  std::error_code unreadable;  // a path the file system refuses (too long) holds none either
  if (!std::filesystem::is_regular_file(other, unreadable))
    throw base::InputError(other.string() + ": no results database here");
  Statement attach(impl_->db, file_, "ATTACH DATABASE ? AS src");
  attach.bind(1, std::string_view(other.string())).run_and_reset();
  try {
    impl_->copy_runs_from_src(file_, other.string());
  } catch (...) {
    impl_->exec(file_, "DETACH DATABASE src", "detaching");
    throw;
  }
  impl_->exec(file_, "DETACH DATABASE src", "detaching");
}

void ResultsDatabase::import_runs(const std::vector<unsigned char>& bytes,
                                  const std::string& source_name) {
  FB_CHECK(!impl_->open_run);
  impl_->exec(file_, "ATTACH DATABASE ':memory:' AS src", "attaching");
  try {
    // SQLite owns the copy from here on and frees it when src is detached.
    auto* copy = static_cast<unsigned char*>(sqlite3_malloc64(bytes.size()));
    if (copy == nullptr) throw base::InputError(source_name + ": out of memory");
    std::copy(bytes.begin(), bytes.end(), copy);
    const auto size = static_cast<sqlite3_int64>(bytes.size());
    if (sqlite3_deserialize(impl_->db, "src", copy, size, size,
                            SQLITE_DESERIALIZE_FREEONCLOSE | SQLITE_DESERIALIZE_RESIZEABLE) !=
        SQLITE_OK)
      throw base::InputError(error_of(source_name, impl_->db, "reading results"));
    impl_->copy_runs_from_src(file_, source_name);
  } catch (...) {
    sqlite3_exec(impl_->db, "DETACH DATABASE src", nullptr, nullptr, nullptr);
    throw;
  }
  impl_->exec(file_, "DETACH DATABASE src", "detaching");
}

std::vector<unsigned char> ResultsDatabase::serialize() const {
  FB_CHECK(!impl_->open_run);
  sqlite3_int64 size = 0;
  unsigned char* data = sqlite3_serialize(impl_->db, "main", &size, 0);
  if (data == nullptr) throw base::InputError(error_of(file_, impl_->db, "serialising"));
  std::vector<unsigned char> bytes(data, data + size);
  sqlite3_free(data);
  return bytes;
}

std::vector<RunKey> ResultsDatabase::completed_runs() const {
  std::vector<RunKey> keys;
  Statement select(impl_->db, file_,
                   "SELECT case_name, seed, onset, steered_by, variant FROM runs ORDER BY id");
  while (select.step())
    keys.push_back(
        RunKey{select.text(0), select.integer(1), select.text(2), select.text(3), select.text(4)});
  return keys;
}

bool ResultsDatabase::is_complete(const RunKey& key) const {
  Statement find(impl_->db, file_, (std::string("SELECT 1 FROM runs WHERE ") + kKeyIs).c_str());
  bind_key(find, key, 1);
  return find.step();
}

std::vector<RunScore> ResultsDatabase::load_scores() const {
  std::vector<RunScore> scores;
  Statement select(
      impl_->db, file_,
      "SELECT s.run_id, r.case_name, r.fault_class, s.diagnoser, s.detected, s.missed, "
      "s.latency_s, s.confirmed_latency_s, s.isolated, s.component_right, s.diagnosed_class, "
      "s.diagnosed_component, s.declared_s, s.correct_time_fraction, s.scored_s, "
      "s.class_changes, s.class_changes_per_minute, s.wrong_class_episodes, s.wrong_class_s, "
      "s.normal_lapses, s.normal_lapse_s, s.false_alarms, s.spurious_ticks, s.nominal_s, "
      "s.in_the_loop, s.end_state, s.actions_after_onset, s.return_ordered, s.return_reached, "
      "r.variant, r.severity_param, r.severity, r.coverage "
      "FROM scores s JOIN runs r ON r.id = s.run_id "
      "ORDER BY r.case_name, r.variant, r.seed, r.onset, r.steered_by, s.diagnoser");
  Statement ticks(impl_->db, file_,
                  "SELECT cpu_s, wall_s FROM timings WHERE run_id = ? AND diagnoser = ? "
                  "ORDER BY tick");
  Statement actions(impl_->db, file_,
                    "SELECT time_s, action, episode, achieved, achieved_at_s FROM actions "
                    "WHERE run_id = ? AND diagnoser = ? ORDER BY n");
  Statement faults(impl_->db, file_,
                   "SELECT n, fault_class, onset_s, detected, missed, latency_s, "
                   "confirmed_latency_s, named_first FROM fault_scores "
                   "WHERE run_id = ? AND diagnoser = ? ORDER BY n");
  const auto optional_real = [](const Statement& st, int column) {
    return st.is_null(column) ? std::nullopt : std::optional<double>(st.real(column));
  };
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
    s.component_right = select.integer(9) != 0;
    s.diagnosed_class = select.text(10);
    s.diagnosed_component = select.text(11);
    s.declared_s = optional_real(select, 12);
    s.correct_time_fraction = optional_real(select, 13);
    s.scored_s = select.real(14);
    s.class_changes = static_cast<int>(select.integer(15));
    s.class_changes_per_minute = optional_real(select, 16);
    s.wrong_class_episodes = static_cast<int>(select.integer(17));
    s.wrong_class_s = select.real(18);
    s.normal_lapses = static_cast<int>(select.integer(19));
    s.normal_lapse_s = select.real(20);
    s.false_alarms = static_cast<int>(select.integer(21));
    s.spurious_ticks = static_cast<int>(select.integer(22));
    s.nominal_s = select.real(23);
    s.loop.in_the_loop = select.integer(24) != 0;
    s.loop.end_state = select.text(25);
    s.loop.actions_after_onset = static_cast<int>(select.integer(26));
    s.loop.return_ordered = select.integer(27) != 0;
    s.loop.return_reached = select.integer(28) != 0;
    s.variant = select.text(29);
    s.severity_param = select.text(30);
    s.severity = optional_real(select, 31);
    s.coverage = select.text(32);
    ticks.bind(1, select.integer(0)).bind(2, s.diagnoser);
    std::vector<TickTime> tick_times;
    while (ticks.step()) tick_times.push_back({ticks.real(0), ticks.real(1)});
    ticks.run_and_reset();
    set_tick_times(s, std::move(tick_times));
    actions.bind(1, select.integer(0)).bind(2, s.diagnoser);
    while (actions.step()) {
      s.loop.actions.push_back({actions.real(0), actions.text(1),
                                static_cast<int>(actions.integer(2)), actions.integer(3) != 0,
                                optional_real(actions, 4)});
    }
    actions.run_and_reset();
    faults.bind(1, select.integer(0)).bind(2, s.diagnoser);
    while (faults.step()) {
      FaultScore f;
      f.index = static_cast<std::size_t>(faults.integer(0));
      f.fault_class = faults.text(1);
      f.onset_s = faults.real(2);
      f.detected = faults.integer(3) != 0;
      f.missed = faults.integer(4) != 0;
      f.latency_s = faults.is_null(5) ? 0.0 : faults.real(5);
      f.confirmed_latency_s = faults.is_null(6) ? 0.0 : faults.real(6);
      f.named_first = faults.integer(7) != 0;
      s.faults.push_back(std::move(f));
    }
    faults.run_and_reset();
    scores.push_back(std::move(s));
  }
  return scores;
}

std::vector<RecordedTicks> ResultsDatabase::load_ticks() const {
  std::vector<RecordedTicks> out;
  Statement select(impl_->db, file_,
                   "SELECT r.case_name, r.seed, r.onset, r.steered_by, r.variant, r.fault_class, "
                   "r.components, r.onset_s, r.end_s, r.run_start_s, r.run_end_s, r.params, "
                   "r.severity_param, r.severity, r.coverage, t.diagnoser, t.segments, r.id "
                   "FROM tick_segments t JOIN runs r ON r.id = t.run_id "
                   "ORDER BY r.case_name, r.variant, r.seed, r.onset, r.steered_by, t.diagnoser");
  Statement faults(impl_->db, file_,
                   "SELECT n, fault_class, components, onset_s, end_s, params FROM run_faults "
                   "WHERE run_id = ? ORDER BY n");
  while (select.step()) {
    RecordedTicks t;
    t.key = {select.text(0), select.integer(1), select.text(2), select.text(3), select.text(4)};
    t.truth.case_name = t.key.case_name;
    t.truth.fault_class = select.text(5);
    t.truth.components = from_json_list(select.text(6));
    t.truth.onset_s = select.real(7);
    if (!select.is_null(8)) t.truth.end_s = select.real(8);
    t.truth.run_start_s = select.real(9);
    t.truth.run_end_s = select.real(10);
    t.parameters.params_json = select.text(11);
    t.parameters.severity_param = select.text(12);
    if (!select.is_null(13)) t.parameters.severity = select.real(13);
    t.parameters.coverage = select.text(14);
    t.diagnoser = select.text(15);
    t.segments = tick_segments_from_json(select.text(16), file_.string());
    faults.bind(1, select.integer(17));
    while (faults.step()) {
      TruthFault f{static_cast<std::size_t>(faults.integer(0)), faults.text(1),
                   from_json_list(faults.text(2)), faults.real(3), std::nullopt};
      if (!faults.is_null(4)) f.end_s = faults.real(4);
      std::vector<std::string>& params = t.parameters.fault_params_json;
      if (params.size() <= f.index) params.resize(f.index + 1, "{}");
      params[f.index] = faults.text(5);
      t.truth.faults.push_back(std::move(f));
    }
    faults.run_and_reset();
    out.push_back(std::move(t));
  }
  return out;
}

std::vector<DiagnosisEvent> ResultsDatabase::load_detections(const RunKey& key) const {
  std::vector<DiagnosisEvent> events;
  const std::string sql = std::string(
                              "SELECT d.diagnoser, d.time_s, d.fault_class, d.component, "
                              "d.action, d.confidence, d.intermittent, d.cause_chain, d.rules, "
                              "d.facts FROM detections d JOIN runs r ON r.id = d.run_id "
                              "WHERE r.id = (SELECT id FROM runs WHERE ") +
                          kKeyIs + ") ORDER BY d.time_s, d.rowid";
  Statement select(impl_->db, file_, sql.c_str());
  bind_key(select, key, 1);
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
