#include "kb/internal/query_terms.h"

namespace faultbench::kb::internal {

const Term& QueryTerms::term(TermId id) const {
  const TermId index = id & ~kLiteralIdBit;
  if (index < kFirstComputed) return dictionary_.term(id);
  return (is_literal_id(id) ? literals_ : resources_)[index - kFirstComputed];
}

TermId QueryTerms::id(const Term& term) {
  if (const std::optional<TermId> known = dictionary_.find(term)) return *known;
  const auto [it, fresh] =
      computed_.try_emplace(Key{term.kind, term.value, term.datatype, term.language}, 0);
  if (fresh) {
    std::vector<Term>& terms = term.is_literal() ? literals_ : resources_;
    it->second = static_cast<TermId>(kFirstComputed + terms.size()) |
                 (term.is_literal() ? kLiteralIdBit : 0u);
    terms.push_back(term);
  }
  return it->second;
}

}  // namespace faultbench::kb::internal
