#pragma once
// A campaign's SQLite database: tables runs (with run_faults, every fault that acted), detections,
// scores (with fault_scores, each fault scored on its own), actions, timings, tick_segments and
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
#include "diagnosis/tick_segments.h"

namespace faultbench::diagnosis {

// What names a run in a campaign.
struct RunKey {
  std::string case_name;  // the scenario
  std::int64_t seed = 0;
  std::string onset;  // the campaign's onset setting as written there ("lap 2", "36.5", ...)
  // The one diagnoser that ran and steered the robot, when each steers runs of its own (a
  // campaign's evaluation.closed_loop: each); empty when they shared the run, the first steering.
  std::string steered_by;
  // A sweep's variant of the scenario's fault ("radius_loss=0.02"); empty for the scenario as
  // its file has it.
  std::string variant;
  bool operator==(const RunKey&) const = default;
};

// What a sweep varied in a run (docs/scenarios.md#sweeps); the defaults for a run of the
// scenario as it is.
struct RunParameters {
  std::string params_json = "{}";  // the fault's parameters, every one, as the run used them
  // Every fault's parameters by its place in the schedule (run_faults.params): a run of two
  // faults keeps both, whichever the sweep varied.
  std::vector<std::string> fault_params_json;
  std::string severity_param;      // the parameter the sweep's curves are drawn against
  std::optional<double> severity;  // its value
  std::string coverage;            // trained, inside or outside training's values; or empty
};

// One diagnoser's ticks of one stored run, to score again under another persistence rule.
struct RecordedTicks {
  RunKey key;
  GroundTruth truth;
  RunParameters parameters;
  std::string diagnoser;
  std::vector<TickSegment> segments;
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

  // Opens the run's transaction and records its ground truth, every fault that acted included;
  // a completed run of the same key is replaced when this run commits.
  void begin_run(const RunKey& key, const GroundTruth& truth, const RunParameters& parameters = {});
  // Records one diagnoser's ticks of the open run (diagnosis/tick_segments.h).
  void record_ticks(const std::string& diagnoser, const std::vector<TickSegment>& segments);
  // Records one event (its diagnoser is event.diagnoser) of the open run.
  void record_detection(const DiagnosisEvent& event);
  // Records one diagnoser's score of the open run, with its per-tick times and per-fault scores.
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
  // Every committed run's recorded ticks, per diagnoser, in key order.
  std::vector<RecordedTicks> load_ticks() const;
  // Every committed event of one run, in time order.
  std::vector<DiagnosisEvent> load_detections(const RunKey& key) const;

  const std::filesystem::path& file() const { return file_; }

 private:
  struct Impl;
  std::filesystem::path file_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace faultbench::diagnosis
