#pragma once
// SPARQL's ORDER BY order of terms (SPARQL 1.1 section 15.1), which MIN and MAX use too.

#include <cmath>
#include <optional>
#include <unordered_map>

#include "kb/internal/query_terms.h"
#include "kb/xsd_number.h"

namespace faultbench::kb::internal {

// SPARQL's ORDER BY order of terms: unbound, blank nodes, IRIs, literals; numbers by value (NaN
// after every other number: it has no order, and a sort needs one), other literals by lexical
// form, then datatype.
class TermOrder {
 public:
  explicit TermOrder(const QueryTerms& terms) : terms_(terms) {}

  int compare(TermId a, TermId b) {
    if (a == b) return 0;
    if (a == kAnyTerm || b == kAnyTerm) return a == kAnyTerm ? -1 : 1;
    const Term& x = terms_.term(a);
    const Term& y = terms_.term(b);
    const int rank_x = rank(x), rank_y = rank(y);
    if (rank_x != rank_y) return rank_x < rank_y ? -1 : 1;
    if (x.is_literal()) {
      const XsdNumber* nx = number(a, x);
      const XsdNumber* ny = number(b, y);
      if (nx != nullptr && ny != nullptr) {
        const bool nan_x = std::isnan(nx->value), nan_y = std::isnan(ny->value);
        if (nan_x != nan_y) return nan_x ? 1 : -1;
        if (const std::optional<int> c = compare_numbers(*nx, *ny); c && *c != 0) return *c;
      } else if ((nx != nullptr) != (ny != nullptr)) {
        return nx != nullptr ? -1 : 1;
      }
    }
    if (const int c = x.value.compare(y.value); c != 0) return c < 0 ? -1 : 1;
    if (const int c = x.datatype.compare(y.datatype); c != 0) return c < 0 ? -1 : 1;
    return x.language.compare(y.language) < 0 ? -1 : 1;
  }

 private:
  static int rank(const Term& t) { return t.is_blank() ? 0 : t.is_iri() ? 1 : 2; }
  const XsdNumber* number(TermId id, const Term& t) {
    const auto [it, fresh] = numbers_.try_emplace(id);
    if (fresh && t.is_literal()) it->second = parse_xsd_number(t.value, t.datatype);
    return it->second ? &*it->second : nullptr;
  }

  const QueryTerms& terms_;
  std::unordered_map<TermId, std::optional<XsdNumber>> numbers_;  // nodes: stable addresses
};

}  // namespace faultbench::kb::internal
