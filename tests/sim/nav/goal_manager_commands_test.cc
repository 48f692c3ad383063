// The goal manager under a supervisor's commands: cancel, re-send, and a goal off the route.
#include <gtest/gtest.h>
#include <numbers>
#include <vector>

#include "sim/nav/goal_manager.h"
#include "tests/sim/nav/square_route.h"

namespace faultbench::sim::nav {
namespace {

TEST(GoalManagerCommands, CancelPreemptsTheActiveGoalAndNothingIsRetried) {
  GoalManager manager(kSquare, GoalManagerConfig{});
  manager.update(0.0, kSquare[0]);
  const std::string id = manager.goal_id();
  manager.cancel(1.0);
  EXPECT_EQ(manager.status(), GoalStatus::kPreempted);
  ASSERT_EQ(manager.events().size(), 1u);
  EXPECT_EQ(manager.events()[0].status, GoalStatus::kPreempted);
  EXPECT_EQ(manager.events()[0].goal_id, id);
  EXPECT_EQ(manager.events()[0].stamp, 1.0);
  // Standing still far past the patience: a cancelled goal neither aborts nor is re-sent.
  for (int k = 11; k < 300; ++k) manager.update(k / 10.0, kSquare[0]);
  EXPECT_EQ(manager.events().size(), 1u);
  EXPECT_EQ(manager.goal_sequence(), 1u);
  EXPECT_TRUE(manager.cancelled());
}

TEST(GoalManagerCommands, SendRouteGoalResumesTheSameWaypointWithANewId) {
  GoalManager manager(kSquare, GoalManagerConfig{});
  manager.update(0.0, kSquare[0]);
  manager.cancel(1.0);
  manager.send_route_goal(5.0, kSquare[0]);
  EXPECT_EQ(manager.status(), GoalStatus::kActive);
  EXPECT_EQ(manager.goal_index(), 1);
  EXPECT_EQ(manager.goal_sequence(), 2u);
  EXPECT_EQ(manager.goal_id(), "/move_base-2-5.000000000");
  EXPECT_FALSE(manager.cancelled());
  // The patience starts again at the re-send: no abort before 5 + 8 s.
  for (int k = 51; k < 130; ++k) manager.update(k / 10.0, kSquare[0]);
  EXPECT_EQ(manager.status(), GoalStatus::kActive);
  manager.update(13.0, kSquare[0]);
  EXPECT_EQ(manager.status(), GoalStatus::kAborted);
}

TEST(GoalManagerCommands, ResendPreemptsAndReissuesTheCurrentGoal) {
  GoalManager manager(kSquare, GoalManagerConfig{});
  manager.update(0.0, kSquare[0]);
  manager.update(0.5, {0.4, 0.0, 0.0});
  manager.resend(1.0, {0.5, 0.0, 0.0});
  ASSERT_EQ(manager.events().size(), 1u);
  EXPECT_EQ(manager.events()[0].status, GoalStatus::kPreempted);
  EXPECT_EQ(manager.status(), GoalStatus::kActive);
  EXPECT_EQ(manager.goal_index(), 1);
  EXPECT_EQ(manager.goal_sequence(), 2u);
  EXPECT_EQ(manager.goal_pose().x, 1.6);
}

TEST(GoalManagerCommands, OffRouteGoalSucceedsOnceAndTheRobotStaysThere) {
  GoalManager manager(kSquare, GoalManagerConfig{});
  manager.update(0.0, kSquare[0]);
  manager.update(1.0, {0.8, 0.0, 0.0});
  const Pose2 emergency{0.0, 0.8, 0.0};
  manager.send_off_route_goal(2.0, {0.9, 0.0, 0.0}, emergency);
  EXPECT_TRUE(manager.off_route());
  EXPECT_EQ(manager.goal_pose().x, 0.0);
  EXPECT_EQ(manager.goal_pose().y, 0.8);
  ASSERT_EQ(manager.events().size(), 1u);
  EXPECT_EQ(manager.events()[0].status, GoalStatus::kPreempted);
  EXPECT_EQ(manager.events()[0].waypoint_index, 1);
  manager.update(3.0, {0.4, 0.5, 0.0});
  manager.update(4.0, {0.05, 0.75, 0.0});
  ASSERT_EQ(manager.events().size(), 2u);
  EXPECT_EQ(manager.events()[1].status, GoalStatus::kSucceeded);
  EXPECT_EQ(manager.events()[1].waypoint_index, GoalManager::kOffRoute);
  EXPECT_EQ(manager.events()[1].stamp, 4.0);
  // No goal follows the emergency waypoint, and no lap was closed.
  const std::uint64_t sent = manager.goal_sequence();
  for (int k = 41; k < 300; ++k) manager.update(k / 10.0, {0.05, 0.75, 0.0});
  EXPECT_EQ(manager.goal_sequence(), sent);
  EXPECT_EQ(manager.status(), GoalStatus::kSucceeded);
  EXPECT_EQ(manager.laps_completed(), 0);
  // Back on the route: the waypoint it was heading for before the emergency.
  manager.send_route_goal(30.0, {0.05, 0.75, 0.0});
  EXPECT_FALSE(manager.off_route());
  EXPECT_EQ(manager.goal_index(), 1);
  EXPECT_EQ(manager.status(), GoalStatus::kActive);
}

TEST(GoalManagerCommands, AStalledOffRouteGoalAbortsAndIsRetriedLikeARouteGoal) {
  const GoalManagerConfig config;  // 8 s patience, 2 s retry delay
  GoalManager manager(kSquare, config);
  manager.update(0.0, kSquare[0]);
  manager.send_off_route_goal(1.0, kSquare[0], {0.0, 0.8, 0.0});
  for (int k = 11; k <= 90; ++k) manager.update(k / 10.0, kSquare[0]);
  ASSERT_EQ(manager.events().back().status, GoalStatus::kAborted);
  EXPECT_EQ(manager.events().back().waypoint_index, GoalManager::kOffRoute);
  for (int k = 91; k <= 110; ++k) manager.update(k / 10.0, kSquare[0]);
  EXPECT_EQ(manager.status(), GoalStatus::kActive);
  EXPECT_TRUE(manager.off_route());
  EXPECT_EQ(manager.goal_pose().y, 0.8);
}

}  // namespace
}  // namespace faultbench::sim::nav
