#include "kb/internal/sparql_parser.h"

#include <string>
#include <utility>

#include "base/error.h"
#include "base/utf8.h"
#include "kb/internal/sparql_grammar.h"
#include "kb/internal/sparql_lexer.h"
#include "kb/internal/sparql_parse_actions.h"
#include "kb/internal/sparql_rules.h"

namespace faultbench::kb::internal {

namespace sparql_grammar {

int yylex(Parser::value_type* value, Parser::location_type* where, SparqlLexer& lexer) {
  const SparqlToken token = lexer.next();
  *value = token.value;
  *where = token.begin;
  return token.kind;
}

}  // namespace sparql_grammar

std::string select_modifier_text(int code) {
  return code == 1 ? "DISTINCT" : code == 2 ? "REDUCED" : "";
}

int solution_modifier_node(SyntaxTree& tree, SyntaxPosition where, int limit, int offset) {
  const auto part = [&](int id) { return id >= 0 ? id : tree.add(Syntax::kNone, where); };
  return tree.add(Syntax::kSolutionModifier, where,
                  {part(-1), part(-1), part(-1), part(limit), part(offset)});
}

int one_variable_values(SyntaxTree& tree, SyntaxPosition where, int variable, int values) {
  const int out =
      tree.add(Syntax::kValues, where, {tree.add(Syntax::kDataVars, where, {variable})});
  for (int value : std::vector<int>(tree.node(values).children)) {
    tree.append(out, tree.add(Syntax::kDataRow, tree.node(value).where, {value}));
  }
  return out;
}

int values_node(SyntaxTree& tree, SyntaxPosition where, int variables, int rows) {
  // Section 19.8, the note on InlineDataFull: as many values in each row as variables.
  const std::size_t width = tree.node(variables).children.size();
  for (int row : tree.node(rows).children) {
    const std::size_t n = tree.node(row).children.size();
    if (n != width) {
      throw_syntax_error(tree.node(row).where, "a VALUES row of " + std::to_string(n) + " value" +
                                                   (n == 1 ? "" : "s") + " for " +
                                                   std::to_string(width) + " variable" +
                                                   (width == 1 ? "" : "s"));
    }
  }
  auto& children = tree.node(rows).children;
  children.insert(children.begin(), variables);
  tree.node(rows).where = where;
  return rows;
}

int with_subject(SyntaxTree& tree, int triples, int subject) {
  auto& children = tree.node(triples).children;
  children.insert(children.begin(), subject);
  tree.node(triples).where = tree.node(subject).where;
  return triples;
}

int with_verb(SyntaxTree& tree, int property, int verb) {
  auto& children = tree.node(property).children;
  children.insert(children.begin(), verb);
  tree.node(property).where = tree.node(verb).where;
  return property;
}

int in_node(SyntaxTree& tree, SyntaxPosition where, int left, int list, std::string_view op) {
  std::vector<int> children{left};
  for (int member : tree.node(list).children) children.push_back(member);
  return tree.add(Syntax::kIn, where, std::move(children), std::string(op));
}

int call(SyntaxTree& tree, int name, std::vector<int> arguments) {
  const SyntaxNode& leaf = tree.node(name);
  return tree.add(Syntax::kCall, leaf.where, std::move(arguments), leaf.text);
}

int aggregate_node(SyntaxTree& tree, SyntaxPosition where, std::string name, int distinct,
                   int argument) {
  return tree.add(Syntax::kAggregate, where, {distinct, argument}, std::move(name));
}

void throw_syntax_error(SyntaxPosition where, const std::string& message) {
  throw base::InputError("SPARQL query, line " + std::to_string(where.line) + ", column " +
                         std::to_string(where.column) + ": " + message);
}

SyntaxTree parse_sparql(std::string_view text) {
  if (const auto bad = base::first_invalid_utf8(text)) {
    const std::string at = base::line_and_column(text, *bad);  // "line:column"
    const std::size_t colon = at.find(':');
    throw base::InputError("SPARQL query, line " + at.substr(0, colon) + ", column " +
                           at.substr(colon + 1) + ": not UTF-8 text");
  }
  const std::string query = replace_codepoint_escapes(text);
  SyntaxTree tree;
  SparqlLexer lexer(query, tree);
  sparql_grammar::Parser parser(lexer, tree);
  parser.parse();
  check_query_rules(tree);
  return tree;
}

}  // namespace faultbench::kb::internal
