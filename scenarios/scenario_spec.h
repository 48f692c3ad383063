#pragma once
// A scenario as its YAML file describes it: the robot, the arena, the route and mission, the
// physics and sensor settings, the faults, the seed and the outputs. docs/scenarios.md is the
// schema; scenario_loader.h reads it strictly.

#include <cstdint>
#include <string>
#include <vector>

#include "sim/nav/navigation_config.h"
#include "sim/world_spec.h"

namespace faultbench::scenarios {

// A route waypoint (world = map frame).
struct Waypoint {
  std::string name;
  double x = 0.0, y = 0.0;  // m
};

// The mission: drive the waypoints in order, continuously, from the first one.
struct MissionSpec {
  std::vector<Waypoint> waypoints{
      {"WP1", -0.8, -0.8}, {"WP2", 0.8, -0.8}, {"WP3", 0.8, 0.8}, {"WP4", -0.8, 0.8}};
  int nominal_laps = 2;     // laps before a fault with the default onset
  double duration = 300.0;  // s of simulated time
  // Where a return-to-emergency-waypoint action sends the robot (map frame). The loader's
  // default is the route's start, the first waypoint, named "emergency".
  Waypoint emergency_waypoint{"emergency", -0.8, -0.8};
  // A slow-down action scales the path follower's speed limits by this fraction.
  double slow_down_scale = 0.5;
};

// What a run writes besides its summary.
struct OutputSpec {
  bool telemetry = true;  // one CSV per topic
  bool bag = true;        // run.bag, a ROS 1 bag of the same topics (robots/telemetry_bag.h)
};

struct ScenarioSpec {
  std::string name;
  std::string description;
  std::string source_path;    // the YAML file
  std::string source_sha256;  // of the file's bytes
  std::string robot_path;     // the robot's YAML file
  sim::WorldSpec world;       // robot, arena, physics, payloads, faults, seed
  MissionSpec mission;
  sim::nav::NavigationConfig navigation;
  OutputSpec outputs;
};

}  // namespace faultbench::scenarios
