# Clearpath Jackal: what its URDF cannot hold. Units: SI (m, s, rad, kg, A, V, ohm), except
# temperatures in deg C and the lidar's field of view in degrees. docs/robot.md explains each.
urdf: jackal.urdf
base_link: base_link
base_height: 0.0635

drive:                       # one motor and driver per side; left = front + rear left
  left_joints: [front_left_wheel, rear_left_wheel]
  right_joints: [front_right_wheel, rear_right_wheel]
  gear_ratio: 20.0
  torque_constant: 0.035
  winding_resistance: 0.25
  gearbox_efficiency: 0.9
  no_load_current: 0.3
  max_current: 20.0          # the driver limit: 12.6 N m per side at the wheels
  wheel_friction: 1.0
  rolling_resistance: 0.01
  tyre_stiffness: 20000.0    # N/m: about 2 mm of tyre deflection under the robot's weight
  tyre_damping: 400.0
  tyre_slip_damping: 500.0   # N s/m, contact wheels only: friction below its limit grows with slip
  motor_thermal_resistance: 3.0
  motor_thermal_capacity: 150.0
  bridge_resistance: 0.02
  bridge_thermal_resistance: 2.0
  bridge_thermal_capacity: 40.0
  ambient_temperature: 25.0
  feedback_rate: 50.0

encoders:
  rate: 50.0
  ticks_per_revolution: 4096
  velocity_noise: 0.01

imu:
  frame: imu_link
  rate: 50.0
  gyro_noise: 0.003
  gyro_bias_walk: 0.0002
  accel_noise: 0.03
  accel_bias: 0.05           # each axis' constant bias is drawn once from N(0, 0.05^2)
  orientation_noise: 0.002
  yaw_drift_walk: 0.001

lidar:                       # Ouster OS1-16, first generation
  frame: os1_sensor
  channels: 16
  vertical_fov: 33.2
  columns: 512
  rate: 10.0
  range_min: 0.8
  range_max: 120.0
  range_noise: 0.03
  scan_ring: 7
  cloud_rings: []            # channels for os1_cloud_node/points, e.g. [0, 1, ..., 15]; none by default

power:
  rate: 1.0
  open_circuit_full: 29.0
  open_circuit_empty: 24.0
  capacity: 270.0
  internal_resistance: 0.1
  computer_current: 1.5
  user_current: 0.4
  mcu_current: 0.2
