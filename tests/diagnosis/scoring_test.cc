#include "diagnosis/scoring.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace faultbench::diagnosis {
namespace {

// One event per tick every period_s from start_s to end_s inclusive: class_at(time) and
// component_at(time) say what the diagnoser says then.
template <typename ClassAt>
std::vector<DiagnosisEvent> stream(double start_s, double end_s, double period_s, ClassAt class_at,
                                   std::string component = "front_right_wheel") {
  std::vector<DiagnosisEvent> events;
  const int n = static_cast<int>((end_s - start_s) / period_s + 0.5);
  for (int i = 0; i <= n; ++i) {
    DiagnosisEvent e;
    e.time = start_s + i * period_s;
    e.diagnoser = "two_tier";
    e.fault_class = class_at(e.time);
    if (e.fault_class != kNormal) e.component = component;
    events.push_back(std::move(e));
  }
  return events;
}

GroundTruth flat_tyre(double onset_s = 36.2) {
  return case_ground_truth("flatyre_jackal", onset_s, std::nullopt, 0.0, 60.0);
}

TEST(CaseGroundTruth, FollowsTheOntologysFaultModes) {
  EXPECT_EQ(case_ground_truth("lidarIntercept_jackal", 1, {}, 0, 2).components,
            std::vector<std::string>{"lidar"});
  EXPECT_EQ(case_ground_truth("odomDrift_jackal", 1, {}, 0, 2, "right").components,
            std::vector<std::string>{"right_encoder"});
  EXPECT_EQ(case_ground_truth("unseenObstacle_jackal", 1, {}, 0, 2).components,
            std::vector<std::string>{"node_move_base"});
  EXPECT_EQ(case_ground_truth("flatyre_jackal", 1, {}, 0, 2).fault_class, "AbNormalFlatyre");
  EXPECT_FALSE(case_ground_truth("weightedbaseline_jackal", 1, {}, 0, 2).faulty());
  EXPECT_EQ(kCaseNames.size(), 7u);
  EXPECT_EQ(kDiagnosedClasses.size(), 7u);
}

TEST(ScoreRun, NoEventsIsAMissWithoutFalseAlarms) {
  const RunScore fault = score_run(flat_tyre(), "two_tier", {}, {});
  EXPECT_TRUE(fault.faulty);
  EXPECT_FALSE(fault.detected);
  EXPECT_TRUE(fault.missed);
  EXPECT_FALSE(fault.isolated);
  EXPECT_EQ(fault.diagnosed_class, kNormal);
  EXPECT_EQ(fault.false_alarms, 0);
  EXPECT_DOUBLE_EQ(fault.nominal_s, 36.2);

  const RunScore clean =
      score_run(case_ground_truth("baseline_jackal", 0, {}, 0, 150), "two_tier", {}, {});
  EXPECT_FALSE(clean.missed);
  EXPECT_EQ(clean.false_alarms, 0);
  EXPECT_DOUBLE_EQ(clean.nominal_s, 150.0);
}

TEST(ScoreRun, LatencyRunsFromOnsetToTheFirstTickOfThePersistentHold) {
  // Ticks every 0.5 s; the tyre is diagnosed from 37.0 s on; onset 36.2 s.
  const auto events =
      stream(0, 60, 0.5, [](double t) { return t >= 37.0 ? "AbNormalFlatyre" : kNormal; });
  const RunScore s = score_run(flat_tyre(), "two_tier", events, {});
  EXPECT_TRUE(s.detected);
  EXPECT_FALSE(s.missed);
  EXPECT_NEAR(s.latency_s, 0.8, 1e-12);
  EXPECT_NEAR(s.confirmed_latency_s, 1.8, 1e-12);  // the third tick, 38.0 s
  EXPECT_TRUE(s.isolated);
  EXPECT_EQ(s.diagnosed_class, "AbNormalFlatyre");
  EXPECT_EQ(s.false_alarms, 0);

  // Held for two ticks only, then Normal: not persistent under the default three ticks.
  const auto brief = stream(
      0, 60, 0.5, [](double t) { return t >= 37.0 && t < 38.0 ? "AbNormalFlatyre" : kNormal; });
  EXPECT_FALSE(score_run(flat_tyre(), "two_tier", brief, {}).detected);
  EXPECT_TRUE(score_run(flat_tyre(), "two_tier", brief, {}, {2, 0.0}).detected);
}

TEST(ScoreRun, TheHoldTimeRuleIsInSeconds) {
  const auto events = stream(
      0, 60, 0.5, [](double t) { return t >= 37.0 && t <= 37.5 ? "AbNormalFlatyre" : kNormal; });
  EXPECT_FALSE(score_run(flat_tyre(), "two_tier", events, {}, {1, 1.0}).detected);  // spans 0.5 s
  const RunScore s = score_run(flat_tyre(), "two_tier", events, {}, {1, 0.5});
  EXPECT_TRUE(s.detected);
  EXPECT_NEAR(s.confirmed_latency_s, 1.3, 1e-12);
}

TEST(ScoreRun, ADiagnosisMadeBeforeOnsetIsAFalseAlarmAndCountsFromOnset) {
  // Diagnosed from 30 s, before the 36.2 s onset, and on to the end.
  const auto events =
      stream(0, 60, 0.5, [](double t) { return t >= 30.0 ? "AbNormalFlatyre" : kNormal; });
  const RunScore s = score_run(flat_tyre(), "two_tier", events, {});
  EXPECT_EQ(s.false_alarms, 1);  // 30.0 .. 36.0 s, one episode
  EXPECT_EQ(s.spurious_ticks, 13);
  EXPECT_TRUE(s.detected);
  EXPECT_NEAR(s.latency_s, 0.3, 1e-12);  // the first tick at or after the onset, 36.5 s
  EXPECT_NEAR(s.confirmed_latency_s, 1.3, 1e-12);
}

TEST(ScoreRun, FlappingDiagnosesNeverPersist) {
  int n = 0;
  const auto on_off = stream(0, 60, 0.5, [&n](double t) {
    return t >= 37.0 && (n++ % 2 == 0) ? "AbNormalFlatyre" : kNormal;
  });
  RunScore s = score_run(flat_tyre(), "two_tier", on_off, {});
  EXPECT_TRUE(s.missed);
  EXPECT_EQ(s.diagnosed_class, kNormal);

  int m = 0;
  const auto two_classes = stream(0, 60, 0.5, [&m](double t) {
    if (t < 37.0) return kNormal;
    return m++ % 2 == 0 ? "AbNormalFlatyre" : "AbNormalOdomDrift";
  });
  s = score_run(flat_tyre(), "two_tier", two_classes, {});
  EXPECT_TRUE(s.missed);
  EXPECT_EQ(s.diagnosed_class, kNormal);
}

TEST(ScoreRun, TheRightClassOnTheWrongComponentIsIsolatedButItsComponentIsNot) {
  const auto events = stream(
      0, 60, 0.5, [](double t) { return t >= 37.0 ? "AbNormalFlatyre" : kNormal; },
      "rear_left_wheel");
  const RunScore s = score_run(flat_tyre(), "two_tier", events, {});
  EXPECT_TRUE(s.detected);
  EXPECT_TRUE(s.isolated);
  EXPECT_FALSE(s.component_right);
  EXPECT_EQ(s.diagnosed_component, "rear_left_wheel");
}

TEST(ScoreRun, AWrongClassFirstIsTheDiagnosedClassEvenIfTheRightOneFollows) {
  const auto events = stream(0, 60, 0.5, [](double t) {
    if (t < 37.0) return kNormal;
    return t < 40.0 ? "AbNormalOdomDrift" : "AbNormalFlatyre";
  });
  const RunScore s = score_run(flat_tyre(), "two_tier", events, {});
  EXPECT_EQ(s.diagnosed_class, "AbNormalOdomDrift");
  EXPECT_TRUE(s.detected);
  EXPECT_NEAR(s.latency_s, 3.8, 1e-12);
  // Detected later, but first diagnosed wrongly: not isolated, whatever comes later.
  EXPECT_FALSE(s.isolated);
  // From the first declaration, 37 s, to the end, 60 s: 3 s wrong, 20 s right.
  ASSERT_TRUE(s.declared_s);
  EXPECT_DOUBLE_EQ(*s.declared_s, 37.0);
  EXPECT_DOUBLE_EQ(s.scored_s, 23.0);
  ASSERT_TRUE(s.correct_time_fraction);
  EXPECT_NEAR(*s.correct_time_fraction, 20.0 / 23.0, 1e-12);
  EXPECT_EQ(s.class_changes, 1);
  EXPECT_NEAR(*s.class_changes_per_minute, 60.0 / 23.0, 1e-12);
  EXPECT_EQ(s.wrong_class_episodes, 1);
  EXPECT_NEAR(s.wrong_class_s, 3.0, 1e-12);
  EXPECT_EQ(s.normal_lapses, 0);
}

TEST(ScoreRun, ADiagnosisThatFlapsAfterItsDetectionIsCountedAgainstIt) {
  // Right from 37 s; from 45 s to 50 s every other tick Normal or an obstacle; right again after.
  int n = 0;
  const auto events = stream(0, 60, 0.5, [&n](double t) -> const char* {
    if (t < 37.0) return kNormal;
    if (t < 45.0 || t >= 50.0) return "AbNormalFlatyre";
    const int k = n++;
    return k % 2 == 0 ? (k % 4 == 0 ? kNormal : "AbNormalUnseenObstacle") : "AbNormalFlatyre";
  });
  const RunScore s = score_run(flat_tyre(), "two_tier", events, {});
  EXPECT_TRUE(s.isolated);
  EXPECT_TRUE(s.detected);
  // 45.0 N, 45.5 F, 46.0 O, 46.5 F, 47.0 N, ... 49.5 F: 10 ticks, 5 of them not right.
  EXPECT_EQ(s.class_changes, 10);
  EXPECT_EQ(s.normal_lapses, 3);         // 45.0, 47.0, 49.0
  EXPECT_EQ(s.wrong_class_episodes, 2);  // 46.0, 48.0
  EXPECT_NEAR(s.normal_lapse_s, 1.5, 1e-12);
  EXPECT_NEAR(s.wrong_class_s, 1.0, 1e-12);
  EXPECT_NEAR(*s.correct_time_fraction, (23.0 - 2.5) / 23.0, 1e-12);
}

TEST(ScoreRun, AMissedFaultIsNeverRightAndHasNoChangeRate) {
  const auto events = stream(0, 60, 0.5, [](double) { return kNormal; });
  const RunScore s = score_run(flat_tyre(), "two_tier", events, {});
  EXPECT_FALSE(s.declared_s);
  EXPECT_NEAR(s.scored_s, 60.0 - 36.2, 1e-12);  // from the onset
  EXPECT_DOUBLE_EQ(*s.correct_time_fraction, 0.0);
  EXPECT_FALSE(s.class_changes_per_minute);
}

TEST(ScoreClosedLoop, NumbersEpisodesAndCountsTheReturnReached) {
  const auto events = stream(0, 60, 0.5, [](double t) {
    if (t < 37.0) return kNormal;
    if (t < 40.0) return "AbNormalFlatyre";
    return t < 41.0 ? kNormal : "AbNormalFlatyre";
  });
  std::vector<ActionOutcome> actions = {
      {20.0, "continue", 0, true, 20.1},
      {37.2, "return_to_emergency_waypoint", 0, false, std::nullopt},
      {40.3, "continue", 0, true, 40.4},
      {41.1, "return_to_emergency_waypoint", 0, true, 52.0}};
  const ClosedLoop loop =
      score_closed_loop(flat_tyre(), events, std::move(actions), "at_emergency_waypoint");
  ASSERT_EQ(loop.actions.size(), 4u);
  EXPECT_EQ(loop.actions[0].episode, 0);
  EXPECT_EQ(loop.actions[1].episode, 1);
  EXPECT_EQ(loop.actions[2].episode, 0);
  EXPECT_EQ(loop.actions[3].episode, 2);
  EXPECT_EQ(loop.actions_after_onset, 3);
  EXPECT_TRUE(loop.return_ordered);
  EXPECT_TRUE(loop.return_reached);
  EXPECT_TRUE(loop.in_the_loop);
}

TEST(ScoreRun, ADetectionAfterTheFaultEndedDoesNotCount) {
  GroundTruth truth = flat_tyre();
  truth.end_s = 40.0;
  const auto events =
      stream(0, 60, 0.5, [](double t) { return t >= 45.0 ? "AbNormalFlatyre" : kNormal; });
  EXPECT_TRUE(score_run(truth, "two_tier", events, {}).missed);
}

TEST(ScoreRun, ABaselineRunWithOneFalseAlarm) {
  // Half an hour fault-free at 1 Hz: one 11-tick alarm and one single-tick flicker.
  const GroundTruth truth = case_ground_truth("baseline_jackal", 0, {}, 0, 1800);
  const auto events = stream(0, 1800, 1.0, [](double t) {
    return (t >= 100 && t <= 110) || t == 200 ? "AbNormalImuIntercept" : kNormal;
  });
  const RunScore s = score_run(truth, "ros_baseline", events, {});
  EXPECT_EQ(s.false_alarms, 1);
  EXPECT_EQ(s.spurious_ticks, 12);
  EXPECT_EQ(s.diagnosed_class, "AbNormalImuIntercept");
  EXPECT_FALSE(s.missed);
  const Aggregate a = aggregate({&s});
  ASSERT_TRUE(a.false_alarms_per_hour);
  EXPECT_DOUBLE_EQ(*a.false_alarms_per_hour, 2.0);
  EXPECT_FALSE(a.isolation_accuracy);  // nothing to isolate
  EXPECT_FALSE(a.latency_median_s);
}

TEST(ScoreRun, TickTimesAreCpuAndWallNearestRankPercentiles) {
  std::vector<TickTime> ticks;
  for (int i = 1; i <= 100; ++i) ticks.push_back({i * 1e-3, i * 2e-3});
  const RunScore s = score_run(flat_tyre(), "two_tier", {}, ticks);
  ASSERT_TRUE(s.tick_cpu && s.tick_wall);
  EXPECT_DOUBLE_EQ(s.tick_cpu->p50, 50e-3);
  EXPECT_DOUBLE_EQ(s.tick_cpu->p99, 99e-3);
  EXPECT_DOUBLE_EQ(s.tick_cpu->max, 100e-3);
  EXPECT_DOUBLE_EQ(s.tick_wall->p99, 198e-3);
  EXPECT_DOUBLE_EQ(percentile({5.0, 1.0, 3.0}, 50.0), 3.0);
  EXPECT_DOUBLE_EQ(percentile({5.0, 1.0, 3.0}, 99.0), 5.0);
}

TEST(Median, OfAnEvenCountIsTheMeanOfTheMiddleTwo) {
  EXPECT_DOUBLE_EQ(median({10.0, 1.0, 4.0, 2.0}), 3.0);
  EXPECT_DOUBLE_EQ(median({10.0, 1.0, 4.0}), 4.0);
  EXPECT_DOUBLE_EQ(median({}), 0.0);
}

TEST(ScoreCampaign, AggregatesPerDiagnoserAndCaseWithTheConfusionMatrix) {
  std::vector<RunScore> runs;
  // two_tier: four tyre runs detected at 1, 2, 4, 10 s (one on the wrong component), one missed.
  for (double latency : {1.0, 2.0, 4.0, 10.0}) {
    const auto events = stream(0, 60, 0.5, [latency](double t) {
      return t >= 36.0 + latency ? "AbNormalFlatyre" : kNormal;
    });
    runs.push_back(score_run(flat_tyre(36.0), "two_tier", events, {{0.001, 0.001}}));
  }
  runs[3] =
      score_run(flat_tyre(36.0), "two_tier",
                stream(
                    0, 60, 0.5, [](double t) { return t >= 46.0 ? "AbNormalFlatyre" : kNormal; },
                    "left_motor"),
                {{0.001, 0.001}});
  runs.push_back(score_run(
      flat_tyre(36.0), "two_tier",
      stream(0, 60, 0.5, [](double t) { return t >= 40.0 ? "AbNormalUnseenObstacle" : kNormal; }),
      {{0.003, 0.004}}));
  // A fault-free hour with two false alarms, and a ros_baseline run.
  const GroundTruth clean = case_ground_truth("baseline_jackal", 0, {}, 0, 3600);
  runs.push_back(score_run(clean, "two_tier",
                           stream(0, 3600, 1.0,
                                  [](double t) {
                                    return (t >= 10 && t < 20) || (t >= 30 && t < 40)
                                               ? "AbNormalBattery"
                                               : kNormal;
                                  }),
                           {{0.002, 0.002}}));
  runs.push_back(
      score_run(clean, "ros_baseline", stream(0, 3600, 1.0, [](double) { return kNormal; }), {}));

  const CampaignScore c = score_campaign(runs);
  ASSERT_EQ(c.diagnosers.size(), 2u);
  const DiagnoserScore& two = c.diagnosers.at("two_tier");
  EXPECT_EQ(two.all.runs, 6);
  EXPECT_EQ(two.all.detected, 4);
  EXPECT_EQ(two.all.missed, 1);
  EXPECT_DOUBLE_EQ(*two.all.latency_median_s, 3.0);
  EXPECT_DOUBLE_EQ(*two.all.latency_max_s, 10.0);
  // The wrong component still names the right class; the obstacle run is not isolated.
  EXPECT_DOUBLE_EQ(*two.all.isolation_accuracy, 4.0 / 5.0);
  EXPECT_EQ(two.all.component_right, 3);
  ASSERT_TRUE(two.all.isolation_interval);
  EXPECT_LT(two.all.isolation_interval->lower, 0.8);
  EXPECT_GT(two.all.isolation_interval->upper, 0.8);
  // Two alarms over 1 h + 5 x 36 s of nominal driving.
  EXPECT_NEAR(*two.all.false_alarms_per_hour, 2.0 / (1.0 + 5 * 36.0 / 3600.0), 1e-12);
  EXPECT_DOUBLE_EQ(two.all.tick_cpu->p99, 0.003);
  EXPECT_DOUBLE_EQ(two.all.tick_wall->p99, 0.004);
  const Aggregate& tyre = two.cases.at("flatyre_jackal");
  EXPECT_EQ(tyre.runs, 5);
  EXPECT_EQ(tyre.false_alarms, 0);
  EXPECT_DOUBLE_EQ(*tyre.false_alarms_per_hour, 0.0);
  EXPECT_EQ(two.cases.at("baseline_jackal").false_alarms, 2);

  EXPECT_EQ(two.confusion.cases.size(), 7u);
  EXPECT_EQ(two.confusion.at("flatyre_jackal", "AbNormalFlatyre"), 4);
  EXPECT_EQ(two.confusion.at("flatyre_jackal", "AbNormalUnseenObstacle"), 1);
  EXPECT_EQ(two.confusion.at("baseline_jackal", kOtherClass), 1);  // AbNormalBattery
  EXPECT_EQ(two.confusion.at("baseline_jackal", kNormal), 0);
  EXPECT_EQ(c.diagnosers.at("ros_baseline").confusion.at("baseline_jackal", kNormal), 1);
  EXPECT_FALSE(c.diagnosers.at("ros_baseline").all.tick_cpu);
}

// Two faults at once (docs/diagnosis.md#several-faults-in-one-run): the front-right tyre from
// 20 s, the left encoder's drift from 36 s, in a 60 s run.
GroundTruth drift_during_deflation() {
  GroundTruth truth;
  truth.case_name = "drift_during_deflation_jackal";
  truth.run_end_s = 60.0;
  truth.set_faults({{0, "AbNormalFlatyre", {"front_right_wheel", "front_right_tyre"}, 20.0, {}},
                    {1, "AbNormalOdomDrift", {"left_encoder"}, 36.0, {}}});
  return truth;
}

// Ticks every period_s from start_s to end_s inclusive, each with one event per class that
// classes_at(time) names (a Normal event when it names none).
template <typename ClassesAt>
std::vector<DiagnosisEvent> multi_stream(double start_s, double end_s, double period_s,
                                         ClassesAt classes_at) {
  std::vector<DiagnosisEvent> events;
  const int n = static_cast<int>((end_s - start_s) / period_s + 0.5);
  for (int i = 0; i <= n; ++i) {
    const double t = start_s + i * period_s;
    std::vector<std::string> classes = classes_at(t);
    if (classes.empty()) classes.push_back(kNormal);
    for (const std::string& c : classes) {
      DiagnosisEvent e;
      e.time = t;
      e.diagnoser = "two_tier";
      e.fault_class = c;
      if (c == "AbNormalFlatyre") e.component = "front_right_wheel";
      if (c == "AbNormalOdomDrift") e.component = "left_encoder";
      events.push_back(std::move(e));
    }
  }
  return events;
}

TEST(GroundTruth, TheFirstFaultToActGivesTheRunsOnsetWhateverItsPlaceInTheSchedule) {
  GroundTruth truth;
  truth.set_faults({{0, "AbNormalOdomDrift", {"left_encoder"}, 36.0, 50.0},
                    {1, "AbNormalFlatyre", {"front_right_wheel"}, 20.0, {}}});
  EXPECT_TRUE(truth.faulty());
  EXPECT_EQ(truth.fault_class, "AbNormalFlatyre");
  EXPECT_DOUBLE_EQ(truth.onset_s, 20.0);
  EXPECT_FALSE(truth.end_s);
  ASSERT_EQ(truth.acting_faults().size(), 2u);
  EXPECT_EQ(truth.acting_faults()[0].index, 0u);  // schedule order kept
  truth.set_faults({});
  EXPECT_FALSE(truth.faulty());
  EXPECT_TRUE(truth.acting_faults().empty());
  // A truth of one fault written field by field stands for that fault.
  const std::vector<TruthFault> one = flat_tyre(36.2).acting_faults();
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0].fault_class, "AbNormalFlatyre");
  EXPECT_DOUBLE_EQ(one[0].onset_s, 36.2);
}

TEST(CaseGroundTruth, ARecordedRunKeepsEveryFaultThatActed) {
  RunGroundTruth recorded;
  recorded.scenario = "drift_during_deflation_jackal";
  recorded.duration_ns = 60'000'000'000;
  GroundTruthFault never, tyre, drift;
  never.label = "AbNormalUnseenObstacle";
  never.components = {"node_move_base"};  // the run ended before the robot met it
  tyre.label = "AbNormalFlatyre";
  tyre.components = {"front_right_wheel", "front_right_tyre"};
  tyre.onset_ns = 20'000'000'000;
  drift.label = "AbNormalOdomDrift";
  drift.components = {"left_encoder"};
  drift.onset_ns = 36'000'000'000;
  drift.end_ns = 50'000'000'000;
  recorded.faults = {never, tyre, drift};
  const GroundTruth truth = case_ground_truth(recorded);
  ASSERT_EQ(truth.faults.size(), 2u);
  EXPECT_EQ(truth.faults[0].index, 1u);
  EXPECT_EQ(truth.faults[1].index, 2u);
  EXPECT_EQ(truth.faults[1].components, std::vector<std::string>{"left_encoder"});
  EXPECT_DOUBLE_EQ(*truth.faults[1].end_s, 50.0);
  EXPECT_EQ(truth.fault_class, "AbNormalFlatyre");
  EXPECT_DOUBLE_EQ(truth.onset_s, 20.0);
  EXPECT_DOUBLE_EQ(truth.nominal_s(), 20.0);
}

// The tyre is named from 22 s, the drift beside it from 37.5 s; between them the diagnoser names
// a lidar loss (never injected) for three ticks, and the drift for three ticks before its onset.
TEST(ScoreRun, EachOfTwoFaultsIsDetectedWithItsOwnLatencyAndOnlyInactiveClassesAreWrong) {
  const auto events = multi_stream(0, 60, 0.5, [](double t) {
    std::vector<std::string> c;
    if (t >= 22.0) c.push_back("AbNormalFlatyre");
    if (t >= 30.0 && t <= 31.0) c.push_back("AbNormalLidarIntercept");
    if ((t >= 33.0 && t <= 34.0) || t >= 37.5) c.push_back("AbNormalOdomDrift");
    return c;
  });
  const RunScore s = score_run(drift_during_deflation(), "two_tier", events, {});
  ASSERT_EQ(s.faults.size(), 2u);
  const FaultScore& tyre = s.faults[0];
  const FaultScore& drift = s.faults[1];
  EXPECT_EQ(tyre.fault_class, "AbNormalFlatyre");
  EXPECT_TRUE(tyre.detected);
  EXPECT_NEAR(tyre.latency_s, 2.0, 1e-12);
  EXPECT_NEAR(tyre.confirmed_latency_s, 3.0, 1e-12);
  EXPECT_TRUE(tyre.named_first);
  // The drift's hold of 33-34 s ends before its onset: it counts from its own onset only.
  EXPECT_EQ(drift.index, 1u);
  EXPECT_TRUE(drift.detected);
  EXPECT_FALSE(drift.missed);
  EXPECT_NEAR(drift.latency_s, 1.5, 1e-12);
  EXPECT_NEAR(drift.confirmed_latency_s, 2.5, 1e-12);
  EXPECT_FALSE(drift.named_first);
  // The run: both found, within the larger latency; first declared the tyre, active then.
  EXPECT_TRUE(s.detected);
  EXPECT_FALSE(s.missed);
  EXPECT_NEAR(s.latency_s, 2.0, 1e-12);
  EXPECT_NEAR(s.confirmed_latency_s, 3.0, 1e-12);
  EXPECT_TRUE(s.isolated);
  EXPECT_TRUE(s.component_right);
  EXPECT_EQ(s.diagnosed_class, "AbNormalFlatyre");
  EXPECT_EQ(s.false_alarms, 0);
  // Wrong: the lidar (never injected) and the drift before its onset, 1.5 s each. The drift
  // named beside the tyre after its onset is right: 11 s of 22-36 s and 22.5 s of 37.5-60 s.
  EXPECT_EQ(s.wrong_class_episodes, 2);
  EXPECT_NEAR(s.wrong_class_s, 3.0, 1e-12);
  EXPECT_NEAR(s.scored_s, 38.0, 1e-12);
  EXPECT_NEAR(*s.correct_time_fraction, 33.5 / 38.0, 1e-12);
  EXPECT_EQ(s.class_changes, 5);
  EXPECT_EQ(s.normal_lapses, 0);

  // Scored as if only the tyre had been injected, the drift is a wrong class throughout.
  const RunScore alone = score_run(
      case_ground_truth("flatyre_jackal", 20.0, std::nullopt, 0.0, 60.0), "two_tier", events, {});
  EXPECT_EQ(alone.wrong_class_episodes, 3);
  EXPECT_NEAR(alone.wrong_class_s, 25.5, 1e-12);
  ASSERT_EQ(alone.faults.size(), 1u);
  EXPECT_TRUE(alone.faults[0].named_first);
}

TEST(ScoreRun, AFirstDeclarationOfAFaultBeforeItsOnsetIsNotIsolatedAndOneMissIsARunMissed) {
  // The drift is named while only the tyre acts (25-27 s), then again from 36.5 s; the tyre never.
  const auto events = multi_stream(0, 60, 0.5, [](double t) {
    return (t >= 25.0 && t <= 27.0) || t >= 36.5 ? std::vector<std::string>{"AbNormalOdomDrift"}
                                                 : std::vector<std::string>{};
  });
  const RunScore s = score_run(drift_during_deflation(), "two_tier", events, {});
  EXPECT_EQ(s.diagnosed_class, "AbNormalOdomDrift");
  EXPECT_NEAR(*s.declared_s, 25.0, 1e-12);
  EXPECT_FALSE(s.isolated);
  EXPECT_FALSE(s.component_right);
  ASSERT_EQ(s.faults.size(), 2u);
  EXPECT_TRUE(s.faults[0].missed);
  EXPECT_FALSE(s.faults[0].named_first);
  EXPECT_TRUE(s.faults[1].detected);
  EXPECT_NEAR(s.faults[1].latency_s, 0.5, 1e-12);
  EXPECT_TRUE(s.faults[1].named_first);
  EXPECT_FALSE(s.detected);
  EXPECT_TRUE(s.missed);
  EXPECT_DOUBLE_EQ(s.latency_s, 0.0);
  // 25-27.5 s names a fault not active then: one wrong-class episode; the tyre is never named.
  EXPECT_EQ(s.wrong_class_episodes, 1);
  EXPECT_NEAR(s.wrong_class_s, 2.5, 1e-12);
  EXPECT_NEAR(*s.correct_time_fraction, 0.0, 1e-12);
}

TEST(ScoreCampaign, EachFaultOfACaseOfSeveralIsAggregatedOnItsOwn) {
  std::vector<RunScore> runs;
  // Run 1: tyre at 22 s, drift at 37.5 s. Run 2: both named on one tick, 40 s. Run 3: neither.
  runs.push_back(score_run(drift_during_deflation(), "two_tier",
                           multi_stream(0, 60, 0.5,
                                        [](double t) {
                                          std::vector<std::string> c;
                                          if (t >= 22.0) c.push_back("AbNormalFlatyre");
                                          if (t >= 37.5) c.push_back("AbNormalOdomDrift");
                                          return c;
                                        }),
                           {}));
  runs.push_back(score_run(drift_during_deflation(), "two_tier",
                           multi_stream(0, 60, 0.5,
                                        [](double t) {
                                          return t >= 40.0
                                                     ? std::vector<std::string>{"AbNormalFlatyre",
                                                                                "AbNormalOdomDrift"}
                                                     : std::vector<std::string>{};
                                        }),
                           {}));
  runs.push_back(
      score_run(drift_during_deflation(), "two_tier",
                multi_stream(0, 60, 0.5, [](double) { return std::vector<std::string>{}; }), {}));
  // A run of one fault is no part of it.
  runs.push_back(score_run(flat_tyre(36.0), "two_tier", {}, {}));
  const CampaignScore c = score_campaign(runs);
  const DiagnoserScore& d = c.diagnosers.at("two_tier");
  ASSERT_EQ(d.multi_fault.size(), 1u);
  const MultiFaultAggregate& m = d.multi_fault.at("drift_during_deflation_jackal");
  EXPECT_EQ(m.runs, 3);
  EXPECT_EQ(m.all_detected, 2);
  EXPECT_EQ(m.named_together, 1);
  EXPECT_EQ(m.none_detected, 1);
  EXPECT_EQ(m.all_detected_interval, wilson_interval(2, 3));
  ASSERT_EQ(m.faults.size(), 2u);
  const FaultAggregate& tyre = m.faults[0];
  const FaultAggregate& drift = m.faults[1];
  EXPECT_EQ(tyre.fault_class, "AbNormalFlatyre");
  EXPECT_EQ(tyre.runs, 3);
  EXPECT_EQ(tyre.detected, 2);
  EXPECT_EQ(tyre.missed, 1);
  EXPECT_DOUBLE_EQ(*tyre.detection_rate, 2.0 / 3.0);
  EXPECT_EQ(tyre.detection_interval, wilson_interval(2, 3));
  EXPECT_DOUBLE_EQ(*tyre.latency_median_s, (2.0 + 20.0) / 2.0);
  EXPECT_DOUBLE_EQ(*tyre.latency_max_s, 20.0);
  EXPECT_TRUE(tyre.latency_median_interval);
  EXPECT_EQ(tyre.named_first, 2);
  EXPECT_EQ(drift.detected, 2);
  EXPECT_DOUBLE_EQ(*drift.latency_median_s, (1.5 + 4.0) / 2.0);
  EXPECT_EQ(drift.named_first, 1);
  EXPECT_EQ(drift.named_first_interval, wilson_interval(1, 3));
  // The case's run-level figures: a run is detected only when both faults are.
  EXPECT_EQ(d.cases.at("drift_during_deflation_jackal").detected, 2);
  EXPECT_FALSE(d.multi_fault.count("flatyre_jackal"));
}

}  // namespace
}  // namespace faultbench::diagnosis
