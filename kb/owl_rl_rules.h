#pragma once
// The OWL 2 RL rules (W3C OWL 2 Profiles, section 4.3) as datalog rules over one store's ids, so
// the reasoner evaluates them with the same engine as the SWRL rules of an ontology.

#include <vector>

#include "kb/rule.h"
#include "kb/store.h"

namespace faultbench::kb {

// The rules with a fixed body, named as in the W3C tables ("cax-sco", "prp-trp", ...); interns
// their vocabulary into `store`.
std::vector<DatalogRule> owl_rl_rules(Store& store);

}  // namespace faultbench::kb
