#include "sim/nav/scan_matcher.h"

#include <gtest/gtest.h>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "base/random.h"
#include "tests/sim/nav/arena_scans.h"

namespace faultbench::sim::nav {
namespace {

using test_support::bench_arena;
using test_support::cast_scan;
using test_support::LidarModel;
using test_support::view_of;

using std::numbers::pi;
// The lidar sits 12 cm ahead of the base origin.
constexpr Pose2 kX_BL{0.12, 0.0, 0.0};
// Poses spread over the arena, clear of the crates, each seeing walls and a crate.
constexpr std::array<Pose2, 4> kTruePoses = {
    {{0.4, -0.3, 0.5}, {-0.8, 0.9, -2.0}, {0.9, -1.0, 3.0}, {-0.2, 0.1, -0.7}}};
// A guess 25 cm and 0.1 rad off the truth.
constexpr Pose2 kGuessError{0.2, -0.15, 0.1};

Pose2 offset(const Pose2& X, const Pose2& error) {
  return {X.x + error.x, X.y + error.y, wrap_angle(X.yaw + error.yaw)};
}

void expect_pose_near(const Pose2& actual, const Pose2& expected, double tol_xy, double tol_yaw) {
  EXPECT_NEAR(actual.x, expected.x, tol_xy);
  EXPECT_NEAR(actual.y, expected.y, tol_xy);
  EXPECT_NEAR(wrap_angle(actual.yaw - expected.yaw), 0.0, tol_yaw);
}

TEST(ScanMatcher, RecoversTheTruePoseFromAnOffsetGuess) {
  const KnownMap map = bench_arena();
  const ScanMatcher matcher(map, ScanMatcherConfig{});
  const LidarModel lidar;
  for (const Pose2& truth : kTruePoses) {
    SCOPED_TRACE(testing::Message() << "truth " << truth.x << " " << truth.y << " " << truth.yaw);
    const std::vector<float> ranges = cast_scan(map, truth, kX_BL, lidar);
    const ScanMatch m = matcher.match(view_of(lidar, ranges), kX_BL, offset(truth, kGuessError));
    ASSERT_TRUE(m.converged);
    expect_pose_near(m.X_MB, truth, 0.01, 0.005);
    EXPECT_GE(m.inliers, ScanMatcherConfig{}.min_inliers);
    EXPECT_LT(m.rms_residual, 1e-3);
  }
}

TEST(ScanMatcher, RecoversTheTruePoseUnderGaussianRangeNoise) {
  const KnownMap map = bench_arena();
  const ScanMatcher matcher(map, ScanMatcherConfig{});
  const LidarModel lidar;
  base::Rng rng(1234);
  for (const Pose2& truth : kTruePoses) {
    std::vector<float> ranges = cast_scan(map, truth, kX_BL, lidar);
    for (float& r : ranges) r = static_cast<float>(r + rng.normal(0.0, 0.01));
    const ScanMatch m = matcher.match(view_of(lidar, ranges), kX_BL, offset(truth, kGuessError));
    ASSERT_TRUE(m.converged);
    expect_pose_near(m.X_MB, truth, 0.02, 0.01);
    // The residuals are the range noise seen along the face normals: about 1 cm rms.
    EXPECT_GT(m.rms_residual, 0.005);
    EXPECT_LT(m.rms_residual, 0.02);
  }
}

TEST(ScanMatcher, AllNanOrAllInfScanDoesNotConverge) {
  const ScanMatcher matcher(bench_arena(), ScanMatcherConfig{});
  const LidarModel lidar;
  const Pose2 guess{0.4, -0.3, 0.5};
  for (float value :
       {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity(),
        -std::numeric_limits<float>::infinity()}) {
    const std::vector<float> ranges(lidar.beams, value);
    const ScanMatch m = matcher.match(view_of(lidar, ranges), kX_BL, guess);
    EXPECT_FALSE(m.converged);
    EXPECT_EQ(m.inliers, 0);
  }
  const std::vector<float> empty;
  EXPECT_FALSE(matcher.match(view_of(lidar, empty), kX_BL, guess).converged);
}

TEST(ScanMatcher, ScanWithEveryOtherBeamInvalidStillConverges) {
  // With point_stride 2 a pattern of dropped odd beams must not leave the matcher with nothing.
  const KnownMap map = bench_arena();
  const ScanMatcher matcher(map, ScanMatcherConfig{});
  const LidarModel lidar;
  const Pose2 truth = kTruePoses[0];
  for (int dropped_parity : {0, 1}) {
    std::vector<float> ranges = cast_scan(map, truth, kX_BL, lidar);
    for (int i = dropped_parity; i < lidar.beams; i += 2) {
      ranges[i] = std::numeric_limits<float>::quiet_NaN();
    }
    const ScanMatch m = matcher.match(view_of(lidar, ranges), kX_BL, offset(truth, kGuessError));
    ASSERT_TRUE(m.converged);
    expect_pose_near(m.X_MB, truth, 0.01, 0.005);
  }
}

TEST(ScanMatcher, ScanWithHalfTheFieldOfViewBlankedStillConverges) {
  const KnownMap map = bench_arena();
  const ScanMatcher matcher(map, ScanMatcherConfig{});
  const LidarModel lidar;
  for (const Pose2& truth : kTruePoses) {
    std::vector<float> ranges = cast_scan(map, truth, kX_BL, lidar);
    for (int i = 0; i < lidar.beams / 2; ++i) ranges[i] = std::numeric_limits<float>::infinity();
    const ScanMatch m = matcher.match(view_of(lidar, ranges), kX_BL, offset(truth, kGuessError));
    ASSERT_TRUE(m.converged);
    expect_pose_near(m.X_MB, truth, 0.01, 0.005);
  }
}

TEST(ScanMatcher, OnlyReturnsWithinTheRangeLimitsAreMatched) {
  // Limits of [1.5, 2.5] m on an exact scan, plus readings of the robot's own body at 0.3 m and
  // of nothing at 500 m: the inliers are exactly every second in-limit return.
  const KnownMap map = bench_arena();
  const ScanMatcher matcher(map, ScanMatcherConfig{});
  LidarModel lidar;
  lidar.range_min = 1.5;
  lidar.range_max = 2.5;
  const Pose2 truth = kTruePoses[0];
  std::vector<float> ranges = cast_scan(map, truth, kX_BL, lidar);
  for (int i = 0; i < lidar.beams; i += 5) ranges[i] = 0.3f;
  for (int i = 1; i < lidar.beams; i += 7) ranges[i] = 500.0f;
  int in_limits = 0;
  for (float r : ranges) in_limits += r >= 1.5f && r <= 2.5f;
  ASSERT_GT(in_limits, 100);
  const ScanMatch m = matcher.match(view_of(lidar, ranges), kX_BL, offset(truth, kGuessError));
  ASSERT_TRUE(m.converged);
  expect_pose_near(m.X_MB, truth, 0.01, 0.005);
  EXPECT_EQ(m.inliers, (in_limits + 1) / 2);
  EXPECT_LT(m.rms_residual, 1e-3);
}

TEST(ScanMatcher, CovarianceAgreesWithTheScatterOfNoisyMatches) {
  // 400 scans with 3 cm range noise: the reported covariance should describe the spread of the
  // matched poses, variances within a factor 1.5 and correlations (x-yaw, y-yaw are strong here)
  // within 0.2.
  const KnownMap map = bench_arena();
  const ScanMatcher matcher(map, ScanMatcherConfig{});
  const LidarModel lidar;
  const Pose2 truth = kTruePoses[2];
  const std::vector<float> exact = cast_scan(map, truth, kX_BL, lidar);
  base::Rng rng(99);
  constexpr int kScans = 400;
  Eigen::Matrix3d sample = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d reported = Eigen::Matrix3d::Zero();
  for (int k = 0; k < kScans; ++k) {
    std::vector<float> ranges = exact;
    for (float& r : ranges) r = static_cast<float>(r + rng.normal(0.0, 0.03));
    const ScanMatch m =
        matcher.match(view_of(lidar, ranges), kX_BL, offset(truth, {0.05, -0.05, 0.02}));
    ASSERT_TRUE(m.converged);
    const Eigen::Vector3d e(m.X_MB.x - truth.x, m.X_MB.y - truth.y,
                            wrap_angle(m.X_MB.yaw - truth.yaw));
    sample += e * e.transpose() / kScans;
    reported += m.covariance / kScans;
  }
  for (int i = 0; i < 3; ++i) {
    EXPECT_GT(reported(i, i), sample(i, i) / 1.5) << i;
    EXPECT_LT(reported(i, i), sample(i, i) * 1.5) << i;
    for (int j = i + 1; j < 3; ++j) {
      const auto correlation = [&](const Eigen::Matrix3d& C) {
        return C(i, j) / std::sqrt(C(i, i) * C(j, j));
      };
      EXPECT_NEAR(correlation(reported), correlation(sample), 0.2) << i << "," << j;
    }
  }
}

TEST(ScanMatcher, ObstacleMissingFromTheMapDoesNotPullTheMatch) {
  // The unseen obstacle: a box in the world the map does not know about.
  const KnownMap map = bench_arena();
  KnownMap world = map;
  world.boxes.push_back({"unseen", -1.0, 1.2, 0.25, 0.25, 0.3});
  const ScanMatcher matcher(map, ScanMatcherConfig{});
  const LidarModel lidar;
  const Pose2 truth = kTruePoses[0];
  const std::vector<float> ranges = cast_scan(world, truth, kX_BL, lidar);
  const ScanMatch m = matcher.match(view_of(lidar, ranges), kX_BL, offset(truth, kGuessError));
  ASSERT_TRUE(m.converged);
  expect_pose_near(m.X_MB, truth, 0.01, 0.005);
}

TEST(ScanMatcher, HuberWeightingLimitsThePullOfAnUnmappedObjectInsideTheGate) {
  // A 1.2 m long bin 12 cm in front of the east wall hides part of it; its points fall inside
  // the gate of the wall. Least squares (an unreachable Huber threshold) is pulled towards the
  // bin; Huber weighting must at least halve that error.
  const KnownMap map = bench_arena();
  KnownMap world = map;
  world.boxes.push_back({"bin", 2.2 - 0.12 - 0.05, -0.3, 0.05, 0.6, 0.0});
  const LidarModel lidar;
  const Pose2 truth = kTruePoses[0];
  const std::vector<float> ranges = cast_scan(world, truth, kX_BL, lidar);
  const auto position_error = [&](double huber_threshold) {
    ScanMatcherConfig config;
    config.huber_threshold = huber_threshold;
    const ScanMatch m =
        ScanMatcher(map, config).match(view_of(lidar, ranges), kX_BL, offset(truth, kGuessError));
    EXPECT_TRUE(m.converged);
    return std::hypot(m.X_MB.x - truth.x, m.X_MB.y - truth.y);
  };
  const double least_squares = position_error(1e9);
  const double huber = position_error(ScanMatcherConfig{}.huber_threshold);
  EXPECT_GT(least_squares, 0.03);
  EXPECT_LT(huber, 0.5 * least_squares);
}

TEST(ScanMatcher, LidarMountedBackwardsIsHandledThroughX_BL) {
  const KnownMap map = bench_arena();
  const ScanMatcher matcher(map, ScanMatcherConfig{});
  const LidarModel lidar;
  const Pose2 X_BL{-0.1, 0.05, pi};
  const Pose2 truth = kTruePoses[2];
  const std::vector<float> ranges = cast_scan(map, truth, X_BL, lidar);
  const ScanMatch m = matcher.match(view_of(lidar, ranges), X_BL, offset(truth, kGuessError));
  ASSERT_TRUE(m.converged);
  expect_pose_near(m.X_MB, truth, 0.01, 0.005);
}

TEST(ScanMatcher, CorridorLeavesTheAlongAxisUnconstrainedAndDoesNotConverge) {
  // Two parallel 200 m walls: nothing fixes x, so no match may claim convergence.
  KnownMap corridor;
  corridor.boxes = {{"left", 0.0, 1.05, 100.0, 0.05, 0.0}, {"right", 0.0, -1.05, 100.0, 0.05, 0.0}};
  const ScanMatcher matcher(corridor, ScanMatcherConfig{});
  const LidarModel lidar;
  const Pose2 truth{0.0, 0.2, 0.1};
  const std::vector<float> ranges = cast_scan(corridor, truth, kX_BL, lidar);
  const ScanMatch m = matcher.match(view_of(lidar, ranges), kX_BL, offset(truth, kGuessError));
  EXPECT_FALSE(m.converged);
}

TEST(MapLocaliser, CorrectsAKnownOdometryDriftToTheTruth) {
  // The odom frame starts on the map frame, then odometry drifts: the EKF reports
  // X_OB = D * X_MB_true. The localiser must find X_MO = inverse(D).
  const KnownMap map = bench_arena();
  MapLocaliser localiser(map, ScanMatcherConfig{});
  const LidarModel lidar;
  const Pose2 D{0.15, -0.1, 0.06};
  const Pose2 truth = kTruePoses[0];
  const std::vector<float> ranges = cast_scan(map, truth, kX_BL, lidar);
  ASSERT_TRUE(localiser.update(view_of(lidar, ranges), kX_BL, compose(D, truth)));
  EXPECT_EQ(localiser.consecutive_failures(), 0);
  expect_pose_near(localiser.X_MB(compose(D, truth)), truth, 1e-3, 1e-3);
  expect_pose_near(localiser.X_MO(), inverse(D), 1e-3, 1e-3);
  // The correction holds for later odometry poses with the same drift, before any new scan.
  const Pose2 later = kTruePoses[1];
  expect_pose_near(localiser.X_MB(compose(D, later)), later, 1e-3, 1e-3);
}

TEST(MapLocaliser, KeepsItsCorrectionWhenScansAreAllNanOrAllInf) {
  const Pose2 X_MO0{0.05, -0.02, 0.01};
  MapLocaliser localiser(bench_arena(), ScanMatcherConfig{}, X_MO0);
  const LidarModel lidar;
  const std::vector<float> nans(lidar.beams, std::numeric_limits<float>::quiet_NaN());
  const std::vector<float> infs(lidar.beams, std::numeric_limits<float>::infinity());
  EXPECT_FALSE(localiser.update(view_of(lidar, nans), kX_BL, kTruePoses[0]));
  EXPECT_FALSE(localiser.update(view_of(lidar, infs), kX_BL, kTruePoses[0]));
  EXPECT_EQ(localiser.consecutive_failures(), 2);
  EXPECT_EQ(localiser.X_MO().x, X_MO0.x);
  EXPECT_EQ(localiser.X_MO().y, X_MO0.y);
  EXPECT_EQ(localiser.X_MO().yaw, X_MO0.yaw);
}

TEST(MapLocaliser, RefusesACorrectionLargerThanTheAllowedJump) {
  const KnownMap map = bench_arena();
  ScanMatcherConfig config;
  config.max_correction_xy = 0.1;
  MapLocaliser localiser(map, config);
  const LidarModel lidar;
  const Pose2 truth = kTruePoses[0];
  const std::vector<float> ranges = cast_scan(map, truth, kX_BL, lidar);
  // The match converges (0.25 m from the guess), but the jump exceeds 0.1 m.
  EXPECT_FALSE(localiser.update(view_of(lidar, ranges), kX_BL, offset(truth, kGuessError)));
  EXPECT_TRUE(localiser.last_match().converged);
  EXPECT_EQ(localiser.consecutive_failures(), 1);
  EXPECT_EQ(localiser.X_MO().x, 0.0);
  EXPECT_EQ(localiser.X_MO().y, 0.0);
  EXPECT_EQ(localiser.X_MO().yaw, 0.0);
}

TEST(MapLocaliser, GainAppliesThatFractionOfTheCorrection) {
  const KnownMap map = bench_arena();
  ScanMatcherConfig config;
  config.correction_gain = 0.5;
  MapLocaliser localiser(map, config);
  const LidarModel lidar;
  const Pose2 D{0.12, 0.08, -0.05};
  const Pose2 truth = kTruePoses[3];
  const std::vector<float> ranges = cast_scan(map, truth, kX_BL, lidar);
  ASSERT_TRUE(localiser.update(view_of(lidar, ranges), kX_BL, compose(D, truth)));
  const Pose2 full = inverse(D);
  expect_pose_near(localiser.X_MO(), {0.5 * full.x, 0.5 * full.y, 0.5 * full.yaw}, 1e-4, 1e-4);
}

}  // namespace
}  // namespace faultbench::sim::nav
