# The reference campaign (Experiment Two, automated): the seven scenarios, trained on four seeds
# with the fault at two onsets, evaluated on ten held-out seeds with the scenario files' own onset
# (after lap 2, about 36 s): 70 evaluation missions, enough for every figure's 95 % interval to
# say something, each flown once per diagnoser with that one steering the robot (280 runs).
# Sized so `faultbench campaign scenarios/paper.yaml` trains and evaluates in under 3 minutes on
# a 2-core machine (113 s measured, docs/performance.md).
name: paper
scenarios: [baseline_jackal, weightedbaseline_jackal, lidarIntercept_jackal, imuIntercept_jackal,
            odomDrift_jackal, flatyre_jackal, unseenObstacle_jackal]
duration: 60                 # s of simulated time per mission
training:
  seeds: [1, 2, 3, 4]
  seed_per_run: true
  onsets:                    # the fault at these times, so the learner never sees one onset only
    - {lap: 1}
    - {time: 30}
  row_stride:                # these learn from every 5th training row (0.5 s apart)
    svm: 5
    logistic: 5
    mlp: 5
evaluation:
  seeds: [101, 102, 103, 104, 105, 106, 107, 108, 109, 110]  # never used for training
  closed_loop: each           # every diagnoser steers its own runs (4 x 70)
  onsets:
    - {lap: 2}
features:
  sets: [paper, extended]    # both are trained and compared (Table 2)
  tick_hz: 10
  rate_window_s: 2
  residual_window_s: 1
algorithms: [j48, nb, svm, logistic, mlp]
online:
  feature_set: extended      # the model the two-tier diagnoser runs
  algorithm: j48
persistence:
  min_ticks: 3               # a diagnosis counts once it holds for 3 ticks (0.2 s at 10 Hz)
  min_hold_s: 0
jobs: 2
