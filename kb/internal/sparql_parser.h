#pragma once
// SPARQL 1.1 queries read into their syntax tree: the lexer (sparql_lexer.cc) and the grammar
// Bison builds from sparql_grammar.yy.

#include <string_view>

#include "kb/internal/sparql_syntax.h"

namespace faultbench::kb::internal {

// The syntax tree of `text`. Throws base::InputError "SPARQL query, line L, column C: ..." for
// text that is not UTF-8, or that the grammar refuses.
SyntaxTree parse_sparql(std::string_view text);

}  // namespace faultbench::kb::internal
