#include "tests/kb/w3c/manifest.h"

#include <filesystem>
#include <optional>

#include "base/file_bytes.h"
#include "kb/rdf_io.h"
#include "kb/store.h"

namespace w3c_sparql {

namespace {

using faultbench::kb::Graph;
using faultbench::kb::Store;
using faultbench::kb::Term;
using faultbench::kb::TermId;
using faultbench::kb::Triple;

const std::string kMf = "http://www.w3.org/2001/sw/DataAccess/tests/test-manifest#";
const std::string kQt = "http://www.w3.org/2001/sw/DataAccess/tests/test-query#";
const std::string kDawgt = "http://www.w3.org/2001/sw/DataAccess/tests/test-dawg#";
const std::string kRdf = "http://www.w3.org/1999/02/22-rdf-syntax-ns#";

class Manifest {
 public:
  explicit Manifest(const std::string& path) : path_(path) {
    faultbench::kb::read_rdf_string(store_, Graph::kAsserted,
                                    faultbench::base::read_file_bytes(path),
                                    faultbench::kb::RdfSyntax::kTurtle, path, "file://" + path);
  }

  std::vector<std::string> includes() {
    std::vector<std::string> out;
    for (TermId list : objects(self(), kMf + "include")) {
      for (TermId item : members(list)) out.push_back(file_of(item));
    }
    return out;
  }

  std::vector<TestCase> entries(const std::string& folder) {
    std::vector<TestCase> out;
    for (TermId list : objects(self(), kMf + "entries")) {
      for (TermId entry : members(list)) out.push_back(test(entry, folder));
    }
    return out;
  }

 private:
  TermId id(const std::string& iri) { return store_.intern(Term::iri(iri)); }
  TermId self() { return id("file://" + path_); }

  std::vector<TermId> objects(TermId s, const std::string& p) {
    std::vector<TermId> out;
    for (const Triple& t : store_.match(Graph::kAsserted, {s, id(p), faultbench::kb::kAnyTerm})) {
      out.push_back(t.o);
    }
    return out;
  }
  std::optional<TermId> object(TermId s, const std::string& p) {
    const std::vector<TermId> all = objects(s, p);
    if (all.empty()) return std::nullopt;
    return all.front();
  }

  std::vector<TermId> members(TermId list) {
    std::vector<TermId> out;
    const TermId nil = id(kRdf + "nil");
    for (int guard = 0; list != nil && guard < 100000; ++guard) {
      const std::optional<TermId> first = object(list, kRdf + "first");
      const std::optional<TermId> rest = object(list, kRdf + "rest");
      if (!first || !rest) break;
      out.push_back(*first);
      list = *rest;
    }
    return out;
  }

  std::string text(TermId t) const { return store_.dictionary().term(t).value; }
  std::string file_of(TermId t) const {
    const std::string iri = text(t);
    return iri.rfind("file://", 0) == 0 ? iri.substr(7) : iri;
  }

  TestCase test(TermId entry, const std::string& folder) {
    TestCase c;
    c.folder = folder;
    const std::string iri = text(entry);
    c.name = iri.substr(iri.find('#') == std::string::npos ? 0 : iri.find('#') + 1);
    if (const auto type = object(entry, kRdf + "type")) {
      const std::string t = text(*type);
      c.type = t.substr(t.find('#') + 1);
    }
    if (const auto approval = object(entry, kDawgt + "approval")) {
      c.withdrawn = text(*approval) == kDawgt + "Withdrawn";
    }
    if (const auto action = object(entry, kMf + "action")) {
      if (store_.dictionary().term(*action).is_iri()) {
        c.query = file_of(*action);  // a syntax test names the query alone
      } else {
        if (const auto q = object(*action, kQt + "query")) c.query = file_of(*q);
        for (TermId d : objects(*action, kQt + "data")) c.data.push_back(file_of(d));
        for (TermId d : objects(*action, kQt + "graphData")) c.graph_data.push_back(file_of(d));
      }
    }
    if (const auto result = object(entry, kMf + "result")) c.result = file_of(*result);
    if (const auto cardinality = object(entry, kMf + "resultCardinality")) {
      c.lax_cardinality = text(*cardinality) == kMf + "LaxCardinality";
    }
    return c;
  }

  std::string path_;
  Store store_;
};

void collect(const std::string& path, const std::string& root, std::vector<TestCase>& out,
             int depth) {
  if (depth > 8) return;
  Manifest m(path);
  std::string folder = std::filesystem::path(path).parent_path().lexically_relative(root).string();
  for (TestCase& c : m.entries(folder)) out.push_back(std::move(c));
  for (const std::string& included : m.includes()) {
    if (std::filesystem::exists(included)) collect(included, root, out, depth + 1);
  }
}

}  // namespace

std::vector<TestCase> read_manifests(const std::string& path, const std::string& root) {
  std::vector<TestCase> out;
  collect(path, root, out, 0);
  return out;
}

}  // namespace w3c_sparql
