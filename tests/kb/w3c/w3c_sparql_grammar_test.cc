// The SPARQL 1.1 parser (kb/internal/sparql_grammar.yy and the rules of sparql_rules.h) against
// the W3C suites' queries: every positive syntax test and every query-evaluation test's query
// must be read, and every negative syntax test refused with its line and column. Updates,
// protocols and federation are out of scope as in w3c_sparql_test.cc.
#include <gtest/gtest.h>

#include <filesystem>
#include <iostream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "base/error.h"
#include "base/file_bytes.h"
#include "kb/internal/sparql_parser.h"
#include "tests/kb/w3c/manifest.h"

namespace w3c_sparql {
namespace {

const std::string kSuites = std::string(FAULTBENCH_SOURCE_DIR) + "/tests/kb/w3c-sparql";

bool in_scope(const TestCase& t) {
  const bool update_file = t.query.size() > 3 && t.query.compare(t.query.size() - 3, 3, ".ru") == 0;
  if (t.withdrawn || update_file || t.type.find("Update") != std::string::npos) return false;
  if (t.folder == "sparql11/service" || t.folder == "sparql11/syntax-fed") return false;
  return t.type == "QueryEvaluationTest" || t.type.find("SyntaxTest") != std::string::npos;
}

std::vector<TestCase> suite_tests() {
  std::vector<TestCase> tests;
  for (const char* suite : {"sparql10/manifest-evaluation.ttl", "sparql10/manifest-syntax.ttl",
                            "sparql11/manifest-all.ttl"}) {
    for (TestCase& t : read_manifests(kSuites + "/" + suite, kSuites)) {
      if (in_scope(t)) tests.push_back(std::move(t));
    }
  }
  return tests;
}

TEST(W3cSparqlGrammar, ReadsEveryQueryOfTheSuitesAndRefusesEveryMalformedOne) {
  const std::vector<TestCase> tests = suite_tests();
  ASSERT_GT(tests.size(), 700u);
  int read = 0, refused = 0;
  std::set<std::string> queries_seen;
  for (const TestCase& t : tests) {
    const std::string id = t.folder + "/" + t.name;
    // Several evaluation tests share one query file.
    if (!queries_seen.insert(t.query).second) continue;
    std::string error;
    try {
      faultbench::kb::internal::parse_sparql(faultbench::base::read_file_bytes(t.query));
    } catch (const faultbench::base::InputError& e) {
      error = e.what();
    }
    const bool negative = t.type.rfind("Negative", 0) == 0;
    if (!negative) {
      EXPECT_EQ(error, "") << id << " (" << t.query << ") is a valid query";
      ++read;
    } else {
      EXPECT_NE(error, "") << id << " (" << t.query << ") is malformed, and the parser reads it";
      EXPECT_EQ(error.rfind("SPARQL query, line ", 0), 0u) << id << ": " << error;
      ++refused;
    }
  }
  std::cout << read << " valid queries read, " << refused << " malformed ones refused\n";
  EXPECT_GT(read, 700);
  EXPECT_GT(refused, 85);
}

}  // namespace
}  // namespace w3c_sparql
