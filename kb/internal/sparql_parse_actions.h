#pragma once
// What the grammar's actions (sparql_grammar.yy) do beyond adding a node: the rules whose node
// is put together from parts. Used by the generated parser only.

#include <string>
#include <string_view>
#include <vector>

#include "kb/internal/sparql_syntax.h"

namespace faultbench::kb::internal {

// "", "DISTINCT" or "REDUCED" for the grammar's codes 0, 1 and 2.
std::string select_modifier_text(int code);
// A SolutionModifier with None for GROUP BY, HAVING and ORDER BY (the rule above fills them)
// and `limit` and `offset` (-1: None).
int solution_modifier_node(SyntaxTree& tree, SyntaxPosition where, int limit, int offset);
// VALUES ?x { a b }: one row per value.
int one_variable_values(SyntaxTree& tree, SyntaxPosition where, int variable, int values);
// Values(DataVars, rows...) from the rows gathered in the Values node `rows`.
int values_node(SyntaxTree& tree, SyntaxPosition where, int variables, int rows);
// Puts `subject` first in the Triples node `triples`, `verb` first in the Property `property`.
int with_subject(SyntaxTree& tree, int triples, int subject);
int with_verb(SyntaxTree& tree, int property, int verb);
// In("IN" or "NOT IN") of `left` and the members of the expression list `list`.
int in_node(SyntaxTree& tree, SyntaxPosition where, int left, int list, std::string_view op);
// A built-in call named by the lexer's leaf `name`.
int call(SyntaxTree& tree, int name, std::vector<int> arguments);
// Aggregate(name) with `distinct` (Name or None) and `argument`.
int aggregate_node(SyntaxTree& tree, SyntaxPosition where, std::string name, int distinct,
                   int argument);
// Throws base::InputError "SPARQL query, line L, column C: message".
[[noreturn]] void throw_syntax_error(SyntaxPosition where, const std::string& message);

}  // namespace faultbench::kb::internal
