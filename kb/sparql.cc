#include "kb/sparql.h"

#include "kb/internal/query_terms.h"
#include "kb/internal/rasqal_query.h"
#include "kb/internal/sparql_eval.h"

namespace faultbench::kb {

SparqlResult sparql_query(const Store& store, std::string_view query) {
  return sparql_query(store, query, SparqlOptions{});
}

SparqlResult sparql_query(const Store& store, std::string_view query,
                          const SparqlOptions& options) {
  internal::QueryTerms terms(store.dictionary());
  internal::RasqalQuery parsed(query, terms);
  const internal::Query& q = parsed.query();
  const std::vector<std::vector<TermId>> rows = internal::evaluate_query(
      store, q, parsed, {options.graphs, options.timeout_seconds, options.max_solutions}, terms);
  SparqlResult result;
  result.is_ask = q.is_ask;
  if (q.is_ask) {
    result.ask = !rows.empty();
    return result;
  }
  for (int v : q.projection) result.variables.push_back(q.variables[static_cast<std::size_t>(v)]);
  result.rows.reserve(rows.size());
  for (const auto& ids : rows) {
    std::vector<std::optional<Term>>& row = result.rows.emplace_back();
    row.reserve(ids.size());
    for (TermId id : ids) {
      if (id == kAnyTerm) {
        row.emplace_back();
      } else {
        row.emplace_back(terms.term(id));
      }
    }
  }
  return result;
}

}  // namespace faultbench::kb
