#pragma once
// SWRL rules in RDF, as Protégé reads and writes them (the W3C SWRL submission's RDF vocabulary),
// compiled to and from the reasoner's datalog form (kb/rule.h).

#include <string>
#include <vector>

#include "kb/rule.h"
#include "kb/store.h"

namespace faultbench::kb {

inline constexpr const char* kSwrl = "http://www.w3.org/2003/11/swrl#";
inline constexpr const char* kSwrlb = "http://www.w3.org/2003/11/swrlb#";
// Protégé's rule annotations (swrla:isRuleEnabled).
inline constexpr const char* kSwrla = "http://swrl.stanford.edu/ontologies/3.3/swrla.owl#";

// One swrl:Imp with its annotations and its datalog form. A class atom C(?x) is the triple
// (?x rdf:type C), sameAs / differentFrom atoms are owl:sameAs / owl:differentFrom triples.
struct SwrlRule {
  std::string iri;      // the swrl:Imp's IRI; empty when it is a blank node
  std::string label;    // rdfs:label; may be empty
  std::string comment;  // rdfs:comment; may be empty
  bool enabled = true;  // swrla:isRuleEnabled; a rule without it is enabled, as in Protégé
  DatalogRule rule;     // rule.name: the label, else the IRI, else "_:" and the blank label
};

// Every swrl:Imp of `graph`, in the order their nodes entered the store. The body and head are
// followed as rdf:Lists (rdf:first / rdf:rest; swrl:AtomList types are not needed); variables
// are the IRIs typed swrl:Variable there, named by their local names and numbered in order of
// first use (body, then head). Interns the vocabulary it needs. Throws base::InputError naming
// the rule for a malformed list or atom, an unknown built-in or an unsafe rule (validate_rule);
// with `left_out` given, such a rule is left out instead and the error's message appended there,
// so that one rule the reasoner cannot apply does not cost a user's ontology all the others.
std::vector<SwrlRule> read_swrl_rules(Store& store, Graph graph,
                                      std::vector<std::string>* left_out = nullptr);

// The triples of `graph` that encode its swrl:Imps, as read_swrl_rules follows them: each rule
// node's own triples, its body and head lists with their atoms, each built-in's argument list
// (not the arguments), and the swrl:Variable type of every variable; sorted, each once. What is
// left is the ontology the rules reason over (a reasoner needs the rules, not their syntax).
std::vector<Triple> swrl_rule_encoding(const Store& store, Graph graph);

// The datalog rules of the enabled ones.
std::vector<DatalogRule> enabled_rules(const std::vector<SwrlRule>& rules);

// Writes `rules` (their terms ids of `store`) into `graph` as Protégé does: a swrl:Imp (the
// rule's IRI, else a fresh blank node, as Protégé writes rules; prefer that: the OWL API 5.1
// loses the body and head of an IRI-named rule read from Turtle) with swrl:body / swrl:head lists
// typed swrl:AtomList, variables `variable_namespace` + name typed swrl:Variable, built-in
// swrl:arguments as an rdf:List (nodes typed rdf:List), swrla:isRuleEnabled, rdfs:label and
// rdfs:comment. A property atom is data-valued when its object is a literal, a built-in argument or
// the property is an owl:DatatypeProperty in any graph. Each built-in is written right after the
// body atom that binds the last of its inputs. Throws base::InputError naming the rule when it has
// a variable predicate or class, or an internal built-in, which SWRL cannot say.
void write_swrl_rules(Store& store, Graph graph, const std::vector<SwrlRule>& rules,
                      const std::string& variable_namespace);

// The rule in Protégé's human-readable syntax, atoms in the order write_swrl_rules uses:
// `has_Ba(?x, ?ba) ^ swrlb:lessThanOrEqual(?ba, 0.27) -> Tableware(?x)`. IRIs by local name;
// numbers and booleans bare, strings quoted, other literals "lexical"^^datatype.
std::string to_protege_syntax(const DatalogRule& rule, const Dictionary& dictionary);

// The local name of an IRI: after its last '#', else '/', else ':'.
std::string local_name(const std::string& iri);

}  // namespace faultbench::kb
