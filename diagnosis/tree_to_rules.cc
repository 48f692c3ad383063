#include "diagnosis/tree_to_rules.h"

namespace faultbench::diagnosis {

namespace {

kb::PathCondition::Op op_of(ml::TreeCondition::Op op) {
  switch (op) {
    case ml::TreeCondition::Op::kLessOrEqual:
      return kb::PathCondition::Op::kLessOrEqual;
    case ml::TreeCondition::Op::kGreater:
      return kb::PathCondition::Op::kGreater;
    case ml::TreeCondition::Op::kEquals:
      break;
  }
  return kb::PathCondition::Op::kEquals;
}

}  // namespace

std::vector<kb::DecisionPath> decision_paths(const ml::J48& tree) {
  std::vector<kb::DecisionPath> paths;
  for (const ml::TreeLeaf& leaf : tree.leaves()) {
    kb::DecisionPath path;
    path.class_name = leaf.class_name;
    path.weight = leaf.weight;
    path.errors = leaf.errors;
    for (const ml::TreeCondition& c : leaf.conditions) {
      path.conditions.push_back({c.attribute_name, op_of(c.op), c.threshold, c.value_name});
    }
    paths.push_back(std::move(path));
  }
  return paths;
}

}  // namespace faultbench::diagnosis
