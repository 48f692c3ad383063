#pragma once
// The global planner (move_base's global planner analogue): a collision-free polyline in the map
// frame around the known boxes, inflated by the robot's radius plus a margin. Sampling-based
// (RRT-Connect) when the straight segment is blocked; deterministic for a given seed.

#include <cstdint>
#include <vector>

#include "sim/nav/known_map.h"
#include "sim/nav/pose2.h"

namespace faultbench::sim::nav {

// Planner settings. The defaults fit the Jackal in the 1.6 m square arena.
struct PlannerConfig {
  // m: clearance kept from every box, robot radius 0.30 plus safety margin 0.05.
  double inflation_radius = 0.30 + 0.05;
  // Planner iterations before giving up; counted, never timed, so results do not depend on speed.
  int max_iterations = 5000;
  // m: largest spacing of clearance checks along a segment.
  double validity_resolution = 0.02;
  // m: longest edge RRT-Connect adds to a tree in one extension.
  double extend_distance = 0.5;
};

// Why a plan ended as it did; recorded as data, never thrown.
enum class PlanStatus {
  kStraightLine,      // the direct segment was free; no sampling
  kSampled,           // found by RRT-Connect, then shortcut
  kStartInCollision,  // start outside the bounds or closer than inflation_radius to a box
  kGoalInCollision,   // goal outside the bounds or closer than inflation_radius to a box
  kNoPathFound,       // no path within max_iterations
};

// A planned path. poses are X_MP (path vertices in the map frame); each yaw points along the
// next segment, and the last pose keeps the goal's yaw. Empty when not found.
struct PlannedPath {
  bool found = false;
  PlanStatus status = PlanStatus::kNoPathFound;
  std::vector<Pose2> poses;  // map frame
  double length = 0.0;       // m, sum of segment lengths
};

// Plans on a private copy of the map. plan() is const and keeps no state between calls, so the
// same start, goal and seed give bitwise the same path, call after call. The first planner of the
// process silences OMPL's console output and fixes its process seed.
class GlobalPlanner {
 public:
  // map: known boxes and bounds (map frame); config: inflation and iteration budget.
  GlobalPlanner(const KnownMap& map, const PlannerConfig& config);

  // A path from start to goal (both map frame; only x, y constrain the path). seed selects the
  // sampling stream when sampling is needed.
  PlannedPath plan(const Pose2& start, const Pose2& goal, std::uint64_t seed) const;

  // True when (x, y) (m, map frame) lies within the bounds and at least inflation_radius from
  // every box.
  bool point_is_free(double x, double y) const;
  // True when every point of the segment (m, map frame) is free. Certified, not just sampled:
  // clearance is 1-Lipschitz, so checks at validity_resolution bound it between the samples.
  bool segment_is_free(double x0, double y0, double x1, double y1) const;

  const PlannerConfig& config() const { return config_; }

 private:
  KnownMap map_;
  PlannerConfig config_;
};

}  // namespace faultbench::sim::nav
