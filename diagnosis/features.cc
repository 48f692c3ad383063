#include "diagnosis/features.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <limits>
#include <optional>
#include <unordered_map>

#include "base/error.h"
#include "base/sim_time.h"
#include "robots/topics.h"

namespace faultbench::diagnosis {

namespace {

namespace topics = robots::topics;
using robots::AnyMessage;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A number read from a message of type M, NaN when the topic carries another type.
template <class M, class F>
double field(const AnyMessage& m, F f) {
  const M* p = std::get_if<M>(&m);
  return p ? static_cast<double>(f(*p)) : kNaN;
}

double yaw_of(const robots::Quaternion& q) {
  return std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
}

// The pitch of a ZYX (yaw, pitch, roll) rotation, as tf's getRPY gives it: positive nose down.
double pitch_of(const robots::Quaternion& q) {
  return std::asin(std::clamp(2.0 * (q.w * q.y - q.z * q.x), -1.0, 1.0));
}

// The roll of a ZYX (yaw, pitch, roll) rotation, as tf's getRPY gives it: positive left side up.
double roll_of(const robots::Quaternion& q) {
  return std::atan2(2.0 * (q.w * q.x + q.y * q.z), 1.0 - 2.0 * (q.x * q.x + q.y * q.y));
}

// The status code of the latest goal (largest goal stamp, the last on ties); NaN when none.
double latest_goal_status(const robots::GoalStatusArray& a) {
  const robots::GoalStatus* latest = nullptr;
  for (const auto& s : a.status_list) {
    if (latest == nullptr || s.goal_id.stamp_ns >= latest->goal_id.stamp_ns) latest = &s;
  }
  return latest ? static_cast<double>(latest->status) : kNaN;
}

bool valid_range(const robots::LaserScan& s, float r) {
  return std::isfinite(r) && r >= s.range_min && r <= s.range_max;
}

double scan_valid_fraction(const robots::LaserScan& s) {
  if (s.ranges.empty()) return kNaN;
  std::size_t valid = 0;
  for (float r : s.ranges) valid += valid_range(s, r) ? 1 : 0;
  return static_cast<double>(valid) / static_cast<double>(s.ranges.size());
}

double scan_min_range(const robots::LaserScan& s) {
  double best = kNaN;
  for (float r : s.ranges) {
    if (valid_range(s, r) && !(r >= best)) best = r;
  }
  return best;
}

// A number every message of one topic gives.
struct ChannelSpec {
  const char* name;
  const char* topic;
  double (*read)(const AnyMessage&);
};

const std::vector<ChannelSpec>& channel_specs() {
  using robots::Drive, robots::Odometry, robots::Imu, robots::LaserScan, robots::Feedback,
      robots::Status, robots::Twist, robots::GoalStatusArray, robots::PoseWithCovarianceStamped;
  static const std::vector<ChannelSpec> kChannels = {
      {"cmd_drive.left", topics::kCmdDrive,
       [](const AnyMessage& m) { return field<Drive>(m, [](auto& d) { return d.drivers[0]; }); }},
      {"cmd_drive.right", topics::kCmdDrive,
       [](const AnyMessage& m) { return field<Drive>(m, [](auto& d) { return d.drivers[1]; }); }},
      {"move_base_status.code", topics::kMoveBaseStatus,
       [](const AnyMessage& m) { return field<GoalStatusArray>(m, latest_goal_status); }},
      {"odom.x", topics::kOdometryFiltered,
       [](const AnyMessage& m) {
         return field<Odometry>(m, [](auto& o) { return o.pose.pose.position.x; });
       }},
      {"odom.y", topics::kOdometryFiltered,
       [](const AnyMessage& m) {
         return field<Odometry>(m, [](auto& o) { return o.pose.pose.position.y; });
       }},
      {"odom.yaw", topics::kOdometryFiltered,
       [](const AnyMessage& m) {
         return field<Odometry>(m, [](auto& o) { return yaw_of(o.pose.pose.orientation); });
       }},
      {"odom.vx", topics::kOdometryFiltered,
       [](const AnyMessage& m) {
         return field<Odometry>(m, [](auto& o) { return o.twist.twist.linear.x; });
       }},
      {"odom.wz", topics::kOdometryFiltered,
       [](const AnyMessage& m) {
         return field<Odometry>(m, [](auto& o) { return o.twist.twist.angular.z; });
       }},
      {"odom.cov_x", topics::kOdometryFiltered,
       [](const AnyMessage& m) {
         return field<Odometry>(m, [](auto& o) { return o.pose.covariance[0]; });
       }},
      {"odom.cov_yaw", topics::kOdometryFiltered,
       [](const AnyMessage& m) {
         return field<Odometry>(m, [](auto& o) { return o.pose.covariance[35]; });
       }},
      {"wheel_odom.vx", topics::kWheelOdom,
       [](const AnyMessage& m) {
         return field<Odometry>(m, [](auto& o) { return o.twist.twist.linear.x; });
       }},
      {"wheel_odom.wz", topics::kWheelOdom,
       [](const AnyMessage& m) {
         return field<Odometry>(m, [](auto& o) { return o.twist.twist.angular.z; });
       }},
      {"cmd_vel.vx", topics::kCmdVel,
       [](const AnyMessage& m) { return field<Twist>(m, [](auto& t) { return t.linear.x; }); }},
      {"cmd_vel.wz", topics::kCmdVel,
       [](const AnyMessage& m) { return field<Twist>(m, [](auto& t) { return t.angular.z; }); }},
      {"imu.wz", topics::kImu,
       [](const AnyMessage& m) {
         return field<Imu>(m, [](auto& i) { return i.angular_velocity.z; });
       }},
      {"imu.pitch", topics::kImu,
       [](const AnyMessage& m) {
         return field<Imu>(m, [](auto& i) { return pitch_of(i.orientation); });
       }},
      {"imu.roll", topics::kImu,
       [](const AnyMessage& m) {
         return field<Imu>(m, [](auto& i) { return roll_of(i.orientation); });
       }},
      {"imu.tilt_fr_bl", topics::kImu,
       [](const AnyMessage& m) {
         return field<Imu>(m, [](auto& i) {
           return (pitch_of(i.orientation) + roll_of(i.orientation)) / std::sqrt(2.0);
         });
       }},
      {"imu.tilt_fl_br", topics::kImu,
       [](const AnyMessage& m) {
         return field<Imu>(m, [](auto& i) {
           return (pitch_of(i.orientation) - roll_of(i.orientation)) / std::sqrt(2.0);
         });
       }},
      {"imu.ax", topics::kImu,
       [](const AnyMessage& m) {
         return field<Imu>(m, [](auto& i) { return i.linear_acceleration.x; });
       }},
      {"imu.ay", topics::kImu,
       [](const AnyMessage& m) {
         return field<Imu>(m, [](auto& i) { return i.linear_acceleration.y; });
       }},
      {"scan.valid_fraction", topics::kScan,
       [](const AnyMessage& m) { return field<LaserScan>(m, scan_valid_fraction); }},
      {"scan.min_range", topics::kScan,
       [](const AnyMessage& m) { return field<LaserScan>(m, scan_min_range); }},
      {"feedback.current_left", topics::kFeedback,
       [](const AnyMessage& m) {
         return field<Feedback>(m, [](auto& f) { return f.drivers[0].current; });
       }},
      {"feedback.current_right", topics::kFeedback,
       [](const AnyMessage& m) {
         return field<Feedback>(m, [](auto& f) { return f.drivers[1].current; });
       }},
      {"feedback.velocity_left", topics::kFeedback,
       [](const AnyMessage& m) {
         return field<Feedback>(m, [](auto& f) { return f.drivers[0].measured_velocity; });
       }},
      {"feedback.velocity_right", topics::kFeedback,
       [](const AnyMessage& m) {
         return field<Feedback>(m, [](auto& f) { return f.drivers[1].measured_velocity; });
       }},
      {"status.battery", topics::kStatus,
       [](const AnyMessage& m) {
         return field<Status>(m, [](auto& s) { return s.measured_battery; });
       }},
      {"status.drive_current", topics::kStatus,
       [](const AnyMessage& m) {
         return field<Status>(m, [](auto& s) { return s.drive_current; });
       }},
      {"amcl.x", topics::kAmclPose,
       [](const AnyMessage& m) {
         return field<PoseWithCovarianceStamped>(m, [](auto& p) { return p.pose.pose.position.x; });
       }},
      {"amcl.y", topics::kAmclPose,
       [](const AnyMessage& m) {
         return field<PoseWithCovarianceStamped>(m, [](auto& p) { return p.pose.pose.position.y; });
       }},
      {"amcl.yaw", topics::kAmclPose,
       [](const AnyMessage& m) {
         return field<PoseWithCovarianceStamped>(
             m, [](auto& p) { return yaw_of(p.pose.pose.orientation); });
       }},
      {"amcl.cov_x", topics::kAmclPose,
       [](const AnyMessage& m) {
         return field<PoseWithCovarianceStamped>(m, [](auto& p) { return p.pose.covariance[0]; });
       }},
  };
  return kChannels;
}

// How a feature is computed at the tick: a held channel value, a topic's message age or rate,
// a channel's sliding-window mean or standard deviation, the difference of two means, or a
// channel's mean minus its mean at the same place on earlier laps (route_reference.h), the place
// being the latest amcl_pose.
enum class Op { kHeld, kAge, kRate, kMean, kStd, kMeanDiff, kRouteResidual };

struct FeatureSpec {
  const char* name;
  const char* unit;
  const char* meaning;
  Op op;
  const char* a;  // channel (held, mean, std, first of a difference) or topic (age, rate)
  const char* b = nullptr;
};

const std::vector<FeatureSpec>& paper_specs() {
  static const std::vector<FeatureSpec> kSpecs = {
      {"cmd_drive_left", "rad/s", "left wheel command, cmd_drive drivers[0]", Op::kHeld,
       "cmd_drive.left"},
      {"cmd_drive_right", "rad/s", "right wheel command, cmd_drive drivers[1]", Op::kHeld,
       "cmd_drive.right"},
      {"move_base_status", "code",
       "actionlib status of the latest goal on move_base/status (1 active, 3 succeeded, 4 aborted)",
       Op::kHeld, "move_base_status.code"},
      {"odom_x", "m", "odometry/filtered pose x (odom frame)", Op::kHeld, "odom.x"},
      {"odom_y", "m", "odometry/filtered pose y (odom frame)", Op::kHeld, "odom.y"},
      {"odom_yaw", "rad", "odometry/filtered yaw (odom frame)", Op::kHeld, "odom.yaw"},
      {"odom_vx", "m/s", "odometry/filtered twist linear x", Op::kHeld, "odom.vx"},
      {"odom_wz", "rad/s", "odometry/filtered twist angular z", Op::kHeld, "odom.wz"},
      {"cmd_drive_age_s", "s", "time since the last cmd_drive", Op::kAge, topics::kCmdDrive},
      {"move_base_status_age_s", "s", "time since the last move_base/status", Op::kAge,
       topics::kMoveBaseStatus},
      {"odom_age_s", "s", "time since the last odometry/filtered", Op::kAge,
       topics::kOdometryFiltered},
  };
  return kSpecs;
}

const std::vector<FeatureSpec>& extended_only_specs() {
  static const std::vector<FeatureSpec> kSpecs = {
      {"imu_wz", "rad/s", "imu/data angular velocity z", Op::kHeld, "imu.wz"},
      {"imu_ax", "m/s^2", "imu/data linear acceleration x", Op::kHeld, "imu.ax"},
      {"imu_ay", "m/s^2", "imu/data linear acceleration y", Op::kHeld, "imu.ay"},
      {"imu_wz_std", "rad/s", "standard deviation of imu/data angular velocity z over the window",
       Op::kStd, "imu.wz"},
      {"imu_age_s", "s", "time since the last imu/data", Op::kAge, topics::kImu},
      {"imu_rate_hz", "Hz", "imu/data messages per second over the rate window", Op::kRate,
       topics::kImu},
      {"scan_valid_fraction", "1", "fraction of scan ranges finite and within range limits",
       Op::kHeld, "scan.valid_fraction"},
      {"scan_min_range", "m", "nearest valid scan range", Op::kHeld, "scan.min_range"},
      {"scan_age_s", "s", "time since the last scan", Op::kAge, topics::kScan},
      {"scan_rate_hz", "Hz", "scan messages per second over the rate window", Op::kRate,
       topics::kScan},
      {"amcl_age_s", "s", "time since the last accepted scan match (amcl_pose)", Op::kAge,
       topics::kAmclPose},
      {"amcl_cov_x", "m^2", "amcl_pose covariance of x", Op::kHeld, "amcl.cov_x"},
      {"odom_cov_yaw", "rad^2", "odometry/filtered pose covariance of yaw", Op::kHeld,
       "odom.cov_yaw"},
      {"current_left", "A", "mean left motor current (feedback) over the window", Op::kMean,
       "feedback.current_left"},
      {"current_right", "A", "mean right motor current (feedback) over the window", Op::kMean,
       "feedback.current_right"},
      {"current_right_minus_left", "A", "mean right minus mean left motor current", Op::kMeanDiff,
       "feedback.current_right", "feedback.current_left"},
      {"feedback_velocity_left", "rad/s", "left measured wheel velocity (feedback)", Op::kHeld,
       "feedback.velocity_left"},
      {"feedback_velocity_right", "rad/s", "right measured wheel velocity (feedback)", Op::kHeld,
       "feedback.velocity_right"},
      {"feedback_age_s", "s", "time since the last feedback", Op::kAge, topics::kFeedback},
      {"battery_v", "V", "battery voltage (status)", Op::kHeld, "status.battery"},
      {"drive_current", "A", "drive current (status)", Op::kHeld, "status.drive_current"},
      {"status_age_s", "s", "time since the last status", Op::kAge, topics::kStatus},
      {"cmd_drive_rate_hz", "Hz", "cmd_drive messages per second over the rate window", Op::kRate,
       topics::kCmdDrive},
      {"odom_rate_hz", "Hz", "odometry/filtered messages per second over the rate window",
       Op::kRate, topics::kOdometryFiltered},
      {"wheel_odom_rate_hz", "Hz",
       "jackal_velocity_controller/odom messages per second over the rate window", Op::kRate,
       topics::kWheelOdom},
      {"feedback_rate_hz", "Hz", "feedback messages per second over the rate window", Op::kRate,
       topics::kFeedback},
      {"cmd_drive_right_minus_left", "rad/s", "mean right minus mean left wheel command",
       Op::kMeanDiff, "cmd_drive.right", "cmd_drive.left"},
      {"residual_drive_left", "rad/s", "mean measured minus mean commanded left wheel velocity",
       Op::kMeanDiff, "feedback.velocity_left", "cmd_drive.left"},
      {"residual_drive_right", "rad/s", "mean measured minus mean commanded right wheel velocity",
       Op::kMeanDiff, "feedback.velocity_right", "cmd_drive.right"},
      {"residual_cmd_vel_vx", "m/s", "mean odometry/filtered vx minus mean cmd_vel linear x",
       Op::kMeanDiff, "odom.vx", "cmd_vel.vx"},
      {"residual_cmd_vel_wz", "rad/s", "mean odometry/filtered wz minus mean cmd_vel angular z",
       Op::kMeanDiff, "odom.wz", "cmd_vel.wz"},
      {"residual_wheel_filtered_wz", "rad/s", "mean wheel odometry wz minus mean filtered wz",
       Op::kMeanDiff, "wheel_odom.wz", "odom.wz"},
      {"residual_imu_wheel_wz", "rad/s", "mean imu/data wz minus mean wheel odometry wz",
       Op::kMeanDiff, "imu.wz", "wheel_odom.wz"},
      {"residual_cmd_vel_wheel_vx", "m/s", "mean wheel odometry vx minus mean cmd_vel linear x",
       Op::kMeanDiff, "wheel_odom.vx", "cmd_vel.vx"},
      {"imu_pitch_route_residual", "rad",
       "mean imu/data pitch minus its mean at the same place on earlier laps", Op::kRouteResidual,
       "imu.pitch"},
      {"imu_roll_route_residual", "rad",
       "mean imu/data roll minus its mean at the same place on earlier laps", Op::kRouteResidual,
       "imu.roll"},
      {"imu_tilt_fr_bl_route_residual", "rad",
       "tilt towards the front-right corner ((pitch + roll) / sqrt 2) minus its mean at the same "
       "place on earlier laps",
       Op::kRouteResidual, "imu.tilt_fr_bl"},
      {"imu_tilt_fl_br_route_residual", "rad",
       "tilt towards the front-left corner ((pitch - roll) / sqrt 2) minus its mean at the same "
       "place on earlier laps",
       Op::kRouteResidual, "imu.tilt_fl_br"},
  };
  return kSpecs;
}

std::vector<FeatureSpec> specs_of(FeatureSetKind kind) {
  if (kind == FeatureSetKind::kPaper) return paper_specs();
  // The extended set leaves out the pose: it says where the robot is on the route, not how it
  // is, and a tree that splits on it learns the training runs' places instead of their faults.
  std::vector<FeatureSpec> out;
  for (const FeatureSpec& s : paper_specs()) {
    const std::string name = s.name;
    if (name != "odom_x" && name != "odom_y" && name != "odom_yaw") out.push_back(s);
  }
  out.insert(out.end(), extended_only_specs().begin(), extended_only_specs().end());
  return out;
}

void require_params(const FeatureParams& p) {
  auto positive = [](double v, const char* key) {
    if (!(v > 0.0) || !std::isfinite(v)) {
      throw base::InputError(
          std::string("feature parameter ").append(key).append(" must be a positive number"));
    }
  };
  positive(p.tick_hz, "tick_hz");
  positive(p.rate_window_s, "rate_window_s");
  positive(p.residual_window_s, "residual_window_s");
  positive(p.route_pose_max_age_s, "route_pose_max_age_s");
}

// The first multiple of period at or after t.
std::int64_t ceil_to_multiple(std::int64_t t, std::int64_t period) {
  std::int64_t q = t / period;
  if (q * period < t) ++q;
  return q * period;
}

struct Sample {
  std::int64_t time_ns;
  double value;
};

}  // namespace

const char* feature_set_name(FeatureSetKind kind) {
  return kind == FeatureSetKind::kPaper ? "paper" : "extended";
}

FeatureSetKind parse_feature_set(const std::string& name) {
  if (name == "paper") return FeatureSetKind::kPaper;
  if (name == "extended") return FeatureSetKind::kExtended;
  throw base::InputError("unknown feature set '" + name + "' (paper, extended)");
}

std::vector<FeatureDefinition> feature_definitions(FeatureSetKind kind) {
  std::vector<FeatureDefinition> out;
  for (const FeatureSpec& s : specs_of(kind)) out.push_back({s.name, s.unit, s.meaning});
  return out;
}

std::set<std::string> feature_topics(FeatureSetKind kind) {
  std::set<std::string> out;
  for (const FeatureSpec& s : specs_of(kind)) {
    if (s.op == Op::kAge || s.op == Op::kRate) {
      out.insert(s.a);
      continue;
    }
    if (s.op == Op::kRouteResidual) out.insert(topics::kAmclPose);
    for (const ChannelSpec& c : channel_specs()) {
      if (c.name == std::string(s.a) || (s.b && c.name == std::string(s.b))) out.insert(c.topic);
    }
  }
  return out;
}

std::string feature_fingerprint(FeatureSetKind kind, const FeatureParams& params) {
  std::uint64_t hash = 14695981039346656037ull;
  auto mix = [&](const std::string& text) {
    for (unsigned char c : text) {
      hash ^= c;
      hash *= 1099511628211ull;
    }
    hash ^= 0xff;  // separator, so "ab"+"c" differs from "a"+"bc"
    hash *= 1099511628211ull;
  };
  for (const FeatureSpec& s : specs_of(kind)) {
    mix(s.name);
    mix(s.unit);
    mix(std::to_string(static_cast<int>(s.op)));
    mix(s.a);
    mix(s.b ? s.b : "");
  }
  char buf[64];
  const RouteReferenceParams& r = params.route;
  for (double p :
       {params.tick_hz, params.rate_window_s, params.residual_window_s, r.cell_m,
        static_cast<double>(r.heading_sectors), r.delay_s, static_cast<double>(r.records_per_cell),
        static_cast<double>(r.min_passes), r.pass_gap_s, params.route_pose_max_age_s}) {
    std::snprintf(buf, sizeof buf, "%.17g", p);
    mix(buf);
  }
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(hash));
  return std::string(feature_set_name(kind)).append("-").append(buf);
}

struct FeatureExtractor::State {
  // A feature resolved to channel and topic indexes.
  struct Feature {
    Op op;
    int a = -1, b = -1;
    int route = -1;  // index into routes (kRouteResidual)
  };
  struct Channel {
    double (*read)(const AnyMessage&);
    double held = kNaN;
    std::deque<Sample> window;  // (T - residual window, newest]
  };
  struct Topic {
    std::optional<std::int64_t> last_ns;
    std::deque<std::int64_t> times;  // within the rate window of the newest
    std::vector<int> channels;
  };

  FeatureSetKind kind;
  FeatureParams params;
  RowCallback on_row;
  std::vector<FeatureDefinition> definitions;
  std::vector<Feature> features;
  std::vector<Channel> channels;
  std::vector<Topic> topics;
  std::unordered_map<std::string, int> topic_index;
  std::vector<RouteReference> routes;
  int pose_x = -1, pose_y = -1, pose_yaw = -1, pose_topic = -1;  // the route's place: amcl_pose
  std::int64_t tick_ns = 0, rate_window_ns = 0, mean_window_ns = 0, pose_max_age_ns = 0;
  std::optional<std::int64_t> next_tick_ns;
  FeatureRow row;

  int topic_of(const std::string& name) {
    auto [it, added] = topic_index.emplace(name, static_cast<int>(topics.size()));
    if (added) topics.emplace_back();
    return it->second;
  }

  int channel_of(const std::string& name) {
    const auto& specs = channel_specs();
    for (std::size_t i = 0; i < specs.size(); ++i) {
      if (name == specs[i].name) return static_cast<int>(i);
    }
    return -1;
  }

  State(FeatureSetKind k, FeatureParams p, RowCallback cb)
      : kind(k), params(p), on_row(std::move(cb)), definitions(feature_definitions(k)) {
    require_params(params);
    tick_ns = base::period_ns(params.tick_hz);
    if (tick_ns <= 0) throw base::InputError("feature parameter tick_hz is too high");
    rate_window_ns = base::nanoseconds(params.rate_window_s);
    mean_window_ns = base::nanoseconds(params.residual_window_s);
    pose_max_age_ns = base::nanoseconds(params.route_pose_max_age_s);
    // Every channel has a slot (features refer to them by index); only the set's topics feed.
    const std::set<std::string> used = feature_topics(kind);
    for (const ChannelSpec& c : channel_specs()) {
      channels.push_back({c.read, kNaN, {}});
      if (used.count(c.topic)) {
        topics[topic_of(c.topic)].channels.push_back(static_cast<int>(channels.size() - 1));
      }
    }
    for (const FeatureSpec& s : specs_of(kind)) {
      Feature f{s.op, -1, -1, -1};
      if (s.op == Op::kAge || s.op == Op::kRate) {
        f.a = topic_of(s.a);
      } else {
        f.a = channel_of(s.a);
        if (s.b) f.b = channel_of(s.b);
      }
      if (s.op == Op::kRouteResidual) {
        f.route = static_cast<int>(routes.size());
        routes.emplace_back(params.route);
        pose_x = channel_of("amcl.x");
        pose_y = channel_of("amcl.y");
        pose_yaw = channel_of("amcl.yaw");
        pose_topic = topic_of(topics::kAmclPose);
      }
      features.push_back(f);
    }
    row.values.resize(features.size());
  }

  void take(const robots::TopicMessage& msg) {
    const auto it = topic_index.find(msg.topic);
    if (it == topic_index.end()) return;
    Topic& topic = topics[static_cast<std::size_t>(it->second)];
    topic.last_ns = msg.time_ns;
    topic.times.push_back(msg.time_ns);
    while (topic.times.front() <= msg.time_ns - rate_window_ns) topic.times.pop_front();
    for (int c : topic.channels) {
      Channel& ch = channels[static_cast<std::size_t>(c)];
      ch.held = ch.read(msg.message);
      ch.window.push_back({msg.time_ns, ch.held});
      while (ch.window.front().time_ns <= msg.time_ns - mean_window_ns) ch.window.pop_front();
    }
  }

  // Mean and population standard deviation of the finite samples in (now - window, now].
  void window_stats(const Channel& ch, std::int64_t now, double& mean, double& std_dev) const {
    double sum = 0.0, sum_sq = 0.0;
    int n = 0;
    for (const Sample& s : ch.window) {
      if (s.time_ns > now || s.time_ns <= now - mean_window_ns || !std::isfinite(s.value)) continue;
      sum += s.value;
      sum_sq += s.value * s.value;
      ++n;
    }
    mean = n > 0 ? sum / n : kNaN;
    std_dev = n > 1 ? std::sqrt(std::max(0.0, sum_sq / n - mean * mean)) : kNaN;
  }

  double mean_of(int c, std::int64_t now) const {
    double mean = kNaN, std_dev = kNaN;
    window_stats(channels[static_cast<std::size_t>(c)], now, mean, std_dev);
    return mean;
  }

  // The latest amcl_pose if it is at most the pose age limit old at now; else NaN.
  void route_pose(std::int64_t now, double& x, double& y, double& yaw) const {
    x = y = yaw = kNaN;
    const Topic& t = topics[static_cast<std::size_t>(pose_topic)];
    if (!t.last_ns || now - *t.last_ns > pose_max_age_ns) return;
    x = channels[static_cast<std::size_t>(pose_x)].held;
    y = channels[static_cast<std::size_t>(pose_y)].held;
    yaw = channels[static_cast<std::size_t>(pose_yaw)].held;
  }

  double route_residual(const Feature& f, std::int64_t now) const {
    double x = kNaN, y = kNaN, yaw = kNaN;
    route_pose(now, x, y, yaw);
    return mean_of(f.a, now) - routes[static_cast<std::size_t>(f.route)].mean_at(x, y, yaw);
  }

  // After a tick: its means join their places' references once old enough. Records due before
  // the next tick are committed now, so row_at between ticks sees what the next tick will.
  void learn_route(std::int64_t now) {
    if (routes.empty()) return;
    double x = kNaN, y = kNaN, yaw = kNaN;
    route_pose(now, x, y, yaw);
    for (const Feature& f : features) {
      if (f.op != Op::kRouteResidual) continue;
      RouteReference& route = routes[static_cast<std::size_t>(f.route)];
      route.record(now, x, y, yaw, mean_of(f.a, now));
      route.commit(now + tick_ns);
    }
  }

  double value(const Feature& f, std::int64_t now) const {
    switch (f.op) {
      case Op::kHeld:
        return channels[static_cast<std::size_t>(f.a)].held;
      case Op::kAge: {
        const Topic& t = topics[static_cast<std::size_t>(f.a)];
        return t.last_ns ? base::seconds(now - *t.last_ns) : kNaN;
      }
      case Op::kRate: {
        int n = 0;
        for (std::int64_t t : topics[static_cast<std::size_t>(f.a)].times) {
          n += (t <= now && t > now - rate_window_ns) ? 1 : 0;
        }
        return n / params.rate_window_s;
      }
      case Op::kMean:
        return mean_of(f.a, now);
      case Op::kStd: {
        double mean = kNaN, std_dev = kNaN;
        window_stats(channels[static_cast<std::size_t>(f.a)], now, mean, std_dev);
        return std_dev;
      }
      case Op::kMeanDiff:
        return mean_of(f.a, now) - mean_of(f.b, now);
      case Op::kRouteResidual:
        return route_residual(f, now);
    }
    return kNaN;
  }

  void fill(FeatureRow& out, std::int64_t now) const {
    out.time_ns = now;
    out.values.resize(features.size());
    for (std::size_t i = 0; i < features.size(); ++i) out.values[i] = value(features[i], now);
  }

  void emit(std::int64_t now) {
    fill(row, now);
    learn_route(now);
    if (on_row) on_row(row);
  }
};

FeatureExtractor::FeatureExtractor(FeatureSetKind kind, FeatureParams params, RowCallback on_row)
    : state_(std::make_unique<State>(kind, params, std::move(on_row))) {}

FeatureExtractor::~FeatureExtractor() = default;
FeatureExtractor::FeatureExtractor(FeatureExtractor&&) noexcept = default;
FeatureExtractor& FeatureExtractor::operator=(FeatureExtractor&&) noexcept = default;

void FeatureExtractor::on_message(const robots::TopicMessage& msg) {
  State& s = *state_;
  if (!s.next_tick_ns) s.next_tick_ns = ceil_to_multiple(msg.time_ns, s.tick_ns);
  while (*s.next_tick_ns < msg.time_ns) {
    s.emit(*s.next_tick_ns);
    *s.next_tick_ns += s.tick_ns;
  }
  s.take(msg);
}

void FeatureExtractor::advance_to(std::int64_t now_ns) {
  State& s = *state_;
  if (!s.next_tick_ns) return;  // no message yet: no row
  while (*s.next_tick_ns <= now_ns) {
    s.emit(*s.next_tick_ns);
    *s.next_tick_ns += s.tick_ns;
  }
}

FeatureRow FeatureExtractor::row_at(std::int64_t now_ns) const {
  FeatureRow out;
  state_->fill(out, now_ns);
  return out;
}

FeatureSetKind FeatureExtractor::kind() const { return state_->kind; }

const std::vector<FeatureDefinition>& FeatureExtractor::definitions() const {
  return state_->definitions;
}

std::string FeatureExtractor::fingerprint() const {
  return feature_fingerprint(state_->kind, state_->params);
}

std::int64_t FeatureExtractor::tick_ns() const { return state_->tick_ns; }

}  // namespace faultbench::diagnosis
