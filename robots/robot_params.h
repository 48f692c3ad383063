#pragma once
// What a URDF cannot hold about a robot: drive train and motor electrics, battery, and each
// sensor's frame, rate and noise. Read strictly from the robot's YAML file (robots/jackal.yaml).

#include <string>
#include <vector>

#include "robots/config_node.h"
#include "robots/robot_model.h"

namespace faultbench::robots {

// One motor and driver per side (skid steer: each side drives its front and rear wheel).
struct DriveParams {
  std::vector<std::string> left_joints{"front_left_wheel", "rear_left_wheel"};
  std::vector<std::string> right_joints{"front_right_wheel", "rear_right_wheel"};
  double gear_ratio = 20.0;                // motor turns per wheel turn
  double torque_constant = 0.035;          // N m / A at the motor shaft (= back-EMF V s/rad)
  double winding_resistance = 0.25;        // ohm
  double gearbox_efficiency = 0.9;         // 0..1
  double no_load_current = 0.3;            // A, friction and iron losses
  double max_current = 20.0;               // A, the driver's current limit per side
  double wheel_friction = 1.0;             // Coulomb friction coefficient of the tyres
  double rolling_resistance = 0.01;        // rolling resistance coefficient (force / load)
  double tyre_stiffness = 20000.0;         // N/m, radial stiffness of one tyre
  double tyre_damping = 400.0;             // N s/m, radial damping of one tyre
  double tyre_slip_damping = 500.0;        // N s/m per tyre, contact wheels: friction below limit
  double motor_thermal_resistance = 3.0;   // K/W, winding to ambient
  double motor_thermal_capacity = 150.0;   // J/K
  double bridge_resistance = 0.02;         // ohm, H-bridge conduction losses
  double bridge_thermal_resistance = 2.0;  // K/W
  double bridge_thermal_capacity = 40.0;   // J/K
  double ambient_temperature = 25.0;       // deg C
  double feedback_rate = 50.0;             // Hz, jackal_msgs/Feedback
};

// Wheel encoders, one per side, read by the velocity controller.
struct EncoderParams {
  double rate = 50.0;               // Hz, jackal_velocity_controller/odom
  int ticks_per_revolution = 4096;  // wheel travel is quantised to these ticks
  double velocity_noise = 0.01;     // rad/s, standard deviation per sample
};

// An IMU: gyro, accelerometer and an orientation filter whose yaw drifts slowly.
struct ImuParams {
  std::string frame = "imu_link";
  double rate = 50.0;                // Hz, imu/data
  double gyro_noise = 0.003;         // rad/s, standard deviation per sample
  double gyro_bias_walk = 0.0002;    // rad/s per sqrt(s), random walk of the gyro bias
  double accel_noise = 0.03;         // m/s^2, standard deviation per sample
  double accel_bias = 0.05;          // m/s^2, standard deviation of each axis' constant bias
  double orientation_noise = 0.002;  // rad, roll/pitch/yaw standard deviation per sample
  double yaw_drift_walk = 0.001;     // rad per sqrt(s), random walk of the filter's yaw
};

// A spinning multi-beam lidar (Ouster OS1-16, first generation) cast by ray tests.
struct LidarParams {
  std::string frame = "os1_sensor";
  int channels = 16;           // beams, evenly spread over the vertical field of view
  double vertical_fov = 33.2;  // deg, total (+-16.6)
  int columns = 512;           // azimuth samples per turn: 512, 1024 or 2048
  double rate = 10.0;          // Hz, turns per second: 10 or 20
  double range_min = 0.8;      // m
  double range_max = 120.0;    // m
  double range_noise = 0.03;   // m, standard deviation
  int scan_ring = 7;           // the channel published as the 2D scan (0 = lowest)
  // Channels cast each turn for the 3D cloud (os1_cloud_node/points); empty: no cloud.
  std::vector<int> cloud_rings;
};

// Battery and power rails, reported on `status`.
struct PowerParams {
  double rate = 1.0;                 // Hz, jackal_msgs/Status
  double open_circuit_full = 29.0;   // V, charged battery
  double open_circuit_empty = 24.0;  // V, at the end of the capacity
  double capacity = 270.0;           // Wh
  double internal_resistance = 0.1;  // ohm
  double computer_current = 1.5;     // A, onboard computer
  double user_current = 0.4;         // A, user power (the lidar)
  double mcu_current = 0.2;          // A, MCU and user port
};

// All of a robot's non-URDF parameters.
struct RobotParams {
  std::string urdf_path;  // the robot's URDF, relative paths from the YAML file
  std::string base_link = "base_link";
  double base_height = 0.0635;  // m, base_link above the ground when resting
  DriveParams drive;
  EncoderParams encoders;
  ImuParams imu;
  LidarParams lidar;
  PowerParams power;
};

// Reads robots/<robot>.yaml strictly; throws base::InputError naming the file, line and key.
RobotParams load_robot_params(const std::string& path);
// The same for YAML text; `source_path` names it and resolves a relative urdf.
RobotParams parse_robot_params(const std::string& text, const std::string& source_path);

// A robot as the simulator builds it: its parameters and the URDF they name.
struct Robot {
  RobotParams params;
  RobotModel model;
};

// Reads the robot YAML and its URDF, and checks that they agree: every wheel joint of `drive` a
// continuous (or revolute) joint of the root link whose child link has mass and a cylinder
// collision, the root link with mass and collision, and the sensor frames links of the URDF.
// Throws base::InputError naming the YAML's file, line and key when they do not (or the URDF's
// file for a URDF error).
Robot load_robot(const std::string& path);

// Checks that the sensor frames of `params` are links of `model`; `node` holds the sensors'
// sections (imu, lidar) whose `frame` key an error names.
void check_sensor_frames(const ConfigNode& node, const RobotParams& params,
                         const RobotModel& model);

// Readers for the sections, so a scenario can override sensor settings with the same keys.
void read_drive_params(const ConfigNode& node, DriveParams& out);
void read_encoder_params(const ConfigNode& node, EncoderParams& out);
void read_imu_params(const ConfigNode& node, ImuParams& out);
void read_lidar_params(const ConfigNode& node, LidarParams& out);
void read_power_params(const ConfigNode& node, PowerParams& out);

}  // namespace faultbench::robots
