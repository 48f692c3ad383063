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

// The columns of one Aggregate as results.md and the campaign report show it (intervals in
// brackets, shares in %, tick times in ms), and its cells; "–" where a figure is absent.
const std::vector<std::string>& aggregate_columns();
std::vector<std::string> aggregate_cells(const Aggregate& a);

// A table as text: its header and rows of cells.
struct TextTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
};

// Several faults at once, as results.md and the campaign report show them: one row per case,
// diagnoser and fault (its runs, detection with its Wilson interval, median latency with its
// bootstrap interval, how often it was named first); and one row per case and diagnoser (runs,
// every fault detected, each fault named first, named together, none detected). No rows when no
// run had several faults acting.
TextTable multi_fault_fault_table(const CampaignScore& score);
TextTable multi_fault_run_table(const CampaignScore& score);

// results.json's text: absent figures (no detection, nothing to isolate) are null.
std::string results_json(const CampaignScore& score, double wall_time_s);

// The tables as Markdown: per fault and diagnoser, the four diagnosers side by side, each
// diagnoser's confusion matrix, and the two tables of several faults at once when any run had
// them.
std::string results_markdown(const CampaignScore& score, double wall_time_s);

// Writes DIR/results.json and DIR/results.md (creating DIR); base::InputError naming the file
// when it cannot be written.
void write_results(const std::filesystem::path& dir, const CampaignScore& score,
                   double wall_time_s);

}  // namespace faultbench::diagnosis
