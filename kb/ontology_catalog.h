#pragma once
// The XML catalog Protégé reads beside an ontology (catalog-v001.xml, OASIS XML Catalogs): one
// <uri name="ONTOLOGY IRI" uri="FILE"/> per ontology, so that each owl:imports resolves to a file
// next to it and nothing is fetched from the network.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "kb/store.h"

namespace faultbench::kb {

// The IRI of the owl:Ontology that the RDF file `path` declares, or nullopt when it declares
// none. Throws base::InputError naming the file when it cannot be read or declares several.
std::optional<std::string> ontology_iri(const std::string& path);

// The catalog's text for the ontologies of `files` (paths; each entry's uri is the file's name,
// so the catalog belongs in the files' folder), in their order; a file that declares no
// ontology, which nothing can import, has no entry.
std::string xml_catalog(const std::vector<std::string>& files);

// The name Protégé looks for.
inline constexpr const char* kCatalogFileName = "catalog-v001.xml";

// The entries of the XML catalog `path` (libxml2, no network, no external entities): each
// <uri name="IRI" uri="FILE"/> in the catalog namespace, at any depth (Protégé nests them in
// <group>), FILE resolved against the catalog's folder. Throws base::InputError naming the file
// and line when it is not such XML.
std::map<std::string, std::string> read_xml_catalog(const std::string& path);

// What read_ontology_closure loaded.
struct OntologyClosure {
  std::vector<std::string> files;       // the file asked for, then each import, in load order
  std::vector<std::string> unresolved;  // imported ontology IRIs no catalog maps to a file
};

// Reads the RDF file `path` into `graph` of `store`, then every ontology it imports,
// transitively: an owl:imports IRI is looked up in the catalog-v001.xml beside the importing
// file (as Protégé resolves imports), its file read once; an IRI no catalog maps is left out
// and listed, never fetched.
OntologyClosure read_ontology_closure(Store& store, Graph graph, const std::string& path);

}  // namespace faultbench::kb
