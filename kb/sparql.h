#pragma once
// SPARQL 1.1 SELECT, ASK and CONSTRUCT over the store: every graph at once (a fact holds when
// any graph has it), so asserted, inferred and live facts answer together. The bench's parser
// reads the query (the W3C grammar, with Bison); the store's own indexes evaluate it, and
// Rasqal computes the expressions the store's algebra does not (docs/kb.md).

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "kb/store.h"
#include "kb/term.h"

namespace faultbench::kb {

// One triple of a CONSTRUCT's graph.
struct SparqlTriple {
  Term s, p, o;
  bool operator==(const SparqlTriple&) const = default;
};

// The answer of a query: a truth value for ASK, a table of bindings for SELECT, a graph for
// CONSTRUCT.
struct SparqlResult {
  bool is_ask = false;
  bool ask = false;                    // ASK: whether the pattern has a solution
  std::vector<std::string> variables;  // SELECT: the projected variables (names without '?')
  std::vector<std::vector<std::optional<Term>>> rows;  // SELECT: one per solution; nullopt is
                                                       // an unbound variable
  bool is_graph = false;
  std::vector<SparqlTriple> triples;  // CONSTRUCT: each once, in the order first made
};

// Runs a query over every graph of `store`. Supported: PREFIX/BASE, SELECT (with *, DISTINCT,
// REDUCED, projection, (expr AS ?v)), ASK, CONSTRUCT, basic graph patterns, groups, OPTIONAL,
// UNION, MINUS, BIND, VALUES, sub-queries, property paths, FILTER (with EXISTS, and any SPARQL
// expression Rasqal evaluates: comparisons, regex, bound, &&, ||, !, str, arithmetic, the SPARQL
// 1.1 functions ...), GROUP BY, HAVING and the aggregates, ORDER BY, LIMIT, OFFSET. Throws
// base::InputError with the line and column for a malformed query, and naming the construct for
// one that parses but is not supported (DESCRIBE, GRAPH, FROM, SERVICE).
SparqlResult sparql_query(const Store& store, std::string_view query);

// What a query may read and spend.
struct SparqlOptions {
  // The graphs that answer (`kb query --graph inferred`): a fact holds when one of them has it.
  std::vector<Graph> graphs = {kAllGraphs.begin(), kAllGraphs.end()};
  double timeout_seconds = 0;     // > 0: stop with base::InputError after this long
  std::size_t max_solutions = 0;  // > 0: stop once the solutions made on the way (every join's
                                  // rows, not just the answer's) exceed this many
};

// The same with `options`. A query that runs out of time or solutions throws base::InputError
// saying which; LIMIT (without ORDER BY or DISTINCT) and ASK stop as soon as they have their
// rows when the query is one basic graph pattern with its filters.
SparqlResult sparql_query(const Store& store, std::string_view query, const SparqlOptions& options);

}  // namespace faultbench::kb
