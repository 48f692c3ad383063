// The knowledge tier's speed, for docs/kb.md: reading telemetry-shaped Turtle (Serd) and
// RDF/XML (Raptor2) into the store, and adding and removing triples of known ids.

#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "kb/rdf_io.h"
#include "kb/store.h"

namespace faultbench::kb {
namespace {

// `observations` observations of ten xsd:double readings each, as Turtle.
std::string telemetry_turtle(int observations) {
  std::string text =
      "@prefix ex: <http://example.org/jackal#> .\n"
      "@prefix xsd: <http://www.w3.org/2001/XMLSchema#> .\n";
  for (int i = 0; i < observations; ++i) {
    text.append("ex:obs").append(std::to_string(i)).append(" a ex:Observation");
    for (int k = 0; k < 9; ++k) {
      text.append(" ;\n  ex:p").append(std::to_string(k)).append(" \"");
      text.append(std::to_string(i * 0.001 + k)).append("\"^^xsd:double");
    }
    text.append(" .\n");
  }
  return text;
}

void BM_ReadTurtle(benchmark::State& state) {
  const std::string text = telemetry_turtle(static_cast<int>(state.range(0)));
  std::size_t triples = 0;
  for (auto _ : state) {
    Store store;
    triples = read_rdf_string(store, Graph::kAsserted, text, RdfSyntax::kTurtle, "bench.ttl",
                              "http://example.org/");
    benchmark::DoNotOptimize(store);
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * triples));
}
BENCHMARK(BM_ReadTurtle)->Arg(100000)->Unit(benchmark::kMillisecond);

void BM_ReadRdfXml(benchmark::State& state) {
  Store source;
  read_rdf_string(source, Graph::kAsserted, telemetry_turtle(static_cast<int>(state.range(0))),
                  RdfSyntax::kTurtle, "bench.ttl", "http://example.org/");
  const std::string xml = write_rdf_string(source, Graph::kAsserted, RdfSyntax::kRdfXml);
  std::size_t triples = 0;
  for (auto _ : state) {
    Store store;
    triples = read_rdf_string(store, Graph::kAsserted, xml, RdfSyntax::kRdfXml, "bench.rdf",
                              "http://example.org/");
    benchmark::DoNotOptimize(store);
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * triples));
}
BENCHMARK(BM_ReadRdfXml)->Arg(20000)->Unit(benchmark::kMillisecond);

// Adds 1 M triples of known ids to an empty graph, then removes them all.
void BM_AddThenRemove(benchmark::State& state) {
  std::vector<Triple> triples;
  for (TermId s = 1; s <= 100000; ++s) {
    for (TermId p = 1; p <= 10; ++p) triples.push_back(Triple{s, p, (s * 10 + p) | kLiteralIdBit});
  }
  for (auto _ : state) {
    Store store;
    for (const Triple& t : triples) store.add(Graph::kLive, t);
    for (const Triple& t : triples) store.remove(Graph::kLive, t);
    benchmark::DoNotOptimize(store);
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * triples.size()));
}
BENCHMARK(BM_AddThenRemove)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace faultbench::kb
