# Fault: the left wheel encoder over-reads by a growing scale error after lap 2.
name: odomDrift_jackal
description: Wheel odometry drifts from the end of lap 2 (left encoder scale error +0.2 %/s).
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
  - type: odometry_drift
    onset: {lap: 2}
    params: {side: left, scale_rate: 0.002, bias: 0.0}
