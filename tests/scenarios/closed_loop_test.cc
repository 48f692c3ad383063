// The loop closed: a scripted supervisor's actions reach the simulated robot, and their effect
// on the mission is measured on the ground truth and in the robot's own telemetry.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "base/sim_time.h"
#include "directory_files.h"
#include "robots/diagnoser_arrays.h"
#include "robots/telemetry_bag.h"
#include "robots/telemetry_csv_reader.h"
#include "robots/topics.h"
#include "scenarios/campaign_evaluation.h"
#include "scenarios/run_renders.h"
#include "scenarios/runner.h"
#include "scenarios/scenario_loader.h"
#include "scripted_supervisor.h"
#include "tests/robots/message_flatten.h"
#include "tests/scenarios/shipped_scenarios.h"
#include "tests/scratch.h"

namespace faultbench::scenarios {

namespace {

namespace fs = std::filesystem;
namespace topics = robots::topics;
using diagnosis::Action;

using test_files::kScenarioDir;
constexpr double kControllerPeriod = 1.0 / 20.0;  // s, the default controller_rate

// The baseline mission with an emergency waypoint of its own, near the arena's centre.
ScenarioSpec closed_loop_spec(double duration, const std::string& extra_mission_keys = "") {
  const std::string yaml = "name: closed_loop\nmission:\n  duration: " + std::to_string(duration) +
                           "\n  emergency_waypoint: {name: E1, x: 0.0, y: -0.3}\n" +
                           extra_mission_keys;
  return load_scenario_text(yaml, "closed_loop.yaml", kScenarioDir);
}

template <class M>
struct Stamped {
  double t = 0.0;  // s
  M msg;
};

struct TruthSample {
  double t = 0.0, x = 0.0, y = 0.0, speed = 0.0;  // s, m, m, m/s (planar, world frame)
};

struct ClosedLoopRun {
  RunSummary summary;
  std::vector<TruthSample> truth;  // 50 Hz
  std::vector<Stamped<robots::Drive>> cmd_drive;
  std::vector<Stamped<robots::GoalStatusArray>> status;
  std::vector<Stamped<robots::MoveBaseActionResult>> results;
  std::vector<Stamped<robots::PoseStamped>> current_goals;
  std::map<std::string, std::uint64_t> supervisor_saw;
};

// The arrays a run recorded on `diagnostics`: the robot's own, then the diagnoser's.
std::pair<std::vector<robots::TopicMessage>, std::vector<robots::TopicMessage>> diagnostics_of(
    const std::string& dir) {
  std::pair<std::vector<robots::TopicMessage>, std::vector<robots::TopicMessage>> out;
  robots::TelemetryCsvReader reader(dir, {topics::kDiagnostics});
  while (auto m = reader.next()) {
    (robots::is_diagnoser_array(*m) ? out.second : out.first).push_back(std::move(*m));
  }
  return out;
}

ClosedLoopRun run_closed(const ScenarioSpec& spec, std::vector<std::pair<double, Action>> script,
                         bool supervised = true, const std::string& output_dir = "") {
  ClosedLoopRun run;
  ScriptedSupervisor supervisor(std::move(script));
  RunOptions options;
  options.output_dir = output_dir;
  if (supervised) options.supervisor = &supervisor;
  options.observer = [&run](const robots::TopicMessage& m) {
    const double t = base::seconds(m.time_ns);
    if (m.topic == topics::kCmdDrive) {
      run.cmd_drive.push_back({t, std::get<robots::Drive>(m.message)});
    } else if (m.topic == topics::kMoveBaseStatus) {
      run.status.push_back({t, std::get<robots::GoalStatusArray>(m.message)});
    } else if (m.topic == topics::kMoveBaseResult) {
      run.results.push_back({t, std::get<robots::MoveBaseActionResult>(m.message)});
    } else if (m.topic == topics::kMoveBaseCurrentGoal) {
      run.current_goals.push_back({t, std::get<robots::PoseStamped>(m.message)});
    }
  };
  std::int64_t next_truth_ns = 0;
  options.truth_observer = [&run, &next_truth_ns](const sim::TruthState& s) {
    if (s.time_ns < next_truth_ns) return;
    next_truth_ns += 20'000'000;
    const Eigen::Vector3d p = s.X_WB.translation();
    run.truth.push_back(
        {base::seconds(s.time_ns), p.x(), p.y(), std::hypot(s.v_WB.x(), s.v_WB.y())});
  };
  run.summary = run_scenario(spec, options);
  run.supervisor_saw = supervisor.seen();
  return run;
}

// Mean ground-truth speed over [t0, t1) s.
double mean_speed(const ClosedLoopRun& run, double t0, double t1) {
  double sum = 0.0;
  int n = 0;
  for (const TruthSample& s : run.truth) {
    if (s.t >= t0 && s.t < t1) {
      sum += s.speed;
      ++n;
    }
  }
  return n ? sum / n : 0.0;
}

int count_results(const ClosedLoopRun& run, sim::nav::GoalStatus status) {
  return static_cast<int>(std::count_if(run.results.begin(), run.results.end(), [&](const auto& r) {
    return r.msg.status.status == static_cast<std::uint8_t>(status);
  }));
}

}  // namespace

TEST(ClosedLoop, ReturnToEmergencyWaypointDrivesThereAndStops) {
  const ClosedLoopRun run =
      run_closed(closed_loop_spec(40.0), {{10.0, Action::kReturnToEmergencyWaypoint}});
  ASSERT_EQ(run.summary.actions.size(), 1u);
  const ActionRecord& a = run.summary.actions[0];
  EXPECT_EQ(a.action, "return_to_emergency_waypoint");
  EXPECT_EQ(a.command, "go_to");
  EXPECT_EQ(a.effect, "goal_sent");
  ASSERT_TRUE(a.applied);
  // Carried out at the next controller tick.
  EXPECT_GT(*a.applied, a.issued);
  EXPECT_LE(*a.applied - a.issued, kControllerPeriod + 1e-9);
  // About 1.2 m from the top edge: well within 10 s, and at rest 2 s after arriving.
  ASSERT_TRUE(a.reached_at);
  EXPECT_LT(*a.reached_at - *a.applied, 10.0);
  ASSERT_TRUE(a.stopped_at);
  EXPECT_LT(*a.stopped_at - *a.reached_at, 2.0);
  ASSERT_TRUE(a.distance_to_target);
  EXPECT_LT(*a.distance_to_target, 0.25);

  // Ground truth: at the waypoint, and it stays put to the end.
  const TruthSample& last = run.truth.back();
  EXPECT_LT(std::hypot(last.x - 0.0, last.y + 0.3), 0.25);
  for (const TruthSample& s : run.truth) {
    if (s.t > *a.reached_at + 2.0) {
      ASSERT_LT(s.speed, kRestSpeed) << s.t;
    }
  }

  // move_base: the route's goal PREEMPTED, a new goal at the waypoint, which SUCCEEDED.
  ASSERT_EQ(count_results(run, sim::nav::GoalStatus::kPreempted), 1);
  const auto preempted = std::find_if(run.results.begin(), run.results.end(), [](const auto& r) {
    return r.msg.status.status == static_cast<std::uint8_t>(sim::nav::GoalStatus::kPreempted);
  });
  EXPECT_DOUBLE_EQ(preempted->t, *a.applied);
  const auto goal = std::find_if(run.current_goals.begin(), run.current_goals.end(),
                                 [&](const auto& g) { return g.t >= *a.applied; });
  ASSERT_NE(goal, run.current_goals.end());
  EXPECT_DOUBLE_EQ(goal->t, *a.applied);
  EXPECT_EQ(goal->msg.pose.position.x, 0.0);
  EXPECT_EQ(goal->msg.pose.position.y, -0.3);
  const auto& final_status = run.status.back().msg.status_list.at(0);
  EXPECT_EQ(final_status.text, "SUCCEEDED");
  EXPECT_NE(final_status.goal_id.id, preempted->msg.status.goal_id.id);
  EXPECT_EQ(run.results.back().msg.status.goal_id.id, final_status.goal_id.id);
  // The emergency goal is no route arrival.
  for (const WaypointArrival& w : run.summary.arrivals) EXPECT_LT(w.time, *a.applied);
}

TEST(ClosedLoop, StopHoldsZeroDriveAndTheRobotComesToRestAndStays) {
  const ClosedLoopRun run = run_closed(closed_loop_spec(30.0), {{10.0, Action::kStop}});
  ASSERT_EQ(run.summary.actions.size(), 1u);
  const ActionRecord& a = run.summary.actions[0];
  EXPECT_EQ(a.effect, "held");
  ASSERT_TRUE(a.applied);
  EXPECT_LE(*a.applied - a.issued, kControllerPeriod + 1e-9);
  int zero_drives = 0;
  for (const auto& d : run.cmd_drive) {
    if (d.t < *a.applied) continue;
    ASSERT_EQ(d.msg.drivers[0], 0.0F) << d.t;
    ASSERT_EQ(d.msg.drivers[1], 0.0F) << d.t;
    ++zero_drives;
  }
  EXPECT_GE(zero_drives, 50 * 19);  // 50 Hz over the 20 s left
  // At rest within 1 s of the command, and at rest to the end.
  ASSERT_TRUE(a.stopped_at);
  EXPECT_LT(*a.stopped_at - *a.applied, 1.0);
  for (const TruthSample& s : run.truth) {
    if (s.t > *a.applied + 1.0) {
      ASSERT_LT(s.speed, kRestSpeed) << s.t;
    }
  }
  EXPECT_LT(a.distance_after, 0.3);  // braking from at most 0.5 m/s
  // move_base shows the goal preempted, not aborted, until the end.
  EXPECT_EQ(run.status.back().msg.status_list.at(0).text, "PREEMPTED");
  EXPECT_EQ(count_results(run, sim::nav::GoalStatus::kPreempted), 1);
  EXPECT_EQ(count_results(run, sim::nav::GoalStatus::kAborted), 0);
  EXPECT_EQ(run.summary.goals_aborted, 0);
}

TEST(ClosedLoop, ContinueAfterStopResumesTheRoute) {
  const ClosedLoopRun run =
      run_closed(closed_loop_spec(40.0), {{10.0, Action::kStop}, {15.0, Action::kContinue}});
  ASSERT_EQ(run.summary.actions.size(), 2u);
  const ActionRecord& stop = run.summary.actions[0];
  const ActionRecord& resume = run.summary.actions[1];
  EXPECT_EQ(stop.effect, "held");
  EXPECT_EQ(resume.effect, "resumed_route");
  ASSERT_TRUE(resume.applied);
  // Stopped during the hold, moving again after it.
  EXPECT_LT(mean_speed(run, *stop.applied + 1.0, *resume.applied), kRestSpeed);
  EXPECT_GT(mean_speed(run, *resume.applied + 2.0, 40.0), 0.2);
  EXPECT_GT(resume.distance_after, 3.0);
  EXPECT_FALSE(resume.stopped_at);
  // The route goes on where it left off: arrivals after the resume, none aborted.
  int arrivals_after = 0;
  for (const WaypointArrival& w : run.summary.arrivals) arrivals_after += w.time > *resume.applied;
  EXPECT_GE(arrivals_after, 3);
  EXPECT_EQ(run.summary.goals_aborted, 0);
  EXPECT_EQ(run.status.back().msg.status_list.at(0).text, "ACTIVE");
  // Stop and continue each leave their mark on move_base: one goal preempted, one re-sent.
  EXPECT_EQ(count_results(run, sim::nav::GoalStatus::kPreempted), 1);
  const auto resent = std::find_if(run.current_goals.begin(), run.current_goals.end(),
                                   [&](const auto& g) { return g.t >= *resume.applied; });
  ASSERT_NE(resent, run.current_goals.end());
  EXPECT_DOUBLE_EQ(resent->t, *resume.applied);
}

TEST(ClosedLoop, SlowDownScalesTheMeanSpeedByTheConfiguredFactor) {
  const ClosedLoopRun nominal = run_closed(closed_loop_spec(45.0), {}, false);
  for (double scale : {0.5, 0.7}) {
    const ScenarioSpec spec =
        closed_loop_spec(45.0, "  slow_down_scale: " + std::to_string(scale) + "\n");
    const ClosedLoopRun slowed = run_closed(spec, {{1.0, Action::kSlowDown}});
    ASSERT_EQ(slowed.summary.actions.size(), 1u);
    EXPECT_EQ(slowed.summary.actions[0].effect, "speed_scaled");
    const double ratio = mean_speed(slowed, 5.0, 45.0) / mean_speed(nominal, 5.0, 45.0);
    EXPECT_NEAR(ratio, scale, 0.1) << "scale " << scale;
    // Slower, but still on the route and never aborting.
    EXPECT_EQ(slowed.summary.goals_aborted, 0);
    EXPECT_GE(slowed.summary.arrivals.size(), 4u);
  }
}

TEST(ClosedLoop, ChangePlanReplansTheCurrentGoalWithoutAborting) {
  const ClosedLoopRun nominal = run_closed(closed_loop_spec(40.0), {}, false);
  const ClosedLoopRun run = run_closed(closed_loop_spec(40.0), {{10.0, Action::kChangePlan}});
  ASSERT_EQ(run.summary.actions.size(), 1u);
  const ActionRecord& a = run.summary.actions[0];
  EXPECT_EQ(a.effect, "goal_resent");
  ASSERT_TRUE(a.applied);
  // The same goal is sent again at once (move_base/current_goal), planned afresh.
  const auto before = std::find_if(run.current_goals.rbegin(), run.current_goals.rend(),
                                   [&](const auto& g) { return g.t < *a.applied; });
  const auto after = std::find_if(run.current_goals.begin(), run.current_goals.end(),
                                  [&](const auto& g) { return g.t >= *a.applied; });
  ASSERT_NE(before, run.current_goals.rend());
  ASSERT_NE(after, run.current_goals.end());
  EXPECT_DOUBLE_EQ(after->t, *a.applied);
  EXPECT_EQ(after->msg.pose.position.x, before->msg.pose.position.x);
  EXPECT_EQ(after->msg.pose.position.y, before->msg.pose.position.y);
  EXPECT_EQ(count_results(run, sim::nav::GoalStatus::kPreempted), 1);
  EXPECT_EQ(count_results(run, sim::nav::GoalStatus::kAborted), 0);
  // The mission goes on as before: the same waypoints reached, lap for lap.
  EXPECT_EQ(run.summary.laps, nominal.summary.laps);
  ASSERT_EQ(run.summary.arrivals.size(), nominal.summary.arrivals.size());
  for (std::size_t i = 0; i < run.summary.arrivals.size(); ++i) {
    EXPECT_EQ(run.summary.arrivals[i].waypoint, nominal.summary.arrivals[i].waypoint);
    EXPECT_NEAR(run.summary.arrivals[i].time, nominal.summary.arrivals[i].time, 1.0);
  }
}

TEST(ClosedLoop, RepeatedActionsChangeNothingMore) {
  const ClosedLoopRun run = run_closed(closed_loop_spec(20.0), {{2.0, Action::kContinue},
                                                                {5.0, Action::kStop},
                                                                {6.0, Action::kStop},
                                                                {7.0, Action::kChangePlan}});
  ASSERT_EQ(run.summary.actions.size(), 4u);
  EXPECT_EQ(run.summary.actions[0].effect, "no_change");
  EXPECT_EQ(run.summary.actions[1].effect, "held");
  EXPECT_EQ(run.summary.actions[2].effect, "no_change");
  EXPECT_EQ(run.summary.actions[3].effect, "ignored_held");
  EXPECT_EQ(count_results(run, sim::nav::GoalStatus::kPreempted), 1);
}

// The scorer's closed loop (scenarios::closed_loop) on real runs: what each action achieved.
TEST(ClosedLoop, TheScorerJudgesWhatEachActionAchieved) {
  const ClosedLoopRun run =
      run_closed(closed_loop_spec(40.0), {{12.0, Action::kStop},
                                          {16.0, Action::kContinue},
                                          {20.0, Action::kReturnToEmergencyWaypoint}});
  const diagnosis::GroundTruth truth =
      diagnosis::case_ground_truth("flatyre_jackal", 14.0, std::nullopt, 0.0, 40.0);
  const diagnosis::ClosedLoop loop = closed_loop(truth, run.summary, {});
  ASSERT_EQ(loop.actions.size(), 3u);
  ASSERT_TRUE(loop.actions[0].achieved) << "held at rest until the continue";
  EXPECT_LT(*loop.actions[0].achieved_at - 12.0, 1.2);
  EXPECT_TRUE(loop.actions[1].achieved);
  ASSERT_TRUE(loop.actions[2].achieved);
  EXPECT_EQ(loop.actions[2].achieved_at, run.summary.actions[2].reached_at);
  EXPECT_EQ(loop.end_state, "at_emergency_waypoint");
  EXPECT_EQ(loop.actions_after_onset, 2);  // the onset is at 14 s
  EXPECT_TRUE(loop.return_ordered && loop.return_reached);
  // The run report's table of them: one row per action, then the end state.
  const renders::ReportTable table = run_actions_table(loop);
  ASSERT_EQ(table.rows.size(), 4u);
  EXPECT_EQ(table.rows[2][1], "return_to_emergency_waypoint");
  EXPECT_EQ(table.rows[2][3], "yes");
  EXPECT_EQ(table.rows[3][1], "mission ended at_emergency_waypoint");
  for (const diagnosis::ActionOutcome& a : loop.actions) EXPECT_EQ(a.episode, 0) << "no events";

  // A plan changed and a waypoint reached on it; a return cut short ends off the route.
  const ClosedLoopRun replanned =
      run_closed(closed_loop_spec(30.0), {{10.0, Action::kChangePlan},
                                          {20.0, Action::kReturnToEmergencyWaypoint},
                                          {20.5, Action::kStop}});
  const diagnosis::ClosedLoop other = closed_loop(truth, replanned.summary, {});
  ASSERT_EQ(other.actions.size(), 3u);
  EXPECT_TRUE(other.actions[0].achieved);
  EXPECT_FALSE(other.actions[1].achieved);
  EXPECT_TRUE(other.return_ordered);
  EXPECT_FALSE(other.return_reached);
  EXPECT_EQ(other.end_state, "stopped");
}

TEST(ClosedLoop, SupervisorDiagnosticsAndActionsAreRecorded) {
  const std::string dir = test_scratch::scratch_path("closed_loop_recorded");
  fs::remove_all(dir);
  ScenarioSpec spec = closed_loop_spec(12.0);
  ScriptedSupervisor supervisor({{5.0, Action::kStop}});
  RunOptions options;
  options.output_dir = dir;
  options.supervisor = &supervisor;
  const RunSummary summary = run_scenario(spec, options);
  const auto files = files_of(dir);
  ASSERT_TRUE(files.count("diagnostics.csv"));
  // The supervisor's arrays and the robot's own share the topic and its file.
  const auto [robot, diagnoser] = diagnostics_of(dir);
  ASSERT_EQ(diagnoser.size(), supervisor.published());
  EXPECT_GE(diagnoser.size(), 11u);  // 1 Hz over 12 s
  EXPECT_FALSE(robot.empty());
  const auto& last = std::get<robots::DiagnosticArray>(diagnoser.back().message);
  ASSERT_EQ(last.status.size(), 1u);
  EXPECT_EQ(last.status[0].message, "stop");
  EXPECT_EQ(summary.message_counts.at(topics::kDiagnostics), robot.size() + diagnoser.size());
  const std::string& json = files.at("run.json");
  EXPECT_NE(json.find("\"actions\""), std::string::npos);
  EXPECT_NE(json.find("\"effect\": \"held\""), std::string::npos);
  EXPECT_NE(json.find("\"stopped_at_s\""), std::string::npos);
}

TEST(ClosedLoop, SupervisorSeesTheTelemetryButNeverTheGroundTruth) {
  const ClosedLoopRun run = run_closed(closed_loop_spec(10.0), {});
  EXPECT_EQ(run.supervisor_saw.count(topics::kGroundTruth), 0u);
  ASSERT_GT(run.summary.message_counts.at(topics::kGroundTruth), 0u);
  for (const auto& [topic, count] : run.summary.message_counts) {
    if (topic == topics::kGroundTruth) continue;
    EXPECT_EQ(run.supervisor_saw.count(topic) ? run.supervisor_saw.at(topic) : 0u, count) << topic;
  }
}

TEST(ClosedLoop, ASupervisorThatNeverActsLeavesTheRobotsTelemetryByteIdentical) {
  const std::string root = test_scratch::scratch_path("closed_loop_silent");
  fs::remove_all(root);
  ScenarioSpec spec = closed_loop_spec(20.0);
  ScriptedSupervisor silent({});
  RunOptions open_loop, supervised;
  open_loop.output_dir = root + "/open";
  supervised.output_dir = root + "/supervised";
  supervised.supervisor = &silent;
  run_scenario(spec, open_loop);
  run_scenario(spec, supervised);
  const auto a = files_of(root + "/open"), b = files_of(root + "/supervised");
  ASSERT_GE(a.size(), 16u);
  for (const auto& [name, bytes] : a) {
    if (name == "run.json") continue;         // gains the (empty) actions list
    if (name == "diagnostics.csv") continue;  // gains the supervisor's arrays, compared below
    if (name == "run.bag") continue;          // the same, on /diagnostics: compared below
    ASSERT_TRUE(b.count(name)) << name;
    EXPECT_TRUE(bytes == b.at(name)) << name << " changed under a silent supervisor";
  }
  EXPECT_EQ(b.size(), a.size());
  const auto open_arrays = diagnostics_of(root + "/open");
  const auto supervised_arrays = diagnostics_of(root + "/supervised");
  EXPECT_TRUE(open_arrays.second.empty());
  EXPECT_FALSE(supervised_arrays.second.empty());
  ASSERT_EQ(open_arrays.first.size(), supervised_arrays.first.size());
  for (std::size_t i = 0; i < open_arrays.first.size(); ++i) {
    EXPECT_EQ(open_arrays.first[i].time_ns, supervised_arrays.first[i].time_ns) << i;
    EXPECT_EQ(robots::flatten(open_arrays.first[i].message),
              robots::flatten(supervised_arrays.first[i].message))
        << i;
  }
  // The bags hold the same messages but for the supervisor's arrays.
  robots::TelemetryBagReader open_bag(root + "/open/run.bag");
  robots::TelemetryBagReader supervised_bag(root + "/supervised/run.bag");
  std::size_t compared = 0;
  for (auto m = open_bag.next(); m; m = open_bag.next(), ++compared) {
    auto s = supervised_bag.next();
    while (s && robots::is_diagnoser_array(*s)) s = supervised_bag.next();
    ASSERT_TRUE(s) << "the supervised bag ends after " << compared << " messages";
    ASSERT_EQ(s->topic, m->topic) << compared;
    ASSERT_EQ(s->time_ns, m->time_ns) << compared;
    ASSERT_EQ(robots::flatten(s->message), robots::flatten(m->message)) << m->topic;
  }
  std::size_t recorded = 0;
  for (robots::TelemetryCsvReader csv(root + "/open"); csv.next();) ++recorded;
  EXPECT_EQ(compared, recorded);
}

}  // namespace faultbench::scenarios
