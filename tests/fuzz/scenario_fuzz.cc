// A scenario file (scenarios/*.yaml), its robot and URDF resolved from the shipped scenarios.

#include "scenarios/scenario_loader.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  faultbench::fuzz::refused_or_done([&] {
    faultbench::scenarios::load_scenario_text(faultbench::fuzz::as_text(data, size), "fuzz.yaml",
                                              FAULTBENCH_SOURCE_DIR "/scenarios");
  });
  return 0;
}
