#pragma once
// The rules of SPARQL 1.1 that a query must keep and that a context-free grammar cannot state,
// checked on the syntax tree:
// - a blank node label names one node of one basic graph pattern (section 19.6; the triples
//   of a group that only FILTERs separate are one basic graph pattern, 18.2.2.1);
// - BIND's variable is not in scope in the group before it, and SELECT's (expr AS ?v) names a
//   variable not in scope in the WHERE clause and not projected before it (18.2.1, 19.8's
//   notes);
// - in a grouped query (GROUP BY, or an aggregate in SELECT, HAVING or ORDER BY), SELECT * is
//   refused and every variable projected or read outside an aggregate is a group key or an
//   earlier (expr AS ?v) (18.2.4.1);
// - aggregates appear only in SELECT, HAVING and ORDER BY, and never inside one another.

#include "kb/internal/sparql_syntax.h"

namespace faultbench::kb::internal {

// Throws base::InputError "SPARQL query, line L, column C: ..." naming the first rule broken.
void check_query_rules(const SyntaxTree& tree);

}  // namespace faultbench::kb::internal
