#include "scenarios/scenario_loader.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <initializer_list>
#include <optional>
#include <set>
#include <string>
#include <utility>

#include "base/digest.h"
#include "base/error.h"
#include "base/file_bytes.h"
#include "base/number_text.h"
#include "robots/config_node.h"
#include "scenarios/internal/fault_param_fields.h"
#include "scenarios/internal/navigation_loader.h"
#include "sim/floor_footprint.h"

namespace faultbench::scenarios {

using internal::read_navigation;

namespace {

using robots::ConfigNode;

std::string resolve(const std::string& base_dir, const std::string& path) {
  const std::filesystem::path p(path);
  return p.is_relative() ? (std::filesystem::path(base_dir) / p).lexically_normal().string() : path;
}

void read_arena(const ConfigNode& n, sim::ArenaSpec& a) {
  n.read("size_x", a.size_x, 1.0, 100.0);
  n.read("size_y", a.size_y, 1.0, 100.0);
  n.read("wall_height", a.wall_height, 0.05, 10.0);
  n.read("wall_thickness", a.wall_thickness, 0.01, 2.0);
  n.read("floor_friction", a.floor_friction, 0.0, 10.0);
  if (auto list = n.optional_child("obstacles")) {
    a.obstacles.clear();
    for (const ConfigNode& item : list->items()) {
      sim::ArenaBox b;
      item.require("name", b.name);
      item.require("x", b.x, -100.0, 100.0);
      item.require("y", b.y, -100.0, 100.0);
      item.read("yaw", b.yaw, -10.0, 10.0);
      item.read("size_x", b.size_x, 0.01, 100.0);
      item.read("size_y", b.size_y, 0.01, 100.0);
      item.read("size_z", b.size_z, 0.01, 100.0);
      item.finish();
      a.obstacles.push_back(b);
    }
  }
  n.finish();
}

void read_physics(const ConfigNode& n, sim::PhysicsSpec& p) {
  n.read("rate", p.rate, 50.0, 10000.0);
  n.read("solver_iterations", p.solver_iterations, 1, 1000);
  // Without weight the tyres have nothing to grip with; the Moon's 1.62 m/s^2 is in range.
  n.read("gravity", p.gravity, 1.0, 100.0);
  std::string wheels = p.wheels == sim::WheelModel::kBodies ? "bodies" : "contacts";
  n.read("wheels", wheels);
  if (wheels == "bodies") {
    p.wheels = sim::WheelModel::kBodies;
  } else if (wheels == "contacts") {
    p.wheels = sim::WheelModel::kContacts;
  } else {
    n.fail_at("wheels", "'" + wheels + "' is not a wheel model: bodies or contacts");
  }
  n.finish();
}

constexpr double kMinLegLength = 0.05;  // m: two waypoints closer than this are one place

void read_mission(const ConfigNode& n, MissionSpec& m) {
  n.read("duration", m.duration, 1.0, 86400.0);
  n.read("nominal_laps", m.nominal_laps, 0, 10000);
  if (auto list = n.optional_child("waypoints")) {
    m.waypoints.clear();
    for (const ConfigNode& item : list->items()) {
      Waypoint w;
      item.require("name", w.name);
      item.require("x", w.x, -100.0, 100.0);
      item.require("y", w.y, -100.0, 100.0);
      item.finish();
      // A waypoint where the previous one is (the last's successor is the first) makes a leg
      // of no length: the robot would arrive without moving, lap after lap.
      if (!m.waypoints.empty() &&
          std::hypot(w.x - m.waypoints.back().x, w.y - m.waypoints.back().y) < kMinLegLength) {
        item.fail("at the same place as waypoint '" + m.waypoints.back().name +
                  "': a leg must be at least " + base::fixed(kMinLegLength, 2) + " m long");
      }
      m.waypoints.push_back(w);
    }
    if (m.waypoints.size() >= 2 &&
        std::hypot(m.waypoints.front().x - m.waypoints.back().x,
                   m.waypoints.front().y - m.waypoints.back().y) < kMinLegLength) {
      list->fail("the last waypoint '" + m.waypoints.back().name + "' is at the first, '" +
                 m.waypoints.front().name + "': the leg that closes the lap would have no length");
    }
    if (m.waypoints.size() < 2) list->fail("a route needs at least two waypoints");
  }
  n.read("slow_down_scale", m.slow_down_scale, 0.01, 1.0);
  if (auto e = n.optional_child("emergency_waypoint")) {
    e->require("name", m.emergency_waypoint.name);
    e->require("x", m.emergency_waypoint.x, -100.0, 100.0);
    e->require("y", m.emergency_waypoint.y, -100.0, 100.0);
    e->finish();
    if (m.emergency_waypoint.name.empty()) e->fail_at("name", "the name must not be empty");
  } else {
    m.emergency_waypoint = {"emergency", m.waypoints[0].x, m.waypoints[0].y};
  }
  n.finish();
}

// An unseen obstacle must lie on the floor inside the arena, clear of its walls and obstacles:
// one inside another solid is thrown out by the contact solver, or never meets the robot.
void check_obstacle_place(const ConfigNode& item, const sim::UnseenObstacleParams& p,
                          const ScenarioSpec& spec) {
  std::vector<std::pair<double, double>> route;
  for (const Waypoint& w : spec.mission.waypoints) route.emplace_back(w.x, w.y);
  const sim::ObstaclePlacement at = sim::unseen_obstacle_placement(p, route);
  const std::string in_the_way = sim::arena_solid_overlapping(
      spec.world.arena, {at.x, at.y, at.yaw, p.size_x / 2, p.size_y / 2});
  if (!in_the_way.empty()) {
    item.fail("unseen_obstacle: the obstacle at (" + base::fixed(at.x, 2) + ", " +
              base::fixed(at.y, 2) + ") m, " + base::fixed(p.size_x, 2) + " m x " +
              base::fixed(p.size_y, 2) + " m, reaches into " + in_the_way);
  }
}

void read_payload(const ConfigNode& n, sim::Payload& p) {
  n.read("name", p.name);
  n.read("link", p.link);
  n.require("mass", p.mass, 0.001, 1000.0);
  n.read("x", p.x, -10.0, 10.0);
  n.read("y", p.y, -10.0, 10.0);
  n.read("z", p.z, -10.0, 10.0);
  n.read("size_x", p.size_x, 0.001, 10.0);
  n.read("size_y", p.size_y, 0.001, 10.0);
  n.read("size_z", p.size_z, 0.001, 10.0);
  n.finish();
}

// Reads a fault's `params` strictly, as internal/fault_param_fields.h declares them.
class FaultParamReader {
 public:
  explicit FaultParamReader(const ConfigNode& n) : n_(n) {}
  void number(const char* key, double& field, double min, double max) {
    n_.read(key, field, min, max);
  }
  void optional_number(const char* key, std::optional<double>& field, double min, double max) {
    if (!n_.has(key)) return;
    double value = 0.0;
    n_.require(key, value, min, max);
    field = value;
  }
  void text(const char* key, std::string& field) { n_.read(key, field); }
  template <class E>
  void choice(const char* key, const char* what, E& field,
              std::initializer_list<std::pair<const char*, E>> names) {
    if (!n_.has(key)) return;
    std::string name;
    n_.read(key, name);
    std::string known;
    for (const auto& [text, value] : names) {
      if (name == text) {
        field = value;
        return;
      }
      known.append(known.empty() ? "" : ", ").append(text);
    }
    n_.fail_at(key, std::string("unknown ").append(what).append(" '").append(name).append("' (") +
                        known + ")");
  }

 private:
  const ConfigNode& n_;
};

void read_fault_params(const ConfigNode& n, sim::FaultSpec& f) {
  FaultParamReader reader(n);
  internal::visit_fault_params(f, reader);
  if (f.type == sim::FaultType::kLidarLoss && f.lidar_loss.sector_end < f.lidar_loss.sector_start)
    n.fail_at("sector_end", "the sector ends before it starts (sector_start " +
                                std::to_string(f.lidar_loss.sector_start) + " rad)");
  // An obstacle's place is both coordinates or neither.
  if (f.type == sim::FaultType::kUnseenObstacle && (n.has("x") || n.has("y"))) {
    double coordinate = 0.0;
    n.require("x", coordinate, -100.0, 100.0);
    n.require("y", coordinate, -100.0, 100.0);
  }
  n.finish();
}

sim::FaultSpec read_fault(const ConfigNode& n, const MissionSpec& mission) {
  sim::FaultSpec f;
  std::string type;
  n.require("type", type);
  const auto parsed = sim::parse_fault_type(type);
  if (!parsed) {
    n.fail_at("type", "unknown fault type '" + type +
                          "' (lidar_loss, imu_loss, odometry_drift, deflated_tyre, "
                          "unseen_obstacle)");
  }
  f.type = *parsed;
  if (auto onset = n.optional_child("onset")) {
    if (onset->has("time") == (onset->has("lap") || onset->has("waypoint")))
      onset->fail("give exactly one of 'time' or 'lap' (with or without 'waypoint')");
    if (onset->has("time")) {
      double t = 0.0;
      onset->read("time", t, 0.0, 86400.0);
      f.onset.time = t;
    } else {
      int lap = 0;
      onset->read("lap", lap, 0, 10000);
      f.onset.lap = lap;
      if (onset->has("waypoint")) {
        std::string name;
        onset->read("waypoint", name);
        const bool on_route = std::any_of(mission.waypoints.begin(), mission.waypoints.end(),
                                          [&](const Waypoint& w) { return w.name == name; });
        if (!on_route) onset->fail_at("waypoint", "no route waypoint is called '" + name + "'");
        f.onset.waypoint = name;
      }
    }
    onset->finish();
  } else {
    f.onset.lap = mission.nominal_laps;
  }
  if (n.has("duration")) {
    double d = 0.0;
    n.read("duration", d, 0.001, 86400.0);
    f.duration = d;
  }
  if (auto pattern = n.optional_child("intermittent")) {
    double on = 0.0, off = 0.0;
    pattern->require("on", on, 0.001, 86400.0);
    pattern->require("off", off, 0.001, 86400.0);
    pattern->finish();
    f.intermittent_on = on;
    f.intermittent_off = off;
  }
  const bool physical =
      f.type == sim::FaultType::kDeflatedTyre || f.type == sim::FaultType::kUnseenObstacle;
  if (physical && f.intermittent_on) {
    n.fail_at("intermittent", std::string("a ") + sim::fault_type_name(f.type) +
                                  " cannot come and go; only sensor faults are intermittent");
  }
  if (f.type == sim::FaultType::kUnseenObstacle && f.duration) {
    n.fail_at("duration", "an unseen obstacle stays where it falls; remove 'duration'");
  }
  if (auto params = n.optional_child("params")) {
    read_fault_params(*params, f);
  } else {
    read_fault_params(ConfigNode::load_string("{}", n.source()), f);
  }
  n.finish();
  return f;
}

void read_sensors(const ConfigNode& n, robots::RobotParams& p) {
  if (auto s = n.optional_child("encoders")) robots::read_encoder_params(*s, p.encoders);
  if (auto s = n.optional_child("imu")) robots::read_imu_params(*s, p.imu);
  if (auto s = n.optional_child("lidar")) robots::read_lidar_params(*s, p.lidar);
  if (auto s = n.optional_child("power")) robots::read_power_params(*s, p.power);
  n.finish();
}

}  // namespace

ScenarioSpec load_scenario(const std::string& path) {
  const std::string text = base::read_input_file(path, "scenario file");
  ScenarioSpec spec =
      load_scenario_text(text, path, std::filesystem::path(path).parent_path().string());
  return spec;
}

ScenarioSpec load_scenario_text(const std::string& text, const std::string& source_name,
                                const std::string& base_dir) {
  const ConfigNode root = ConfigNode::load_string(text, source_name);
  ScenarioSpec spec;
  spec.source_path = source_name;
  spec.source_sha256 = base::sha256_hex(text);
  root.require_file_name("name", spec.name);
  root.read("description", spec.description);
  std::string robot = "../robots/jackal.yaml";
  root.read("robot", robot);
  spec.robot_path = resolve(base_dir, robot);
  try {
    robots::Robot loaded = robots::load_robot(spec.robot_path);
    spec.world.params = std::move(loaded.params);
    spec.world.robot = std::move(loaded.model);
  } catch (const base::InputError& e) {
    root.fail_at("robot", e.what());
  }
  root.read("seed", spec.world.seed);
  if (auto n = root.optional_child("mission")) read_mission(*n, spec.mission);
  if (auto n = root.optional_child("arena")) read_arena(*n, spec.world.arena);
  if (auto n = root.optional_child("physics")) read_physics(*n, spec.world.physics);
  if (auto n = root.optional_child("sensors")) {
    read_sensors(*n, spec.world.params);
    robots::check_sensor_frames(*n, spec.world.params, spec.world.robot);
  }
  if (auto n = root.optional_child("navigation")) read_navigation(*n, spec.navigation);
  if (auto n = root.optional_child("payloads")) {
    for (const ConfigNode& item : n->items()) {
      sim::Payload p;
      read_payload(item, p);
      if (p.link != spec.world.robot.root_link()) {
        item.fail_at("link", "'" + p.link + "': only the root link '" +
                                 spec.world.robot.root_link() + "' can carry a payload");
      }
      spec.world.payloads.push_back(p);
    }
  }
  if (auto n = root.optional_child("faults")) {
    for (const ConfigNode& item : n->items()) {
      sim::FaultSpec f = read_fault(item, spec.mission);
      if (f.type == sim::FaultType::kDeflatedTyre) {
        const auto& d = spec.world.params.drive;
        const std::string& joint = f.deflated_tyre.joint;
        if (std::find(d.left_joints.begin(), d.left_joints.end(), joint) == d.left_joints.end() &&
            std::find(d.right_joints.begin(), d.right_joints.end(), joint) ==
                d.right_joints.end()) {
          item.fail("deflated_tyre: '" + joint + "' is not one of the robot's wheel joints");
        }
      }
      if (f.type == sim::FaultType::kUnseenObstacle) {
        check_obstacle_place(item, f.unseen_obstacle, spec);
      }
      spec.world.faults.push_back(f);
    }
  }
  if (auto n = root.optional_child("outputs")) {
    n->read("telemetry", spec.outputs.telemetry);
    n->read("bag", spec.outputs.bag);
    n->finish();
  }
  root.finish();

  // Cross-checks that no single key can make.
  const auto& params = spec.world.params;
  const double physics = spec.world.physics.rate;
  for (double rate : {params.encoders.rate, params.imu.rate, params.lidar.rate, params.power.rate,
                      params.drive.feedback_rate}) {
    if (rate > physics) {
      root.fail_at("physics", "every sensor rate must be at most the physics rate");
    }
  }
  for (const Waypoint& w : spec.mission.waypoints) {
    spec.world.waypoints.emplace_back(w.x, w.y);
    if (std::abs(w.x) >= spec.world.arena.size_x / 2 ||
        std::abs(w.y) >= spec.world.arena.size_y / 2) {
      root.fail_at("mission", "waypoint " + w.name + " lies outside the arena");
    }
  }
  const Waypoint& e = spec.mission.emergency_waypoint;
  if (std::abs(e.x) >= spec.world.arena.size_x / 2 ||
      std::abs(e.y) >= spec.world.arena.size_y / 2) {
    root.child("mission")
        .child("emergency_waypoint")
        .fail("emergency waypoint " + e.name + " lies outside the arena");
  }
  spec.world.start = {spec.mission.waypoints[0].x, spec.mission.waypoints[0].y,
                      std::atan2(spec.mission.waypoints[1].y - spec.mission.waypoints[0].y,
                                 spec.mission.waypoints[1].x - spec.mission.waypoints[0].x)};
  const sim::FootprintBounds footprint = sim::footprint_bounds(spec.world.robot);
  const std::string in_the_way = sim::arena_solid_overlapping(
      spec.world.arena, sim::placed_footprint(footprint, spec.world.start.x, spec.world.start.y,
                                              spec.world.start.yaw));
  if (!in_the_way.empty()) {
    root.fail_at("mission", "the robot (" + base::fixed(footprint.length(), 2) + " m x " +
                                base::fixed(footprint.width(), 2) + " m) would start at " +
                                spec.mission.waypoints[0].name + " reaching into " + in_the_way +
                                "; move the first waypoint");
  }
  return spec;
}

}  // namespace faultbench::scenarios
