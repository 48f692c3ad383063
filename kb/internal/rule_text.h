#pragma once
// A compact text form for writing rules in code and tests:
//   "?c1 rdfs:subClassOf ?c2 . ?x rdf:type ?c1 -> ?x rdf:type ?c2"
// Atoms are separated by " . ", the body from the head by "->" (an empty head concludes false).
// Terms: ?var, a CURIE with prefix rdf, rdfs, owl, xsd or ex (http://example.org/robot#), an
// <iri>, or a literal "lexical"^^xsd:type (no spaces). A built-in atom is its name
// (builtin_name, e.g. swrlb:lessThan) followed by its arguments.

#include <string>
#include <string_view>

#include "kb/rule.h"
#include "kb/store.h"

namespace faultbench::kb::internal {

// Parses and validates the rule, interning its constants into `store`; throws
// base::InputError naming the rule on a malformed text.
DatalogRule parse_rule(Store& store, std::string name, std::string_view text);

}  // namespace faultbench::kb::internal
