#pragma once
// The learnt J48 tree in the knowledge tier's neutral form, so kb/ can turn it into SWRL rules
// without knowing the learning tier.

#include <vector>

#include "kb/tree_rules.h"
#include "ml/j48.h"

namespace faultbench::diagnosis {

// One DecisionPath per leaf of the trained tree, in Weka's printing order: the conditions from
// the root (attribute names, thresholds or nominal values), the leaf's class and its counts.
std::vector<kb::DecisionPath> decision_paths(const ml::J48& tree);

}  // namespace faultbench::diagnosis
