#pragma once
// The plots of a campaign: each diagnoser's confusion matrix over the cases, the detection
// latency of every detected run per fault with each median and its 95 % interval, the
// distribution of the diagnosers' time per tick,
// and the knowledge tier's reasoning time against the ontology's size beside the reference
// experiment's two Pellet points. The caller copies its scores into plain data: the renders
// know no diagnoser.

#include <string>
#include <vector>

namespace faultbench::renders {

struct CampaignPlotData {
  struct Confusion {
    std::string diagnoser;
    std::vector<std::string> cases, classes;
    std::vector<std::vector<int>> counts;  // counts[case][class] = runs
  };
  struct Latencies {
    std::string diagnoser;
    std::vector<std::vector<double>> per_fault;  // s, the detected runs of each fault case
    // s, per fault case: the median latency and its 95 % interval; NaN where none.
    std::vector<double> median, median_lower, median_upper;
  };
  struct TickTimes {
    std::string diagnoser;
    std::vector<double> seconds;  // thread CPU s of every tick of every run
  };
  struct ScalePoint {
    double ontology_mb = 0;    // the populated ontology as Turtle, 10^6 bytes
    double materialise_s = 0;  // full materialisation
    double incremental_s = 0;  // one telemetry sample added and reasoned on
  };
  // A sweep's curve for one case, parameter and diagnoser, one entry per severity.
  struct SeverityCurve {
    std::string case_name, parameter, diagnoser;
    std::vector<double> severity;
    std::vector<double> detection, detection_lower, detection_upper;  // shares, NaN where none
    std::vector<double> latency_median, latency_q1, latency_q3;       // s, NaN where none
    std::vector<bool> held_out;  // training never ran this severity
  };
  // One diagnoser's operating curve, one entry per persistence rule.
  struct OperatingCurve {
    std::string diagnoser;
    std::vector<double> false_alarms_per_hour, detection;  // NaN where none
  };
  std::vector<Confusion> confusions;
  std::vector<SeverityCurve> severity_curves;
  std::vector<OperatingCurve> operating_curves;
  std::vector<std::string> fault_cases;   // the latency plot's categories
  std::vector<double> latency_targets_s;  // per fault case, its bound; empty for none
  std::vector<Latencies> latencies;
  std::vector<TickTimes> tick_times;
  std::vector<ScalePoint> kb_scale;
};

// The reference experiment's Pellet times: 2 s for a 0.343 MB ontology, 30 s for 4 MB.
inline constexpr double kPelletSmallMb = 0.343, kPelletSmallS = 2.0;
inline constexpr double kPelletLargeMb = 4.0, kPelletLargeS = 30.0;

struct CampaignPlotOptions {
  int width = 1280;  // px (pt in SVG)
  int height = 720;
};

// Writes into out_dir (created), each as NAME.png and NAME.svg: confusion_<diagnoser>, latency,
// tick_time, kb_scale, and for sweeps detection_<case>_<parameter> and
// latency_<case>_<parameter> (every diagnoser's curve, held-out severities marked) and
// operating_curve; a plot with nothing to draw is left out. Returns the files written.
std::vector<std::string> write_campaign_plots(const CampaignPlotData& data,
                                              const std::string& out_dir,
                                              const CampaignPlotOptions& options = {});

}  // namespace faultbench::renders
