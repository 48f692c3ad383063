#pragma once
// Everything a simulated world is made from: the robot (URDF model and parameters), the arena,
// the physics settings, the faults and the seed. Plain data with defaults; the scenario loader
// fills it.

#include <cstdint>
#include <string>
#include <vector>

#include "robots/robot_model.h"
#include "robots/robot_params.h"
#include "sim/faults.h"

namespace faultbench::sim {

// A static box in the arena (walls, crates), world frame.
struct ArenaBox {
  std::string name;
  double x = 0.0, y = 0.0;                          // m, centre in the world frame
  double yaw = 0.0;                                 // rad
  double size_x = 0.4, size_y = 0.4, size_z = 0.5;  // m, full edge lengths
};

// The enclosed test arena: a floor, four walls around [-size_x/2, size_x/2] x [-size_y/2,
// size_y/2] (inner faces) and the obstacles the robot's map knows.
struct ArenaSpec {
  double size_x = 4.4;          // m, inner length along world x
  double size_y = 4.0;          // m, inner width along world y
  double wall_height = 0.6;     // m
  double wall_thickness = 0.1;  // m
  double floor_friction = 0.8;  // Coulomb coefficient (Bullet multiplies it by the tyre's)
  std::vector<ArenaBox> obstacles{{"crate_ne", 1.7, 1.5, 0.0, 0.4, 0.4, 0.5},
                                  {"crate_sw", -1.7, -1.5, 0.0, 0.4, 0.4, 0.5}};
};

// How the wheels meet the ground (docs/performance.md compares the two).
enum class WheelModel {
  kBodies,    // a rigid body per wheel on a motorised hinge, touching the world by Bullet contacts
  kContacts,  // spin-only wheels fixed to the chassis, their tyre contacts solved per wheel
};

// The physics engine's settings.
struct PhysicsSpec {
  double rate = 500.0;         // Hz, fixed step (one Bullet step each)
  int solver_iterations = 10;  // sequential-impulse iterations per step
  double gravity = 9.81;       // m/s^2, along -z
  WheelModel wheels = WheelModel::kContacts;
};

// A mass fixed to a link: the weighted baseline's 5 kg on the front right of the chassis.
struct Payload {
  std::string name = "payload";
  std::string link = "base_link";
  double mass = 5.0;                                   // kg
  double x = 0.12, y = -0.10, z = 0.20;                // m, centre in the link frame
  double size_x = 0.15, size_y = 0.10, size_z = 0.08;  // m, a solid box
};

// The robot's starting pose on the floor (world frame).
struct StartPose {
  double x = -0.8, y = -0.8;  // m
  double yaw = 0.0;           // rad
};

struct WorldSpec {
  robots::RobotModel robot;
  robots::RobotParams params;
  ArenaSpec arena;
  PhysicsSpec physics;
  StartPose start;
  std::vector<Payload> payloads;
  std::vector<FaultSpec> faults;
  // The route's waypoints (world frame), used to place a default unseen obstacle.
  std::vector<std::pair<double, double>> waypoints;
  std::uint64_t seed = 1;
};

}  // namespace faultbench::sim
