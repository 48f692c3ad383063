# Base case: as the baseline, with about 5 kg added on the front right of the chassis.
name: weightedbaseline_jackal
description: Nominal Jackal carrying a 5 kg weight on the front right of its top plate.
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
payloads:
  - {name: weight_5kg, link: base_link, mass: 5.0, x: 0.12, y: -0.10, z: 0.22, size_x: 0.15, size_y: 0.10, size_z: 0.06}
