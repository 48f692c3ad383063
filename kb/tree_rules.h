#pragma once
// SWRL rules from a decision tree, one per leaf, with no human step: the path's tests become
// data-property atoms and swrlb comparisons, the leaf's class the head. The tree arrives in a
// neutral form, so kb/ does not depend on the learning tier.

#include <optional>
#include <string>
#include <vector>

#include "kb/store.h"
#include "kb/swrl.h"

namespace faultbench::kb {

// One test on the path from the root to a leaf.
struct PathCondition {
  enum class Op { kLessOrEqual, kGreater, kEquals };
  std::string attribute;  // "Ba"
  Op op = Op::kLessOrEqual;
  double threshold = 0.0;  // numeric tests
  std::string value;       // kEquals: the nominal value
};

// One leaf: the conditions that lead to it, its class and its training counts.
struct DecisionPath {
  std::vector<PathCondition> conditions;
  std::string class_name;  // "tableware"
  double weight = 0.0;     // training weight that reaches the leaf
  double errors = 0.0;     // of it, the weight not of the leaf's class
};

// How the rules' terms are named.
struct TreeRuleOptions {
  std::string ns = "http://example.org/tree#";  // namespace of properties and classes
  std::string property_prefix = "has_";         // attribute Ba -> property ns + "has_Ba"
  std::string rule_prefix = "rule_";            // leaf 3 -> rule label "rule_3"
  std::string datatype = kXsdFloat;             // of the threshold literals
  // A leaf with no condition (a one-leaf tree) has no atom to bind ?x: its rule's body is then
  // the class atom <subject_class>(?x). Empty: such a leaf is an error.
  std::string subject_class;
};

// The IRI-safe local name of a class or attribute: each character outside [A-Za-z0-9_-] is '_'
// ("build wind float" -> "build_wind_float").
std::string iri_safe_name(const std::string& name);

// The literal a threshold or data value is written as: the shortest decimal form that reads
// back as exactly the same double, so the reasoner compares the tree's own numbers; integral
// values keep a decimal point ("13.0"), as the OWL API (Protégé) writes them.
Term number_literal(double value, const std::string& datatype);

// One rule per path, in order: body has_<attr>(?x, ?<attr in lower case>) for each attribute on
// the path (one variable per attribute, reused when it repeats), then the comparison
// (swrlb:lessThanOrEqual / greaterThan / equal) with the threshold or value; head
// <class>(?x). Each rule has the label rule_prefix + (index from 1) and, as comment, the leaf's
// counts as Weka prints them ("(9.0/1.0)", or "(9.0)" without errors). Like Protégé's, the rules
// have no IRI (they are written as blank nodes): the OWL API 5.1 drops the body and head of an
// IRI-named swrl:Imp it reads from Turtle or N-Triples. Interns its terms in `store`. Throws
// base::InputError for a leaf with no condition and no subject_class.
std::vector<SwrlRule> rules_from_tree(Store& store, const std::vector<DecisionPath>& paths,
                                      const TreeRuleOptions& options);

// The share of a leaf's training weight that is of its class, 1 - errors / weight, read back from
// the comment rules_from_tree gives its rule ("(9.0/1.0)" -> 0.889, "(70.0)" -> 1); nullopt for a
// comment of another form or a weight of 0.
std::optional<double> leaf_accuracy(const std::string& comment);

}  // namespace faultbench::kb
