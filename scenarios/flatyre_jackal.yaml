# Fault: the front-right tyre deflates after lap 2 (radius -6 % over 10 s, more rolling resistance).
name: flatyre_jackal
description: Front-right tyre deflates at the end of lap 2.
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
  - type: deflated_tyre
    onset: {lap: 2}
    params: {joint: front_right_wheel, radius_loss: 0.06, deflation_time: 10.0, rolling_resistance: 0.08}
