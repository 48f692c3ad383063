// One regression test per shipped scenario: the base cases complete their laps with bounded
// localisation error, and each fault shows its physical signature after its onset and not
// before. Each reads its mission as the fixture scenario.RecordMission.<name> recorded it, once
// per ctest run: 150 s (the fault comes after two laps, at about 36 s).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "recorded_run.h"

namespace faultbench::scenarios {

namespace {

constexpr double kDuration = FAULTBENCH_MISSION_SECONDS;  // s, as recorded

double abs_current(const robots::Feedback& f, int side) {
  return std::abs(f.drivers[side].current);
}

double yaw_variance(const robots::Odometry& o) { return o.pose.covariance[35]; }

// Mean signed current (A) of a side while both sides drive forward (out of the turns).
double mean_forward_current(const RecordedRun& run, int side, double t0, double t1) {
  double sum = 0.0;
  int n = 0;
  for (const auto& s : run.feedback) {
    const auto& d = s.msg.drivers;
    if (s.t < t0 || s.t >= t1 || d[0].measured_velocity < 3.0 || d[1].measured_velocity < 3.0) {
      continue;
    }
    sum += d[side].current;
    ++n;
  }
  return n ? sum / n : 0.0;
}

// Standard deviation (m/s^2) of the IMU's vertical acceleration over [t0, t1).
double vertical_vibration(const RecordedRun& run, double t0, double t1) {
  const auto az = [](const robots::Imu& i) { return i.linear_acceleration.z; };
  const double mean = mean_over(run.imu, t0, t1, az);
  return std::sqrt(mean_over(
      run.imu, t0, t1, [&](const robots::Imu& i) { return (az(i) - mean) * (az(i) - mean); }));
}

constexpr double kAccelNoise = 0.03;  // m/s^2, robots/jackal.yaml imu.accel_noise

// Expects every waypoint of every completed lap to have been reached, in order.
void expect_every_waypoint_reached(const RecordedRun& run) {
  const char* order[] = {"WP2", "WP3", "WP4", "WP1"};
  ASSERT_GE(run.summary.arrivals.size(), 4u * run.summary.laps);
  for (std::size_t i = 0; i < run.summary.arrivals.size(); ++i) {
    EXPECT_EQ(run.summary.arrivals[i].waypoint, order[i % 4]) << "arrival " << i;
  }
}

}  // namespace

TEST(BaselineScenario, CompletesItsLapsWithBoundedLocalisationError) {
  const RecordedRun run = read_recorded("baseline_jackal");
  // About 19 s a lap at move_base's 0.5 m/s.
  EXPECT_GE(run.summary.laps, 6);
  EXPECT_EQ(run.summary.goals_aborted, 0);
  expect_every_waypoint_reached(run);
  EXPECT_LT(run.summary.localisation_error_mean, 0.03);
  EXPECT_LT(run.summary.localisation_error_max, 0.10);
  EXPECT_TRUE(run.summary.faults.empty());
}

// A chassis driving on a flat floor shakes the IMU no more than its own noise: on flat
// cylinders the contact point jumped across the tread whenever the chassis rolled through level,
// and the rocking gave 0.42 m/s^2 (0.60 weighted), 14x the noise (docs/robot.md). Measured with
// the crowned tread on contact wheels: 0.031 and 0.036 m/s^2 (hinged wheel bodies 0.031 and 0.040,
// a 20 Hz trace of 0.026 under the payload).
TEST(BaselineScenario, TheImuShakesNoMoreThanItsOwnNoise) {
  for (const char* name : {"baseline_jackal", "weightedbaseline_jackal"}) {
    const RecordedRun run = read_recorded(name);
    const double shaking = vertical_vibration(run, 5.0, kDuration);  // after the spawn's drop
    EXPECT_GT(shaking, 0.8 * kAccelNoise) << name;
    EXPECT_LT(shaking, 1.5 * kAccelNoise) << name;
  }
}

TEST(WeightedBaselineScenario, CompletesItsLapsAndDrawsMoreCurrent) {
  const RecordedRun weighted = read_recorded("weightedbaseline_jackal");
  const RecordedRun baseline = read_recorded("baseline_jackal");
  EXPECT_GE(weighted.summary.laps, 6);
  EXPECT_EQ(weighted.summary.goals_aborted, 0);
  expect_every_waypoint_reached(weighted);
  EXPECT_LT(weighted.summary.localisation_error_max, 0.10);
  // 5 kg more on the tyres (+26 % load): more rolling resistance, and more scrub in the turns,
  // so more current on both sides.
  for (int side : {0, 1}) {
    const auto current = [side](const robots::Feedback& f) { return abs_current(f, side); };
    EXPECT_GT(mean_over(weighted.feedback, 0, kDuration, current),
              1.05 * mean_over(baseline.feedback, 0, kDuration, current))
        << "side " << side;
  }
}

TEST(FlatyreScenario, RightWheelShrinksPullsAndDrawsMoreCurrentAfterOnset) {
  const RecordedRun run = read_recorded("flatyre_jackal");
  const double onset = run.onset();
  const double flat = onset + 10.0;  // deflation_time
  for (const auto& s : run.truth) {
    for (const auto& w : s.msg.wheels) {
      if (w.joint != "front_right_wheel") continue;
      // The truth at t follows the step that began at t - 2 ms, which used that time's radius.
      if (s.t < onset) {
        EXPECT_DOUBLE_EQ(w.radius, 0.098);
      } else if (s.t > flat + 0.001) {
        EXPECT_NEAR(w.radius, 0.098 * (1 - 0.06), 1e-12);
      }
    }
  }
  // To hold its course the controller must now drive the right side faster than before.
  const auto differential = [](const robots::Drive& d) { return d.drivers[1] - d.drivers[0]; };
  EXPECT_GT(mean_over(run.cmd_drive, flat, kDuration, differential),
            mean_over(run.cmd_drive, 0, onset, differential) + 0.05);
  // Driving forward, the right motor now also works against the flat tyre's rolling
  // resistance and the scrub between its two wheels of different radius.
  EXPECT_GT(mean_forward_current(run, 1, flat, kDuration),
            mean_forward_current(run, 1, 0, onset) + 0.5);
  // The front-right corner sinks with its tyre: the chassis, and the IMU on it, pitch nose down.
  const auto pitch = [](const robots::Imu& m) {
    const auto& q = m.orientation;
    return std::asin(std::clamp(2.0 * (q.w * q.y - q.z * q.x), -1.0, 1.0));
  };
  EXPECT_GT(mean_over(run.imu, flat, kDuration, pitch),
            mean_over(run.imu, 0, onset, pitch) + 0.008);
  EXPECT_GE(run.summary.laps, 6);
}

// A soft tyre does not quieten the chassis: on flat cylinders the rocking stopped about 8 s
// into the deflation, once the chassis rested on three wheels, and a learner took the silence
// for the fault. Now the IMU shakes by its noise before, during and after.
TEST(FlatyreScenario, TheDeflationLeavesTheImuNoiseAsItWas) {
  const RecordedRun run = read_recorded("flatyre_jackal");
  const double onset = run.onset();
  const double before = vertical_vibration(run, 5.0, onset);
  for (const auto& [t0, t1] :
       {std::pair{onset, onset + 10.0}, std::pair{onset + 10.0, kDuration}}) {
    const double after = vertical_vibration(run, t0, t1);
    EXPECT_GT(after, 0.8 * before) << t0 << " to " << t1 << " s";
    EXPECT_LT(after, 1.25 * before) << t0 << " to " << t1 << " s";
  }
  EXPECT_LT(before, 1.5 * kAccelNoise);
}

TEST(ImuInterceptScenario, ImuFallsSilentAndTheEkfYawCovarianceGrows) {
  const RecordedRun run = read_recorded("imuIntercept_jackal");
  const double onset = run.onset();
  const auto before = std::count_if(run.imu_times.begin(), run.imu_times.end(),
                                    [&](double t) { return t < onset; });
  EXPECT_NEAR(static_cast<double>(before), onset * 50.0, 2.0);
  EXPECT_EQ(static_cast<std::size_t>(before), run.imu_times.size()) << "imu/data after onset";
  const double var_before = mean_over(run.filtered, onset - 10, onset, yaw_variance);
  const double var_end = mean_over(run.filtered, kDuration - 5, kDuration, yaw_variance);
  EXPECT_GT(var_end, 100.0 * var_before);
  // The mission goes on with wheel odometry and the lidar.
  EXPECT_GE(run.summary.laps, 6);
}

TEST(LidarInterceptScenario, ScansStopAndLocalisationErrorGrows) {
  const RecordedRun run = read_recorded("lidarIntercept_jackal");
  const double onset = run.onset();
  ASSERT_FALSE(run.scan_times.empty());
  EXPECT_LT(run.scan_times.back(), onset);
  EXPECT_NEAR(static_cast<double>(run.scan_times.size()), onset * 10.0, 1.0);
  EXPECT_GT(run.summary.localisation_error_mean_after_fault,
            3.0 * run.summary.localisation_error_mean_before_fault);
}

TEST(OdomDriftScenario, WheelOdometryDivergesFromGroundTruthAfterOnset) {
  const RecordedRun run = read_recorded("odomDrift_jackal");
  const double onset = run.onset();
  // The ratio of wheel-odometry speed to true speed, over the straight-line driving.
  const auto speed_ratio = [&](double t0, double t1) {
    double odom = 0.0, truth = 0.0;
    for (std::size_t i = 0; i < std::min(run.wheel_odom.size(), run.ground_truth.size()); ++i) {
      if (run.wheel_odom[i].t < t0 || run.wheel_odom[i].t >= t1) continue;
      odom += std::abs(run.wheel_odom[i].msg.twist.twist.linear.x);
      truth += std::abs(run.ground_truth[i].msg.twist.twist.linear.x);
    }
    return odom / truth;
  };
  EXPECT_NEAR(speed_ratio(5, onset), 1.0, 0.03);
  // Left scale error 0.002/s: +0.16 at 80 s after onset, so the mean speed reads ~+8 %.
  EXPECT_GT(speed_ratio(onset + 70, onset + 90), 1.05);
}

namespace {

// A side's encoder speed against the true speed of its wheels (their mean, as the encoder model
// sees them), summed over the truth's samples in [t0, t1) at which the side drives forward
// faster than 3 rad/s, each with the feedback message of its time: 1 for a sound encoder,
// whatever the tyre's radius.
double encoder_over_truth(const RecordedRun& run, int side, double t0, double t1) {
  const std::string prefix = side == 0 ? "_left_" : "_right_";
  double encoder = 0.0, truth = 0.0;
  for (const auto& s : run.truth) {
    if (s.t < t0 || s.t >= t1) continue;
    double sum = 0.0;
    int n = 0;
    for (const auto& w : s.msg.wheels) {
      if (w.joint.find(prefix) == std::string::npos) continue;
      sum += w.angular_velocity;
      ++n;
    }
    if (n == 0 || sum / n < 3.0) continue;
    const auto f = std::lower_bound(run.feedback.begin(), run.feedback.end(), s.t - 0.005,
                                    [](const auto& x, double t) { return x.t < t; });
    if (f == run.feedback.end() || f->t > s.t + 0.005) continue;
    encoder += f->msg.drivers[side].measured_velocity;
    truth += sum / n;
  }
  return encoder / truth;
}

}  // namespace

// Two faults at once, each with its own signature from its own onset: the front-right tyre
// goes down after lap 1 exactly as in flatyre_jackal, and at 24 s, while it does, the left encoder
// alone starts to over-read, as in odomDrift_jackal; the tyre leaves the encoders true.
TEST(DriftDuringDeflationScenario, TheTyreGoesDownFirstAndTheLeftEncoderDriftsFromItsOwnOnset) {
  const RecordedRun run = read_recorded("drift_during_deflation_jackal");
  ASSERT_EQ(run.summary.faults.size(), 2u);
  ASSERT_TRUE(run.summary.faults[0].onset && run.summary.faults[1].onset);
  const double tyre = *run.summary.faults[0].onset;
  const double flat = tyre + 10.0;  // deflation_time
  const double drift = *run.summary.faults[1].onset;
  EXPECT_EQ(run.summary.faults[0].type, "deflated_tyre");
  EXPECT_EQ(run.summary.faults[1].type, "odometry_drift");
  EXPECT_GT(drift, tyre) << "the drift starts while the tyre deflates";
  EXPECT_LT(drift, flat) << "the drift starts while the tyre deflates";
  for (const auto& s : run.truth) {
    for (const auto& w : s.msg.wheels) {
      if (w.joint != "front_right_wheel") continue;
      if (s.t < tyre) {
        EXPECT_DOUBLE_EQ(w.radius, 0.098);
      } else if (s.t > flat + 0.001) {
        EXPECT_NEAR(w.radius, 0.098 * (1 - 0.06), 1e-12);
      }
    }
  }
  // Before the drift both encoders read their wheels' true speed, deflating tyre or not.
  for (int side : {0, 1}) {
    EXPECT_NEAR(encoder_over_truth(run, side, 5.0, tyre), 1.0, 0.005) << side;
    EXPECT_NEAR(encoder_over_truth(run, side, tyre, drift), 1.0, 0.005) << side;
  }
  // Left scale error 0.002/s: (1 + 0.002 t) over 70-90 s after the drift's onset, 1.16 (1.1612
  // measured; before it 1.0001 and 1.0003).
  EXPECT_NEAR(encoder_over_truth(run, 0, drift + 70.0, drift + 90.0), 1.16, 0.005);
  EXPECT_NEAR(encoder_over_truth(run, 1, drift + 70.0, drift + 90.0), 1.0, 0.005);
  // The controller holds the course on the flat tyre: the right side is driven faster (1.97
  // against 1.49 rad/s measured, the drift's odometry error corrected by the lidar).
  const auto differential = [](const robots::Drive& d) { return d.drivers[1] - d.drivers[0]; };
  EXPECT_GT(mean_over(run.cmd_drive, flat, kDuration, differential),
            mean_over(run.cmd_drive, 0, tyre, differential) + 0.05);
}

TEST(UnseenObstacleScenario, RobotStallsAtTheObstacleWithWheelsTurningAndGoalsAbort) {
  const RecordedRun run = read_recorded("unseenObstacle_jackal");
  const double onset = run.onset();
  ASSERT_FALSE(run.truth.empty());
  const auto& last = run.truth.back().msg;
  ASSERT_EQ(last.X_WO.size(), 1u);
  // The fault acts from the robot's first contact with the bag, a few seconds after it landed
  // on the leg ahead: there the robot touches it (half the chassis plus half the bag apart).
  ASSERT_EQ(run.summary.faults.size(), 1u);
  ASSERT_TRUE(run.summary.faults[0].injected.has_value());
  const double injected = *run.summary.faults[0].injected;
  EXPECT_GT(onset, injected + 0.5);
  EXPECT_LT(onset, injected + 5.0);
  const auto at_contact = std::find_if(run.truth.begin(), run.truth.end(),
                                       [onset](const auto& s) { return s.t >= onset; });
  ASSERT_NE(at_contact, run.truth.end());
  ASSERT_EQ(at_contact->msg.X_WO.size(), 1u);
  const Eigen::Vector3d robot = at_contact->msg.X_WB.translation();
  const Eigen::Vector3d bag = at_contact->msg.X_WO[0].translation();
  EXPECT_LT(std::hypot(robot.x() - bag.x(), robot.y() - bag.y()), 0.45);
  EXPECT_GT(std::hypot(robot.x() - bag.x(), robot.y() - bag.y()), 0.2);
  // Stuck against the bag (mid-way between WP1 and WP2) for the rest of the run.
  const Eigen::Vector3d p = last.X_WB.translation(), o = last.X_WO[0].translation();
  EXPECT_LT(std::hypot(p.x() - o.x(), p.y() - o.y()), 0.6);
  EXPECT_LT(last.v_WB.head<2>().norm(), 0.05);
  EXPECT_EQ(run.summary.laps, 2);
  // The wheels still turn at times while the robot does not move: it keeps trying.
  bool spinning_in_place = false;
  for (const auto& s : run.truth) {
    if (s.t > onset + 30 && s.msg.v_WB.head<2>().norm() < 0.02 &&
        std::abs(s.msg.wheels[0].angular_velocity) > 1.0) {
      spinning_in_place = true;
    }
  }
  EXPECT_TRUE(spinning_in_place);
  bool aborted_before = false, aborted_after = false;
  for (const auto& s : run.status) {
    for (const auto& g : s.msg.status_list) {
      if (g.status != robots::GoalStatus::kAborted) continue;
      (s.t < onset ? aborted_before : aborted_after) = true;
    }
  }
  EXPECT_FALSE(aborted_before);
  EXPECT_TRUE(aborted_after);
}

}  // namespace faultbench::scenarios
