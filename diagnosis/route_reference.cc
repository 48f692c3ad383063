#include "diagnosis/route_reference.h"

#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "base/error.h"
#include "base/sim_time.h"

namespace faultbench::diagnosis {

namespace {

void require_positive(double v, const char* key) {
  if (!(v > 0.0) || !std::isfinite(v)) {
    throw base::InputError(
        std::string("route reference parameter ").append(key).append(" must be a positive number"));
  }
}

}  // namespace

RouteReference::RouteReference(RouteReferenceParams params) : params_(params) {
  require_positive(params_.cell_m, "route_cell_m");
  require_positive(params_.heading_sectors, "route_heading_sectors");
  require_positive(params_.delay_s, "route_delay_s");
  require_positive(params_.records_per_cell, "route_records_per_cell");
  require_positive(params_.min_passes, "route_min_passes");
  require_positive(params_.pass_gap_s, "route_pass_gap_s");
  delay_ns_ = base::nanoseconds(params_.delay_s);
  pass_gap_ns_ = base::nanoseconds(params_.pass_gap_s);
}

RouteReference::CellKey RouteReference::cell_of(double x, double y, double yaw) const {
  const double turn = 2.0 * std::numbers::pi;
  const double sector_width = turn / params_.heading_sectors;
  // Sector 0 is centred on yaw 0, so a robot driving along an axis stays in one sector.
  const double wrapped = yaw - turn * std::floor((yaw + sector_width / 2) / turn);
  int sector = static_cast<int>(std::floor((wrapped + sector_width / 2) / sector_width));
  if (sector >= params_.heading_sectors) sector = 0;
  return {std::llround(x / params_.cell_m), std::llround(y / params_.cell_m), sector};
}

double RouteReference::mean_at(double x, double y, double yaw) const {
  if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(yaw))
    return std::numeric_limits<double>::quiet_NaN();
  const auto it = cells_.find(cell_of(x, y, yaw));
  if (it == cells_.end() || it->second.passes < params_.min_passes)
    return std::numeric_limits<double>::quiet_NaN();
  return it->second.sum / it->second.count;
}

void RouteReference::record(std::int64_t time_ns, double x, double y, double yaw, double value) {
  if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(yaw) || !std::isfinite(value))
    return;
  pending_.push_back({time_ns, cell_of(x, y, yaw), value});
}

void RouteReference::commit(std::int64_t now_ns) {
  while (!pending_.empty() && pending_.front().time_ns <= now_ns - delay_ns_) {
    const Pending& p = pending_.front();
    Cell& cell = cells_[p.cell];
    if (cell.count < params_.records_per_cell) {
      if (cell.count == 0 || p.time_ns - cell.last_ns >= pass_gap_ns_) ++cell.passes;
      cell.sum += p.value;
      ++cell.count;
      cell.last_ns = p.time_ns;
    }
    pending_.pop_front();
  }
}

}  // namespace faultbench::diagnosis
