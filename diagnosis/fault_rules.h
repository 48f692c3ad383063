#pragma once
// The Jackal's rules from the learnt tree: a J48 trained on one feature set's rows becomes one
// SWRL rule per leaf over the live vocabulary of diagnosis ticks — a tick is a jackal:Tick
// individual with one functional data property jackal:has_feature_<name> per feature (declared
// for both sets in kb/ontologies/jackal_features.ttl), and each leaf's class is the Jackal
// ontology's class of that row label (jackal:Normal, jackal:AbNormalFlatyre, ...).

#include <string>
#include <vector>

#include "diagnosis/features.h"
#include "kb/rdf_io.h"
#include "kb/store.h"
#include "kb/swrl.h"
#include "kb/tree_rules.h"
#include "ml/j48.h"

namespace faultbench::diagnosis {

// The Jackal ontology's namespace.
inline constexpr const char* kJackalNs = "http://faultbench.org/ontology/jackal#";
// The namespace of the tree rules' variables.
inline constexpr const char* kTreeRuleVariableNs = "http://faultbench.org/ontology/jackal/tree#";

// jackal:has_feature_<name> of a feature ("imu_age_s" -> jackal:has_feature_imu_age_s).
std::string feature_property_iri(const std::string& feature);
// The class of a row label ("AbNormalFlatyre" -> jackal:AbNormalFlatyre).
std::string row_class_iri(const std::string& label);

// How tree rules are named: the Jackal namespace, has_feature_<attribute>, labels tree_rule_<n>,
// thresholds as xsd:double (the type the diagnoser asserts feature values in).
kb::TreeRuleOptions fault_rule_options();

// One rule per leaf of `tree`, in Weka's printing order. Throws base::InputError when the tree
// tests an attribute that is not a feature of `kind`, or a leaf's class is not a row label of
// dataset_class_labels().
std::vector<kb::SwrlRule> fault_rules(kb::Store& store, const ml::J48& tree, FeatureSetKind kind);

// The rules as Turtle (tree_rules.ttl of a model directory): the swrl:Imp nodes, written by
// kb/swrl.h as Protégé writes them, after the prefixes jackal, swrl, swrlb, swrla, rdfs, xsd.
std::string tree_rules_turtle(const ml::J48& tree, FeatureSetKind kind);

// The prefixes the generated rule files are written with: jackal, var, swrl, swrlb, swrla, rdf,
// rdfs, owl, xsd.
std::vector<kb::Prefix> fault_rule_prefixes();

// Makes the generated rule file of `store` the ontology `ontology_iri` (for example
// http://faultbench.org/ontology/jackal/tree) importing the feature vocabulary
// (jackal_features.ttl, which imports jackal.ttl), so that Protégé opens it with the vocabulary
// its rules and individuals use.
void add_rule_ontology_header(kb::Store& store, const std::string& ontology_iri);

// The rules in Protégé's syntax, one line each: `tree_rule_1: has_feature_imu_age_s(?x, ?a) ^
// swrlb:greaterThan(?a, 0.35) -> AbNormalImuIntercept(?x)`.
std::vector<std::string> tree_rules_protege(const ml::J48& tree, FeatureSetKind kind);

// The vocabulary of live feature values, kb/ontologies/jackal_features.ttl: one functional data
// property per feature of the extended set (a superset of the paper's), with its unit and
// meaning as comment.
std::string feature_vocabulary_turtle();

}  // namespace faultbench::diagnosis
