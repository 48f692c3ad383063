// A robot's YAML (robots/jackal.yaml): the parameters URDF cannot hold.

#include "robots/robot_params.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  faultbench::fuzz::refused_or_done([&] {
    faultbench::robots::parse_robot_params(faultbench::fuzz::as_text(data, size),
                                           FAULTBENCH_SOURCE_DIR "/robots/fuzz.yaml");
  });
  return 0;
}
