#pragma once
// The expected answers of the W3C SPARQL tests, in the four formats the suites use: SPARQL
// Query Results XML (.srx) and JSON (.srj), TSV (.tsv), and the result-set vocabulary in Turtle
// (.ttl, http://www.w3.org/2001/sw/DataAccess/tests/result-set#), and their comparison with an
// answer: equal as multisets of solutions up to a renaming of blank nodes (in order, when the
// query orders).

#include <map>
#include <string>
#include <vector>

#include "kb/sparql.h"
#include "kb/term.h"

namespace w3c_sparql {

struct ResultSet {
  bool is_boolean = false;
  bool boolean = false;
  std::vector<std::map<std::string, faultbench::kb::Term>> rows;  // the bound variables only
};

// Reads `path` by its extension; throws base::InputError for a file it cannot read, and for a
// Turtle file that holds a graph rather than a result set (a CONSTRUCT's answer).
ResultSet read_expected(const std::string& path);

// The graph a CONSTRUCT or DESCRIBE test expects (Turtle, N-Triples or RDF/XML, by extension),
// one row {s, p, o} per triple, so that same_answer compares graphs up to a renaming of blank
// nodes.
ResultSet read_expected_graph(const std::string& path);

// The answer in the same form (a graph's triples as rows {s, p, o}).
ResultSet from_answer(const faultbench::kb::SparqlResult& answer);

// Whether the two are the same answer; `ordered`: the rows in the same order too; `lax`: as
// sets, each row's multiplicity aside (mf:LaxCardinality, for REDUCED).
bool same_answer(ResultSet expected, ResultSet actual, bool ordered, bool lax);

}  // namespace w3c_sparql
