// An unseen obstacle is never dropped onto the robot, and a run whose obstacle the robot never
// meets says so: both would otherwise label rows faulty with no fault acting as planned.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "scenarios/runner.h"
#include "scenarios/scenario_loader.h"

namespace faultbench::scenarios {

namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

// The shipped obstacle scenario with the obstacle at (x, y), due at `onset_s`.
RunSummary run_obstacle(double x, double y, double onset_s, double duration_s,
                        std::vector<sim::TruthState>* truth = nullptr) {
  ScenarioSpec spec =
      load_scenario(std::string(FAULTBENCH_SOURCE_DIR) + "/scenarios/unseenObstacle_jackal.yaml");
  spec.mission.duration = duration_s;
  sim::FaultSpec& f = spec.world.faults.at(0);
  f.onset = {onset_s, std::nullopt, std::nullopt};
  f.unseen_obstacle.x = x;
  f.unseen_obstacle.y = y;
  RunOptions options;
  if (truth) options.truth_observer = [truth](const sim::TruthState& t) { truth->push_back(t); };
  return run_scenario(spec, options);
}

}  // namespace

TEST(ObstacleDrop, AnObstacleDueWhereTheRobotStandsLandsOnceItHasLeft) {
  // The robot starts at WP1 (-0.8, -0.8); the obstacle is due there 0.2 s in.
  std::vector<sim::TruthState> truth;
  const RunSummary s = run_obstacle(-0.8, -0.8, 0.2, 6.0, &truth);
  ASSERT_EQ(s.notes.size(), 2u);
  EXPECT_THAT(s.notes[0], HasSubstr("unseen_obstacle: due at 0.200 s, dropped "));
  EXPECT_THAT(s.notes[0], HasSubstr(" s later, once the robot had left its place"));
  EXPECT_THAT(s.notes[1], HasSubstr("it never touched the robot"));
  // Dropped onto the robot it tipped the chassis; held back, the robot drives on level.
  double max_tilt = 0.0;
  for (const sim::TruthState& t : truth) {
    max_tilt = std::max(max_tilt, std::acos(std::clamp(t.X_WB.linear()(2, 2), -1.0, 1.0)));
  }
  EXPECT_LT(max_tilt, 0.1) << "rad";
}

TEST(ObstacleDrop, AnObstacleTheRobotNeverMeetsIsNamedInTheSummary) {
  // In the middle of the square, inside the route: the robot drives round it.
  const RunSummary s = run_obstacle(0.0, 0.0, 1.0, 8.0);
  EXPECT_THAT(s.notes, ElementsAre("unseen_obstacle: dropped after 1.000 s, it never touched the "
                                   "robot: no fault acted in this run"));
  ASSERT_EQ(s.faults.size(), 1u);
  EXPECT_FALSE(s.faults[0].onset.has_value());
}

TEST(ObstacleDrop, TheShippedObstacleScenarioHasNothingToSay) {
  EXPECT_TRUE(run_obstacle(0.0, -0.8, 0.2, 6.0).notes.empty());
}

}  // namespace faultbench::scenarios
