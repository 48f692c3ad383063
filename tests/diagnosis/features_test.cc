#include "diagnosis/features.h"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <set>

#include "base/error.h"
#include "robots/topics.h"

namespace faultbench::diagnosis {

namespace {

namespace topics = robots::topics;
constexpr std::int64_t kMs = 1'000'000;

robots::TopicMessage drive(std::int64_t t_ms, float left, float right) {
  robots::Drive d;
  d.drivers = {left, right};
  return {topics::kCmdDrive, t_ms * kMs, d};
}

robots::TopicMessage imu(std::int64_t t_ms, double wz) {
  robots::Imu m;
  m.angular_velocity.z = wz;
  return {topics::kImu, t_ms * kMs, m};
}

robots::TopicMessage feedback(std::int64_t t_ms, float velocity_left, float current_left) {
  robots::Feedback m;
  m.drivers[0].measured_velocity = velocity_left;
  m.drivers[0].current = current_left;
  return {topics::kFeedback, t_ms * kMs, m};
}

robots::TopicMessage goal_status(std::int64_t t_ms, std::vector<std::pair<int, int>> goals) {
  robots::GoalStatusArray m;
  for (auto [stamp_ms, code] : goals) {
    robots::GoalStatus s;
    s.goal_id.stamp_ns = stamp_ms * kMs;
    s.status = static_cast<std::uint8_t>(code);
    m.status_list.push_back(s);
  }
  return {topics::kMoveBaseStatus, t_ms * kMs, m};
}

// Feeds messages to an extractor and keeps its rows.
struct Harness {
  std::vector<FeatureRow> rows;
  FeatureExtractor extractor;

  explicit Harness(FeatureSetKind kind, FeatureParams params = {})
      : extractor(kind, params, [this](const FeatureRow& r) { rows.push_back(r); }) {}

  std::size_t column(const std::string& name) const {
    const auto& defs = extractor.definitions();
    for (std::size_t i = 0; i < defs.size(); ++i) {
      if (defs[i].name == name) return i;
    }
    ADD_FAILURE() << "no feature " << name;
    return 0;
  }
  double at(std::size_t row, const std::string& name) const {
    return rows.at(row).values.at(column(name));
  }
};

}  // namespace

TEST(FeatureDefinitions, ThePaperSetIsTheThreeTopicsAndTheExtendedSetBeginsWithItsNonPoseFeatures) {
  const auto paper = feature_definitions(FeatureSetKind::kPaper);
  const auto extended = feature_definitions(FeatureSetKind::kExtended);
  std::vector<std::string> names;
  for (const auto& d : paper) names.push_back(d.name);
  EXPECT_EQ(names,
            (std::vector<std::string>{"cmd_drive_left", "cmd_drive_right", "move_base_status",
                                      "odom_x", "odom_y", "odom_yaw", "odom_vx", "odom_wz",
                                      "cmd_drive_age_s", "move_base_status_age_s", "odom_age_s"}));
  EXPECT_EQ(feature_topics(FeatureSetKind::kPaper),
            (std::set<std::string>{topics::kCmdDrive, topics::kMoveBaseStatus,
                                   topics::kOdometryFiltered}));
  EXPECT_FALSE(feature_topics(FeatureSetKind::kExtended).count(topics::kGroundTruth));
  ASSERT_GT(extended.size(), paper.size() + 20);
  std::set<std::string> unique;
  // The extended set begins with the paper's features but its pose, which says where the robot
  // is rather than how it is.
  std::vector<std::string> paper_but_pose;
  for (const auto& d : paper) {
    if (d.name != "odom_x" && d.name != "odom_y" && d.name != "odom_yaw") {
      paper_but_pose.push_back(d.name);
    }
  }
  for (std::size_t i = 0; i < extended.size(); ++i) {
    if (i < paper_but_pose.size()) {
      EXPECT_EQ(extended[i].name, paper_but_pose[i]);
    }
    EXPECT_FALSE(extended[i].unit.empty()) << extended[i].name;
    EXPECT_FALSE(extended[i].meaning.empty()) << extended[i].name;
    EXPECT_TRUE(unique.insert(extended[i].name).second) << "duplicate " << extended[i].name;
  }
}

// "<set>-" and 16 lower-case hex digits. (Not std::regex: GCC 12 warns falsely inside it under
// the sanitizer build's -O2, and warnings are errors.)
bool is_fingerprint_of(const std::string& fingerprint, const std::string& set) {
  const std::string prefix = set + "-";
  if (fingerprint.size() != prefix.size() + 16 || fingerprint.rfind(prefix, 0) != 0) return false;
  return fingerprint.find_first_not_of("0123456789abcdef", prefix.size()) == std::string::npos;
}

TEST(FeatureDefinitions, TheFingerprintNamesTheSetAndChangesWithItsParameters) {
  const FeatureParams defaults;
  const std::string paper = feature_fingerprint(FeatureSetKind::kPaper, defaults);
  const std::string extended = feature_fingerprint(FeatureSetKind::kExtended, defaults);
  EXPECT_TRUE(is_fingerprint_of(paper, "paper")) << paper;
  EXPECT_TRUE(is_fingerprint_of(extended, "extended")) << extended;
  EXPECT_FALSE(is_fingerprint_of("paper-0123456789abcdeg", "paper"));
  EXPECT_EQ(paper, feature_fingerprint(FeatureSetKind::kPaper, defaults));
  FeatureParams faster = defaults;
  faster.tick_hz = 20.0;
  EXPECT_NE(paper, feature_fingerprint(FeatureSetKind::kPaper, faster));
  FeatureParams wider = defaults;
  wider.residual_window_s = 2.0;
  EXPECT_NE(extended, feature_fingerprint(FeatureSetKind::kExtended, wider));
  EXPECT_EQ(FeatureExtractor(FeatureSetKind::kPaper, {}, nullptr).fingerprint(), paper);
}

TEST(FeatureDefinitions, BadNamesAndParametersAreInputErrors) {
  EXPECT_EQ(parse_feature_set("extended"), FeatureSetKind::kExtended);
  EXPECT_THROW(parse_feature_set("papers"), base::InputError);
  FeatureParams bad;
  bad.tick_hz = 0.0;
  EXPECT_THROW(FeatureExtractor(FeatureSetKind::kPaper, bad, nullptr), base::InputError);
  bad = {};
  bad.rate_window_s = std::nan("");
  EXPECT_THROW(FeatureExtractor(FeatureSetKind::kPaper, bad, nullptr), base::InputError);
}

TEST(FeatureExtractor, TicksOnTheMessageClockIncludingMessagesStampedAtTheTick) {
  Harness h(FeatureSetKind::kPaper);
  EXPECT_EQ(h.extractor.tick_ns(), 100 * kMs);
  h.extractor.on_message(drive(50, 1, 1));   // first tick: 100 ms
  h.extractor.on_message(drive(100, 2, 2));  // stamped at the tick: belongs to it
  EXPECT_TRUE(h.rows.empty());
  h.extractor.on_message(drive(150, 3, 3));  // closes tick 100
  ASSERT_EQ(h.rows.size(), 1u);
  EXPECT_EQ(h.rows[0].time_ns, 100 * kMs);
  EXPECT_EQ(h.at(0, "cmd_drive_left"), 2.0);
  h.extractor.advance_to(300 * kMs);
  ASSERT_EQ(h.rows.size(), 3u);
  EXPECT_EQ(h.rows[1].time_ns, 200 * kMs);
  EXPECT_EQ(h.rows[2].time_ns, 300 * kMs);
  EXPECT_EQ(h.at(2, "cmd_drive_left"), 3.0);
}

TEST(FeatureExtractor, AMissingMessageHoldsTheValueWhileItsAgeGrows) {
  Harness h(FeatureSetKind::kPaper);
  h.extractor.on_message(drive(0, 4, 5));
  h.extractor.advance_to(1000 * kMs);  // a one-second gap
  ASSERT_EQ(h.rows.size(), 11u);
  for (std::size_t i = 0; i < h.rows.size(); ++i) {
    EXPECT_EQ(h.at(i, "cmd_drive_left"), 4.0);
    EXPECT_EQ(h.at(i, "cmd_drive_right"), 5.0);
    EXPECT_NEAR(h.at(i, "cmd_drive_age_s"), 0.1 * static_cast<double>(i), 1e-12);
  }
  // Topics never seen are missing, values and ages alike.
  EXPECT_TRUE(std::isnan(h.at(10, "odom_x")));
  EXPECT_TRUE(std::isnan(h.at(10, "odom_age_s")));
  EXPECT_TRUE(std::isnan(h.at(10, "move_base_status")));
}

TEST(FeatureExtractor, TheStatusIsTheLatestGoalsCodeAndNanWhenThereIsNoGoal) {
  Harness h(FeatureSetKind::kPaper);
  h.extractor.on_message(goal_status(0, {{500, 4}, {900, 1}, {200, 3}}));
  h.extractor.on_message(goal_status(100, {}));
  h.extractor.on_message(goal_status(200, {{100, 3}}));
  h.extractor.advance_to(200 * kMs);
  ASSERT_EQ(h.rows.size(), 3u);
  EXPECT_EQ(h.at(0, "move_base_status"), 1.0);
  EXPECT_TRUE(std::isnan(h.at(1, "move_base_status")));
  EXPECT_EQ(h.at(2, "move_base_status"), 3.0);
}

TEST(FeatureExtractor, OdometryGivesPoseYawAndTwist) {
  Harness h(FeatureSetKind::kPaper);
  robots::Odometry o;
  o.pose.pose.position.x = 1.5;
  o.pose.pose.position.y = -2.0;
  const double yaw = 2.5;
  o.pose.pose.orientation.z = std::sin(yaw / 2);
  o.pose.pose.orientation.w = std::cos(yaw / 2);
  o.twist.twist.linear.x = 0.3;
  o.twist.twist.angular.z = -0.4;
  h.extractor.on_message({topics::kOdometryFiltered, 0, o});
  h.extractor.advance_to(0);
  ASSERT_EQ(h.rows.size(), 1u);
  EXPECT_EQ(h.at(0, "odom_x"), 1.5);
  EXPECT_EQ(h.at(0, "odom_y"), -2.0);
  EXPECT_NEAR(h.at(0, "odom_yaw"), yaw, 1e-12);
  EXPECT_EQ(h.at(0, "odom_vx"), 0.3);
  EXPECT_EQ(h.at(0, "odom_wz"), -0.4);
  EXPECT_EQ(h.at(0, "odom_age_s"), 0.0);
}

TEST(FeatureExtractor, RatesCountMessagesOverTheWindowAndFallInAGap) {
  Harness h(FeatureSetKind::kExtended);                                      // rate window 2 s
  for (int t = 20; t <= 3000; t += 20) h.extractor.on_message(imu(t, 0.0));  // 50 Hz to 3 s
  h.extractor.advance_to(5000 * kMs);
  auto row_at = [&](std::int64_t t_ms) {
    for (std::size_t i = 0; i < h.rows.size(); ++i) {
      if (h.rows[i].time_ns == t_ms * kMs) return i;
    }
    ADD_FAILURE() << "no row at " << t_ms;
    return std::size_t{0};
  };
  EXPECT_DOUBLE_EQ(h.at(row_at(3000), "imu_rate_hz"), 50.0);  // (1, 3] s: 100 messages
  EXPECT_DOUBLE_EQ(h.at(row_at(4000), "imu_rate_hz"), 25.0);  // (2, 4] s: 50 messages
  EXPECT_DOUBLE_EQ(h.at(row_at(5000), "imu_rate_hz"), 0.0);
  EXPECT_NEAR(h.at(row_at(4500), "imu_age_s"), 1.5, 1e-12);
  EXPECT_DOUBLE_EQ(h.at(row_at(5000), "imu_wz"), 0.0);        // held
  EXPECT_TRUE(std::isnan(h.at(row_at(5000), "imu_wz_std")));  // nothing in the window
}

TEST(FeatureExtractor, ResidualsCompareWindowMeansOfCommandAndMeasurement) {
  Harness h(FeatureSetKind::kExtended);  // mean window 1 s
  for (int t = 0; t <= 2000; t += 20) {
    h.extractor.on_message(drive(t, t < 1000 ? 10.0f : 20.0f, 0.0f));
    h.extractor.on_message(feedback(t, 9.0f, t % 40 == 0 ? 1.0f : 3.0f));
  }
  h.extractor.advance_to(2000 * kMs);
  const std::size_t last = h.rows.size() - 1;
  ASSERT_EQ(h.rows[last].time_ns, 2000 * kMs);
  // (1, 2] s: every command is 20, every measurement 9.
  EXPECT_NEAR(h.at(last, "residual_drive_left"), -11.0, 1e-6);
  EXPECT_NEAR(h.at(last, "cmd_drive_right_minus_left"), -20.0, 1e-6);
  EXPECT_NEAR(h.at(last, "current_left"), 2.0, 1e-6);  // half 1 A, half 3 A
  // At 1.5 s the window (0.5, 1.5] holds 24 commands of 10 and 26 of 20: mean 15.2.
  ASSERT_EQ(h.rows[15].time_ns, 1500 * kMs);
  EXPECT_NEAR(h.at(15, "residual_drive_left"), 9.0 - 15.2, 1e-6);
}

TEST(FeatureExtractor, NanFieldsAreHeldAsNanAndLeftOutOfMeans) {
  Harness h(FeatureSetKind::kExtended);
  h.extractor.on_message(imu(0, 1.0));
  h.extractor.on_message(imu(20, std::nan("")));
  h.extractor.on_message(imu(40, -1.0));
  h.extractor.on_message(imu(60, std::nan("")));
  h.extractor.advance_to(100 * kMs);
  ASSERT_EQ(h.rows.size(), 2u);
  EXPECT_TRUE(std::isnan(h.at(1, "imu_wz")));
  EXPECT_DOUBLE_EQ(h.at(1, "imu_wz_std"), 1.0);               // of 1 and -1
  EXPECT_TRUE(std::isnan(h.at(1, "residual_imu_wheel_wz")));  // no wheel odometry yet
}

TEST(FeatureExtractor, ScanValidityCountsFiniteRangesWithinLimits) {
  Harness h(FeatureSetKind::kExtended);
  robots::LaserScan s;
  s.range_min = 0.1f;
  s.range_max = 10.0f;
  s.ranges = {0.5f, std::numeric_limits<float>::infinity(), std::nanf(""), 0.05f, 2.0f};
  h.extractor.on_message({topics::kScan, 0, s});
  h.extractor.advance_to(0);
  EXPECT_DOUBLE_EQ(h.at(0, "scan_valid_fraction"), 0.4);
  EXPECT_DOUBLE_EQ(h.at(0, "scan_min_range"), 0.5);
  s.ranges.assign(4, std::nanf(""));
  h.extractor.on_message({topics::kScan, 100 * kMs, s});
  h.extractor.advance_to(100 * kMs);
  EXPECT_DOUBLE_EQ(h.at(1, "scan_valid_fraction"), 0.0);
  EXPECT_TRUE(std::isnan(h.at(1, "scan_min_range")));
}

TEST(FeatureExtractor, OutOfOrderStampsAreTakenWithoutBreakingTheTickSequence) {
  Harness h(FeatureSetKind::kExtended);
  h.extractor.on_message(drive(0, 1, 1));
  h.extractor.on_message(drive(350, 2, 2));
  h.extractor.on_message(drive(120, 3, 3));  // late: older than three emitted ticks
  h.extractor.on_message(drive(420, 4, 4));
  h.extractor.advance_to(500 * kMs);
  ASSERT_EQ(h.rows.size(), 6u);
  for (std::size_t i = 0; i < h.rows.size(); ++i) {
    EXPECT_EQ(h.rows[i].time_ns, static_cast<std::int64_t>(i) * 100 * kMs);
  }
  EXPECT_EQ(h.at(3, "cmd_drive_left"), 1.0);  // tick 300: before 350 arrived
  // Tick 400 holds the last message delivered (the late 120), and its age says how old it is.
  EXPECT_EQ(h.at(4, "cmd_drive_left"), 3.0);
  EXPECT_NEAR(h.at(4, "cmd_drive_age_s"), 0.28, 1e-12);
  EXPECT_EQ(h.at(5, "cmd_drive_left"), 4.0);
}

TEST(FeatureExtractor, TheOrderOfMessagesWithEqualStampsDoesNotChangeARow) {
  const auto run = [](bool drive_first) {
    Harness h(FeatureSetKind::kExtended);
    for (int t = 0; t <= 1000; t += 20) {
      if (drive_first) h.extractor.on_message(drive(t, 0.01f * t, 1));
      h.extractor.on_message(feedback(t, 0.02f * t, 1));
      if (!drive_first) h.extractor.on_message(drive(t, 0.01f * t, 1));
    }
    h.extractor.advance_to(1000 * kMs);
    return h.rows;
  };
  const auto a = run(true);
  const auto b = run(false);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].values.size(), b[i].values.size());
    for (std::size_t j = 0; j < a[i].values.size(); ++j) {
      const double x = a[i].values[j], y = b[i].values[j];
      EXPECT_TRUE((std::isnan(x) && std::isnan(y)) || x == y) << i << " " << j;
    }
  }
}

}  // namespace faultbench::diagnosis

namespace faultbench::diagnosis {
namespace {

robots::TopicMessage imu_pitched(std::int64_t t_ms, double pitch) {
  robots::Imu m;
  m.orientation = {0.0, std::sin(pitch / 2), 0.0, std::cos(pitch / 2)};  // about y
  return {topics::kImu, t_ms * kMs, m};
}

robots::TopicMessage amcl_at(std::int64_t t_ms, double x, double y) {
  robots::PoseWithCovarianceStamped m;
  m.pose.pose.position.x = x;
  m.pose.pose.position.y = y;
  m.pose.pose.orientation.w = 1.0;
  return {topics::kAmclPose, t_ms * kMs, m};
}

}  // namespace

// A robot held at one place of its route: the pitch there is learnt from the first ticks, and a
// later tilt shows as the difference, until the place is no longer known.
TEST(FeatureExtractor, TheRouteResidualIsThePitchAgainstEarlierPassesOfTheSamePlace) {
  // Delay 5 s, 6 records a cell, pose valid 1 s; the robot stands still, so one pass is all
  // the cell gets (the rule of two passes is route_reference_test's).
  FeatureParams params;
  params.route.min_passes = 1;
  Harness h(FeatureSetKind::kExtended, params);
  const double level = 0.004, tilted = 0.014;
  std::optional<FeatureRow> predicted;
  for (int t = 0; t <= 14000; t += 20) {
    if (t == 5000) predicted = h.extractor.row_at(5000 * kMs);
    h.extractor.on_message(imu_pitched(t, t < 10000 ? level : tilted));
    if (t % 100 == 0 && t <= 12000) h.extractor.on_message(amcl_at(t, 1.0, 2.0));
  }
  h.extractor.advance_to(14000 * kMs);
  auto at = [&](int t_ms) {
    return h.at(static_cast<std::size_t>(t_ms / 100), "imu_pitch_route_residual");
  };
  ASSERT_EQ(h.rows[49].time_ns, 4900 * kMs);
  EXPECT_TRUE(std::isnan(at(4900)));  // nothing old enough yet
  EXPECT_NEAR(at(5000), 0.0, 1e-12);
  EXPECT_NEAR(at(9500), 0.0, 1e-12);
  EXPECT_NEAR(at(11500), tilted - level, 1e-9);  // the cell kept its first six ticks
  EXPECT_TRUE(std::isnan(at(13500)));            // amcl_pose 1.5 s old: no place
  ASSERT_TRUE(predicted.has_value());
  const std::size_t column = h.column("imu_pitch_route_residual");
  EXPECT_EQ(predicted->values[column], h.rows[50].values[column]);  // row_at sees the next tick
}

}  // namespace faultbench::diagnosis
