#pragma once
// RDF/XML through Raptor2, with network, file and external-entity access switched off.

#include <string>
#include <string_view>
#include <vector>

#include "kb/internal/triple_sink.h"
#include "kb/rdf_io.h"

namespace faultbench::kb::internal {

// Parses RDF/XML into `sink`; throws base::InputError with "source:line: message" at the first
// error.
void raptor_read(std::string_view text, const std::string& source, const std::string& base_iri,
                 TripleSink& sink);

// Writes the triples of `graph` as RDF/XML (Raptor's abbreviating serialiser).
std::string raptor_write(const Store& store, Graph graph, const std::vector<Prefix>& prefixes);

}  // namespace faultbench::kb::internal
