// SWRL rules as Protégé writes them, in Turtle (a model's ontology/tree_rules.ttl): read from
// the graph, compiled to datalog, and materialised with the OWL 2 RL rules.

#include "kb/rdf_io.h"
#include "kb/reasoner.h"
#include "kb/store.h"
#include "kb/swrl.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace faultbench::kb;
  faultbench::fuzz::refused_or_done([&] {
    Store store;
    read_rdf_string(store, Graph::kAsserted, faultbench::fuzz::as_text(data, size),
                    RdfSyntax::kTurtle, "fuzz.ttl", "http://example.org/fuzz");
    const std::vector<SwrlRule> rules = read_swrl_rules(store, Graph::kAsserted);
    Reasoner reasoner(store);
    reasoner.add_rules(enabled_rules(rules));
    reasoner.materialise();
    reasoner.inconsistencies();
  });
  return 0;
}
