#pragma once
// The scene of a recorded run at one moment: the arena (floor, walls, the crates the map
// knows), the route and its waypoints, the unseen obstacle once dropped, the robot drawn from
// its URDF geometry (chassis, wheels, sensors, and its payloads) at its ground-truth pose, the
// rays of its latest scan, and both trajectories so far (ground truth and its own estimate).

#include "renders/internal/scene.h"
#include "renders/run_record.h"
#include "robots/robot_model.h"

namespace faultbench::renders::internal {

// The colours a run's scene is drawn in, named for the tests and the legend in docs/renders.md.
namespace palette {
inline constexpr Colour kBackground{38, 42, 50};
inline constexpr Colour kFloor{214, 210, 200};
inline constexpr Colour kWall{112, 124, 140};
inline constexpr Colour kCrate{170, 120, 64};
inline constexpr Colour kChassis{245, 190, 20};  // Clearpath yellow
inline constexpr Colour kWheel{28, 28, 28};
inline constexpr Colour kSensor{40, 70, 160};
inline constexpr Colour kPayload{150, 60, 150};
inline constexpr Colour kObstacle{200, 40, 40};
inline constexpr Colour kWaypoint{30, 140, 70};
inline constexpr Colour kRoute{150, 150, 150};
inline constexpr Colour kTruthPath{20, 110, 50};
inline constexpr Colour kEstimatePath{40, 110, 230};
inline constexpr Colour kLidarRay{0, 190, 210};
inline constexpr Colour kFaultyPart{220, 0, 120};  // a lost lidar, a deflated tyre
}  // namespace palette

// The scene at time t (s). From a fault's onset to its end, the part it strikes is drawn in
// kFaultyPart: the lidar (the scans' frame) when lost, the tyre when deflating, its radius
// shrinking as run.json's tyre entry says. The robot is left out when the run recorded no ground
// truth; the lidar rays when it recorded no scan or the robot has no link named by the scan's
// frame_id.
Scene run_scene_at(const RunRecord& run, const robots::RobotModel& robot, double t);

// The rectangle a top-down view of the run shows: the arena and its walls, with a margin (m).
struct PlanBounds {
  double x_min = -1, x_max = 1, y_min = -1, y_max = 1;
};
PlanBounds plan_bounds(const RunRecord& run);

}  // namespace faultbench::renders::internal
