# Where detection breaks: every fault swept over its severity, new fault modes beside the five
# cases (a blocked lidar sector, a frozen lidar, a frozen IMU, a drifting IMU bias, intermittent
# sensor losses, sudden and slow deflations, obstacles of several heights, masses and places, and
# two faults at once), onsets at random times and at places on the route, and severities training
# never ran, inside its range and beyond it. 1,022 evaluation runs of 60 s, each watched by the
# four diagnosers
# (two_tier in the loop). `faultbench campaign scenarios/sweep.yaml --out out/sweep` (or under
# mpirun); the curves are in out/sweep/sweep.{json,md} and the report's plots.
name: sweep
scenarios: [baseline_jackal, weightedbaseline_jackal, lidarIntercept_jackal, imuIntercept_jackal,
            odomDrift_jackal, flatyre_jackal, unseenObstacle_jackal]
duration: 60                 # s of simulated time per mission
training:                    # the reference campaign's, and two severities more of tyre and drift
  seeds: [1, 2, 3, 4]
  seed_per_run: true
  onsets: [{lap: 1}, {time: 30}]
  row_stride: {svm: 5, logistic: 5, mlp: 5}
  sweeps:
    - {scenario: flatyre_jackal, severity: radius_loss,
       grid: {radius_loss: [0.03, 0.09], deflation_time: [10]}}
    - {scenario: odomDrift_jackal, severity: scale_rate, grid: {scale_rate: [0.001, 0.004]}}
evaluation:
  seeds: [101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114]
  onsets: [{lap: 2}]
  sweeps:
    # Tyre: how small a deflation is caught (training ran 0.03, 0.06 and 0.09).
    - scenario: flatyre_jackal
      severity: radius_loss
      grid: {radius_loss: [0.01, 0.02, 0.03, 0.04, 0.05, 0.06, 0.08, 0.10], deflation_time: [10]}
    # Sudden and slow deflations.
    - scenario: flatyre_jackal
      severity: deflation_time
      grid: {radius_loss: [0.06], deflation_time: [0.5, 2, 30]}
    # The tyre going down at other places on the route.
    - scenario: flatyre_jackal
      grid: {radius_loss: [0.06]}
      onsets: [{lap: 2, waypoint: WP2}, {lap: 2, waypoint: WP3}]
    # Drift: how latency grows as it slows (training ran 0.001, 0.002, 0.004), at random onsets.
    - scenario: odomDrift_jackal
      severity: scale_rate
      grid: {scale_rate: [0.0005, 0.001, 0.002, 0.003, 0.004, 0.006, 0.008]}
      onsets: [{window: [30, 45], draws: 2, seed: 7}]
    # Lidar: partial loss, a blocked sector, a frozen driver, intermittent loss.
    - scenario: lidarIntercept_jackal
      severity: invalid_fraction
      grid: {mode: [invalid_ranges], invalid_fraction: [0.1, 0.25, 0.5, 0.75, 1.0]}
    - scenario: lidarIntercept_jackal
      severity: sector_end
      grid: {mode: [blocked_sector], sector_start: [-0.5], sector_end: [-0.3, 0.0, 0.5, 1.5]}
    - scenario: lidarIntercept_jackal
      grid: {mode: [frozen]}
    - scenario: lidarIntercept_jackal
      severity: intermittent.on
      grid: {intermittent.on: [0.5, 1, 2, 5], intermittent.off: [2]}
    # IMU: frozen, a drifting gyro bias, intermittent loss.
    - scenario: imuIntercept_jackal
      grid: {mode: [frozen]}
    - scenario: imuIntercept_jackal
      severity: gyro_bias_rate
      grid: {mode: [bias_drift], gyro_bias_rate: [0.0005, 0.001, 0.002, 0.005, 0.01]}
    - scenario: imuIntercept_jackal
      severity: intermittent.on
      grid: {intermittent.on: [0.5, 1, 2, 5], intermittent.off: [2]}
    # Obstacles of several heights and masses, and at other places on the leg.
    - scenario: unseenObstacle_jackal
      severity: size_z
      grid: {size_z: [0.03, 0.05, 0.10, 0.15], mass: [5, 25, 50]}
    - scenario: unseenObstacle_jackal
      severity: x
      grid: {x: [-0.4, 0.4]}
    # Two faults at once, in evaluation only (a training row takes one class): the left encoder
    # drifts from 24 s while the tyre deflates after lap 1, the scenario as its file has it,
    # each fault at its own onset.
    - scenario: drift_during_deflation_jackal
      onsets: [{own: true}]
features:
  sets: [paper, extended]
  tick_hz: 10
  rate_window_s: 2
  residual_window_s: 1
algorithms: [j48, nb, svm, logistic, mlp]
online:
  feature_set: extended
  algorithm: j48
persistence:
  min_ticks: 3
  min_hold_s: 0
jobs: 2
