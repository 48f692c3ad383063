#pragma once
// The diagnosers a campaign compares, made from one trained model: two_tier first (the one in
// the loop), then ml_only, kb_only and the stock-ROS baseline.

#include <memory>
#include <vector>

#include "diagnosis/diagnoser.h"
#include "diagnosis/model_bundle.h"

namespace faultbench::diagnosis {

// bundle must outlive the diagnosers. Throws base::InputError when the bundle cannot drive one.
std::vector<std::unique_ptr<Diagnoser>> make_diagnosers(const ModelBundle& bundle);

}  // namespace faultbench::diagnosis
