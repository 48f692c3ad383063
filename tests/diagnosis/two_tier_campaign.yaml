# The model of the two-tier diagnoser tests (two_tier_diagnoser_test.cc), trained once per ctest
# run by the fixture test diagnosis.TwoTierTestModel: J48 on the extended feature set of the
# seven scenarios over four seeds, 16 s each with the fault at 6 s. The tests run seeds 7, 8 and
# 9, which it never trains on.
name: two_tier_test
scenario_dir: ../../scenarios
duration: 16
training:
  seeds: [1, 2, 3, 4]
  onsets:
    - {time: 6}
evaluation:
  seeds: [7, 8, 9]
features:
  sets: [extended]
algorithms: [j48]
