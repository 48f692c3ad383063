# Base case: the Jackal drives the square for five minutes with nothing wrong.
name: baseline_jackal
description: Nominal Jackal on the 1.6 m square, no fault.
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
