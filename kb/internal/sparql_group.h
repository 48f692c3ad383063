#pragma once
// SPARQL 1.1's Group, Aggregation and HAVING (section 18.5): a grouped query's solutions
// become one row per group, its keys and aggregates bound, kept when every HAVING condition
// holds.

#include <cstddef>
#include <vector>

#include "kb/internal/query_terms.h"
#include "kb/internal/sparql_algebra.h"

namespace faultbench::kb::internal {

// Solutions as the evaluator holds them: `rows` rows of `width` ids (kAnyTerm unbound), flat.
struct Solutions {
  std::size_t width = 0;
  std::size_t rows = 0;
  std::vector<TermId> cells;
};

// The groups of `in` by `query.group_by` (one group of all, even of none, when it is empty),
// in the order their first solution came, after `query.having`.
Solutions group_solutions(const Query& query, const Solutions& in, FilterFallback& fallback,
                          QueryTerms& terms);

}  // namespace faultbench::kb::internal
