# Two faults at once: the front-right tyre deflates after lap 1 (about 17 s; radius -6 % over
# 10 s, more rolling resistance), and at 24 s, while it goes down, the left wheel encoder starts
# to over-read by a growing scale error (+0.2 %/s). The drift's onset is a time, not a lap, so it
# comes whatever the tyre's diagnosis makes the robot do (a return to the emergency waypoint ends
# the laps). Each fault is scored on its own (docs/diagnosis.md#several-faults-in-one-run).
name: drift_during_deflation_jackal
description: Front-right tyre deflates after lap 1; the left encoder drifts from 24 s, during the deflation.
robot: ../robots/jackal.yaml
seed: 1
mission:
  duration: 300              # s of simulated time
  nominal_laps: 1            # laps before the first fault
  waypoints:                 # the 1.6 m x 1.6 m square, driven anticlockwise from WP1
    - {name: WP1, x: -0.8, y: -0.8}
    - {name: WP2, x: 0.8, y: -0.8}
    - {name: WP3, x: 0.8, y: 0.8}
    - {name: WP4, x: -0.8, y: 0.8}
physics:
  rate: 500                  # Hz
faults:
  - type: deflated_tyre
    onset: {lap: 1}
    params: {joint: front_right_wheel, radius_loss: 0.06, deflation_time: 10.0, rolling_resistance: 0.08}
  - type: odometry_drift
    onset: {time: 24}
    params: {side: left, scale_rate: 0.002, bias: 0.0}
