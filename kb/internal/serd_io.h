#pragma once
// Turtle and N-Triples through Serd.

#include <string>
#include <string_view>
#include <vector>

#include "kb/internal/triple_sink.h"
#include "kb/rdf_io.h"

namespace faultbench::kb::internal {

// Parses Turtle (or N-Triples when `ntriples`) into `sink`; throws base::InputError with
// "source:line:column: message" at the first error.
void serd_read(std::string_view text, bool ntriples, const std::string& source,
               const std::string& base_iri, TripleSink& sink);

// Writes the triples of `graph` as Turtle (abbreviated by subject) or N-Triples.
std::string serd_write(const Store& store, Graph graph, bool ntriples,
                       const std::vector<Prefix>& prefixes);

}  // namespace faultbench::kb::internal
