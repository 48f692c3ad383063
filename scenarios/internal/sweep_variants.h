#pragma once
// The sweeps of a campaign file (docs/scenarios.md#sweeps): reading one into its variants,
// loading a scenario with a variant's parameters written into its fault, and judging each
// evaluation variant's severity against the values training saw.

#include <string>
#include <vector>

#include "robots/config_node.h"
#include "scenarios/campaign.h"
#include "scenarios/scenario_spec.h"

namespace faultbench::scenarios::internal {

// Reads scenario, fault, severity and grid or sample of a sweep item (the caller reads seeds and
// onsets, and finishes the item), and checks every variant loads: an unknown parameter or a
// value out of range names the item's key. An item with neither grid nor sample is the scenario
// as its file has it: one variant without parameters.
Sweep read_sweep(const robots::ConfigNode& item, const std::string& scenario_dir);

// The scenario file at path with the variant's parameters in place of its fault's.
ScenarioSpec load_variant(const std::string& path, const RunVariant& variant);

// Sets each evaluation variant's coverage from the severities training ran with every other
// parameter of the variant as it is: the training sweeps' variants of the same scenario and
// fault, and the scenario file's own fault when training runs the scenario as it is (it is one
// of `scenarios`).
void set_coverage(const RunSet& training, RunSet& evaluation,
                  const std::vector<std::string>& scenarios, const std::string& scenario_dir);

}  // namespace faultbench::scenarios::internal
