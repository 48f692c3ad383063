# The model of the diagnosis regression tests (diagnosis_regression_test.cc), trained once per
# ctest run by the fixture test scenario.DiagnosisRegressionModel: the reference campaign's
# training (scenarios/paper.yaml: four seeds, a world seed per run, the fault after lap 1 or at
# 30 s) on other seeds, J48 only. The tests then run seed 201, which neither file trains on.
name: regression
scenario_dir: ../../scenarios
duration: 60
training:
  seeds: [11, 12, 13, 14]
  seed_per_run: true
  onsets:
    - {lap: 1}
    - {time: 30}
evaluation:
  seeds: [201]
features:
  sets: [extended]
algorithms: [j48]
