// RDF text (kb/ontologies/*.ttl, .owl): the first byte picks Turtle (Serd), N-Triples or
// RDF/XML (Raptor); what is read is written back as Turtle and read again.

#include "kb/rdf_io.h"
#include "kb/store.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace faultbench::kb;
  if (size == 0) return 0;
  constexpr RdfSyntax kSyntaxes[] = {RdfSyntax::kTurtle, RdfSyntax::kNTriples, RdfSyntax::kRdfXml};
  faultbench::fuzz::refused_or_done([&] {
    Store store;
    read_rdf_string(store, Graph::kAsserted, faultbench::fuzz::as_text(data + 1, size - 1),
                    kSyntaxes[data[0] % 3], "fuzz", "http://example.org/fuzz");
    const std::string turtle = write_rdf_string(store, Graph::kAsserted, RdfSyntax::kTurtle);
    Store again;
    read_rdf_string(again, Graph::kAsserted, turtle, RdfSyntax::kTurtle, "fuzz-written",
                    "http://example.org/fuzz");
  });
  return 0;
}
