# The model of the diagnosis regression tests (diagnosis_regression_test.cc), trained once per
# ctest run by the fixture test scenario.DiagnosisRegressionModel: the reference campaign's
# training (scenarios/paper.yaml: seeds 1 to 4, a world seed per run, the fault after lap 1 or
# at 30 s), J48 only, so the tests guard the model the targets are stated on. They run seeds 201
# to 203, which neither file evaluates. (A draw on other training seeds, 11 to 14, is measured in
# docs/performance.md: it misses the drift and tyre latency targets.)
name: regression
scenario_dir: ../../scenarios
duration: 60
training:
  seeds: [1, 2, 3, 4]
  seed_per_run: true
  onsets:
    - {lap: 1}
    - {time: 30}
evaluation:
  seeds: [201, 202, 203]
features:
  sets: [extended]
algorithms: [j48]
