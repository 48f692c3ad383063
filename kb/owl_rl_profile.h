#pragma once
// The axioms of an ontology that the reasoner does not apply, so that none is dropped silently:
// OWL constructs outside the OWL 2 RL profile (W3C OWL 2 Profiles, section 4.2: no minimum or
// exact cardinalities, maxima of 0 and 1 only, no existentials, unions or enumerations as
// superclasses, no reflexive properties, no self restrictions, no disjoint unions, no datatype
// restrictions).

#include <string>
#include <vector>

#include "kb/store.h"

namespace faultbench::kb {

// One axiom left unapplied: the triple that states it and why.
struct UnappliedAxiom {
  Triple triple;
  std::string why;  // "a minimum cardinality is outside OWL 2 RL", ...
};

// The unapplied axioms stated in `graph`, in triple order.
std::vector<UnappliedAxiom> unapplied_axioms(const Store& store, Graph graph);

}  // namespace faultbench::kb
