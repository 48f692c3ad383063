// A URDF (robots/jackal.urdf) read with urdfdom, then walked as the simulator walks it: every
// link's pose through the joints, the total mass, the footprint on the floor.

#include "robots/robot_model.h"
#include "sim/floor_footprint.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  faultbench::fuzz::refused_or_done([&] {
    const auto robot = faultbench::robots::RobotModel::from_urdf_string(
        faultbench::fuzz::as_text(data, size), "fuzz.urdf");
    for (const faultbench::robots::Link& l : robot.links()) robot.X_RootL(l.name);
    robot.total_mass();
    faultbench::sim::footprint_bounds(robot);
  });
  return 0;
}
