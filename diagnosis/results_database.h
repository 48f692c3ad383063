#pragma once
// A campaign's SQLite database: tables runs, detections, scores, actions, timings and
// aggregates (every campaign figure with its 95 % interval, rewritten at the campaign's end). Each
// run is written in ONE transaction, from begin_run to end_run, so a campaign killed mid-run keeps
// every finished run and nothing of the unfinished one; completed_runs() tells `--resume` which
// (case, seed, onset) runs to skip. Schema: docs/diagnosis.md#the-results-database.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "diagnosis/diagnosis_event.h"
#include "diagnosis/scoring.h"

namespace faultbench::diagnosis {

// What names a run in a campaign.
struct RunKey {
  std::string case_name;  // the scenario
  std::int64_t seed = 0;
  std::string onset;  // the campaign's onset setting as written there ("lap 2", "36.5", ...)
  // The one diagnoser that ran and steered the robot, when each steers runs of its own (a
  // campaign's evaluation.closed_loop: each); empty when they shared the run, the first steering.
  std::string steered_by;
  bool operator==(const RunKey&) const = default;
};

class ResultsDatabase {
 public:
  // Opens file (":memory:" for a database in memory), creating it and its tables if missing.
  // base::InputError naming the file when it is not an SQLite database, or is one of some other
  // schema.
  explicit ResultsDatabase(const std::filesystem::path& file);
  // An unfinished run is rolled back, as if the campaign had been killed.
  ~ResultsDatabase();
  ResultsDatabase(const ResultsDatabase&) = delete;
  ResultsDatabase& operator=(const ResultsDatabase&) = delete;

  // Opens the run's transaction and records its ground truth; a completed run of the same key
  // is replaced when this run commits.
  void begin_run(const RunKey& key, const GroundTruth& truth);
  // Records one event (its diagnoser is event.diagnoser) of the open run.
  void record_detection(const DiagnosisEvent& event);
  // Records one diagnoser's score of the open run, with its per-tick times.
  void record_score(const RunScore& score);
  // Commits the open run.
  void end_run();
  // Replaces the aggregates table with the campaign's figures, in one transaction.
  void record_aggregates(const CampaignScore& score);

  // The meta table: what made these results (the campaign file's SHA-256, the model's, the
  // shard). set_meta replaces a key's value.
  void set_meta(const std::string& key, const std::string& value);
  std::optional<std::string> meta(const std::string& key) const;

  // Copies every committed run of another results database (a file, or the bytes of
  // serialize()) into this one, in one transaction, each replacing a run of the same key here.
  // The other's meta and aggregates are not copied. base::InputError naming the source when it
  // is not faultbench results of this schema.
  void import_runs(const std::filesystem::path& other);
  void import_runs(const std::vector<unsigned char>& bytes, const std::string& source_name);
  // The whole database as bytes (an in-memory one, ":memory:", travels this way).
  std::vector<unsigned char> serialize() const;

  // The committed runs, in the order they were begun.
  std::vector<RunKey> completed_runs() const;
  bool is_complete(const RunKey& key) const;
  // Every committed score (with its tick times), in key order (case, seed, onset, steered_by,
  // diagnoser) whatever order the runs were stored in, to aggregate a campaign whole.
  std::vector<RunScore> load_scores() const;
  // Every committed event of one run, in time order.
  std::vector<DiagnosisEvent> load_detections(const RunKey& key) const;

  const std::filesystem::path& file() const { return file_; }

 private:
  struct Impl;
  std::filesystem::path file_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace faultbench::diagnosis
