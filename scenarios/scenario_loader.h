#pragma once
// Strict loading of scenario YAML files (schema: docs/scenarios.md). An unknown key, a missing
// required key, a wrong type, an out-of-range value or an unknown fault throws base::InputError
// naming the file, line, column and key path.

#include <string>

#include "scenarios/scenario_spec.h"

namespace faultbench::scenarios {

// Reads a scenario file; relative paths in it are taken from the file's directory.
ScenarioSpec load_scenario(const std::string& path);
// Reads scenario text; source_name names it in messages and base_dir resolves relative paths.
ScenarioSpec load_scenario_text(const std::string& text, const std::string& source_name,
                                const std::string& base_dir);

}  // namespace faultbench::scenarios
