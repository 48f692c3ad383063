// The SPARQL 1.1 parser: the trees it builds, the W3C terminals its lexer reads, the rules it
// checks after the grammar, and how it refuses (line and column). The W3C suites' queries are
// read by w3c/w3c_sparql_grammar_test.cc.
#include "kb/internal/sparql_parser.h"

#include <gtest/gtest.h>

#include <string>

#include "base/error.h"
#include "kb/internal/sparql_lexer.h"

namespace faultbench::kb::internal {
namespace {

std::string tree_of(const std::string& query) { return parse_sparql(query).dump(); }

// The error parse_sparql raises, or "" when it reads the query.
std::string error_of(const std::string& query) {
  try {
    parse_sparql(query);
  } catch (const base::InputError& e) {
    return e.what();
  }
  return "";
}

// The tree of the one expression in FILTER(...).
std::string filter_of(const std::string& expression) {
  const SyntaxTree tree = parse_sparql("ASK { FILTER(" + expression + ") }");
  int id = tree.root();
  for (int step : {1, 1, 0, 0, 0}) id = tree.node(id).children[static_cast<std::size_t>(step)];
  return tree.dump(id);
}

TEST(SparqlParser, BuildsTheTreeOfAQueryWithPathsCollectionsAggregatesAndModifiers) {
  EXPECT_EQ(tree_of("PREFIX : <http://ex/>\n"
                    "SELECT ?x (COUNT(*) AS ?n) WHERE {\n"
                    "  ?x :p/:q* [ :r (1 -2.5 \"a\"@en) ] .\n"
                    "  OPTIONAL { ?x a ?t }\n"
                    "} GROUP BY ?x ORDER BY DESC(?n) LIMIT 5"),
            "(Query (Prologue (Prefix (PrefixedName \":\") (Iri \"http://ex/\"))) (SelectQuery "
            "(SelectClause (Var \"x\") (SelectAs (Aggregate \"COUNT\" (None) (Name \"*\")) "
            "(Var \"n\"))) (Datasets) (Where (Group (TriplesBlock (Triples (Var \"x\") (Property "
            "(PathSequence (PrefixedName \":p\") (PathMod \"*\" (PrefixedName \":q\"))) "
            "(BlankNodeList (Property (PrefixedName \":r\") (Collection (Integer \"1\") "
            "(Decimal \"-2.5\") (Literal (String \"a\") (LangTag \"en\")))))))) (Optional "
            "(Group (TriplesBlock (Triples (Var \"x\") (Property (Iri "
            "\"http://www.w3.org/1999/02/22-rdf-syntax-ns#type\") (Var \"t\")))))))) "
            "(SolutionModifier (GroupBy (Var \"x\")) (None) (OrderBy (OrderCondition \"DESC\" "
            "(Var \"n\"))) (Limit \"5\") (None))) (None))");
}

TEST(SparqlParser, ReadsASignedNumberAfterAnOperandAsAnAddition) {
  // Production [116]: the lexer makes "-1" one token, which the grammar adds.
  EXPECT_EQ(filter_of("?a -1"), "(Arithmetic \"+\" (Var \"a\") (Integer \"-1\"))");
  EXPECT_EQ(filter_of("1-2*3"),
            "(Arithmetic \"+\" (Integer \"1\") (Arithmetic \"*\" (Integer \"-2\") (Integer "
            "\"3\")))");
  EXPECT_EQ(filter_of("?a - 1"), "(Arithmetic \"-\" (Var \"a\") (Integer \"1\"))");
  EXPECT_EQ(filter_of("-?a"), "(Unary \"-\" (Var \"a\"))");
}

TEST(SparqlParser, GivesOperatorsTheirPrecedence) {
  EXPECT_EQ(filter_of("?a || ?b && !?c = 1 + 2 * 3"),
            "(Or (Var \"a\") (And (Var \"b\") (Compare \"=\" (Unary \"!\" (Var \"c\")) "
            "(Arithmetic \"+\" (Integer \"1\") (Arithmetic \"*\" (Integer \"2\") (Integer "
            "\"3\"))))))");
  EXPECT_EQ(filter_of("?x NOT IN (1, <a>)"),
            "(In \"NOT IN\" (Var \"x\") (Integer \"1\") (Iri \"a\"))");
  EXPECT_EQ(filter_of("NOT EXISTS { ?s ?p ?o }"),
            "(Exists \"NOT EXISTS\" (Group (TriplesBlock (Triples (Var \"s\") (Property (Var "
            "\"p\") (Var \"o\"))))))");
  EXPECT_EQ(filter_of("<f>(DISTINCT ?x, 2)"),
            "(Function \"DISTINCT\" (Iri \"f\") (Var \"x\") (Integer \"2\"))");
  EXPECT_EQ(filter_of("isIRI(?x) && sameTerm(?x, ?y) && regex(?x, \"a\", \"i\")"),
            "(And (And (Call \"ISIRI\" (Var \"x\")) (Call \"SAMETERM\" (Var \"x\") (Var \"y\"))) "
            "(Call \"REGEX\" (Var \"x\") (Literal (String \"a\")) (Literal (String \"i\"))))");
}

TEST(SparqlParser, ReadsKeywordsInAnyCaseButAOnlyInLowerCase) {
  EXPECT_EQ(error_of("select DISTINCT * wHeRe { ?s a ?o } limit 1"), "");
  EXPECT_EQ(error_of("SELECT * { ?s A ?o }"),
            "SPARQL query, line 1, column 15: unknown word 'A' (a prefixed name needs its ':')");
  EXPECT_EQ(filter_of("TRUE"), "(Boolean \"true\")");
}

TEST(SparqlParser, ReadsTheTerminalsOfTheW3cGrammar) {
  // PN_LOCAL takes ':', escapes and percent codes, but does not end in '.'.
  EXPECT_EQ(
      tree_of("ASK { ex:s ex:a\\.b:c%20 ex:o. }").find("(PrefixedName \"ex:a\\\\.b:c%20\")") !=
          std::string::npos,
      true);
  EXPECT_NE(tree_of("ASK { ex:s ex:p ex:o. }").find("(PrefixedName \"ex:o\")"), std::string::npos);
  // NIL and ANON may hold space and comments; a blank node label, a long string, a double.
  EXPECT_NE(tree_of("ASK { ( # none\n ) ?p [ ] }").find("(Nil) (Property (Var \"p\") (Anon))"),
            std::string::npos);
  EXPECT_NE(tree_of("ASK { _:b1.x ?p '''two\nlines''' , 1.e5 }")
                .find("(BlankLabel \"b1.x\") (Property (Var \"p\") (Literal (String "
                      "\"two\nlines\")) (Double \"1.e5\"))"),
            std::string::npos);
  EXPECT_NE(tree_of("ASK { ?s ?p \"tab\\there\"^^<http://www.w3.org/2001/XMLSchema#string> }")
                .find("(Literal (String \"tab\there\") (Iri "
                      "\"http://www.w3.org/2001/XMLSchema#string\"))"),
            std::string::npos);
}

TEST(SparqlParser, ReplacesCodePointEscapesBeforeReadingTheQuery) {
  EXPECT_NE(
      tree_of("ASK { ?s ?p \"caf\\u00E9 \\U0001F600\" }").find("\"caf\xC3\xA9 \xF0\x9F\x98\x80\""),
      std::string::npos);
  // In a variable name too (section 19.2: before the grammar).
  EXPECT_NE(tree_of("ASK { ?\\u0078 ?p ?o }").find("(Var \"x\")"), std::string::npos);
  EXPECT_EQ(error_of("ASK { ?s ?p \"\\uD800\" }"),
            "SPARQL query, line 1: \\uD800 is no code point escape of a character");
}

TEST(SparqlParser, RefusesWithTheLineAndTheColumnInCodePoints) {
  EXPECT_EQ(error_of("SELECT *\nWHERE { ?s ?p \"\xC3\xA9t\xC3\xA9\" ) }"),
            "SPARQL query, line 2, column 21: syntax error, unexpected ')'");
  EXPECT_EQ(error_of("ASK { ?s ?p '''a\nb\nc''' . ?s ?q & }"),
            "SPARQL query, line 3, column 14: '&' alone (did you mean '&&'?)");
  EXPECT_EQ(error_of("ASK { ?s ?p \"a\nb\" }"),
            "SPARQL query, line 1, column 13: a line break in a short string (use \"\"\" for a "
            "long one)");
  EXPECT_EQ(error_of("ASK { ?s ?p \"\\q\" }"),
            "SPARQL query, line 1, column 14: an unknown escape '\\q' in a string");
  EXPECT_EQ(error_of("ASK { ?s ?p \"\xFF\" }"), "SPARQL query, line 1, column 14: not UTF-8 text");
  EXPECT_EQ(error_of(""), "SPARQL query, line 1, column 1: syntax error, unexpected end of query");
}

TEST(SparqlParser, RefusesBracketsNestedPastTheLimitWithoutRecursingIntoThem) {
  const std::string deep(kMaxSparqlNesting + 1, '{');
  EXPECT_EQ(error_of("ASK " + deep),
            "SPARQL query, line 1, column " + std::to_string(5 + kMaxSparqlNesting) +
                ": brackets nested deeper than " + std::to_string(kMaxSparqlNesting) + " levels");
  std::string nested = "ASK ";
  for (int i = 0; i < kMaxSparqlNesting - 1; ++i) nested += "{";
  for (int i = 0; i < kMaxSparqlNesting - 1; ++i) nested += "}";
  EXPECT_EQ(error_of(nested), "");
}

TEST(SparqlParser, RefusesValuesRowsOfTheWrongLength) {
  EXPECT_EQ(error_of("SELECT * { VALUES (?a ?b) { (1 2) (1) } }"),
            "SPARQL query, line 1, column 35: a VALUES row of 1 value for 2 variables");
  EXPECT_EQ(error_of("SELECT * { VALUES ?a { 1 2 UNDEF } }"), "");
}

TEST(SparqlParser, ChecksTheScopeRulesTheGrammarCannotState) {
  // One basic graph pattern across a FILTER; two across an OPTIONAL.
  EXPECT_EQ(error_of("ASK { _:a ?p ?v FILTER(?v) _:a ?q 1 }"), "");
  EXPECT_EQ(error_of("ASK { _:a ?p ?v OPTIONAL { ?s ?p ?v } _:a ?q 1 }"),
            "SPARQL query, line 1, column 39: the blank node _:a is used in two basic graph "
            "patterns (a label names one node of one)");
  // BIND after a FILTER that reads its variable is fine; after a pattern that binds it, not.
  EXPECT_EQ(error_of("SELECT * { ?s ?p ?o FILTER(?z) BIND(1 AS ?z) }"), "");
  EXPECT_EQ(error_of("SELECT * { { ?s ?p ?z } BIND(1 AS ?z) }"),
            "SPARQL query, line 1, column 35: BIND assigns ?z, which is already in scope in the "
            "group before it");
  EXPECT_EQ(error_of("SELECT * { ?s ?p ?o MINUS { ?s ?q ?z } BIND(1 AS ?z) }"), "");
  EXPECT_EQ(error_of("SELECT (1 AS ?x) { SELECT (2 AS ?x) {} }"),
            "SPARQL query, line 1, column 14: SELECT (... AS ?x) names a variable already in "
            "scope");
}

TEST(SparqlParser, ChecksTheProjectionOfGroupedQueries) {
  EXPECT_EQ(error_of("SELECT ?s (COUNT(?o) AS ?n) { ?s ?p ?o } GROUP BY ?s"), "");
  EXPECT_EQ(error_of("SELECT ?k (SUM(?o) AS ?t) ((?t * 2) AS ?u) { ?s ?p ?o } "
                     "GROUP BY (STR(?s) AS ?k)"),
            "");
  EXPECT_EQ(error_of("SELECT ?p (COUNT(?o) AS ?n) { ?s ?p ?o }"),
            "SPARQL query, line 1, column 8: ?p is read in the SELECT of a grouped query but is "
            "no group key (use it inside an aggregate, or GROUP BY it)");
  EXPECT_EQ(error_of("SELECT * { ?s ?p ?o } HAVING (COUNT(?o) > 1)"),
            "SPARQL query, line 1, column 1: SELECT * in a query with GROUP BY or an aggregate");
  EXPECT_EQ(error_of("SELECT ?s { ?s ?p ?o FILTER(COUNT(?o) > 1) }"),
            "SPARQL query, line 1, column 29: COUNT is an aggregate, which only SELECT, HAVING "
            "and ORDER BY may hold, and not inside another aggregate");
  EXPECT_EQ(error_of("SELECT (SUM(MAX(?o)) AS ?m) { ?s ?p ?o }"),
            "SPARQL query, line 1, column 13: MAX is an aggregate, which only SELECT, HAVING "
            "and ORDER BY may hold, and not inside another aggregate");
}

}  // namespace
}  // namespace faultbench::kb::internal
