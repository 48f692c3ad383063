#include "tests/kb/w3c/expected_results.h"

#include <libxml/parser.h>
#include <libxml/tree.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <functional>
#include <memory>
#include <sstream>

#include "base/error.h"
#include "base/file_bytes.h"
#include "kb/rdf_io.h"
#include "kb/store.h"
#include "kb/xsd_number.h"

namespace w3c_sparql {

namespace {

using faultbench::base::InputError;
using faultbench::kb::Graph;
using faultbench::kb::Store;
using faultbench::kb::Term;
using faultbench::kb::TermId;
using faultbench::kb::Triple;

const std::string kRs = "http://www.w3.org/2001/sw/DataAccess/tests/result-set#";
const std::string kRdfType = "http://www.w3.org/1999/02/22-rdf-syntax-ns#type";

Term literal(const std::string& value, const std::string& datatype, const std::string& language) {
  if (!language.empty()) return Term::lang_literal(value, language);
  return Term::literal(value, datatype.empty() ? faultbench::kb::kXsdString : datatype);
}

std::string attribute(xmlNode* node, const char* name, const char* ns = nullptr) {
  xmlChar* v = ns == nullptr ? xmlGetProp(node, reinterpret_cast<const xmlChar*>(name))
                             : xmlGetNsProp(node, reinterpret_cast<const xmlChar*>(name),
                                            reinterpret_cast<const xmlChar*>(ns));
  if (v == nullptr) return "";
  std::string out(reinterpret_cast<char*>(v));
  xmlFree(v);
  return out;
}

std::string content(xmlNode* node) {
  xmlChar* v = xmlNodeGetContent(node);
  std::string out = v != nullptr ? reinterpret_cast<char*>(v) : "";
  xmlFree(v);
  return out;
}

bool named(xmlNode* node, const char* name) {
  return node->type == XML_ELEMENT_NODE &&
         xmlStrcmp(node->name, reinterpret_cast<const xmlChar*>(name)) == 0;
}

ResultSet read_srx(const std::string& path) {
  const std::string text = faultbench::base::read_file_bytes(path);
  std::unique_ptr<xmlDoc, void (*)(xmlDoc*)> doc(
      xmlReadMemory(text.data(), static_cast<int>(text.size()), path.c_str(), nullptr,
                    XML_PARSE_NONET | XML_PARSE_NOBLANKS),
      xmlFreeDoc);
  if (!doc) throw InputError(path + ": not XML");
  ResultSet out;
  const std::function<void(xmlNode*)> walk = [&](xmlNode* node) {
    for (xmlNode* n = node; n != nullptr; n = n->next) {
      if (named(n, "boolean")) {
        out.is_boolean = true;
        out.boolean = content(n).find("true") != std::string::npos;
      } else if (named(n, "result")) {
        std::map<std::string, Term> row;
        for (xmlNode* b = n->children; b != nullptr; b = b->next) {
          if (!named(b, "binding")) continue;
          for (xmlNode* v = b->children; v != nullptr; v = v->next) {
            if (named(v, "uri")) row[attribute(b, "name")] = Term::iri(content(v));
            if (named(v, "bnode")) row[attribute(b, "name")] = Term::blank(content(v));
            if (named(v, "literal")) {
              row[attribute(b, "name")] =
                  literal(content(v), attribute(v, "datatype"),
                          attribute(v, "lang", "http://www.w3.org/XML/1998/namespace"));
            }
          }
        }
        out.rows.push_back(std::move(row));
        continue;
      }
      walk(n->children);
    }
  };
  walk(xmlDocGetRootElement(doc.get()));
  return out;
}

ResultSet read_srj(const std::string& path) {
  const nlohmann::json j = nlohmann::json::parse(faultbench::base::read_file_bytes(path));
  ResultSet out;
  if (j.contains("boolean")) {
    out.is_boolean = true;
    out.boolean = j["boolean"].get<bool>();
    return out;
  }
  for (const auto& binding : j["results"]["bindings"]) {
    std::map<std::string, Term> row;
    for (const auto& [name, v] : binding.items()) {
      const std::string type = v["type"], value = v["value"];
      if (type == "uri") row[name] = Term::iri(value);
      if (type == "bnode") row[name] = Term::blank(value);
      if (type == "literal" || type == "typed-literal") {
        row[name] = literal(value, v.value("datatype", ""), v.value("xml:lang", ""));
      }
    }
    out.rows.push_back(std::move(row));
  }
  return out;
}

// One TSV cell, a term in Turtle's syntax, read by the project's Turtle reader.
Term tsv_term(const std::string& cell, const std::string& path) {
  Store s;
  faultbench::kb::read_rdf_string(s, Graph::kAsserted, "<http://x/s> <http://x/p> " + cell + " .",
                                  faultbench::kb::RdfSyntax::kTurtle, path, "http://x/");
  return s.dictionary().term(s.triples(Graph::kAsserted).at(0).o);
}

ResultSet read_tsv(const std::string& path) {
  std::istringstream in(faultbench::base::read_file_bytes(path));
  std::string line;
  std::vector<std::string> names;
  ResultSet out;
  const auto cells = [](const std::string& l) {
    std::vector<std::string> v;
    std::size_t start = 0;
    for (;;) {
      const std::size_t tab = l.find('\t', start);
      v.push_back(l.substr(start, tab == std::string::npos ? std::string::npos : tab - start));
      if (tab == std::string::npos) return v;
      start = tab + 1;
    }
  };
  if (std::getline(in, line)) {
    for (const std::string& n : cells(line)) names.push_back(n.empty() ? n : n.substr(1));
  }
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::vector<std::string> v = cells(line);
    std::map<std::string, Term> row;
    for (std::size_t i = 0; i < v.size() && i < names.size(); ++i) {
      if (!v[i].empty()) row[names[i]] = tsv_term(v[i], path);
    }
    out.rows.push_back(std::move(row));
  }
  return out;
}

// The result-set vocabulary (rs:ResultSet) in Turtle or RDF/XML.
ResultSet read_result_set_rdf(const std::string& path, faultbench::kb::RdfSyntax syntax) {
  Store s;
  faultbench::kb::read_rdf_string(s, Graph::kAsserted, faultbench::base::read_file_bytes(path),
                                  syntax, path, "file://" + path);
  const auto id = [&s](const std::string& iri) { return s.intern(Term::iri(iri)); };
  const auto objects = [&s](TermId subject, TermId p) {
    std::vector<TermId> o;
    for (const Triple& t : s.match(Graph::kAsserted, {subject, p, faultbench::kb::kAnyTerm})) {
      o.push_back(t.o);
    }
    return o;
  };
  const std::vector<Triple> sets =
      s.match(Graph::kAsserted, {faultbench::kb::kAnyTerm, id(kRdfType), id(kRs + "ResultSet")});
  if (sets.empty()) throw InputError(path + ": a graph, not a result set");
  ResultSet out;
  const TermId set = sets.front().s;
  if (const auto b = objects(set, id(kRs + "boolean")); !b.empty()) {
    out.is_boolean = true;
    out.boolean = s.dictionary().term(b.front()).value == "true";
    return out;
  }
  std::vector<std::pair<long, std::map<std::string, Term>>> indexed;
  for (TermId solution : objects(set, id(kRs + "solution"))) {
    std::map<std::string, Term> row;
    for (TermId binding : objects(solution, id(kRs + "binding"))) {
      const auto var = objects(binding, id(kRs + "variable"));
      const auto value = objects(binding, id(kRs + "value"));
      if (var.empty() || value.empty()) continue;
      row[s.dictionary().term(var.front()).value] = s.dictionary().term(value.front());
    }
    const auto index = objects(solution, id(kRs + "index"));
    const long at = index.empty() ? 0 : std::stol(s.dictionary().term(index.front()).value);
    indexed.emplace_back(at, std::move(row));
  }
  std::stable_sort(indexed.begin(), indexed.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  for (auto& [at, row] : indexed) out.rows.push_back(std::move(row));
  return out;
}

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// Literals of one datatype compared by value, as the suites' own page defines a pass (W3C
// rdf-tests, sparql11/index.html, "Query Evaluation Tests": "equal literal nodes that are
// compared by value"): "6"^^xsd:double is "6.0E0"^^xsd:double, and "1"^^xsd:boolean "true";
// other literals, and literals of two datatypes, by their lexical form.
bool literals_equal(const Term& a, const Term& b) {
  if (a == b) return true;
  if (a.datatype != b.datatype || a.language != b.language) return false;
  const auto x = faultbench::kb::parse_xsd_number(a.value, a.datatype);
  const auto y = faultbench::kb::parse_xsd_number(b.value, b.datatype);
  if (x && y) return faultbench::kb::compare_numbers(*x, *y) == 0;
  const auto p = faultbench::kb::boolean_value(a), q = faultbench::kb::boolean_value(b);
  return p && q && a.datatype == faultbench::kb::kXsdBoolean && *p == *q;
}

// Whether `a` and `b` match under the blank-node renaming `map` (expected label -> actual),
// extended as needed; `used` holds the actual labels taken.
bool terms_match(const Term& a, const Term& b, std::map<std::string, std::string>& map,
                 std::map<std::string, std::string>& used) {
  if (a.is_blank() != b.is_blank()) return false;
  if (a.is_literal() && b.is_literal()) return literals_equal(a, b);
  if (!a.is_blank()) return a == b;
  const auto it = map.find(a.value);
  if (it != map.end()) return it->second == b.value;
  if (used.count(b.value) != 0) return false;
  map[a.value] = b.value;
  used[b.value] = a.value;
  return true;
}

bool rows_match(const std::map<std::string, Term>& e, const std::map<std::string, Term>& a,
                std::map<std::string, std::string>& map, std::map<std::string, std::string>& used) {
  if (e.size() != a.size()) return false;
  for (const auto& [name, term] : e) {
    const auto it = a.find(name);
    if (it == a.end() || !terms_match(term, it->second, map, used)) return false;
  }
  return true;
}

// Backtracking over the pairings of expected and actual rows, the renaming kept consistent.
bool match_from(const std::vector<std::map<std::string, Term>>& expected,
                const std::vector<std::map<std::string, Term>>& actual, std::size_t i,
                std::vector<bool>& taken, std::map<std::string, std::string>& map,
                std::map<std::string, std::string>& used, bool ordered, long& budget) {
  if (i == expected.size()) return true;
  if (--budget < 0) return false;
  for (std::size_t j = ordered ? i : 0; j < (ordered ? i + 1 : actual.size()); ++j) {
    if (taken[j]) continue;
    auto map2 = map;
    auto used2 = used;
    if (!rows_match(expected[i], actual[j], map2, used2)) continue;
    taken[j] = true;
    if (match_from(expected, actual, i + 1, taken, map2, used2, ordered, budget)) return true;
    taken[j] = false;
  }
  return false;
}

}  // namespace

ResultSet read_expected(const std::string& path) {
  if (ends_with(path, ".srx")) return read_srx(path);
  if (ends_with(path, ".srj")) return read_srj(path);
  if (ends_with(path, ".tsv")) return read_tsv(path);
  if (ends_with(path, ".ttl")) return read_result_set_rdf(path, faultbench::kb::RdfSyntax::kTurtle);
  if (ends_with(path, ".rdf")) return read_result_set_rdf(path, faultbench::kb::RdfSyntax::kRdfXml);
  throw InputError(path + ": a result format the runner does not read");
}

ResultSet read_expected_graph(const std::string& path) {
  Store s;
  faultbench::kb::read_rdf_file(s, Graph::kAsserted, path);
  ResultSet out;
  for (const Triple& t :
       s.match(Graph::kAsserted,
               {faultbench::kb::kAnyTerm, faultbench::kb::kAnyTerm, faultbench::kb::kAnyTerm})) {
    const auto& d = s.dictionary();
    out.rows.push_back({{"s", d.term(t.s)}, {"p", d.term(t.p)}, {"o", d.term(t.o)}});
  }
  return out;
}

ResultSet from_answer(const faultbench::kb::SparqlResult& answer) {
  ResultSet out;
  if (answer.is_graph) {
    for (const auto& t : answer.triples) out.rows.push_back({{"s", t.s}, {"p", t.p}, {"o", t.o}});
    return out;
  }
  out.is_boolean = answer.is_ask;
  out.boolean = answer.ask;
  for (const auto& row : answer.rows) {
    std::map<std::string, Term> r;
    for (std::size_t i = 0; i < row.size(); ++i) {
      if (row[i]) r[answer.variables[i]] = *row[i];
    }
    out.rows.push_back(std::move(r));
  }
  return out;
}

bool same_answer(ResultSet expected, ResultSet actual, bool ordered, bool lax) {
  if (expected.is_boolean || actual.is_boolean) {
    return expected.is_boolean == actual.is_boolean && expected.boolean == actual.boolean;
  }
  if (lax) {
    for (ResultSet* r : {&expected, &actual}) {
      std::map<std::string, std::map<std::string, Term>> distinct;
      for (auto& row : r->rows) {
        std::string key;
        for (const auto& [name, term] : row)
          key += name + "=" + faultbench::kb::to_ntriples(term) + "\n";
        distinct.emplace(std::move(key), std::move(row));
      }
      r->rows.clear();
      for (auto& [key, row] : distinct) r->rows.push_back(std::move(row));
    }
  }
  if (expected.rows.size() != actual.rows.size()) return false;
  std::vector<bool> taken(actual.rows.size(), false);
  std::map<std::string, std::string> map, used;
  long budget = 200000;
  return match_from(expected.rows, actual.rows, 0, taken, map, used, ordered, budget);
}

}  // namespace w3c_sparql
