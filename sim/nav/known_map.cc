#include "sim/nav/known_map.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace faultbench::sim::nav {

std::vector<Segment2> KnownMap::segments() const {
  std::vector<Segment2> out;
  out.reserve(boxes.size() * 4);
  for (const MapBox& b : boxes) {
    const double c = std::cos(b.yaw), s = std::sin(b.yaw);
    const double lx[4] = {b.half_x, -b.half_x, -b.half_x, b.half_x};
    const double ly[4] = {b.half_y, b.half_y, -b.half_y, -b.half_y};
    double px[4], py[4];
    for (int i = 0; i < 4; ++i) {
      px[i] = b.center_x + c * lx[i] - s * ly[i];
      py[i] = b.center_y + s * lx[i] + c * ly[i];
    }
    for (int i = 0; i < 4; ++i) {
      const int j = (i + 1) % 4;
      out.push_back({px[i], py[i], px[j], py[j]});
    }
  }
  return out;
}

double KnownMap::distance_to_nearest_box(double x, double y) const {
  double best = std::numeric_limits<double>::infinity();
  for (const MapBox& b : boxes) {
    // The point in the box frame, then the signed distance to an axis-aligned box.
    const double c = std::cos(b.yaw), s = std::sin(b.yaw);
    const double dx = x - b.center_x, dy = y - b.center_y;
    const double qx = std::abs(c * dx + s * dy) - b.half_x;
    const double qy = std::abs(-s * dx + c * dy) - b.half_y;
    const double outside = std::hypot(std::max(qx, 0.0), std::max(qy, 0.0));
    const double inside = std::min(std::max(qx, qy), 0.0);
    best = std::min(best, outside + inside);
  }
  return best;
}

}  // namespace faultbench::sim::nav
