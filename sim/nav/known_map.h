#pragma once
// The map the robot knows before it drives: the arena's walls and the obstacles on the plan,
// as oriented boxes in the map frame. The unseen obstacle is, by definition, not in it.

#include <string>
#include <vector>

namespace faultbench::sim::nav {

// An oriented rectangle in the map frame (the footprint of a wall or an obstacle).
struct MapBox {
  std::string name;
  double center_x = 0.0;  // m, map frame
  double center_y = 0.0;  // m, map frame
  double half_x = 0.0;    // m, half length along the box's own x axis
  double half_y = 0.0;    // m, half length along the box's own y axis
  double yaw = 0.0;       // rad, box x axis from map x axis
};

// A straight edge between two points, map frame (m).
struct Segment2 {
  double x0 = 0.0, y0 = 0.0, x1 = 0.0, y1 = 0.0;
};

// The known 2D map: boxes inside the rectangular bounds [min_x, max_x] x [min_y, max_y].
struct KnownMap {
  std::vector<MapBox> boxes;
  double min_x = 0.0, max_x = 0.0, min_y = 0.0, max_y = 0.0;  // m, map frame

  // The four edges of every box, for scan matching.
  std::vector<Segment2> segments() const;
  // Distance (m) from (x, y) to the nearest box; negative inside a box.
  double distance_to_nearest_box(double x, double y) const;
};

}  // namespace faultbench::sim::nav
