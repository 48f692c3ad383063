#include "robots/robot_params.h"

#include <cmath>
#include <filesystem>
#include <utility>

#include "base/error.h"

namespace faultbench::robots {

void read_drive_params(const ConfigNode& n, DriveParams& p) {
  n.read("left_joints", p.left_joints);
  n.read("right_joints", p.right_joints);
  n.read("gear_ratio", p.gear_ratio, 1e-3, 1e4);
  n.read("torque_constant", p.torque_constant, 1e-6, 10.0);
  n.read("winding_resistance", p.winding_resistance, 1e-6, 100.0);
  n.read("gearbox_efficiency", p.gearbox_efficiency, 0.01, 1.0);
  n.read("no_load_current", p.no_load_current, 0.0, 100.0);
  n.read("max_current", p.max_current, 0.01, 1000.0);
  n.read("wheel_friction", p.wheel_friction, 0.0, 10.0);
  n.read("rolling_resistance", p.rolling_resistance, 0.0, 1.0);
  n.read("tyre_stiffness", p.tyre_stiffness, 100.0, 1e9);
  n.read("tyre_damping", p.tyre_damping, 0.0, 1e7);
  n.read("tyre_slip_damping", p.tyre_slip_damping, 0.0, 1e7);
  n.read("motor_thermal_resistance", p.motor_thermal_resistance, 1e-3, 1e3);
  n.read("motor_thermal_capacity", p.motor_thermal_capacity, 1e-3, 1e6);
  n.read("bridge_resistance", p.bridge_resistance, 0.0, 10.0);
  n.read("bridge_thermal_resistance", p.bridge_thermal_resistance, 1e-3, 1e3);
  n.read("bridge_thermal_capacity", p.bridge_thermal_capacity, 1e-3, 1e6);
  n.read("ambient_temperature", p.ambient_temperature, -50.0, 100.0);
  n.read("feedback_rate", p.feedback_rate, 0.1, 1000.0);
  if (p.left_joints.empty() || p.right_joints.empty()) {
    n.fail("left_joints and right_joints must each name at least one wheel joint");
  }
  n.finish();
}

void read_encoder_params(const ConfigNode& n, EncoderParams& p) {
  n.read("rate", p.rate, 0.1, 1000.0);
  n.read("ticks_per_revolution", p.ticks_per_revolution, 1, 1 << 24);
  n.read("velocity_noise", p.velocity_noise, 0.0, 100.0);
  n.finish();
}

void read_imu_params(const ConfigNode& n, ImuParams& p) {
  n.read("frame", p.frame);
  n.read("rate", p.rate, 0.1, 1000.0);
  n.read("gyro_noise", p.gyro_noise, 0.0, 10.0);
  n.read("gyro_bias_walk", p.gyro_bias_walk, 0.0, 10.0);
  n.read("accel_noise", p.accel_noise, 0.0, 100.0);
  n.read("accel_bias", p.accel_bias, 0.0, 100.0);
  n.read("orientation_noise", p.orientation_noise, 0.0, 10.0);
  n.read("yaw_drift_walk", p.yaw_drift_walk, 0.0, 10.0);
  n.finish();
}

void read_lidar_params(const ConfigNode& n, LidarParams& p) {
  n.read("frame", p.frame);
  n.read("channels", p.channels, 1, 128);
  n.read("vertical_fov", p.vertical_fov, 0.0, 180.0);
  n.read("columns", p.columns, 8, 4096);
  n.read("rate", p.rate, 0.1, 100.0);
  n.read("range_min", p.range_min, 0.0, 1000.0);
  n.read("range_max", p.range_max, 0.0, 10000.0);
  n.read("range_noise", p.range_noise, 0.0, 10.0);
  n.read("scan_ring", p.scan_ring, 0, 127);
  std::vector<double> rings;
  n.read("cloud_rings", rings);
  if (n.has("cloud_rings")) p.cloud_rings.clear();
  for (double r : rings) {
    if (r != std::floor(r) || r < 0 || r >= p.channels) {
      n.fail_at("cloud_rings", "each ring must be a channel index in [0, channels)");
    }
    p.cloud_rings.push_back(static_cast<int>(r));
  }
  if (p.range_max <= p.range_min) n.fail("range_max must be greater than range_min");
  if (p.scan_ring >= p.channels) n.fail_at("scan_ring", "must be below channels");
  n.finish();
}

void read_power_params(const ConfigNode& n, PowerParams& p) {
  n.read("rate", p.rate, 0.01, 1000.0);
  n.read("open_circuit_full", p.open_circuit_full, 1.0, 100.0);
  n.read("open_circuit_empty", p.open_circuit_empty, 0.0, 100.0);
  // A battery's voltage falls as it empties: an empty one reading above a full one has no
  // discharge curve to follow.
  if (p.open_circuit_empty >= p.open_circuit_full) {
    n.fail_at(n.has("open_circuit_empty") ? "open_circuit_empty" : "open_circuit_full",
              "open_circuit_empty must be below open_circuit_full");
  }
  n.read("capacity", p.capacity, 1e-3, 1e6);
  n.read("internal_resistance", p.internal_resistance, 0.0, 10.0);
  n.read("computer_current", p.computer_current, 0.0, 100.0);
  n.read("user_current", p.user_current, 0.0, 100.0);
  n.read("mcu_current", p.mcu_current, 0.0, 100.0);
  n.finish();
}

namespace {

RobotParams read_robot_params(const ConfigNode& root, const std::string& path) {
  RobotParams p;
  root.require("urdf", p.urdf_path);
  const std::filesystem::path urdf(p.urdf_path);
  if (urdf.is_relative()) p.urdf_path = (std::filesystem::path(path).parent_path() / urdf).string();
  root.read("base_link", p.base_link);
  root.read("base_height", p.base_height, 0.0, 10.0);
  if (auto n = root.optional_child("drive")) read_drive_params(*n, p.drive);
  if (auto n = root.optional_child("encoders")) read_encoder_params(*n, p.encoders);
  if (auto n = root.optional_child("imu")) read_imu_params(*n, p.imu);
  if (auto n = root.optional_child("lidar")) read_lidar_params(*n, p.lidar);
  if (auto n = root.optional_child("power")) read_power_params(*n, p.power);
  root.finish();
  return p;
}

// A link the simulator makes a rigid body of: it needs mass and a shape to touch the world.
std::string body_link_problem(const RobotModel& model, const std::string& link) {
  const Link& l = model.link(link);
  if (!l.inertial) return "link '" + link + "' of " + model.source() + " has no <inertial>";
  if (l.collisions.empty()) {
    return "link '" + link + "' of " + model.source() + " has no <collision> to touch the world";
  }
  return "";
}

std::string wheel_joint_problem(const RobotModel& model, const std::string& name) {
  bool found = false;
  for (const Joint& j : model.joints()) found |= j.name == name;
  if (!found) return "'" + name + "' is not a joint of " + model.source();
  const Joint& joint = model.joint(name);
  if (joint.parent_link != model.root_link()) {
    return "wheel joint '" + name + "' must hang from the root link '" + model.root_link() + "'";
  }
  if (joint.type != Joint::Type::kContinuous && joint.type != Joint::Type::kRevolute) {
    return "wheel joint '" + name + "' must be continuous";
  }
  if (std::string p = body_link_problem(model, joint.child_link); !p.empty()) return p;
  for (const PlacedGeometry& c : model.link(joint.child_link).collisions) {
    if (c.geometry.kind == Geometry::Kind::kCylinder) return "";
  }
  return "wheel link '" + joint.child_link + "' needs a cylinder collision";
}

}  // namespace

RobotParams load_robot_params(const std::string& path) {
  return read_robot_params(ConfigNode::load_file(path), path);
}

RobotParams parse_robot_params(const std::string& text, const std::string& source_path) {
  return read_robot_params(ConfigNode::load_string(text, source_path), source_path);
}

void check_sensor_frames(const ConfigNode& node, const RobotParams& params,
                         const RobotModel& model) {
  const std::pair<const char*, const std::string*> frames[] = {{"imu", &params.imu.frame},
                                                               {"lidar", &params.lidar.frame}};
  for (const auto& [section, frame] : frames) {
    if (model.has_link(*frame)) continue;
    const std::string message = "'" + *frame + "' is not a link of " + model.source();
    if (auto n = node.optional_child(section); n && n->has("frame")) n->fail_at("frame", message);
  }
}

Robot load_robot(const std::string& path) {
  const ConfigNode root = ConfigNode::load_file(path);
  Robot robot{read_robot_params(root, path), {}};
  try {
    robot.model = RobotModel::from_urdf_file(robot.params.urdf_path);
  } catch (const base::InputError& e) {
    root.fail_at("urdf", e.what());
  }
  const RobotModel& model = robot.model;
  if (const std::string p = body_link_problem(model, model.root_link()); !p.empty()) {
    root.fail_at("urdf", p);
  }
  if (!model.has_link(robot.params.base_link)) {
    root.fail_at("base_link",
                 "'" + robot.params.base_link + "' is not a link of " + model.source());
  }
  const DriveParams& d = robot.params.drive;
  for (const auto& [key, joints] :
       {std::pair{"left_joints", &d.left_joints}, std::pair{"right_joints", &d.right_joints}}) {
    for (const std::string& name : *joints) {
      if (const std::string p = wheel_joint_problem(model, name); !p.empty()) {
        if (auto drive = root.optional_child("drive"); drive && drive->has(key)) {
          drive->fail_at(key, p);
        }
        root.fail_at("drive", p);  // a default joint name the URDF lacks
      }
    }
  }
  check_sensor_frames(root, robot.params, model);
  for (const auto& [section, frame] :
       {std::pair{"imu", &robot.params.imu.frame}, std::pair{"lidar", &robot.params.lidar.frame}}) {
    if (!model.has_link(*frame)) {
      root.fail_at(section,
                   "'" + *frame + "' (the default frame) is not a link of " + model.source());
    }
  }
  return robot;
}

}  // namespace faultbench::robots
