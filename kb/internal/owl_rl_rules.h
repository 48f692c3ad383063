#pragma once
// The OWL 2 RL rules (W3C OWL 2 Profiles, section 4.3) as datalog rules over one store's ids, so
// the reasoner evaluates them with the same engine as the SWRL rules of an ontology.

#include <vector>

#include "kb/rule.h"
#include "kb/store.h"

namespace faultbench::kb::internal {

// The rules with a fixed body, named as in the W3C tables ("cax-sco", "prp-trp", ...), those
// with an empty one (cls-thing, prp-ap, dt-type1: axiomatic triples) among them; interns their
// vocabulary into `store`.
std::vector<DatalogRule> owl_rl_rules(Store& store);

// The rules over RDF lists, instantiated from the lists the asserted and live graphs hold now:
// cax-adc for each owl:AllDisjointClasses (one rule per pair of members), eq-diff2 and eq-diff3
// for each owl:AllDifferent (owl:members, owl:distinctMembers), cls-int1, cls-int2 and scm-int
// for each owl:intersectionOf, cls-uni and scm-uni for each owl:unionOf, prp-spo2 for each
// owl:propertyChainAxiom, prp-key for each owl:hasKey, cls-oo for each owl:oneOf and prp-adp
// for each owl:AllDisjointProperties (one rule per pair of members). A malformed list gives no
// rule.
std::vector<DatalogRule> owl_rl_list_rules(Store& store);

// The terms whose triples owl_rl_list_rules reads, interned once.
class ListVocabulary {
 public:
  explicit ListVocabulary(Store& store);
  // Whether a change to `t` can change what owl_rl_list_rules builds (a list triple, owl:members,
  // owl:distinctMembers, intersectionOf, unionOf, propertyChainAxiom, hasKey, oneOf, or the type
  // AllDisjointClasses / AllDifferent / AllDisjointProperties).
  bool touches(const Triple& t) const;

 private:
  TermId type_, first_, rest_, members_, distinct_members_, all_disjoint_, all_different_,
      all_disjoint_properties_;
  TermId list_properties_[5];  // intersectionOf, unionOf, propertyChainAxiom, hasKey, oneOf
};

}  // namespace faultbench::kb::internal
