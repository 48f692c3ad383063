#pragma once
// The part of the simulator's truth the mission tests examine, as a CSV beside a recorded run:
// one row per sample, time_ns, the base's planar position and velocity in the world, each
// wheel's rolling radius and angular velocity, then the planar position of each dropped
// obstacle. Numbers are written with 17 significant digits, so they read back exactly.

#include <cstdint>
#include <string>
#include <vector>

#include "sim/world.h"

namespace faultbench::scenarios {

// ns between two truth samples (10 Hz).
inline constexpr std::int64_t kTruthPeriodNs = 100'000'000;

void write_truth_csv(const std::string& path, const std::vector<sim::TruthState>& truth);

// Reads write_truth_csv's file back. Only the fields it wrote are set: X_WB and X_WO carry
// their translation's x and y, v_WB its x and y, each wheel its joint, radius and angular
// velocity. Throws base::InputError naming the file and line of a malformed row.
std::vector<sim::TruthState> read_truth_csv(const std::string& path);

}  // namespace faultbench::scenarios
