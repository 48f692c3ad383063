# Fault: the lidar stops delivering scans after lap 2 (hardware failure or cable break).
name: lidarIntercept_jackal
description: The lidar stops publishing scans at the end of lap 2.
robot: ../robots/jackal.yaml
seed: 1
mission:
  duration: 300              # s of simulated time
  nominal_laps: 2            # laps before the fault (the default onset)
  waypoints:                 # the 1.6 m x 1.6 m square, driven anticlockwise from WP1
    - {name: WP1, x: -0.8, y: -0.8}
    - {name: WP2, x: 0.8, y: -0.8}
    - {name: WP3, x: 0.8, y: 0.8}
    - {name: WP4, x: -0.8, y: 0.8}
physics:
  rate: 500                  # Hz
faults:
  - type: lidar_loss
    onset: {lap: 2}
    params: {mode: no_messages}
