#include "kb/owl_rl_rules.h"

#include "kb/internal/rule_text.h"

namespace faultbench::kb {

namespace {

struct RuleText {
  const char* name;
  const char* text;
};

// Body atoms in the order of the W3C tables, so an explanation lists the premises that way.
constexpr RuleText kRules[] = {
    // Table 9: the schema.
    {"scm-sco", "?c1 rdfs:subClassOf ?c2 . ?c2 rdfs:subClassOf ?c3 -> ?c1 rdfs:subClassOf ?c3"},
    {"scm-spo",
     "?p1 rdfs:subPropertyOf ?p2 . ?p2 rdfs:subPropertyOf ?p3 -> ?p1 rdfs:subPropertyOf ?p3"},
    {"scm-dom1", "?p rdfs:domain ?c1 . ?c1 rdfs:subClassOf ?c2 -> ?p rdfs:domain ?c2"},
    {"scm-dom2", "?p2 rdfs:domain ?c . ?p1 rdfs:subPropertyOf ?p2 -> ?p1 rdfs:domain ?c"},
    {"scm-rng1", "?p rdfs:range ?c1 . ?c1 rdfs:subClassOf ?c2 -> ?p rdfs:range ?c2"},
    {"scm-rng2", "?p2 rdfs:range ?c . ?p1 rdfs:subPropertyOf ?p2 -> ?p1 rdfs:range ?c"},
    // Table 7: classes.
    {"cax-sco", "?c1 rdfs:subClassOf ?c2 . ?x rdf:type ?c1 -> ?x rdf:type ?c2"},
    {"cax-eqc1", "?c1 owl:equivalentClass ?c2 . ?x rdf:type ?c1 -> ?x rdf:type ?c2"},
    {"cax-eqc2", "?c1 owl:equivalentClass ?c2 . ?x rdf:type ?c2 -> ?x rdf:type ?c1"},
    // Table 5: properties.
    {"prp-dom", "?p rdfs:domain ?c . ?x ?p ?y -> ?x rdf:type ?c"},
    {"prp-rng", "?p rdfs:range ?c . ?x ?p ?y -> ?y rdf:type ?c"},
    {"prp-spo1", "?p1 rdfs:subPropertyOf ?p2 . ?x ?p1 ?y -> ?x ?p2 ?y"},
    {"prp-inv1", "?p1 owl:inverseOf ?p2 . ?x ?p1 ?y -> ?y ?p2 ?x"},
    {"prp-inv2", "?p1 owl:inverseOf ?p2 . ?x ?p2 ?y -> ?y ?p1 ?x"},
    {"prp-symp", "?p rdf:type owl:SymmetricProperty . ?x ?p ?y -> ?y ?p ?x"},
    {"prp-trp", "?p rdf:type owl:TransitiveProperty . ?x ?p ?y . ?y ?p ?z -> ?x ?p ?z"},
};

}  // namespace

std::vector<DatalogRule> owl_rl_rules(Store& store) {
  std::vector<DatalogRule> rules;
  for (const RuleText& r : kRules) rules.push_back(internal::parse_rule(store, r.name, r.text));
  return rules;
}

}  // namespace faultbench::kb
