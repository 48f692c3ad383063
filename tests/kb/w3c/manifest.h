#pragma once
// The W3C SPARQL test suites' manifests (test-manifest vocabulary, the rdf-tests README): every
// test listed under mf:entries, through mf:include, with what it runs and expects.

#include <string>
#include <vector>

namespace w3c_sparql {

// One entry of a manifest.
struct TestCase {
  std::string folder;      // the manifest's folder, relative to the suite root ("sparql11/bind")
  std::string name;        // the test's IRI fragment ("bind01")
  std::string type;        // the local name of its rdf:type ("QueryEvaluationTest", ...)
  bool withdrawn = false;  // dawgt:approval dawgt:Withdrawn
  std::string query;       // a file: qt:query (mf:action itself for syntax tests)
  std::vector<std::string> data;        // qt:data files
  std::vector<std::string> graph_data;  // qt:graphData (named graphs)
  std::string result;                   // mf:result file, or ""
  bool lax_cardinality = false;         // mf:resultCardinality mf:LaxCardinality (REDUCED's tests)
};

// Every test reachable from the manifest at `path` (its mf:entries and those of the manifests
// it includes, depth first), with absolute file paths; `root` is the folder `folder` is
// relative to. Throws base::InputError for a manifest that cannot be read.
std::vector<TestCase> read_manifests(const std::string& path, const std::string& root);

}  // namespace w3c_sparql
