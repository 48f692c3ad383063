// A scenario file run as `faultbench run` runs it, for its first 2 s of simulated time: what the
// loader accepts must also simulate, without an abort, a NaN or a robot thrown through the
// arena (the accepted contradictions an outside fuzzer of `faultbench run` found: a spawn in a
// wall, an EKF fed an infinite variance). The simulator is not instrumented for coverage, so the
// search is guided by the loader's; it finds what the loader lets through.

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "scenarios/runner.h"
#include "scenarios/scenario_loader.h"
#include "tests/fuzz/fuzz_input.h"

namespace {

// Stops the fuzzer with what went wrong: a finding.
[[noreturn]] void contradiction(const char* what, double value) {
  std::fprintf(stderr, "accepted contradiction: %s (%g)\n", what, value);
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace faultbench;
  std::optional<scenarios::ScenarioSpec> spec;
  fuzz::refused_or_done([&] {
    spec = scenarios::load_scenario_text(fuzz::as_text(data, size), "fuzz.yaml",
                                         FAULTBENCH_SOURCE_DIR "/scenarios");
  });
  if (!spec) return 0;
  spec->mission.duration = std::min(spec->mission.duration, 2.0);
  scenarios::RunOptions options;
  options.truth_observer = [](const sim::TruthState& t) {
    const Eigen::Vector3d p = t.X_WB.translation();
    if (!p.allFinite() || !t.v_WB.allFinite()) contradiction("a pose or velocity not finite", 0);
    // The Jackal tops out at 2 m/s; faster is a body thrown out of another one.
    if (t.v_WB.norm() > 5.0) contradiction("the robot moves faster than 5 m/s", t.v_WB.norm());
    if (p.z() < -0.1 || p.z() > 1.0) contradiction("the robot left the floor", p.z());
  };
  fuzz::refused_or_done([&] {
    const scenarios::RunSummary s = scenarios::run_scenario(*spec, options);
    if (!std::isfinite(s.localisation_error_mean)) {
      contradiction("the localisation error is not finite", s.localisation_error_mean);
    }
  });
  return 0;
}
