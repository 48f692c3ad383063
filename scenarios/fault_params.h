#pragma once
// A fault's parameters by the names of its scenario file's `params` (docs/scenarios.md), each
// with the value the run used, defaults included: what run.json and a campaign's results
// database record of every run, and what a sweep's held-out values are judged against.

#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "sim/faults.h"

namespace faultbench::scenarios {

struct FaultParam {
  std::string name;
  std::variant<double, std::string> value;
};

// In the order docs/scenarios.md lists them; an unseen obstacle's x and y only when given.
std::vector<FaultParam> fault_params(const sim::FaultSpec& fault);

// The value of a numeric parameter; nullopt when the fault has none of that name, or it is text.
std::optional<double> numeric_fault_param(const sim::FaultSpec& fault, const std::string& name);

// The parameters as a JSON object's text, keys in the order above.
std::string fault_params_json(const sim::FaultSpec& fault);

}  // namespace faultbench::scenarios
