#pragma once
// What a value usually is at each place of a route the robot drives again and again, learnt
// from the run itself. The map-frame pose is cut into cells (a square grid on x, y and equal
// heading sectors); each cell keeps the mean of the values recorded in it. A record joins its
// cell only once it is older than a delay, so the value of the pass being driven is compared
// with earlier passes, never with itself; and each cell learns from its first records only, so
// a fault that lasts does not become the reference it is measured against. A cell answers only
// once it holds records of two passes or more: against one pass, the residual carries all of
// that pass's own wobble (the chassis' tilt at a place differs by up to 3 mrad from one lap to
// the next), against two it carries half.
//
// The residual against this reference removes what the route itself does to a signal (the
// chassis pitching as it brakes into a corner, a payload's tilt, a floor's slope) and leaves
// what has changed since the first laps.

#include <cstdint>
#include <deque>
#include <map>
#include <tuple>

namespace faultbench::diagnosis {

struct RouteReferenceParams {
  double cell_m = 0.1;       // m, side of a grid cell
  int heading_sectors = 8;   // equal sectors of the yaw, the first centred on yaw 0
  double delay_s = 5.0;      // s, age at which a record joins its cell
  int records_per_cell = 6;  // a cell learns from this many records, then holds its mean
  int min_passes = 2;        // a cell answers once it holds records of this many passes
  double pass_gap_s = 5.0;   // s; a record this long after its cell's last one starts a pass
};

class RouteReference {
 public:
  // Throws base::InputError naming the parameter that is not positive.
  explicit RouteReference(RouteReferenceParams params);

  // The mean recorded at a pose; NaN when its cell holds records of fewer than min_passes
  // passes or the pose is not finite.
  double mean_at(double x, double y, double yaw) const;

  // Records a value seen at a pose at time_ns; non-finite poses and values are left out.
  void record(std::int64_t time_ns, double x, double y, double yaw, double value);

  // Moves into their cells the records old enough by now_ns (time_ns <= now_ns - delay).
  void commit(std::int64_t now_ns);

  // The delay (ns).
  std::int64_t delay_ns() const { return delay_ns_; }

 private:
  using CellKey = std::tuple<std::int64_t, std::int64_t, int>;
  struct Cell {
    int count = 0;
    double sum = 0.0;
    int passes = 0;
    std::int64_t last_ns = 0;  // the time of its latest record
  };
  struct Pending {
    std::int64_t time_ns;
    CellKey cell;
    double value;
  };

  CellKey cell_of(double x, double y, double yaw) const;

  RouteReferenceParams params_;
  std::int64_t delay_ns_ = 0;
  std::int64_t pass_gap_ns_ = 0;
  std::map<CellKey, Cell> cells_;
  std::deque<Pending> pending_;
};

}  // namespace faultbench::diagnosis
