#include "renders/campaign_plots.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>

#include "base/error.h"
#include "renders/internal/plot.h"

namespace faultbench::renders {

using internal::Colour;
using internal::MatrixPlotSpec;
using internal::PlotSpec;
using internal::Series;
using internal::write_matrix_plot;
using internal::write_plot;
using Latencies = CampaignPlotData::Latencies;

namespace {

namespace fs = std::filesystem;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr std::size_t kCdfPoints = 400;  // points a distribution is drawn with

// One colour per diagnoser, in the order the bench lists them.
Colour diagnoser_colour(std::size_t i) {
  static const Colour kColours[] = {{31, 119, 180}, {255, 127, 14},  {44, 160, 44},
                                    {214, 39, 40},  {148, 103, 189}, {140, 86, 75}};
  return kColours[i % std::size(kColours)];
}

class Writer {
 public:
  Writer(std::string dir, const CampaignPlotOptions& options)
      : dir_(std::move(dir)), options_(options) {}

  template <class Spec, class Draw>
  void both(const std::string& name, const Spec& spec, Draw draw) {
    for (const char* ext : {".png", ".svg"}) {
      const std::string path = (fs::path(dir_) / (name + ext)).string();
      draw(spec, path, options_.width, options_.height);
      written_.push_back(path);
    }
  }
  std::vector<std::string> written() const { return written_; }

 private:
  std::string dir_;
  CampaignPlotOptions options_;
  std::vector<std::string> written_;
};

// "AbNormalUnseenObstacle" -> "UnseenObstacle": the columns are narrow.
std::string short_class(const std::string& c) {
  const std::string prefix = "AbNormal";
  return c.rfind(prefix, 0) == 0 ? c.substr(prefix.size()) : c;
}

// "unseenObstacle_jackal" -> "unseenObstacle".
std::string short_case(const std::string& c) {
  const std::string suffix = "_jackal";
  return c.ends_with(suffix) ? c.substr(0, c.size() - suffix.size()) : c;
}

PlotSpec latency_plot(const CampaignPlotData& d) {
  PlotSpec spec{"Detection latency of each detected run",
                "fault case",
                "latency, onset to diagnosis (s)",
                {},
                {}};
  for (const std::string& c : d.fault_cases) spec.x_categories.push_back(short_case(c));
  const double n = static_cast<double>(d.latencies.size());
  for (std::size_t k = 0; k < d.latencies.size(); ++k) {
    // Side by side within each case, so the diagnosers' dots do not cover each other.
    const double offset = n > 1 ? -0.3 + 0.6 * static_cast<double>(k) / (n - 1) : 0.0;
    Series s{d.latencies[k].diagnoser, {}, {}, diagnoser_colour(k), false, true};
    for (std::size_t c = 0; c < d.latencies[k].per_fault.size(); ++c) {
      for (double t : d.latencies[k].per_fault[c]) {
        s.x.push_back(static_cast<double>(c) + offset);
        s.y.push_back(t);
      }
    }
    // The median as a short bar, its interval as a vertical line through it.
    Series m{d.latencies[k].diagnoser + " median, 95 % CI", {}, {}, diagnoser_colour(k)};
    const Latencies& l = d.latencies[k];
    for (std::size_t c = 0; c < l.median.size(); ++c) {
      if (!std::isfinite(l.median[c])) continue;
      const double x = static_cast<double>(c) + offset;
      m.x.insert(m.x.end(), {x - 0.06, x + 0.06, kNaN, x, x, kNaN});
      m.y.insert(m.y.end(),
                 {l.median[c], l.median[c], kNaN, l.median_lower[c], l.median_upper[c], kNaN});
    }
    spec.series.push_back(std::move(s));
    if (!m.x.empty()) spec.series.push_back(std::move(m));
  }
  if (!d.latency_targets_s.empty()) {
    Series target{"target (median)", {}, {}, {90, 90, 90}, true, false};
    for (std::size_t c = 0; c < d.latency_targets_s.size(); ++c) {
      target.x.insert(target.x.end(), {c - 0.45, c + 0.45, kNaN});
      target.y.insert(target.y.end(), {d.latency_targets_s[c], d.latency_targets_s[c], kNaN});
    }
    spec.series.push_back(std::move(target));
  }
  return spec;
}

// Each diagnoser's share of ticks at or under each time: the empirical distribution function.
PlotSpec tick_time_plot(const CampaignPlotData& d) {
  PlotSpec spec{"Diagnoser CPU time per tick",
                "thread CPU time per tick (ms)",
                "fraction of ticks (1)",
                {},
                {{1.0, "1 ms", {90, 90, 90}}}};
  spec.log_x = true;
  for (std::size_t k = 0; k < d.tick_times.size(); ++k) {
    std::vector<double> t = d.tick_times[k].seconds;
    std::sort(t.begin(), t.end());
    Series s{d.tick_times[k].diagnoser, {}, {}, diagnoser_colour(k)};
    const std::size_t step = std::max<std::size_t>(1, t.size() / kCdfPoints);
    for (std::size_t i = 0; i < t.size(); i += step) {
      s.x.push_back(t[i] * 1e3);
      s.y.push_back(static_cast<double>(i + 1) / static_cast<double>(t.size()));
    }
    if (!t.empty()) {
      s.x.push_back(t.back() * 1e3);
      s.y.push_back(1.0);
    }
    spec.series.push_back(std::move(s));
  }
  return spec;
}

PlotSpec kb_scale_plot(const CampaignPlotData& d) {
  PlotSpec spec{"Reasoning time against ontology size",
                "ontology as Turtle (MB)",
                "reasoning time (s)",
                {},
                {}};
  spec.log_y = true;  // four decades apart; the sizes read better on a linear axis
  Series full{"full materialisation", {}, {}, diagnoser_colour(0)};
  Series incremental{"one sample, incremental", {}, {}, diagnoser_colour(1)};
  for (const CampaignPlotData::ScalePoint& p : d.kb_scale) {
    full.x.push_back(p.ontology_mb);
    full.y.push_back(p.materialise_s);
    incremental.x.push_back(p.ontology_mb);
    incremental.y.push_back(p.incremental_s);
  }
  Series pellet{"Pellet (reference)",
                {kPelletSmallMb, kPelletLargeMb},
                {kPelletSmallS, kPelletLargeS},
                {214, 39, 40},
                false,
                true};
  spec.series = {full, incremental, pellet};
  return spec;
}

// The curves of one case and parameter: a line per diagnoser with its band dashed (detection:
// the Wilson interval; latency: the quartiles), and the held-out severities as black dots on
// every line, so that the legend's one "held out" entry stands for all of them.
constexpr Colour kHeldOutColour{0, 0, 0};

PlotSpec severity_plot(const std::vector<const CampaignPlotData::SeverityCurve*>& curves,
                       bool latency) {
  const CampaignPlotData::SeverityCurve& first = *curves.front();
  PlotSpec spec{
      (latency ? "Detection latency against " : "Detection probability against ") +
          first.parameter + ": " + short_case(first.case_name),
      first.parameter,
      latency ? "latency (s): median, quartiles dashed" : "detected share: Wilson 95 % dashed",
      {},
      {}};
  for (std::size_t k = 0; k < curves.size(); ++k) {
    const CampaignPlotData::SeverityCurve& c = *curves[k];
    const Colour colour = diagnoser_colour(k);
    const auto& mid = latency ? c.latency_median : c.detection;
    const auto& low = latency ? c.latency_q1 : c.detection_lower;
    const auto& high = latency ? c.latency_q3 : c.detection_upper;
    spec.series.push_back({c.diagnoser, c.severity, mid, colour});
    spec.series.push_back({"", c.severity, low, colour, true});
    spec.series.push_back({"", c.severity, high, colour, true});
    Series held{k == 0 ? "held out" : "", {}, {}, kHeldOutColour, false, true};
    for (std::size_t i = 0; i < c.severity.size(); ++i) {
      if (!c.held_out[i] || std::isnan(mid[i])) continue;
      held.x.push_back(c.severity[i]);
      held.y.push_back(mid[i]);
    }
    if (!held.x.empty()) spec.series.push_back(std::move(held));
  }
  if (!latency) spec.y_range = std::make_pair(-0.02, 1.02);
  return spec;
}

PlotSpec operating_plot(const CampaignPlotData& d) {
  PlotSpec spec{"Operating curves: min_ticks 1 to 30, scored again from the recorded ticks",
                "false alarms per hour",
                "detected share of faulty runs",
                {},
                {}};
  for (std::size_t k = 0; k < d.operating_curves.size(); ++k) {
    const auto& c = d.operating_curves[k];
    spec.series.push_back({c.diagnoser, c.false_alarms_per_hour, c.detection, diagnoser_colour(k)});
    spec.series.push_back(
        {"", c.false_alarms_per_hour, c.detection, diagnoser_colour(k), false, true});
  }
  spec.y_range = std::make_pair(-0.02, 1.02);
  return spec;
}

bool any_finite(const std::vector<double>& v) {
  return std::any_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
}

}  // namespace

std::vector<std::string> write_campaign_plots(const CampaignPlotData& data,
                                              const std::string& out_dir,
                                              const CampaignPlotOptions& options) {
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec) throw base::InputError(out_dir + ": cannot create: " + ec.message());
  Writer w(out_dir, options);
  for (const CampaignPlotData::Confusion& c : data.confusions) {
    MatrixPlotSpec spec{
        "Confusion matrix: " + c.diagnoser, "case", "diagnosed class", c.cases, {}, c.counts};
    for (const std::string& cls : c.classes) spec.columns.push_back(short_class(cls));
    w.both("confusion_" + c.diagnoser, spec, write_matrix_plot);
  }
  bool any_latency = false;
  for (const auto& l : data.latencies)
    for (const auto& c : l.per_fault) any_latency = any_latency || !c.empty();
  if (any_latency && !data.fault_cases.empty()) w.both("latency", latency_plot(data), write_plot);
  bool any_tick = false;
  for (const auto& t : data.tick_times) any_tick = any_tick || !t.seconds.empty();
  if (any_tick) w.both("tick_time", tick_time_plot(data), write_plot);
  if (!data.kb_scale.empty()) w.both("kb_scale", kb_scale_plot(data), write_plot);
  // One detection and one latency plot per case and parameter, every diagnoser on it.
  std::vector<std::vector<const CampaignPlotData::SeverityCurve*>> groups;
  for (const auto& c : data.severity_curves) {
    if (!groups.empty() && groups.back().front()->case_name == c.case_name &&
        groups.back().front()->parameter == c.parameter) {
      groups.back().push_back(&c);
    } else {
      groups.push_back({&c});
    }
  }
  for (const auto& g : groups) {
    const std::string name = short_case(g.front()->case_name) + "_" + g.front()->parameter;
    bool detection = false, latency = false;
    for (const auto* c : g) {
      detection = detection || any_finite(c->detection);
      latency = latency || any_finite(c->latency_median);
    }
    if (detection) w.both("detection_" + name, severity_plot(g, false), write_plot);
    if (latency) w.both("latency_" + name, severity_plot(g, true), write_plot);
  }
  bool any_operating = false;
  for (const auto& c : data.operating_curves)
    any_operating =
        any_operating || (any_finite(c.detection) && any_finite(c.false_alarms_per_hour));
  if (any_operating) w.both("operating_curve", operating_plot(data), write_plot);
  return w.written();
}

}  // namespace faultbench::renders
