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

// What one incremental update did.
struct UpdateStats {
  std::size_t changed = 0;    // triples of the batch the graph did not hold (add) or held (remove)
  std::size_t inferred = 0;   // triples added to the inferred graph
  std::size_t withdrawn = 0;  // triples leaving the inferred graph (stated now, or not following)
  std::size_t overdeleted = 0;  // remove: inferred triples with a derivation using a removed fact
  std::size_t rederived = 0;    // remove: over-deleted or removed triples that still follow
  // A change to the lists the list rules read (or no materialisation yet): the inferred graph
  // was recomputed, and `withdrawn` / `inferred` count the whole old and new inferred graphs.
  bool recomputed = false;
};

// Computes and explains the inferred graph of one store. A triple holds when any graph has it;
// the inferred graph only holds what the other two do not. Conclusions with a literal subject
// or predicate (prp-rng on a data property, say) are not stored: RDF has no such triples.
class Reasoner {
 public:
  // Reasons over `store`, which must outlive the reasoner, with the OWL 2 RL rules.
  explicit Reasoner(Store& store);
  // A reasoner over `store` in the state `other` is in: its rules compiled, its closure and
  // explanations, without materialising again. `store` must be a copy of other's store, made
  // while other held its present state (a knowledge base built once, then copied per user).
  Reasoner(const Reasoner& other, Store& store);
  ~Reasoner();
  Reasoner(const Reasoner&) = delete;
  Reasoner& operator=(const Reasoner&) = delete;

  // Adds rules (SWRL rules compiled to datalog) to those applied from the next materialise();
  // throws base::InputError naming the rule when one is unsafe or malformed (validate_rule),
  // adding none of them then.
  void add_rules(std::vector<DatalogRule> rules);

  // Drops the inferred graph and recomputes it from the asserted and live graphs.
  MaterialiseStats materialise();

  // Adds `triples` to `graph` (asserted or live) and derives only their consequences,
  // semi-naively from them. A triple that was inferred moves out of the inferred graph. Before
  // the first materialise() (or after add_rules), materialises instead.
  UpdateStats add(Graph graph, const std::vector<Triple>& triples);

  // Removes `triples` from `graph` (asserted or live) and withdraws exactly the inferred triples
  // that no longer follow (DRed: over-delete what has a derivation using a removed fact,
  // re-derive what still has one, propagate). A removed triple that still follows from the rest
  // becomes inferred.
  UpdateStats remove(Graph graph, const std::vector<Triple>& triples);

  // The explanation of an inferred triple, or nullptr when the triple was not inferred.
  const Explanation* explain(const Triple& triple) const;

  // Every match of a rule with no head in the current closure, sorted.
  const std::vector<Inconsistency>& inconsistencies() const;

 private:
  class Engine;
  std::unique_ptr<Engine> engine_;
};

}  // namespace faultbench::kb
