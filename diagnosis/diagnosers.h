#pragma once
// The diagnosers a campaign compares, made from one trained model: two_tier first (the one in
// the loop when they share a run), then ml_only, kb_only and the stock-ROS baseline.

#include <memory>
#include <string>
#include <vector>

#include "diagnosis/diagnoser.h"
#include "diagnosis/model_bundle.h"

namespace faultbench::diagnosis {

// In kDiagnoserNames' order (diagnosis/results.h). bundle must outlive the diagnosers. Throws
// base::InputError when the bundle cannot drive one.
std::vector<std::unique_ptr<Diagnoser>> make_diagnosers(const ModelBundle& bundle);
// The one of that name; base::InputError naming it when there is none.
std::unique_ptr<Diagnoser> make_diagnoser(const ModelBundle& bundle, const std::string& name);

}  // namespace faultbench::diagnosis
