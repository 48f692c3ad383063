# The small campaign whose results.json the golden digests pin (tests/golden/digests.sha256):
# three scenarios, 12 s missions with the fault at 6 s, one training and one held-out seed, J48,
# each diagnoser steering runs of its own.
# The fixture test golden.SmallCampaign runs it once per ctest pass.
name: golden
scenario_dir: ../../scenarios
scenarios: [baseline_jackal, lidarIntercept_jackal, flatyre_jackal]
duration: 12
training:
  seeds: [1]
  onsets:
    - {time: 6}
evaluation:
  seeds: [2]
  closed_loop: each
  onsets:
    - {time: 6}
features:
  sets: [extended]
algorithms: [j48]
