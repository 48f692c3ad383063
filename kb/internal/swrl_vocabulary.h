#pragma once
// The RDF, RDFS, OWL and SWRL IRIs that SWRL reading, writing and printing share, and the order
// in which a datalog rule's body atoms and built-ins are written.

#include <cstddef>
#include <string>
#include <vector>

#include "kb/rule.h"
#include "kb/swrl.h"

namespace faultbench::kb::internal {

inline const std::string kRdfNs = "http://www.w3.org/1999/02/22-rdf-syntax-ns#";
inline const std::string kRdfsNs = "http://www.w3.org/2000/01/rdf-schema#";
inline const std::string kOwlNs = "http://www.w3.org/2002/07/owl#";
inline const std::string kSwrlNs = kSwrl;
inline const std::string kSwrlbNs = kSwrlb;
inline const std::string kIsRuleEnabled = std::string(kSwrla) + "isRuleEnabled";

// One item of a rule body as SWRL lists it: a triple atom or a built-in, by index.
struct BodyItem {
  bool builtin = false;
  std::size_t index = 0;
};

// The body atoms in their order, each built-in placed right after the atom that binds the last
// of its inputs (so `has_Ba(?x, ?ba) ^ swrlb:lessThanOrEqual(?ba, 0.27) ^ has_Mg(...)`).
std::vector<BodyItem> body_order(const DatalogRule& rule);

}  // namespace faultbench::kb::internal
