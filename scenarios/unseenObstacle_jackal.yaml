# Fault: a heavy low object (a bag of stone chippings) lands mid-way between WP1 and WP2 as the
# robot sets off on lap 3, below the lidar's beams and absent from the map. The fault acts from
# the robot's first contact with it (about 2 s later), which run.json records as the onset.
name: unseenObstacle_jackal
description: A 25 kg bag of chippings appears mid-way between WP1 and WP2 at the end of lap 2.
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
  - type: unseen_obstacle
    onset: {lap: 2}
    params: {x: 0.0, y: -0.8, yaw: 1.5707963, size_x: 0.40, size_y: 0.30, size_z: 0.10,
             mass: 25.0, friction: 0.9}       # across the WP1 -> WP2 leg
