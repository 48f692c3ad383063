#pragma once
// Forward chaining over the store: the closure of the asserted and live graphs under a first set
// of OWL 2 RL rules (W3C OWL 2 Profiles, section 4.3), computed semi-naively into the inferred
// graph, with the rule and premises of every inferred triple.

#include <cstddef>
#include <map>
#include <string_view>
#include <unordered_set>
#include <vector>

#include "kb/store.h"

namespace faultbench::kb {

// The OWL 2 RL rules applied so far, by their names in the W3C tables.
enum class Rule : unsigned char {
  kCaxSco,   // c1 subClassOf c2, x type c1 -> x type c2
  kScmSco,   // c1 subClassOf c2, c2 subClassOf c3 -> c1 subClassOf c3
  kPrpDom,   // p domain c, x p y -> x type c
  kPrpRng,   // p range c, x p y -> y type c
  kPrpSpo1,  // p1 subPropertyOf p2, x p1 y -> x p2 y
  kPrpInv1,  // p1 inverseOf p2, x p1 y -> y p2 x
  kPrpInv2,  // p1 inverseOf p2, x p2 y -> y p1 x
  kPrpSymp,  // p type SymmetricProperty, x p y -> y p x
  kPrpTrp,   // p type TransitiveProperty, x p y, y p z -> x p z
  kCaxEqc1,  // c1 equivalentClass c2, x type c1 -> x type c2
  kCaxEqc2,  // c1 equivalentClass c2, x type c2 -> x type c1
  kScmSpo,   // p1 subPropertyOf p2, p2 subPropertyOf p3 -> p1 subPropertyOf p3
  kScmDom1,  // p domain c1, c1 subClassOf c2 -> p domain c2
  kScmDom2,  // p2 domain c, p1 subPropertyOf p2 -> p1 domain c
  kScmRng1,  // p range c1, c1 subClassOf c2 -> p range c2
  kScmRng2,  // p2 range c, p1 subPropertyOf p2 -> p1 range c
};

// The rule's W3C name ("cax-sco", ...).
std::string_view rule_name(Rule rule);

// Why an inferred triple holds: the rule and the premises it was first derived from.
struct Explanation {
  Rule rule = Rule::kCaxSco;
  std::vector<Triple> premises;
};

// What one materialisation did.
struct MaterialiseStats {
  std::size_t inferred = 0;  // triples added to the inferred graph
  std::size_t rounds = 0;    // semi-naive rounds until nothing new followed
};

// Computes and explains the inferred graph of one store. A triple holds when any graph has it;
// the inferred graph only holds what the other two do not. Conclusions with a literal subject
// or predicate (prp-rng on a data property, say) are not stored: RDF has no such triples.
class Reasoner {
 public:
  // Reasons over `store`, which must outlive the reasoner; interns the RDF/OWL vocabulary.
  explicit Reasoner(Store& store);

  // Drops the inferred graph and recomputes it from the asserted and live graphs.
  MaterialiseStats materialise();

  // The explanation of an inferred triple, or nullptr when the triple was not inferred.
  const Explanation* explain(const Triple& triple) const;

 private:
  bool holds(const Triple& t) const;
  // The subjects of (x rdf:type property_class) in any graph.
  std::unordered_set<TermId> typed(TermId property_class) const;
  // Calls `visit` for every triple of any graph matching `pattern`.
  template <typename Visit>
  void for_each_fact(const TriplePattern& pattern, Visit visit) const;
  // Every conclusion that has `t` as one of its premises, with the others holding now.
  void fire(const Triple& t, std::vector<std::pair<Triple, Explanation>>* out) const;

  Store& store_;
  TermId type_, sub_class_of_, sub_property_of_, domain_, range_, inverse_of_, equivalent_class_;
  TermId symmetric_, transitive_;
  std::map<Triple, Explanation> explanations_;
  std::unordered_set<TermId> symmetric_properties_;   // this round's snapshot
  std::unordered_set<TermId> transitive_properties_;  // this round's snapshot
};

}  // namespace faultbench::kb
