#pragma once
// Solids as rectangles on the floor, for the checks that no two start inside each other: the
// robot at its start pose against the arena's walls and obstacles, an unseen obstacle against
// them, and against the robot where it is dropped. A solid placed inside another is thrown out
// by the contact solver (at metres a second) or never meets what it was meant to meet.

#include <string>

#include "robots/robot_model.h"
#include "sim/world_spec.h"

namespace faultbench::sim {

// An oriented rectangle on the floor, world frame.
struct FloorRect {
  double x = 0.0, y = 0.0;            // m, centre
  double yaw = 0.0;                   // rad, the rectangle's x axis from world x
  double half_x = 0.0, half_y = 0.0;  // m, half extents along its own axes
};

// Whether two rectangles overlap (separating axis theorem); touching edges do not.
bool rects_overlap(const FloorRect& a, const FloorRect& b);

// The extent on the floor of a robot's collision geometry, in its root link's frame, with the
// robot's joints at zero.
struct FootprintBounds {
  double min_x = 0.0, max_x = 0.0, min_y = 0.0, max_y = 0.0;  // m
  double length() const { return max_x - min_x; }
  double width() const { return max_y - min_y; }
};
FootprintBounds footprint_bounds(const robots::RobotModel& robot);

// The footprint with the root link at (x, y, yaw), grown by `margin` (m) on every side.
FloorRect placed_footprint(const FootprintBounds& bounds, double x, double y, double yaw,
                           double margin = 0.0);

// What of the arena the rectangle reaches into: "the arena's walls", "obstacle crate_ne", or ""
// when nothing.
std::string arena_solid_overlapping(const ArenaSpec& arena, const FloorRect& rect);

}  // namespace faultbench::sim
