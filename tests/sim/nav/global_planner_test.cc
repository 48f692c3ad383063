#include "sim/nav/global_planner.h"

#include <gtest/gtest.h>
#include <cmath>
#include <cstring>
#include <limits>

namespace faultbench::sim::nav {
namespace {

KnownMap open_map() {
  KnownMap map;
  map.min_x = -2.0;
  map.max_x = 2.0;
  map.min_y = -2.0;
  map.max_y = 2.0;
  return map;
}

// A wall across x = 2 from y = -2 to 2, with a 1 m gap for y in [0.5, 1.5]; the bounds leave no
// way around it.
KnownMap wall_with_gap() {
  KnownMap map;
  map.min_x = -1.0;
  map.max_x = 5.0;
  map.min_y = -2.0;
  map.max_y = 2.0;
  map.boxes.push_back({"wall_low", 2.0, -0.75, 0.1, 1.25, 0.0});
  map.boxes.push_back({"wall_high", 2.0, 1.75, 0.1, 0.25, 0.0});
  return map;
}

// The smallest clearance (m) along the path, sampled every millimetre, independently of the
// planner's own check.
double min_clearance_along(const KnownMap& map, const PlannedPath& path) {
  double lowest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < path.poses.size(); ++i) {
    const Pose2& a = path.poses[i];
    const Pose2& b = path.poses[i + 1];
    const int n = static_cast<int>(std::ceil(std::hypot(b.x - a.x, b.y - a.y) / 0.001)) + 1;
    for (int k = 0; k <= n; ++k) {
      const double t = static_cast<double>(k) / n;
      lowest = std::min(lowest,
                        map.distance_to_nearest_box(a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)));
    }
  }
  return lowest;
}

TEST(GlobalPlanner, OpenMapGivesTheStraightTwoVertexPath) {
  const GlobalPlanner planner(open_map(), PlannerConfig{});
  const Pose2 start{-1.0, -0.5, 2.0};
  const Pose2 goal{1.0, 1.0, -0.3};
  const PlannedPath path = planner.plan(start, goal, 1);
  ASSERT_TRUE(path.found);
  EXPECT_EQ(path.status, PlanStatus::kStraightLine);
  ASSERT_EQ(path.poses.size(), 2u);
  EXPECT_EQ(path.poses[0].x, start.x);
  EXPECT_EQ(path.poses[0].y, start.y);
  EXPECT_DOUBLE_EQ(path.poses[0].yaw, std::atan2(1.5, 2.0));
  EXPECT_EQ(path.poses[1].x, goal.x);
  EXPECT_EQ(path.poses[1].y, goal.y);
  EXPECT_DOUBLE_EQ(path.poses[1].yaw, goal.yaw);
  EXPECT_DOUBLE_EQ(path.length, 2.5);
}

TEST(GlobalPlanner, PlansThroughTheGapClearOfTheInflatedWall) {
  const KnownMap map = wall_with_gap();
  const PlannerConfig config;
  const GlobalPlanner planner(map, config);
  const Pose2 start{0.0, 0.0, 0.0};
  const Pose2 goal{4.0, 0.0, 0.0};
  const PlannedPath path = planner.plan(start, goal, 42);
  ASSERT_TRUE(path.found);
  EXPECT_EQ(path.status, PlanStatus::kSampled);
  ASSERT_GE(path.poses.size(), 3u);
  EXPECT_EQ(path.poses.front().x, start.x);
  EXPECT_EQ(path.poses.front().y, start.y);
  EXPECT_EQ(path.poses.back().x, goal.x);
  EXPECT_EQ(path.poses.back().y, goal.y);

  double length = 0.0;
  for (std::size_t i = 0; i < path.poses.size(); ++i) {
    const Pose2& p = path.poses[i];
    EXPECT_GE(p.x, map.min_x);
    EXPECT_LE(p.x, map.max_x);
    EXPECT_GE(p.y, map.min_y);
    EXPECT_LE(p.y, map.max_y);
    if (i + 1 < path.poses.size()) {
      const Pose2& q = path.poses[i + 1];
      EXPECT_DOUBLE_EQ(p.yaw, std::atan2(q.y - p.y, q.x - p.x));
      length += std::hypot(q.x - p.x, q.y - p.y);
    }
  }
  EXPECT_GE(min_clearance_along(map, path), config.inflation_radius - 1e-12);
  EXPECT_NEAR(path.length, length, 1e-12);
  EXPECT_GE(path.length, std::hypot(goal.x - start.x, goal.y - start.y));
}

TEST(GlobalPlanner, SameSeedGivesBitwiseIdenticalPaths) {
  const KnownMap map = wall_with_gap();
  const GlobalPlanner planner(map, PlannerConfig{});
  const GlobalPlanner other_planner(map, PlannerConfig{});
  const Pose2 start{0.0, -1.0, 0.0};
  const Pose2 goal{4.0, -1.0, 0.0};
  const PlannedPath first = planner.plan(start, goal, 7);
  // Plans in between advance OMPL's process-wide seed sequence; the result must not notice.
  planner.plan(start, goal, 8);
  const PlannedPath second = other_planner.plan(start, goal, 7);
  ASSERT_TRUE(first.found);
  ASSERT_EQ(first.poses.size(), second.poses.size());
  EXPECT_EQ(
      std::memcmp(first.poses.data(), second.poses.data(), first.poses.size() * sizeof(Pose2)), 0);
  EXPECT_EQ(std::memcmp(&first.length, &second.length, sizeof(double)), 0);
}

TEST(GlobalPlanner, GoalInsideABoxIsNotFound) {
  const GlobalPlanner planner(wall_with_gap(), PlannerConfig{});
  const PlannedPath path = planner.plan({0.0, 0.0, 0.0}, {2.0, -1.0, 0.0}, 3);
  EXPECT_FALSE(path.found);
  EXPECT_EQ(path.status, PlanStatus::kGoalInCollision);
  EXPECT_TRUE(path.poses.empty());
}

TEST(GlobalPlanner, StartWithinTheInflationIsNotFound) {
  const GlobalPlanner planner(wall_with_gap(), PlannerConfig{});
  // 0.2 m from the wall's face: outside the box but inside the 0.35 m inflation.
  const PlannedPath path = planner.plan({1.7, -1.0, 0.0}, {4.0, 0.0, 0.0}, 3);
  EXPECT_FALSE(path.found);
  EXPECT_EQ(path.status, PlanStatus::kStartInCollision);
}

TEST(GlobalPlanner, ClosedWallGivesUpAfterTheIterationBudget) {
  KnownMap map = wall_with_gap();
  map.boxes.push_back({"plug", 2.0, 1.0, 0.1, 0.5, 0.0});
  PlannerConfig config;
  config.max_iterations = 300;
  const GlobalPlanner planner(map, config);
  const PlannedPath path = planner.plan({0.0, 0.0, 0.0}, {4.0, 0.0, 0.0}, 5);
  EXPECT_FALSE(path.found);
  EXPECT_EQ(path.status, PlanStatus::kNoPathFound);
}

TEST(GlobalPlanner, SegmentAlongAWallNeedsHalfAResolutionStepOfSlack) {
  KnownMap map = open_map();
  map.boxes.push_back({"crate", 0.0, 0.0, 0.5, 0.1, 0.0});
  const PlannerConfig config;
  const GlobalPlanner planner(map, config);
  // Parallel to the crate's top face (y = 0.1), so the clearance is y - 0.1 along the segment.
  const double certified = 0.1 + config.inflation_radius + 0.5 * config.validity_resolution;
  EXPECT_TRUE(planner.segment_is_free(-1.0, certified + 1e-9, 1.0, certified + 1e-9));
  EXPECT_TRUE(planner.segment_is_free(1.0, certified + 1e-9, -1.0, certified + 1e-9));
  const double too_close = 0.1 + config.inflation_radius - 1e-3;
  EXPECT_FALSE(planner.segment_is_free(-1.0, too_close, 1.0, too_close));
}

}  // namespace
}  // namespace faultbench::sim::nav
