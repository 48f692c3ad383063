#include "sim/nav/goal_manager.h"
#include "tests/sim/nav/square_route.h"

#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <set>
#include <string>
#include <vector>

namespace faultbench::sim::nav {
namespace {

TEST(GoalManager, FirstUpdateSendsTheSecondWaypoint) {
  GoalManager manager(kSquare, GoalManagerConfig{});
  EXPECT_EQ(manager.status(), GoalStatus::kPending);
  EXPECT_EQ(manager.goal_sequence(), 0u);
  manager.update(0.0, kSquare[0]);
  EXPECT_EQ(manager.status(), GoalStatus::kActive);
  EXPECT_EQ(manager.goal_index(), 1);
  EXPECT_EQ(manager.goal_pose().x, 1.6);
  EXPECT_EQ(manager.goal_sequence(), 1u);
  EXPECT_EQ(manager.goal_id(), "/move_base-1-0.000000000");
}

TEST(GoalManager, ALapVisitingEveryWaypointSucceedsInOrderAndClosesOneLap) {
  GoalManager manager(kSquare, GoalManagerConfig{});
  manager.update(0.0, kSquare[0]);
  int step = 0;
  // Straight legs WP1 -> WP2 -> WP3 -> WP4 -> WP1 in 0.05 m steps, one every 0.1 s.
  for (std::size_t leg = 0; leg < 4; ++leg) {
    const Pose2& from = kSquare[leg];
    const Pose2& to = kSquare[(leg + 1) % 4];
    for (int k = 1; k <= 32; ++k) {
      const double t = k / 32.0;
      ++step;
      manager.update(step / 10.0,
                     {from.x + t * (to.x - from.x), from.y + t * (to.y - from.y), to.yaw});
    }
  }
  const std::vector<GoalEvent>& events = manager.events();
  ASSERT_EQ(events.size(), 4u);
  const int expected_waypoints[4] = {1, 2, 3, 0};
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(events[i].status, GoalStatus::kSucceeded);
    EXPECT_EQ(events[i].waypoint_index, expected_waypoints[i]);
  }
  EXPECT_LT(events[0].stamp, events[1].stamp);
  EXPECT_EQ(manager.laps_completed(), 1);
  EXPECT_EQ(manager.result_sequence(), 4u);
  // Continuous driving: each arrival sent the next goal at once, so WP2 is out again.
  EXPECT_EQ(manager.goal_sequence(), 5u);
  EXPECT_EQ(manager.goal_index(), 1);
  EXPECT_EQ(manager.status(), GoalStatus::kActive);
}

TEST(GoalManager, StalledRobotAbortsAfterTheTimeoutAndTheGoalIsResentAfterTheDelay) {
  const GoalManagerConfig config;  // 8 s patience, 2 s retry delay
  GoalManager manager(kSquare, config);
  manager.update(0.0, kSquare[0]);
  const std::string first_id = manager.goal_id();
  for (int k = 1; k < 80; ++k) manager.update(k / 10.0, kSquare[0]);
  EXPECT_EQ(manager.status(), GoalStatus::kActive);
  manager.update(8.0, kSquare[0]);
  EXPECT_EQ(manager.status(), GoalStatus::kAborted);
  ASSERT_EQ(manager.events().size(), 1u);
  EXPECT_EQ(manager.events()[0].status, GoalStatus::kAborted);
  EXPECT_EQ(manager.events()[0].stamp, 8.0);
  EXPECT_EQ(manager.events()[0].waypoint_index, 1);
  EXPECT_EQ(manager.events()[0].goal_id, first_id);

  for (int k = 81; k < 100; ++k) manager.update(k / 10.0, kSquare[0]);
  EXPECT_EQ(manager.status(), GoalStatus::kAborted);
  EXPECT_EQ(manager.goal_sequence(), 1u);
  manager.update(10.0, kSquare[0]);
  EXPECT_EQ(manager.status(), GoalStatus::kActive);
  EXPECT_EQ(manager.goal_sequence(), 2u);
  EXPECT_EQ(manager.goal_index(), 1);
  EXPECT_EQ(manager.goal_id(), "/move_base-2-10.000000000");
  EXPECT_NE(manager.goal_id(), first_id);
}

TEST(GoalManager, ProgressOfAtLeastTheProgressDistanceRestartsThePatience) {
  GoalManager manager(kSquare, GoalManagerConfig{});
  // 0.11 m closer to WP2 every 7 s, five times, then standing still from t = 35 s.
  for (int k = 0; k <= 450; ++k) {
    const double stamp = k / 10.0;
    const double x = 0.11 * std::min(5.0, std::floor(stamp / 7.0));
    manager.update(stamp, {x, 0.0, 0.0});
  }
  ASSERT_EQ(manager.events().size(), 1u);
  EXPECT_EQ(manager.events()[0].status, GoalStatus::kAborted);
  EXPECT_EQ(manager.events()[0].stamp, 43.0);
}

TEST(GoalManager, UnknownPoseCountsAsNoProgress) {
  GoalManager manager(kSquare, GoalManagerConfig{});
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (int k = 0; k <= 80; ++k) manager.update(k / 10.0, {nan, nan, nan});
  EXPECT_EQ(manager.status(), GoalStatus::kAborted);
}

// Goal ids over a scripted run with arrivals, an abort and a retry.
std::vector<std::string> ids_of_scripted_run() {
  GoalManager manager(kSquare, GoalManagerConfig{});
  std::vector<std::string> ids;
  std::uint64_t seen = 0;
  for (int k = 0; k <= 400; ++k) {
    const double stamp = k / 10.0;
    // Waits at WP1 for 12 s (abort at 8 s, retry at 10 s), then jumps along the route.
    const Pose2 X_MB = stamp < 12.0 ? kSquare[0] : kSquare[static_cast<std::size_t>(k / 20) % 4];
    manager.update(stamp, X_MB);
    if (manager.goal_sequence() != seen) {
      seen = manager.goal_sequence();
      ids.push_back(manager.goal_id());
    }
  }
  return ids;
}

TEST(GoalManager, GoalIdsAreUniqueAndDeterministic) {
  const std::vector<std::string> first = ids_of_scripted_run();
  const std::vector<std::string> second = ids_of_scripted_run();
  ASSERT_GE(first.size(), 5u);
  EXPECT_EQ(first, second);
  EXPECT_EQ(std::set<std::string>(first.begin(), first.end()).size(), first.size());
}

TEST(GoalManager, StatusCodesHaveTheirRosValuesAndNames) {
  EXPECT_EQ(static_cast<int>(GoalStatus::kPending), 0);
  EXPECT_EQ(static_cast<int>(GoalStatus::kSucceeded), 3);
  EXPECT_EQ(static_cast<int>(GoalStatus::kAborted), 4);
  EXPECT_EQ(static_cast<int>(GoalStatus::kLost), 9);
  EXPECT_STREQ(goal_status_name(GoalStatus::kAborted), "ABORTED");
  EXPECT_STREQ(goal_status_name(GoalStatus::kRecalled), "RECALLED");
}

}  // namespace
}  // namespace faultbench::sim::nav
