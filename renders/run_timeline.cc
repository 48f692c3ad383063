#include "renders/run_timeline.h"

#include <algorithm>
#include <filesystem>
#include <system_error>

#include "base/error.h"
#include "renders/internal/class_colours.h"
#include "renders/internal/plot.h"
#include "renders/run_record.h"

namespace faultbench::renders {

namespace {

namespace fs = std::filesystem;

internal::Band span(double from, double to, const std::string& cls) {
  return {from, to, cls, internal::class_colour(cls)};
}

// Normal between the faults, each fault's label from its onset to its end; overlapping faults
// each get their span, the later drawn over the earlier.
internal::TimelineRow truth_row(const RunRecord& run) {
  internal::TimelineRow row{"ground truth", {}, {}};
  row.spans.push_back(span(0.0, run.duration_s, "Normal"));
  for (const RecordedFault& f : run.faults) {
    if (!f.onset_s) continue;  // it never acted
    row.spans.push_back(span(*f.onset_s, f.end_s.value_or(run.duration_s), f.label));
  }
  return row;
}

internal::TimelineRow diagnoser_row(const DiagnoserTimeline& d, double duration_s) {
  internal::TimelineRow row{d.diagnoser, {}, {}};
  for (std::size_t i = 0; i < d.changes.size(); ++i) {
    const double end = i + 1 < d.changes.size() ? d.changes[i + 1].time_s : duration_s;
    row.spans.push_back(span(d.changes[i].time_s, end, d.changes[i].fault_class));
  }
  for (const SentAction& a : d.actions) row.ticks.push_back({a.time_s, a.action, {}});
  return row;
}

}  // namespace

std::vector<std::string> write_run_timeline(const std::string& run_dir,
                                            const std::vector<DiagnoserTimeline>& diagnosers,
                                            const std::string& out_dir,
                                            const RunPlotOptions& options) {
  const RunRecord run = read_run_json(run_dir);
  internal::TimelinePlotSpec spec{"What happened and what each diagnoser said",
                                  "time (s)",
                                  0.0,
                                  run.duration_s,
                                  {truth_row(run)}};
  for (const DiagnoserTimeline& d : diagnosers)
    spec.rows.push_back(diagnoser_row(d, run.duration_s));
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec) throw base::InputError(out_dir + ": cannot create: " + ec.message());
  // A strip: its height grows with its rows, so each row stays a readable band.
  const int height =
      options.height > 0 ? options.height : 130 + 46 * static_cast<int>(spec.rows.size());
  std::vector<std::string> written;
  for (const char* ext : {".png", ".svg"}) {
    const std::string path = (fs::path(out_dir) / (std::string("timeline") + ext)).string();
    internal::write_timeline_plot(spec, path, options.width, height);
    written.push_back(path);
  }
  return written;
}

}  // namespace faultbench::renders
