#pragma once
// What a finished campaign leaves for people to look at, beside results.{json,md,sqlite}: its
// plots (DIR/plots: confusion matrices, detection latency, time per tick, reasoning time against
// ontology size) and its report (DIR/report.md and report.html) with the scoring tables and
// links to the runs it rendered whole (DIR/runs/<case>/, each with its own report).

#include <string>
#include <vector>

#include "diagnosis/results.h"
#include "diagnosis/scoring.h"
#include "diagnosis/sweep_curves.h"
#include "experiments/kb_scale.h"

namespace faultbench::scenarios::internal {

struct CampaignRenderInputs {
  std::string campaign_name;
  std::string campaign_file;
  diagnosis::ResultsProvenance provenance;  // what made the results, listed at the end
  double wall_time_s = 0;
  diagnosis::CampaignScore score;
  std::vector<diagnosis::RunScore> run_scores;       // every diagnoser's score of every run
  std::vector<experiments::KbScaleRow> kb_scale;     // the knowledge tier's reasoning time by size
  std::vector<std::string> rendered_runs;            // run directories under DIR, relative to it
  std::vector<diagnosis::SeverityPoint> severity;    // the sweeps' curves
  std::vector<diagnosis::OperatingPoint> operating;  // each diagnoser's operating curve
};

// Writes DIR/plots (whole, through DIR/plots.partial) and then the report; returns the report
// files. Throws base::InputError naming the file at fault.
std::vector<std::string> write_campaign_renders(const std::string& dir,
                                                const CampaignRenderInputs& inputs);

// The Turtle sizes the campaign's reasoning-time curve is measured at (MB): the reference
// experiment's two, and between and beyond them.
inline const std::vector<double> kCampaignKbScaleSizesMb = {0.343, 1.0, 2.0, 4.0, 8.0};

}  // namespace faultbench::scenarios::internal
