#include "scenarios/internal/known_map.h"

namespace faultbench::scenarios::internal {

sim::nav::KnownMap known_map(const sim::ArenaSpec& a) {
  sim::nav::KnownMap map;
  const double hx = a.size_x / 2, hy = a.size_y / 2, t = a.wall_thickness;
  map.min_x = -hx;
  map.max_x = hx;
  map.min_y = -hy;
  map.max_y = hy;
  map.boxes.push_back({"wall_north", 0.0, hy + t / 2, hx + t, t / 2, 0.0});
  map.boxes.push_back({"wall_south", 0.0, -hy - t / 2, hx + t, t / 2, 0.0});
  map.boxes.push_back({"wall_east", hx + t / 2, 0.0, t / 2, hy, 0.0});
  map.boxes.push_back({"wall_west", -hx - t / 2, 0.0, t / 2, hy, 0.0});
  for (const sim::ArenaBox& b : a.obstacles) {
    map.boxes.push_back({b.name, b.x, b.y, b.size_x / 2, b.size_y / 2, b.yaw});
  }
  return map;
}

}  // namespace faultbench::scenarios::internal
