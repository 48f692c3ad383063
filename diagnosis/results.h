#pragma once
// A campaign's results: results.json (for each diagnoser and each case every figure of
// diagnosis::Aggregate, each with its 95 % interval as `<name>_ci95`: [lower, upper]; and the
// campaign's wall_time_s), the same tables as Markdown, and the SQLite database of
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

// results.json's text: absent figures (no detection, nothing to isolate) are null.
std::string results_json(const CampaignScore& score, double wall_time_s);

// The tables as Markdown: per fault and diagnoser, the four diagnosers side by side, and each
// diagnoser's confusion matrix.
std::string results_markdown(const CampaignScore& score, double wall_time_s);

// Writes DIR/results.json and DIR/results.md (creating DIR); base::InputError naming the file
// when it cannot be written.
void write_results(const std::filesystem::path& dir, const CampaignScore& score,
                   double wall_time_s);

}  // namespace faultbench::diagnosis
