# A small sweep that a test runs (tests/scenarios/campaign_sweep_test.cc) and a user can read in a
# minute: odometry drift at four rates, one that training ran, one between and two beyond
# training's; a lidar with a blocked sector of two widths; and an unseen obstacle met at a place
# on the route. 20 evaluation runs of 45 s, each watched by the four diagnosers.
name: sweep_small
scenarios: [baseline_jackal, lidarIntercept_jackal, odomDrift_jackal]
duration: 45                 # s; the fault comes after lap 2, at about 36 s
training:
  seeds: [1]
  seed_per_run: true
  onsets: [{lap: 1}, {time: 25}]
  sweeps:
    - scenario: odomDrift_jackal
      severity: scale_rate
      grid: {scale_rate: [0.001, 0.004]}   # with the file's own 0.002: training saw 0.001-0.004
evaluation:
  seeds: [101, 102]
  onsets: [{lap: 2}]
  sweeps:
    - scenario: odomDrift_jackal
      severity: scale_rate
      grid: {scale_rate: [0.0005, 0.002, 0.003, 0.008]}   # outside, trained, inside, outside
    - scenario: lidarIntercept_jackal
      severity: sector_end
      grid: {mode: [blocked_sector], sector_start: [-0.5], sector_end: [0.0, 1.0]}
    - scenario: unseenObstacle_jackal
      grid: {mass: [25]}
      onsets: [{lap: 1, waypoint: WP4}]   # dropped as the robot reaches WP4 on lap 2
features:
  sets: [extended]
algorithms: [j48]
