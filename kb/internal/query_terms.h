#pragma once
// The terms one SPARQL query sees: the store's, and the values its expressions compute
// (SELECT (expr AS ?v), BIND, ORDER BY expr) that the store lacks. A computed term gets an id
// of its own, past every id the dictionary gives, with the literal bit when it is a literal; a
// computed term the store has keeps the store's id, so that equal terms always have equal ids
// (joins, DISTINCT and the store's patterns compare ids). The store is never changed.

#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "kb/dictionary.h"
#include "kb/term.h"

namespace faultbench::kb::internal {

class QueryTerms {
 public:
  explicit QueryTerms(const Dictionary& dictionary) : dictionary_(dictionary) {}

  const Dictionary& dictionary() const { return dictionary_; }
  // The term of an id from the dictionary or from id().
  const Term& term(TermId id) const;
  // The id of `term`: the dictionary's, else one made for it once.
  TermId id(const Term& term);

 private:
  // Computed ids start here (below kLiteralIdBit, with it for literals): a dictionary would
  // need more than 1.8 billion terms of one kind to reach them.
  static constexpr TermId kFirstComputed = 0x70000000u;

  const Dictionary& dictionary_;
  std::vector<Term> resources_, literals_;  // [id - kFirstComputed], without the literal bit
  using Key = std::tuple<TermKind, std::string, std::string, std::string>;
  std::map<Key, TermId> computed_;
};

}  // namespace faultbench::kb::internal
