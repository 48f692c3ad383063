#pragma once
// A campaign's results: results.json (for each diagnoser and each case every figure of
// diagnosis::Aggregate, each with its 95 % interval as `<name>_ci95`: [lower, upper]; the figures
// of each case of several faults at once; and the campaign's wall_time_s), the same tables as
// Markdown, and the SQLite database of
// every run (diagnosis/results_database.h). Schema and rules: docs/diagnosis.md#results.

#include <filesystem>
#include <string>
#include <vector>

#include "diagnosis/scoring.h"

namespace faultbench::diagnosis {

// The diagnosers every results file lists, in this order, whether or not they ran.
extern const std::vector<std::string> kDiagnoserNames;  // two_tier, ml_only, kb_only, ros_baseline
// The diagnosers a campaign's tables list: the four, then any other that ran (a user's, from
// --diagnoser-cmd), by name.
std::vector<std::string> diagnosers_of(const CampaignScore& score);

// The columns of one Aggregate as results.md and the campaign report show it (intervals in
// brackets, shares in %, tick times in ms), and its cells; "–" where a figure is absent.
const std::vector<std::string>& aggregate_columns();
std::vector<std::string> aggregate_cells(const Aggregate& a);
// What each of those columns counts, in the same order, as the results files and the campaign
// report list them beside the tables (docs/diagnosis.md#scoring has them in full).
const std::vector<std::string>& aggregate_column_definitions();

// A table as text: its header and rows of cells.
struct TextTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
};

// The latency targets beside what was measured: one row per paper fault case that ran (the
// cases latency_target_s has a target for): the target, then per diagnoser its median latency
// over its detected runs with the bootstrap interval and how many runs it stands on.
TextTable latency_target_table(const CampaignScore& score);

// Several faults at once, as results.md and the campaign report show them: one row per case,
// diagnoser and fault (its runs, detection with its Wilson interval, median latency with its
// bootstrap interval, how often it was named first); and one row per case and diagnoser (runs,
// every fault detected, each fault named first, named together, none detected). No rows when no
// run had several faults acting.
TextTable multi_fault_fault_table(const CampaignScore& score);
TextTable multi_fault_run_table(const CampaignScore& score);

// One session of the command that stored a campaign's runs: its first run, each --resume, each
// shard, a merge of shards.
struct ResultsSession {
  std::string faultbench_version;
  std::string source_commit;  // base::source_commit()
  std::string command_line;
  bool operator==(const ResultsSession&) const = default;
};

// What made the results: the campaign file (and its SHA-256), the model (its directory and its
// fingerprint, the SHA-256 of its manifest, which lists every model file's), the shard, and the
// sessions in order. Empty (no campaign name) for results with no campaign behind them.
struct ResultsProvenance {
  std::string campaign_name, campaign_file, campaign_sha256, model_dir, model_sha256, shard;
  std::vector<ResultsSession> sessions;
};

// The sessions as a JSON array of {faultbench_version, source_commit, command_line} (the
// results database's meta `sessions`), and back; base::InputError naming `where` otherwise.
std::string sessions_json(const std::vector<ResultsSession>& sessions);
std::vector<ResultsSession> sessions_from_json(const std::string& text, const std::string& where);

// The provenance as lines for a report's list ("campaign file: ...").
std::vector<std::string> provenance_lines(const ResultsProvenance& provenance);

// results.json's text: absent figures (no detection, nothing to isolate) are null; the
// provenance under "provenance" unless it is empty.
std::string results_json(const CampaignScore& score, double wall_time_s,
                         const ResultsProvenance& provenance = {});

// The tables as Markdown: per fault and diagnoser, the four diagnosers side by side, each
// diagnoser's confusion matrix, and the two tables of several faults at once when any run had
// them; then the provenance unless it is empty.
std::string results_markdown(const CampaignScore& score, double wall_time_s,
                             const ResultsProvenance& provenance = {});

// Writes DIR/results.json and DIR/results.md (creating DIR); base::InputError naming the file
// when it cannot be written.
void write_results(const std::filesystem::path& dir, const CampaignScore& score, double wall_time_s,
                   const ResultsProvenance& provenance = {});

}  // namespace faultbench::diagnosis
