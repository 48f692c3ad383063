#include "kb/ontology_catalog.h"

#include <libxml/parser.h>
#include <libxml/tree.h>

#include <algorithm>
#include <deque>
#include <filesystem>
#include <memory>
#include <set>

#include "base/error.h"
#include "base/strings.h"
#include "kb/rdf_io.h"

namespace faultbench::kb {

namespace {

namespace fs = std::filesystem;

constexpr const char* kOwl = "http://www.w3.org/2002/07/owl#";
constexpr const char* kCatalogNamespace = "urn:oasis:names:tc:entity:xmlns:xml:catalog";

struct XmlDocumentFree {
  void operator()(xmlDoc* doc) const { xmlFreeDoc(doc); }
};

// An attribute's value, or "" when the element has none.
std::string attribute(xmlNode* node, const char* name) {
  xmlChar* value = xmlGetProp(node, reinterpret_cast<const xmlChar*>(name));
  if (value == nullptr) return {};
  std::string out(reinterpret_cast<const char*>(value));
  xmlFree(value);
  return out;
}

bool is_catalog_element(const xmlNode* node, const char* name) {
  return node->type == XML_ELEMENT_NODE && node->ns != nullptr &&
         xmlStrcmp(node->ns->href, reinterpret_cast<const xmlChar*>(kCatalogNamespace)) == 0 &&
         xmlStrcmp(node->name, reinterpret_cast<const xmlChar*>(name)) == 0;
}

// A catalog entry's file: relative to the catalog's folder, or a path or file: URI as it is.
fs::path entry_file(const fs::path& folder, std::string uri) {
  if (uri.rfind("file:", 0) == 0) {
    uri.erase(0, 5);
    if (uri.rfind("//", 0) == 0) uri.erase(0, 2);
  }
  const fs::path file(uri);
  return (file.is_absolute() ? file : folder / file).lexically_normal();
}

void collect_entries(xmlNode* node, const std::string& path, const fs::path& folder,
                     std::map<std::string, std::string>& out) {
  for (xmlNode* n = node; n != nullptr; n = n->next) {
    if (is_catalog_element(n, "uri")) {
      const std::string name = attribute(n, "name"), uri = attribute(n, "uri");
      if (name.empty() || uri.empty()) {
        throw base::InputError(path + ":" + std::to_string(xmlGetLineNo(n)) +
                               ": a catalog <uri> needs both its name and its uri");
      }
      out.emplace(name, entry_file(folder, uri).string());
    }
    collect_entries(n->children, path, folder, out);
  }
}

}  // namespace

std::optional<std::string> ontology_iri(const std::string& path) {
  Store store;
  read_rdf_file(store, Graph::kAsserted, path);
  const TermId type = store.intern(Term::iri(kRdfType));
  const TermId ontology = store.intern(Term::iri(std::string(kOwl) + "Ontology"));
  std::vector<std::string> iris;
  for (const Triple& t : store.match(Graph::kAsserted, {kAnyTerm, type, ontology})) {
    const Term& subject = store.dictionary().term(t.s);
    if (subject.is_iri()) iris.push_back(subject.value);
  }
  std::sort(iris.begin(), iris.end());
  if (iris.size() > 1) {
    throw base::InputError(path + ": declares " + std::to_string(iris.size()) + " ontologies (" +
                           iris[0] + ", " + iris[1] + "); one file holds one ontology");
  }
  if (iris.empty()) return std::nullopt;
  return iris.front();
}

std::string xml_catalog(const std::vector<std::string>& files) {
  std::string out =
      "<?xml version=\"1.0\" encoding=\"UTF-8\" standalone=\"no\"?>\n"
      "<catalog prefer=\"public\" xmlns=\"urn:oasis:names:tc:entity:xmlns:xml:catalog\">\n";
  for (const std::string& file : files) {
    const std::optional<std::string> iri = ontology_iri(file);
    if (!iri) continue;
    out += "  <uri name=\"" + base::markup_escape(*iri) + "\" uri=\"" +
           base::markup_escape(std::filesystem::path(file).filename().string()) + "\"/>\n";
  }
  out += "</catalog>\n";
  return out;
}

std::map<std::string, std::string> read_xml_catalog(const std::string& path) {
  // No network, no DTD loading, no entity substitution: a catalog is read as plain data.
  const std::unique_ptr<xmlDoc, XmlDocumentFree> doc(xmlReadFile(
      path.c_str(), nullptr, XML_PARSE_NONET | XML_PARSE_NOERROR | XML_PARSE_NOWARNING));
  if (!doc) {
    const xmlError* e = xmlGetLastError();
    std::string why = e != nullptr && e->message != nullptr ? e->message : "cannot be read";
    while (!why.empty() && (why.back() == '\n' || why.back() == ' ')) why.pop_back();
    throw base::InputError(path + ":" + std::to_string(e != nullptr ? e->line : 0) +
                           ": not an XML catalog: " + why);
  }
  xmlNode* root = xmlDocGetRootElement(doc.get());
  if (root == nullptr || !is_catalog_element(root, "catalog")) {
    throw base::InputError(path + ": not an XML catalog: the root element is not <catalog> of " +
                           kCatalogNamespace);
  }
  std::map<std::string, std::string> out;
  collect_entries(root->children, path, fs::path(path).parent_path(), out);
  return out;
}

OntologyClosure read_ontology_closure(Store& store, Graph graph, const std::string& path) {
  OntologyClosure out;
  const TermId type = store.intern(Term::iri(kRdfType));
  const TermId ontology = store.intern(Term::iri(std::string(kOwl) + "Ontology"));
  const TermId imports = store.intern(Term::iri(std::string(kOwl) + "imports"));
  std::map<std::string, fs::path> folder_of;  // ontology IRI -> the folder of its file
  std::map<std::string, std::map<std::string, std::string>> catalogs;  // by catalog path
  std::set<std::string> loaded, seen;
  std::deque<std::string> queue{path};
  while (!queue.empty()) {
    const std::string file = queue.front();
    queue.pop_front();
    const std::string key = fs::weakly_canonical(file).string();
    if (!loaded.insert(key).second) continue;
    read_rdf_file(store, graph, file);
    out.files.push_back(file);
    for (const Triple& t : store.match(graph, {kAnyTerm, type, ontology})) {
      const Term& o = store.dictionary().term(t.s);
      if (o.is_iri()) folder_of.emplace(o.value, fs::path(file).parent_path());
    }
    for (const Triple& t : store.match(graph, {kAnyTerm, imports, kAnyTerm})) {
      const Term& importer = store.dictionary().term(t.s);
      const Term& imported = store.dictionary().term(t.o);
      if (!imported.is_iri() || folder_of.count(imported.value) > 0) continue;  // loaded
      if (!seen.insert(imported.value).second) continue;
      const auto at = folder_of.find(importer.value);
      const fs::path catalog =
          (at != folder_of.end() ? at->second : fs::path(file).parent_path()) / kCatalogFileName;
      std::string target;
      if (fs::is_regular_file(catalog)) {
        auto [it, added] = catalogs.try_emplace(catalog.string());
        if (added) it->second = read_xml_catalog(catalog.string());
        const auto entry = it->second.find(imported.value);
        if (entry != it->second.end()) target = entry->second;
      }
      if (target.empty()) {
        out.unresolved.push_back(imported.value);
      } else {
        queue.push_back(target);
      }
    }
  }
  return out;
}

}  // namespace faultbench::kb
