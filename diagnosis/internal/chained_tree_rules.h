#pragma once
// The J48 tree's SWRL rules rewritten for the incremental reasoner: one rule per edge of the tree
// instead of one per leaf, so a tick derives only its own path (tick_graph.h).

#include <vector>

#include "kb/rule.h"
#include "kb/store.h"

namespace faultbench::diagnosis::internal {

// The name prefix of the rules that evaluate the tree edge by edge (tree_node_<n>).
inline constexpr const char* kTreeNodePrefix = "tree_node_";

// The tree's rules (named tree_rule_*) as edge rules and leaf rules, the other rules unchanged;
// interns the nodes' IRIs (jackal:tree_node_<n>) into `store`.
std::vector<kb::DatalogRule> chained_tree_rules(std::vector<kb::DatalogRule> rules,
                                                kb::Store& store);

}  // namespace faultbench::diagnosis::internal
