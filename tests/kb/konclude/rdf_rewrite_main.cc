// rdf_rewrite IN OUT: reads an RDF file and writes it again, each in the syntax its extension
// implies, through the store's own reader and writer. The Konclude tests use it to check that
// the RDF/XML the bench writes loads in the OWL API (Protégé's parser) unchanged.

#include <iostream>

#include "base/error.h"
#include "kb/rdf_io.h"
#include "kb/store.h"

int main(int argc, char** argv) {
  using namespace faultbench::kb;
  if (argc != 3) {
    std::cerr << "usage: rdf_rewrite IN OUT\n";
    return 2;
  }
  try {
    Store store;
    read_rdf_file(store, Graph::kAsserted, argv[1]);
    write_rdf_file(store, Graph::kAsserted, argv[2], syntax_for_path(argv[2]),
                   {{"jackal", "http://faultbench.org/ontology/jackal#"},
                    {"owl", "http://www.w3.org/2002/07/owl#"},
                    {"rdfs", "http://www.w3.org/2000/01/rdf-schema#"},
                    {"xsd", "http://www.w3.org/2001/XMLSchema#"}});
  } catch (const faultbench::base::InputError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
  return 0;
}
