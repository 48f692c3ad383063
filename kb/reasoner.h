#pragma once
// Forward chaining over the store: the closure of the asserted and live graphs under datalog
// rules — the OWL 2 RL rules (W3C OWL 2 Profiles, section 4.3, kb/owl_rl_rules.h) and any rules
// added (SWRL rules of an ontology) — computed semi-naively by one engine into the inferred
// graph, with the rule and premises of every inferred triple.

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "kb/rule.h"
#include "kb/store.h"

namespace faultbench::kb {

// Why an inferred triple holds: the rule's name and the premises (one per body atom, in the
// rule's body order) of the derivation that first produced it.
struct Explanation {
  std::string rule;
  std::vector<Triple> premises;
};

// A rule with no head matched: the rule's name and the facts (its body's premises, sorted, each
// once) that clash.
struct Inconsistency {
  std::string rule;
  std::vector<Triple> facts;
  bool operator==(const Inconsistency&) const = default;
  auto operator<=>(const Inconsistency&) const = default;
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
  // Reasons over `store`, which must outlive the reasoner, with the OWL 2 RL rules.
  explicit Reasoner(Store& store);
  ~Reasoner();
  Reasoner(const Reasoner&) = delete;
  Reasoner& operator=(const Reasoner&) = delete;

  // Adds rules (SWRL rules compiled to datalog) to those applied from the next materialise();
  // throws base::InputError naming the rule when one is unsafe or malformed (validate_rule),
  // adding none of them then.
  void add_rules(std::vector<DatalogRule> rules);

  // Drops the inferred graph and recomputes it from the asserted and live graphs.
  MaterialiseStats materialise();

  // The explanation of an inferred triple, or nullptr when the triple was not inferred.
  const Explanation* explain(const Triple& triple) const;

  // Every match of a rule with no head in the current closure, sorted.
  const std::vector<Inconsistency>& inconsistencies() const;

 private:
  class Engine;
  std::unique_ptr<Engine> engine_;
};

}  // namespace faultbench::kb
