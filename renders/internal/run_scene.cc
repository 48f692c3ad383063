#include "renders/internal/run_scene.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace faultbench::renders::internal {

namespace {

constexpr double kPathSpacingS = 0.05;  // s between the trajectory points drawn
constexpr double kStaleScanS = 0.5;     // s: an older scan is not the robot's current view
constexpr std::size_t kRayStride = 16;  // beams between the rays drawn
constexpr double kRayStartM = 0.35;     // m from the sensor: outside the chassis

Eigen::Isometry3d planar_pose(double x, double y, double z, double yaw) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(x, y, z);
  X.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return X;
}

Solid box(const Eigen::Isometry3d& X_WS, const Eigen::Vector3d& size, Colour colour) {
  return {Solid::Kind::kBox, X_WS, size, colour};
}

Solid placed_box(const Eigen::Isometry3d& X_WF, const PlacedBox& b, Colour colour) {
  return box(X_WF * planar_pose(b.x, b.y, b.z, b.yaw), {b.size_x, b.size_y, b.size_z}, colour);
}

void add_arena(const ArenaLayout& a, Scene& scene) {
  const double t = a.wall_thickness, h = a.wall_height;
  const double outer_x = a.size_x + 2 * t, outer_y = a.size_y + 2 * t;
  scene.solids.push_back(
      box(planar_pose(0, 0, -0.005, 0), {outer_x, outer_y, 0.01}, palette::kFloor));
  for (const double side : {-1.0, 1.0}) {
    scene.solids.push_back(
        box(planar_pose(0, side * (a.size_y + t) / 2, h / 2, 0), {outer_x, t, h}, palette::kWall));
    scene.solids.push_back(
        box(planar_pose(side * (a.size_x + t) / 2, 0, h / 2, 0), {t, a.size_y, h}, palette::kWall));
  }
  for (const PlacedBox& b : a.boxes) {
    scene.solids.push_back(placed_box(Eigen::Isometry3d::Identity(), b, palette::kCrate));
  }
}

void add_route(const std::vector<RouteWaypoint>& waypoints, Scene& scene) {
  Lines route{Lines::Kind::kLoop, {}, palette::kRoute, 2.0f};
  for (const RouteWaypoint& w : waypoints) {
    route.points.emplace_back(w.x, w.y, 0.003);
    scene.solids.push_back({Solid::Kind::kCylinder,
                            planar_pose(w.x, w.y, 0.002, 0),
                            {0.14, 0.14, 0.004},
                            palette::kWaypoint});
  }
  if (route.points.size() >= 2) scene.lines.push_back(std::move(route));
}

Colour link_colour(const robots::RobotModel& robot, const std::string& link) {
  if (link == robot.root_link()) return palette::kChassis;
  for (const robots::Joint& j : robot.joints()) {
    if (j.child_link == link && j.type == robots::Joint::Type::kContinuous) return palette::kWheel;
  }
  return palette::kSensor;
}

// How a fault changes a link's look at time t: its colour, and a tyre's radius.
struct FaultyLink {
  std::string link;
  double radius_scale = 1.0;
};

std::vector<FaultyLink> faulty_links(const RunRecord& run, const robots::RobotModel& robot,
                                     double t) {
  std::vector<FaultyLink> out;
  for (const RecordedFault& f : run.faults) {
    if (!f.onset_s || t < *f.onset_s || (f.end_s && t > *f.end_s)) continue;
    if (f.tyre) {
      for (const robots::Joint& j : robot.joints()) {
        if (j.name != f.tyre->joint) continue;
        const double progress = f.tyre->deflation_time_s > 0
                                    ? std::min(1.0, (t - *f.onset_s) / f.tyre->deflation_time_s)
                                    : 1.0;
        out.push_back({j.child_link, 1.0 - f.tyre->radius_loss * progress});
      }
    } else if (f.type == "lidar_loss" && !run.scans.empty()) {
      out.push_back({run.scans.front().frame_id, 1.0});
    }
  }
  return out;
}

void add_robot(const robots::RobotModel& robot, const std::vector<PlacedBox>& payloads,
               const std::vector<FaultyLink>& faulty, const Eigen::Isometry3d& X_WB, Scene& scene) {
  for (const robots::Link& link : robot.links()) {
    const Eigen::Isometry3d X_WL = X_WB * robot.X_RootL(link.name);
    Colour colour = link_colour(robot, link.name);
    double radius_scale = 1.0;
    for (const FaultyLink& f : faulty) {
      if (f.link != link.name) continue;
      colour = palette::kFaultyPart;
      radius_scale = f.radius_scale;
    }
    // The visual geometry, or the collision geometry of a link that has none.
    for (const robots::PlacedGeometry& g : link.visuals.empty() ? link.collisions : link.visuals) {
      const Eigen::Isometry3d X_WS = X_WL * g.X_LS;
      switch (g.geometry.kind) {
        case robots::Geometry::Kind::kBox:
          scene.solids.push_back(box(X_WS, g.geometry.box_size, colour));
          break;
        case robots::Geometry::Kind::kCylinder: {
          const double d = 2 * g.geometry.radius * radius_scale;
          scene.solids.push_back({Solid::Kind::kCylinder, X_WS, {d, d, g.geometry.length}, colour});
          break;
        }
        case robots::Geometry::Kind::kSphere: {  // drawn as the cylinder that holds it
          const double d = 2 * g.geometry.radius;
          scene.solids.push_back({Solid::Kind::kCylinder, X_WS, {d, d, d}, colour});
          break;
        }
        case robots::Geometry::Kind::kMesh:  // meshes are not loaded; the URDF's are primitives
          break;
      }
    }
  }
  for (const PlacedBox& p : payloads) {
    if (!robot.has_link(p.link)) continue;
    scene.solids.push_back(placed_box(X_WB * robot.X_RootL(p.link), p, palette::kPayload));
  }
}

void add_scan_rays(const RunRecord& run, const robots::RobotModel& robot, double t, Scene& scene) {
  const TimedScan* scan = scan_at(run.scans, t);
  if (scan == nullptr || scan->time_s > t || t - scan->time_s > kStaleScanS) return;
  if (!robot.has_link(scan->frame_id)) return;
  const TimedPose* pose = pose_at(run.truth, scan->time_s);
  if (pose == nullptr) return;
  const Eigen::Isometry3d X_WS = pose->X_WB * robot.X_RootL(scan->frame_id);
  // Every hit as a dot, and one beam in kRayStride as a ray from just outside the chassis, so
  // that the robot stays visible beneath them.
  Lines hits{Lines::Kind::kPoints, {}, palette::kLidarRay, 3.0f};
  Lines rays{Lines::Kind::kSegments, {}, palette::kLidarRay, 1.0f};
  for (std::size_t i = 0; i < scan->ranges.size(); ++i) {
    const double r = scan->ranges[i];
    if (!std::isfinite(r) || r < scan->range_min || r > scan->range_max) continue;
    const double a = scan->angle_min + static_cast<double>(i) * scan->angle_increment;
    const Eigen::Vector3d direction(std::cos(a), std::sin(a), 0);
    hits.points.push_back(X_WS * (r * direction));
    if (i % kRayStride == 0 && r > kRayStartM) {
      rays.points.push_back(X_WS * (kRayStartM * direction));
      rays.points.push_back(X_WS * (r * direction));
    }
  }
  if (!hits.points.empty()) scene.lines.push_back(std::move(hits));
  if (!rays.points.empty()) scene.lines.push_back(std::move(rays));
}

void add_path(const std::vector<TimedPose>& poses, double t, double z, Colour colour,
              float width_px, Scene& scene) {
  Lines path{Lines::Kind::kStrip, {}, colour, width_px};
  double last = -1e9;
  for (const TimedPose& p : poses) {
    if (p.time_s > t) break;
    if (p.time_s - last < kPathSpacingS) continue;
    const Eigen::Vector3d x = p.X_WB.translation();
    if (!x.allFinite()) continue;  // an estimate lost to a fault
    path.points.emplace_back(x.x(), x.y(), z);
    last = p.time_s;
  }
  if (path.points.size() >= 2) scene.lines.push_back(std::move(path));
}

}  // namespace

Scene run_scene_at(const RunRecord& run, const robots::RobotModel& robot, double t) {
  Scene scene;
  scene.background = palette::kBackground;
  add_arena(run.arena, scene);
  add_route(run.waypoints, scene);
  for (const RecordedFault& f : run.faults) {
    if (f.obstacle && f.injected_s && *f.injected_s <= t) {
      scene.solids.push_back(
          placed_box(Eigen::Isometry3d::Identity(), *f.obstacle, palette::kObstacle));
    }
  }
  // The ground truth wider and below the estimate, so both show where they agree.
  add_path(run.truth, t, 0.006, palette::kTruthPath, 5.0f, scene);
  add_path(run.estimate, t, 0.009, palette::kEstimatePath, 2.0f, scene);
  if (const TimedPose* pose = pose_at(run.truth, t)) {
    add_robot(robot, run.payloads, faulty_links(run, robot, t), pose->X_WB, scene);
    add_scan_rays(run, robot, t, scene);
  }
  return scene;
}

PlanBounds plan_bounds(const RunRecord& run) {
  constexpr double kMargin = 0.15;  // m
  const double hx = run.arena.size_x / 2 + run.arena.wall_thickness + kMargin;
  const double hy = run.arena.size_y / 2 + run.arena.wall_thickness + kMargin;
  return {-hx, hx, -hy, hy};
}

}  // namespace faultbench::renders::internal
